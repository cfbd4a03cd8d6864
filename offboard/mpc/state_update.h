// offboard/mpc/state_update.h — the state each cycle's plan starts from.
//
// Owns the state update (paper II-E) as a first-order filter of the
// measurement in the plan's state:
//   x0 = x*(t_apply) ⊕ β (x̂(t_apply) ⊖ x*(t_apply)),   β = 1 - exp(-Δt / T)
// with x̂(t_apply) the measurement predicted to t_apply (state_predictor.h),
// x*(t_apply) the previous policy's own state there and Δt the time since
// the previous measurement. T = 0 is the paper's state update (β = 1, the
// plan restarts from the measurement every cycle); no state update is
// β = 0 (the plan restarts from itself). With T > 0 a deviation from the
// plan enters it at the rate 1/T whatever the solver's rate: deviations
// slower than T (drift, slips, model error, a push) still reach the plan
// and the loop stays closed on the measurement; faster ones are left to
// the robot's feedback K, which acts on them every control tick.
//
// Why (issue 20): the 20 ms planning model gets the robot's fast modes
// wrong (the whole robot yawing on its hip-yaw servos: 9-10 Hz and damped
// on the plant, about 5 Hz and undamped in the planning copy), and one
// Gauss-Newton step per measurement re-planned from them at the solver's
// rate, a loop whose bandwidth grew as 1/τ: upper-body reaching pivoted
// on its feet at lags of 15, 20 and 30 ms. With T = 0.2 s every lag from
// 10 to 60 ms passed on both plants (66 of 66 lockstep runs; 65 of 66 since
// the plant starts settled, README "Lag sweep"), and the
// switch no longer steps the command: the plan absorbs β of the deviation
// and the robot's K covers the rest, so the new law at the measured state
// is the old one to first order. T = 0.1 s passed the sweep too, but left
// the nominal upper-body reach at 40 ms 0.36 cm worse than the paper's
// update and let multi-contact on a robot with 2 Nm of unmodelled joint
// friction fall (the hand's contact with the table entered the plan too
// slowly); T = 0.05 s failed upper-body reaching at 20 ms with encoder noise.
// Allocation-free after construction; one thread.
#pragma once

#include <cstdint>
#include <vector>

#include <mujoco/mujoco.h>

#include "policy/policy.h"

namespace hrp2::mpc {

// β for a measurement `since_s` after the previous one; tau_s = 0: 1.
double stateUpdateGain(double since_s, double tau_s) noexcept;

class StateUpdate {
 public:
  explicit StateUpdate(const mjModel* m);  // the planning model (the policy layout)
  // x (nq + nv) holds x̂(t_ns) on entry and x0 on return: the blend by β
  // from `previous`'s state at t_ns toward it (geodesic for the base
  // orientation). β = 1 leaves x as it is, β = 0 makes it the plan's state.
  void blend(const policy::Policy& previous, std::int64_t t_ns, double beta, double* x) noexcept;

 private:
  const mjModel* m_;
  std::vector<double> plan_, u_, scratch_;
};

}  // namespace hrp2::mpc
