// offboard/solver/state_space.cpp — differences and retractions on x.
#include "offboard/solver/state_space.h"

#include <algorithm>

namespace hrp2::solver {

void stateDifference(const mjModel* m, const double* x, const double* x_ref, double* dx) noexcept {
  const int nq = m->nq, nv = m->nv, na = m->na;
  // mj_differentiatePos(m, qvel, dt, qpos1, qpos2) = (qpos2 - qpos1) / dt
  mj_differentiatePos(m, dx, 1.0, x_ref, x);
  for (int i = 0; i < nv + na; ++i) dx[nv + i] = x[nq + i] - x_ref[nq + i];
}

void stateIntegrate(const mjModel* m, const double* x_ref, const double* dx, double scale, double* x) noexcept {
  const int nq = m->nq, nv = m->nv, na = m->na;
  if (x != x_ref) std::copy(x_ref, x_ref + nq, x);
  mj_integratePos(m, x, dx, scale);
  for (int i = 0; i < nv + na; ++i) x[nq + i] = x_ref[nq + i] + scale * dx[nv + i];
}

void stateInterpolate(const mjModel* m, const double* a, const double* b, double t, double* x,
                      double* scratch) noexcept {
  stateDifference(m, b, a, scratch);
  stateIntegrate(m, a, scratch, t, x);
}

void setState(const mjModel* m, mjData* d, const double* x) noexcept {
  std::copy(x, x + m->nq, d->qpos);
  std::copy(x + m->nq, x + m->nq + m->nv, d->qvel);
  std::copy(x + m->nq + m->nv, x + m->nq + m->nv + m->na, d->act);
}

void getState(const mjModel* m, const mjData* d, double* x) noexcept {
  std::copy(d->qpos, d->qpos + m->nq, x);
  std::copy(d->qvel, d->qvel + m->nv, x + m->nq);
  std::copy(d->act, d->act + m->na, x + m->nq + m->nv);
}

}  // namespace hrp2::solver
