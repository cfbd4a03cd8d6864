// offboard/solver/rollout.cpp — the forward pass.
#include "offboard/solver/rollout.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "offboard/solver/state_space.h"

namespace hrp2::solver {
namespace {

bool finite(const double* v, int n) noexcept {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

// MuJoCo's checkPos/checkVel/checkAcc reset the data (to qpos0, time 0) on a
// bad state and count a warning; mj_resetData clears the counters before
// counting, so they are cleared here before every step and read after it.
void clearBadWarnings(mjData* d) noexcept {
  d->warning[mjWARN_BADQPOS].number = 0;
  d->warning[mjWARN_BADQVEL].number = 0;
  d->warning[mjWARN_BADQACC].number = 0;
}
bool badStep(const mjData* d, double t_expected) noexcept {
  return d->warning[mjWARN_BADQPOS].number > 0 || d->warning[mjWARN_BADQVEL].number > 0 ||
         d->warning[mjWARN_BADQACC].number > 0 || std::fabs(d->time - t_expected) > 1e-9;
}

}  // namespace

double rollout(const mjModel* m, mjData* d, const ControlMap& controls, const Objective& objective,
               ObjectiveWorkspace& ws, const double* x0, const double* warmstart0, const RolloutPolicy& p,
               Trajectory& out, RolloutScratch s) {
  const int N = out.knots, nu = out.nu, nx = out.nx;
  const int ndx = 2 * m->nv + m->na;
  out.diverged = false;
  out.total = 0;
  std::fill(out.term_cost.begin(), out.term_cost.end(), 0.0);
  std::copy(x0, x0 + nx, out.xAt(0));
  setState(m, d, x0);
  if (warmstart0 != nullptr) std::copy(warmstart0, warmstart0 + m->nv, d->qacc_warmstart);
  double* term_costs = out.nterms > 0 ? out.term_cost.data() : nullptr;

  for (int k = 0; k < N; ++k) {
    d->time = out.timeAt(k);
    double* u = out.uAt(k);
    const double* ur = p.u_ref + static_cast<std::ptrdiff_t>(k) * nu;
    std::copy(ur, ur + nu, u);
    if (p.k != nullptr) {
      const double* kk = p.k + static_cast<std::ptrdiff_t>(k) * nu;
      for (int c = 0; c < nu; ++c) u[c] += p.alpha * kk[c];
    }
    if (p.K != nullptr) {
      stateDifference(m, out.xAt(k), p.x_ref + static_cast<std::ptrdiff_t>(k) * nx, s.dx);
      const double* Kk = p.K + static_cast<std::ptrdiff_t>(k) * nu * ndx;
      for (int c = 0; c < nu; ++c) {
        const double* row = Kk + static_cast<std::ptrdiff_t>(c) * ndx;
        double acc = 0;
        for (int j = 0; j < ndx; ++j) acc += row[j] * s.dx[j];
        u[c] += acc;
      }
    }
    controls.clamp(u);
    controls.apply(u, d->ctrl);
    std::copy(d->qacc_warmstart, d->qacc_warmstart + m->nv, out.warmstartAt(k));

    clearBadWarnings(d);
    mj_step1(m, d);
    const KnotInfo info{k, d->time, false};
    out.cost[static_cast<std::size_t>(k)] = objective.cost(m, d, u, info, term_costs, ws);
    mj_step2(m, d);

    getState(m, d, out.xAt(k + 1));
    if (!finite(out.xAt(k + 1), nx) || badStep(d, out.timeAt(k) + m->opt.timestep)) {
      out.diverged = true;
      out.total = std::numeric_limits<double>::infinity();
      return out.total;
    }
    out.total += out.cost[static_cast<std::size_t>(k)];
  }

  // Terminal cost: position and velocity stages at x_N.
  d->time = out.timeAt(N);
  mj_fwdPosition(m, d);
  mj_fwdVelocity(m, d);
  const KnotInfo info{N, d->time, true};
  out.cost[static_cast<std::size_t>(N)] = objective.cost(m, d, nullptr, info, term_costs, ws);
  out.total += out.cost[static_cast<std::size_t>(N)];
  if (!std::isfinite(out.total)) {
    out.diverged = true;
    out.total = std::numeric_limits<double>::infinity();
  }
  return out.total;
}

}  // namespace hrp2::solver
