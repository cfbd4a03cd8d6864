// offboard/solver/state_space.h — the solver's state and its tangent space.
//
// Owns the layout of a state x = (qpos, qvel, act) of a MuJoCo model and the
// quaternion-aware difference and retraction the solver uses everywhere
// (gains, line search, warm start): dx = x ⊖ x_ref with the position part
// from mj_differentiatePos (rotation vectors for free and ball joints), so
// dx lives in the same space as mjd_transitionFD's A and B, and x ⊕ dx via
// mj_integratePos. Allocation-free.
#pragma once

#include <mujoco/mujoco.h>

namespace hrp2::solver {

struct StateSpace {
  int nq = 0, nv = 0, na = 0;
  int nx = 0;   // nq + nv + na (stored state)
  int ndx = 0;  // 2 nv + na (tangent)

  static StateSpace of(const mjModel* m) noexcept {
    StateSpace s;
    s.nq = m->nq;
    s.nv = m->nv;
    s.na = m->na;
    s.nx = m->nq + m->nv + m->na;
    s.ndx = 2 * m->nv + m->na;
    return s;
  }
};

// dx (ndx) = x ⊖ x_ref.
void stateDifference(const mjModel* m, const double* x, const double* x_ref, double* dx) noexcept;
// x (nx) = x_ref ⊕ (scale dx); x may alias x_ref.
void stateIntegrate(const mjModel* m, const double* x_ref, const double* dx, double scale, double* x) noexcept;
// x = interpolation between a and b at fraction t in [0, 1] (geodesic for
// quaternions); `scratch` holds ndx values.
void stateInterpolate(const mjModel* m, const double* a, const double* b, double t, double* x,
                      double* scratch) noexcept;

// Copy a state into / out of mjData (time untouched).
void setState(const mjModel* m, mjData* d, const double* x) noexcept;
void getState(const mjModel* m, const mjData* d, double* x) noexcept;

}  // namespace hrp2::solver
