// offboard/mpc/policy_export.cpp — nominal + gains -> Policy.
#include "offboard/mpc/policy_export.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace hrp2::mpc {

Status checkPolicyLayout(const mjModel* m, const solver::ControlMap& controls, std::int32_t* actuated) {
  if (m->nq != policy::kNq || m->nv != policy::kNv || m->na != 0)
    return makeError("solver model has nq " + std::to_string(m->nq) + ", nv " + std::to_string(m->nv) +
                     "; the policy needs the HRP-2 layout (37, 36)");
  if (controls.nu() > policy::kMaxControls) return makeError("more controls than a policy holds");
  for (int c = 0; c < controls.nu(); ++c) {
    const int a = controls.actuator[static_cast<std::size_t>(c)];
    if (m->actuator_trntype[a] != mjTRN_JOINT) return makeError("control " + std::to_string(c) + " is not a joint actuator");
    const int dof = m->jnt_dofadr[m->actuator_trnid[2 * a]];
    const int j = dof - hal::kJointV0;
    if (j < 0 || j >= hal::kNumJoints) return makeError("control " + std::to_string(c) + " drives no HAL joint");
    actuated[c] = j;
  }
  return {};
}

void exportPolicy(const solver::Ilqr& s, const std::int32_t* actuated, policy::ControlKind kind,
                  std::int64_t t_measured_ns, std::int64_t t_knot0_ns, std::uint64_t seq, policy::Policy& out) {
  const solver::Trajectory& tr = s.nominal();
  const int N = tr.knots, nu = s.nu(), nq = policy::kNq, nv = policy::kNv, ndx = policy::kNdx;
  const int knots = std::min(N + 1, policy::kMaxKnots);
  out.resize(knots, nu);
  out.seq = seq;
  out.kind = kind;
  out.t_measured_ns = t_measured_ns;
  out.t_apply_ns = t_knot0_ns;
  std::copy(actuated, actuated + nu, out.actuated.begin());
  const auto dt_ns = static_cast<std::int64_t>(std::llround(tr.dt * 1e9));
  for (int k = 0; k < knots; ++k) {
    out.knot_ns[static_cast<std::size_t>(k)] = t_knot0_ns + k * dt_ns;
    const double* x = tr.xAt(k);
    std::copy(x, x + nq, out.qAt(k));
    std::copy(x + nq, x + nq + nv, out.vAt(k));
    const int ku = std::min(k, N - 1);
    std::copy(tr.uAt(ku), tr.uAt(ku) + nu, out.uAt(k));
    std::copy(s.gain(ku), s.gain(ku) + static_cast<std::ptrdiff_t>(nu) * ndx, out.KAt(k));
  }
}

void convertToServoTargets(const double* k1, const double* k2, policy::Policy& p) {
  const int nu = p.nu, ndx = policy::kNdx;
  for (int k = 0; k < p.n_knots; ++k) {
    const double* q = p.qAt(k);
    const double* v = p.vAt(k);
    double* u = p.uAt(k);
    double* K = p.KAt(k);
    for (int c = 0; c < nu; ++c) {
      const int j = p.actuated[static_cast<std::size_t>(c)];
      const double inv = 1.0 / k1[c];
      u[c] = q[hal::kJointQ0 + j] + (u[c] + k2[c] * v[hal::kJointV0 + j]) * inv;
      double* row = K + static_cast<std::ptrdiff_t>(c) * ndx;
      for (int i = 0; i < ndx; ++i) row[i] *= inv;
      row[hal::kJointV0 + j] += 1.0;                          // S_q: dq of joint j
      row[policy::kNv + hal::kJointV0 + j] += k2[c] * inv;    // S_v: dv of joint j
    }
  }
  p.kind = policy::ControlKind::kPosition;
}

}  // namespace hrp2::mpc
