// offboard/solver/rollout.h — forward simulation of a policy, with its cost.
//
// Owns the forward pass shared by the nominal rollout, the line search and
// the warm start: from x_0, for k = 0..N-1,
//   u_k = clamp(u_ref,k + α k_k + K_k (x_k ⊖ x_ref,k))
// (k and K optional), one physics step per knot (mj_step1, the knot's cost
// on the stages it computed, mj_step2), then the terminal cost at x_N. A
// rollout diverges when a state turns non-finite or MuJoCo flags a bad
// state (its checkPos/Vel/Acc would silently reset the data to qpos0); its cost is
// then +inf. Runs on the caller's mjData and workspace; no allocation.
#pragma once

#include <mujoco/mujoco.h>

#include "offboard/solver/control_map.h"
#include "offboard/solver/objective.h"
#include "offboard/solver/trajectory.h"

namespace hrp2::solver {

struct RolloutPolicy {
  const double* x_ref = nullptr;  // (N + 1) x nx; needed when K is set
  const double* u_ref = nullptr;  // N x nu (required)
  const double* k = nullptr;      // N x nu feedforward step, scaled by alpha
  const double* K = nullptr;      // N x nu x ndx feedback gains
  double alpha = 1.0;
};

struct RolloutScratch {
  double* dx = nullptr;    // ndx
  double* ctrl = nullptr;  // m->nu
};

// out.t0, out.dt, sizes must be set; x0 (nx); warmstart0 (nv) or null to
// keep d's. Returns out.total (+inf when diverged).
double rollout(const mjModel* m, mjData* d, const ControlMap& controls, const Objective& objective,
               ObjectiveWorkspace& ws, const double* x0, const double* warmstart0, const RolloutPolicy& policy,
               Trajectory& out, RolloutScratch scratch);

}  // namespace hrp2::solver
