// offboard/solver/fd_dynamics.cpp — finite-difference transition matrices.
#include "offboard/solver/fd_dynamics.h"

#include <algorithm>

#include "offboard/solver/state_space.h"

namespace hrp2::solver {
namespace {

// (b ⊖ a) / h into col (ndx).
void difference(const mjModel* m, const double* a, const double* b, double h, double* col) noexcept {
  stateDifference(m, b, a, col);
  const int ndx = 2 * m->nv + m->na;
  for (int i = 0; i < ndx; ++i) col[i] /= h;
}

// B columns of the controlled actuators: one mj_step1 for the stages at
// x_k, then one mj_step2 per nudge from the restored state.
void controlColumns(const mjModel* m, mjData* d, const ControlMap& controls, const FdSettings& s, double* B,
                    const FdScratch& w) {
  const int nv = m->nv, ndx = 2 * nv + m->na, nu = controls.nu();
  const double time = d->time;
  getState(m, d, w.state);
  std::copy(d->qacc_warmstart, d->qacc_warmstart + nv, w.warmstart);
  std::copy(d->ctrl, d->ctrl + m->nu, w.ctrl);
  auto restore = [&] {
    setState(m, d, w.state);
    std::copy(w.warmstart, w.warmstart + nv, d->qacc_warmstart);
    std::copy(w.ctrl, w.ctrl + m->nu, d->ctrl);
    d->time = time;
  };

  mj_step1(m, d);
  mj_step2(m, d);
  getState(m, d, w.next);

  for (int c = 0; c < nu; ++c) {
    const int a = controls.actuator[static_cast<std::size_t>(c)];
    const bool limited = m->actuator_ctrllimited[a] != 0;
    const double lo = m->actuator_ctrlrange[2 * a], hi = m->actuator_ctrlrange[2 * a + 1];
    const double u0 = w.ctrl[a];
    const bool fwd = !limited || (u0 + s.eps <= hi && u0 >= lo);
    const bool back = (s.centered || !fwd) && (!limited || (u0 - s.eps >= lo && u0 <= hi));
    if (fwd) {
      restore();
      d->ctrl[a] = u0 + s.eps;
      mj_step2(m, d);
      getState(m, d, w.next_plus);
    }
    if (back) {
      restore();
      d->ctrl[a] = u0 - s.eps;
      mj_step2(m, d);
      getState(m, d, w.next_minus);
    }
    if (fwd && back) {
      difference(m, w.next_minus, w.next_plus, 2 * s.eps, w.column);
    } else if (fwd) {
      difference(m, w.next, w.next_plus, s.eps, w.column);
    } else if (back) {
      difference(m, w.next_minus, w.next, s.eps, w.column);
    } else {
      std::fill(w.column, w.column + ndx, 0.0);
    }
    for (int i = 0; i < ndx; ++i) B[static_cast<std::ptrdiff_t>(i) * nu + c] = w.column[i];
  }
  restore();
}

}  // namespace

void transitionDerivatives(const mjModel* m, mjData* d, const ControlMap& controls, const FdSettings& s,
                           double* A, double* B, FdScratch w) {
  const double time = d->time;
  if (controls.all(m)) {
    mjd_transitionFD(m, d, s.eps, s.centered ? 1 : 0, A, B, nullptr, nullptr);
    d->time = time;
    return;
  }
  mjd_transitionFD(m, d, s.eps, s.centered ? 1 : 0, A, nullptr, nullptr, nullptr);
  d->time = time;
  controlColumns(m, d, controls, s, B, w);
}

}  // namespace hrp2::solver
