// Lockstep with a solver on another thread: the solver sees exactly the
// measurement instants t_i = t_0 + i τ, its policy for t_i is in force from
// the tick at t_i + τ, and two runs with random solver delays are identical.
#include "rt/robot/lockstep_cadence.h"

#include <gtest/gtest.h>

#include <random>
#include <thread>
#include <vector>

#include "policy/link.h"
#include "policy/wave_policy.h"
#include "rt/robot/robot.h"
#include "tests/runtime/runtime_fixtures.h"

namespace {

namespace rt = hrp2::rt;
namespace hp = hrp2::policy;
constexpr std::int64_t kMs = 1'000'000;

struct Trace {
  std::vector<std::int64_t> solver_saw;     // stamps of the states the solver got
  std::vector<std::uint64_t> active_seq;    // the policy in force in each of those states
  std::vector<std::array<double, hp::kNq>> q;
};

class TeeSink final : public hp::StateSink {
 public:
  explicit TeeSink(hp::InProcessLink& link) : link_(link) {}
  void publish(const hp::RobotStateMsg& s) override { link_.publish(s); }

 private:
  hp::InProcessLink& link_;
};

Trace runOnce(unsigned seed, std::int64_t lag_ns) {
  rt::SimClock clock;
  rt::testing::EchoBackend hal(clock);
  hp::InProcessLink link;
  TeeSink sink(link);
  rt::RobotConfig cfg;
  cfg.runtime.loop.period_ns = 5 * kMs;
  cfg.runtime.loop.realtime = false;
  cfg.runtime.loop.lock_memory = false;
  cfg.runtime.loop.max_ticks = 300;
  cfg.link.lockstep_lag_ns = lag_ns;
  cfg.lockstep = true;
  Trace tr;
  std::atomic<bool> stop{false};
  std::thread solver([&] {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> delay_us(0, 3000);
    std::uint64_t last = 0, seq = 0;
    hp::RobotStateMsg s;
    hp::Policy p;
    while (!stop.load()) {
      if (!link.waitNewer(last, s, 20 * kMs)) continue;
      last = s.seq;
      tr.solver_saw.push_back(s.stamp_ns);
      tr.active_seq.push_back(s.active_policy_seq);
      tr.q.push_back(s.q);
      std::this_thread::sleep_for(std::chrono::microseconds(delay_us(rng)));  // "computing"
      hp::makeWavePolicy({}, s.stamp_ns + lag_ns, 0, ++seq, p);
      p.t_measured_ns = s.stamp_ns;
      p.t_apply_ns = s.stamp_ns + lag_ns;
      link.send(p);
    }
  });
  rt::Robot robot(clock, hal, &link, &sink, /*answers_states=*/true, cfg);
  EXPECT_TRUE(robot.start().ok());
  while (robot.running()) rt::waitUntil(clock, INT64_MAX, 10 * kMs);
  robot.stop();
  EXPECT_TRUE(robot.status().link.lockstep);
  stop.store(true);
  link.close();
  solver.join();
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
