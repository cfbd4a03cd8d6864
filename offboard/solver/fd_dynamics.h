// offboard/solver/fd_dynamics.h — A, B of one physics step by finite differences.
//
// Owns the linearisation x_{k+1} = f(x_k, u_k) at one knot on a scratch
// mjData: MuJoCo's mjd_transitionFD (forward or centred differences, C = D
// = NULL so sensors are skipped), with the 2.2.2 quirks handled — d->time
// is saved and restored (it advances on every perturbed step), and the
// derived fields it leaves behind are the caller's to recompute. When the
// solver controls only some actuators, A comes from mjd_transitionFD and
// the B columns of the controlled actuators from our own differences that
// reuse one position/velocity stage (mj_step1 once, mj_step2 per nudge),
// which is what mjd_transitionFD does internally for controls.
#pragma once

#include <mujoco/mujoco.h>

#include "offboard/solver/control_map.h"

namespace hrp2::solver {

struct FdSettings {
  double eps = 1e-6;
  bool centered = false;
};

struct FdScratch {
  double* state = nullptr;       // nq + nv + na
  double* next = nullptr;        // nq + nv + na
  double* next_plus = nullptr;   // nq + nv + na
  double* next_minus = nullptr;  // nq + nv + na
  double* column = nullptr;      // ndx
  double* warmstart = nullptr;   // nv
  double* ctrl = nullptr;        // m->nu
};

// d holds x_k, ctrl and qacc_warmstart of the knot. Writes A (ndx x ndx)
// and B (ndx x nu, the solver's controls). d's state, ctrl, time and warm
// start are as on entry afterwards; its derived fields are not.
void transitionDerivatives(const mjModel* m, mjData* d, const ControlMap& controls, const FdSettings& s,
                           double* A, double* B, FdScratch scratch);

}  // namespace hrp2::solver
