// tests/solver/ilqr_toy_test.cpp — the solver on a nonlinear problem with
// contacts (toy biped): cost decreases, warm start by shifting reproduces
// the solution moved by one knot, and derivative skipping still descends.
// Cost: ~2 s on the 2-core VM (about 25 iterations of 25 knots).
#include <gtest/gtest.h>

#include <cmath>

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
