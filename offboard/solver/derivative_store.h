// offboard/solver/derivative_store.h — the linearisation along a trajectory.
//
// Owns the storage of what the backward pass consumes, for knots 0..N-1
// (transitions) and N (terminal cost): A_k (ndx x ndx), B_k (ndx x nu) of
// x_{k+1} = f(x_k, u_k) in the tangent space, and the cost derivatives
// l_x, l_u, l_xx, l_uu, l_ux. Row-major, allocated once.
#pragma once

#include <cstddef>
#include <vector>

#include "offboard/solver/objective.h"

namespace hrp2::solver {

struct DerivativeStore {
  int ndx = 0, nu = 0, knots = 0;  // knots = N transitions; costs have N + 1
  std::vector<double> A, B, lx, lu, lxx, luu, lux;

  void allocate(int ndx_, int nu_, int knots_) {
    ndx = ndx_;
    nu = nu_;
    knots = knots_;
    const auto n = static_cast<std::size_t>(ndx), m = static_cast<std::size_t>(nu);
    const auto N = static_cast<std::size_t>(knots), N1 = N + 1;
    A.assign(N * n * n, 0.0);
    B.assign(N * n * m, 0.0);
    lx.assign(N1 * n, 0.0);
    lu.assign(N1 * m, 0.0);
    lxx.assign(N1 * n * n, 0.0);
    luu.assign(N1 * m * m, 0.0);
    lux.assign(N1 * m * n, 0.0);
  }
  double* Aat(int k) noexcept { return A.data() + static_cast<std::ptrdiff_t>(k) * ndx * ndx; }
  double* Bat(int k) noexcept { return B.data() + static_cast<std::ptrdiff_t>(k) * ndx * nu; }
  const double* Aat(int k) const noexcept { return A.data() + static_cast<std::ptrdiff_t>(k) * ndx * ndx; }
  const double* Bat(int k) const noexcept { return B.data() + static_cast<std::ptrdiff_t>(k) * ndx * nu; }
  CostDerivatives costAt(int k) noexcept {
    const auto kk = static_cast<std::ptrdiff_t>(k);
    return {lx.data() + kk * ndx, lu.data() + kk * nu, lxx.data() + kk * ndx * ndx, luu.data() + kk * nu * nu,
            lux.data() + kk * nu * ndx};
  }
  const double* lxAt(int k) const noexcept { return lx.data() + static_cast<std::ptrdiff_t>(k) * ndx; }
  const double* luAt(int k) const noexcept { return lu.data() + static_cast<std::ptrdiff_t>(k) * nu; }
  const double* lxxAt(int k) const noexcept { return lxx.data() + static_cast<std::ptrdiff_t>(k) * ndx * ndx; }
  const double* luuAt(int k) const noexcept { return luu.data() + static_cast<std::ptrdiff_t>(k) * nu * nu; }
  const double* luxAt(int k) const noexcept { return lux.data() + static_cast<std::ptrdiff_t>(k) * nu * ndx; }
};

}  // namespace hrp2::solver
