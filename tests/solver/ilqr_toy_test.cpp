// tests/solver/ilqr_toy_test.cpp — the solver on a nonlinear problem with
// contacts (toy biped): cost decreases, warm start by shifting reproduces
// the solution moved by one knot, a shift by a fraction of a knot starts
// from the law the robot executes there, and derivative skipping still
// descends.
// Cost: ~2 s on the 2-core VM (about 25 iterations of 25 knots).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "offboard/solver/state_space.h"

#include "toy_problem.h"

namespace hrp2::solver {
namespace {

TEST(IlqrToy, CostDecreasesAndTheHandApproachesItsTarget) {
  testing::ToyProblem p;
  ASSERT_TRUE(p.build());
  IlqrSettings s;
  s.knots = 25;
  s.threads = 2;
  auto solver = Ilqr::create(p.model.get(), p.controls, *p.objective, s);
  ASSERT_TRUE(solver) << solver.error().message;
  Ilqr& ilqr = **solver;
  ASSERT_TRUE(ilqr.reset(p.x0.data(), 0.0, p.u_hold.data()));
  const double c0 = ilqr.nominal().total;
  int accepted = 0;
  double prev = c0;
  for (int i = 0; i < 12; ++i) {
    auto it = ilqr.iterate();
    ASSERT_TRUE(it) << it.error().message;
    if (it->accepted) {
      ++accepted;
      EXPECT_LT(it->cost_after, it->cost_before);
    } else {
      EXPECT_EQ(it->cost_after, it->cost_before);
    }
    EXPECT_LE(ilqr.nominal().total, prev);
    prev = ilqr.nominal().total;
  }
  EXPECT_GE(accepted, 8);
  EXPECT_LT(ilqr.nominal().total, 0.5 * c0);
  // The hand term is the largest at the start; it must have come down.
  EXPECT_LT(ilqr.nominal().term_cost[0], 0.5 * c0);
}

TEST(IlqrToy, ShiftByOneKnotReproducesTheTailOfTheSolution) {
  testing::ToyProblem p;
  ASSERT_TRUE(p.build());
  IlqrSettings s;
  s.knots = 20;
  s.threads = 2;
  auto solver = Ilqr::create(p.model.get(), p.controls, *p.objective, s);
  ASSERT_TRUE(solver);
  Ilqr& ilqr = **solver;
  ASSERT_TRUE(ilqr.reset(p.x0.data(), 0.0, p.u_hold.data()));
  for (int i = 0; i < 4; ++i) ASSERT_TRUE(ilqr.iterate());
  const Trajectory before = ilqr.nominal();
  const double dt = before.dt;
  // Starting exactly on the old x_1 one knot later, the shifted policy
  // (with its feedback, zero deviation) replays the old trajectory.
  ASSERT_TRUE(ilqr.shift(before.xAt(1), before.t0 + dt));
  const Trajectory& after = ilqr.nominal();
  EXPECT_DOUBLE_EQ(after.t0, before.t0 + dt);
  for (int k = 0; k + 1 <= before.knots; ++k) {
    for (int i = 0; i < before.nx; ++i)
      ASSERT_NEAR(after.xAt(k)[i], before.xAt(k + 1)[i], 1e-9) << "knot " << k << " i " << i;
  }
  for (int k = 0; k + 1 < before.knots; ++k)
    for (int c = 0; c < before.nu; ++c) ASSERT_NEAR(after.uAt(k)[c], before.uAt(k + 1)[c], 1e-9);
  // And one more iteration from there still works.
  auto it = ilqr.iterate();
  ASSERT_TRUE(it);
}

// A robot executing the policy holds the gains of knot k over [t_k, t_k+1)
// (policy/resample.h) and interpolates u*, x* linearly. A shift to a time
// 1.6 knots in, from a state off the plan there, must start from exactly
// that law: u = u*(t) + K_1 (x0 ⊖ x*(t)), clamped as every control is.
// (Rounding to the nearest knot took K_2: the command then stepped at the
// switch by (K_2 - K_1)(x0 ⊖ x*), issue 20.)
TEST(IlqrToy, AShiftByAFractionOfAKnotStartsFromTheLawInForceThere) {
  testing::ToyProblem p;
  ASSERT_TRUE(p.build());
  IlqrSettings s;
  s.knots = 20;
  s.threads = 2;
  auto solver = Ilqr::create(p.model.get(), p.controls, *p.objective, s);
  ASSERT_TRUE(solver);
  Ilqr& ilqr = **solver;
  ASSERT_TRUE(ilqr.reset(p.x0.data(), 0.0, p.u_hold.data()));
  for (int i = 0; i < 4; ++i) ASSERT_TRUE(ilqr.iterate());
  const mjModel* m = p.model.get();
  const Trajectory before = ilqr.nominal();
  const int nu = ilqr.nu(), ndx = 2 * m->nv + m->na;
  auto differs = [&](int a, int b) {
    for (int i = 0; i < nu * ndx; ++i)
      if (ilqr.gain(a)[i] != ilqr.gain(b)[i]) return true;
    return false;
  };
  ASSERT_TRUE(differs(1, 2)) << "the test needs knots whose gains differ";
  const std::vector<double> K1(ilqr.gain(1), ilqr.gain(1) + nu * ndx);
  const double f = 0.6;
  std::vector<double> x_ref(static_cast<std::size_t>(before.nx)), x0(x_ref.size()), scratch(static_cast<std::size_t>(ndx));
  stateInterpolate(m, before.xAt(1), before.xAt(2), f, x_ref.data(), scratch.data());
  // Off the plan: every velocity 0.05 faster (the measurement a state update brings).
  x0 = x_ref;
  for (int i = 0; i < m->nv; ++i) x0[static_cast<std::size_t>(m->nq + i)] += 0.05;
  std::vector<double> dx(static_cast<std::size_t>(ndx)), u(static_cast<std::size_t>(nu));
  stateDifference(m, x0.data(), x_ref.data(), dx.data());
  for (int c = 0; c < nu; ++c) {
    double acc = (1 - f) * before.uAt(1)[c] + f * before.uAt(2)[c];
    for (int i = 0; i < ndx; ++i) acc += K1[static_cast<std::size_t>(c * ndx + i)] * dx[static_cast<std::size_t>(i)];
    u[static_cast<std::size_t>(c)] = acc;
  }
  p.controls.clamp(u.data());
  ASSERT_TRUE(ilqr.shift(x0.data(), before.t0 + (1 + f) * before.dt));
  for (int c = 0; c < nu; ++c) EXPECT_NEAR(ilqr.nominal().uAt(0)[c], u[static_cast<std::size_t>(c)], 1e-9) << "control " << c;
}

TEST(IlqrToy, DerivativeSkippingStillDescends) {
  testing::ToyProblem p;
  ASSERT_TRUE(p.build());
  IlqrSettings s;
  s.knots = 25;
  s.threads = 2;
  s.derivative_skip = 3;
  auto solver = Ilqr::create(p.model.get(), p.controls, *p.objective, s);
  ASSERT_TRUE(solver);
  Ilqr& ilqr = **solver;
  ASSERT_TRUE(ilqr.reset(p.x0.data(), 0.0, p.u_hold.data()));
  const double c0 = ilqr.nominal().total;
  for (int i = 0; i < 8; ++i) ASSERT_TRUE(ilqr.iterate());
  EXPECT_LT(ilqr.nominal().total, 0.6 * c0);
}

}  // namespace
}  // namespace hrp2::solver
