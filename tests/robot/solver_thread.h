// A lockstep run of the robot against a solver on another thread, for the
// cadence's tests: the solver answers every state it gets with a wave
// policy computed from it, after a random real-time "computing" delay, so
// two runs differ only in their timing; what the solver saw and the robot
// did is kept.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <chrono>
#include <random>
#include <thread>
#include <vector>

#include "policy/link.h"
#include "policy/wave_policy.h"
#include "rt/robot/robot.h"
#include "tests/runtime/runtime_fixtures.h"

namespace hrp2::rt::testing {

struct SolverTrace {
  std::vector<std::int64_t> solver_saw;   // stamps of the states the solver got
  std::vector<std::uint64_t> active_seq;  // the policy in force in each of them
  std::vector<std::array<double, policy::kNq>> q;
  RobotStatus status;
};

// `cfg.link.lockstep_lag_ns` is τ, which the solver also plans with (t_apply = t_i + τ).
inline SolverTrace runAgainstSolver(RobotConfig cfg, unsigned seed, int max_delay_us) {
  const std::int64_t lag_ns = cfg.link.lockstep_lag_ns;
  SimClock clock;
  EchoBackend hal(clock);
  policy::InProcessLink link;
  SolverTrace tr;
  std::atomic<bool> stop{false};
  std::thread solver([&] {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> delay_us(0, max_delay_us);
    std::uint64_t last = 0, seq = 0;
    policy::RobotStateMsg s;
    policy::Policy p;
    while (!stop.load()) {
      if (!link.waitNewer(last, s, 20'000'000)) continue;
      last = s.seq;
      tr.solver_saw.push_back(s.stamp_ns);
      tr.active_seq.push_back(s.active_policy_seq);
      tr.q.push_back(s.q);
      std::this_thread::sleep_for(std::chrono::microseconds(delay_us(rng)));  // "computing"
      policy::makeWavePolicy({}, s.stamp_ns + lag_ns, 0, ++seq, p);
      p.t_measured_ns = s.stamp_ns;
      p.t_apply_ns = s.stamp_ns + lag_ns;
      link.send(p);
    }
  });
  Robot robot(clock, hal, &link, &link, /*answers_states=*/true, cfg);
  EXPECT_TRUE(robot.start().ok());
  while (robot.running()) waitUntil(clock, INT64_MAX, 10'000'000);
  robot.stop();
  stop.store(true);
  link.close();
  solver.join();
  tr.status = robot.status();
  return tr;
}

}  // namespace hrp2::rt::testing
