// Lockstep with a solver on another thread: the solver sees exactly the
// measurement instants t_i = t_0 + i τ, its policy for t_i is in force from
// the tick at t_i + τ, and two runs with random solver delays are identical.
#include "rt/robot/lockstep_cadence.h"

#include <gtest/gtest.h>

#include <thread>

#include "tests/robot/solver_thread.h"

namespace {

namespace rt = hrp2::rt;
namespace hp = hrp2::policy;
constexpr std::int64_t kMs = 1'000'000;

using Trace = rt::testing::SolverTrace;

Trace runOnce(unsigned seed, std::int64_t lag_ns) {
  rt::RobotConfig cfg;
  cfg.runtime = rt::testing::lockstepConfig(300);
  cfg.link.lockstep_lag_ns = lag_ns;
  cfg.lockstep = true;
  Trace tr = rt::testing::runAgainstSolver(cfg, seed, 3000);
  EXPECT_TRUE(tr.status.link.lockstep);
  return tr;
}

TEST(LockstepCadence, SolverSeesExactInstantsAndRunsRepeat) {
  const Trace a = runOnce(1, 100 * kMs);
  const Trace b = runOnce(2, 100 * kMs);
  ASSERT_GE(a.solver_saw.size(), 14u);  // 1.5 s / 100 ms
  for (std::size_t i = 0; i < a.solver_saw.size(); ++i) {
    EXPECT_EQ(a.solver_saw[i], 5 * kMs + static_cast<std::int64_t>(i) * 100 * kMs) << i;
  }
  EXPECT_EQ(a.solver_saw, b.solver_saw);
  // The policy computed from t_{i-1} (seq i) is in force at t_i = t_{i-1} + τ.
  for (std::size_t i = 0; i < a.active_seq.size(); ++i) EXPECT_EQ(a.active_seq[i], i) << i;
  EXPECT_EQ(a.q, b.q);
}

TEST(LockstepCadence, GateHoldsTheInstantUntilTheAnswer) {
  rt::LockstepCadence c(100 * kMs, 5 * kMs, 0);
  EXPECT_TRUE(c.allows(5 * kMs));    // the first tick
  EXPECT_FALSE(c.allows(10 * kMs));  // not before the first request
  EXPECT_TRUE(c.shouldPublish(5 * kMs));
  EXPECT_FALSE(c.shouldPublish(10 * kMs));
  EXPECT_TRUE(c.allows(100 * kMs));
  EXPECT_FALSE(c.allows(105 * kMs));  // t_0 + τ: needs the answer
  c.answered(4 * kMs);                // an answer to something else
  EXPECT_FALSE(c.allows(105 * kMs));
  c.answered(5 * kMs);
  EXPECT_TRUE(c.allows(105 * kMs));
  EXPECT_FALSE(c.allows(110 * kMs));  // not past t_1 before t_1 is published
  EXPECT_FALSE(c.shouldPublish(100 * kMs));
  EXPECT_TRUE(c.shouldPublish(105 * kMs));
  EXPECT_TRUE(c.allows(110 * kMs));
  EXPECT_EQ(c.requests(), 2u);
  rt::LockstepCadence odd(42 * kMs, 5 * kMs, 0);  // τ not a multiple of the period: rounds up
  EXPECT_EQ(odd.nextInstant(5 * kMs), 50 * kMs);
}

}  // namespace

namespace {

TEST(LockstepCadence, GivesUpOnADeadSolverAfterItsRealTimeout) {
  rt::LockstepCadence c(100 * kMs, 5 * kMs, 0, /*give_up_real_ns=*/2 * kMs);
  ASSERT_TRUE(c.shouldPublish(5 * kMs));
  EXPECT_FALSE(c.allows(105 * kMs));
  std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_TRUE(c.allows(105 * kMs));  // no answer for 2 ms of real time: stop holding
  EXPECT_EQ(c.givenUp(), 1u);
  EXPECT_TRUE(c.allows(500 * kMs));  // not per request: time runs free while the solver is gone
  EXPECT_TRUE(c.shouldPublish(105 * kMs));  // the instants go on
  EXPECT_TRUE(c.shouldPublish(205 * kMs));
  c.answered(205 * kMs);  // the solver is back: the gate holds again
  EXPECT_TRUE(c.shouldPublish(305 * kMs));
  EXPECT_FALSE(c.allows(405 * kMs));
}

}  // namespace
