// offboard/solver/trajectory.h — one state-control trajectory and its cost.
//
// Owns the storage of a rollout over N knots: states x_0..x_N (nx each,
// see state_space.h), controls u_0..u_{N-1} (the solver's controls), the
// constraint solver's warm start at each knot (so derivatives linearise the
// same map the rollout evaluated), the cost of each knot, the cost of each
// term summed over the horizon, and whether the rollout diverged. Allocated
// once; copy-assignment between trajectories of the same size does not
// allocate.
#pragma once

#include <cstddef>
#include <vector>

namespace hrp2::solver {

struct Trajectory {
  int knots = 0, nx = 0, nu = 0, nv = 0, nterms = 0;
  double t0 = 0;   // time of knot 0 (task clock, s)
  double dt = 0;   // knot spacing (s)
  std::vector<double> x;          // (N + 1) x nx
  std::vector<double> u;          // N x nu
  std::vector<double> warmstart;  // N x nv (qacc_warmstart at each knot)
  std::vector<double> cost;       // N + 1
  std::vector<double> term_cost;  // nterms, summed over knots
  double total = 0;
  bool diverged = false;

  void allocate(int knots_, int nx_, int nu_, int nv_, int nterms_) {
    knots = knots_;
    nx = nx_;
    nu = nu_;
    nv = nv_;
    nterms = nterms_;
    const auto N = static_cast<std::size_t>(knots);
    x.assign((N + 1) * static_cast<std::size_t>(nx), 0.0);
    u.assign(N * static_cast<std::size_t>(nu), 0.0);
    warmstart.assign(N * static_cast<std::size_t>(nv), 0.0);
    cost.assign(N + 1, 0.0);
    term_cost.assign(static_cast<std::size_t>(nterms), 0.0);
  }
  double* xAt(int k) noexcept { return x.data() + static_cast<std::ptrdiff_t>(k) * nx; }
  const double* xAt(int k) const noexcept { return x.data() + static_cast<std::ptrdiff_t>(k) * nx; }
  double* uAt(int k) noexcept { return u.data() + static_cast<std::ptrdiff_t>(k) * nu; }
  const double* uAt(int k) const noexcept { return u.data() + static_cast<std::ptrdiff_t>(k) * nu; }
  double* warmstartAt(int k) noexcept { return warmstart.data() + static_cast<std::ptrdiff_t>(k) * nv; }
  const double* warmstartAt(int k) const noexcept {
    return warmstart.data() + static_cast<std::ptrdiff_t>(k) * nv;
  }
  double timeAt(int k) const noexcept { return t0 + dt * k; }
};

}  // namespace hrp2::solver
