// offboard/mpc/state_update.cpp — the measurement filtered into the plan.
#include "offboard/mpc/state_update.h"

#include <algorithm>
#include <cmath>

#include "offboard/solver/state_space.h"
#include "policy/resample.h"

namespace hrp2::mpc {

double stateUpdateGain(double since_s, double tau_s) noexcept {
  if (!(tau_s > 0.0)) return 1.0;
  if (!(since_s > 0.0)) return 0.0;
  return -std::expm1(-since_s / tau_s);
}

StateUpdate::StateUpdate(const mjModel* m)
    : m_(m),
      plan_(static_cast<std::size_t>(m->nq + m->nv), 0.0),
      u_(static_cast<std::size_t>(policy::kMaxControls), 0.0),
      scratch_(static_cast<std::size_t>(2 * m->nv), 0.0) {}

void StateUpdate::blend(const policy::Policy& previous, std::int64_t t_ns, double beta, double* x) noexcept {
  if (beta >= 1.0) return;
  policy::interpolateAt(previous, t_ns, plan_.data(), plan_.data() + m_->nq, u_.data(), nullptr);
  if (beta <= 0.0) {
    std::copy(plan_.begin(), plan_.end(), x);
    return;
  }
  solver::stateInterpolate(m_, plan_.data(), x, beta, x, scratch_.data());
}

}  // namespace hrp2::mpc
