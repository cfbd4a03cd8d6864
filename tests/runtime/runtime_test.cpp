// The runtime end to end on the model/echo backends: tracking, watchdog
// timing, refused policies, HAL faults (lockstep: exact and repeatable), and
// the RT-path guarantees on the wall clock (no allocation, no page fault).
#include "rt/runtime/runtime.h"

#include <gtest/gtest.h>

#include <cmath>
#include <mutex>
#include <vector>

#include "hal/model_backend.h"
#include "rt/core/alloc_guard.h"
#include "runtime_fixtures.h"

namespace {

using hrp2::policy::RuntimeMode;
namespace rt = hrp2::rt;
namespace hp = hrp2::policy;
constexpr std::int64_t kMs = 1'000'000;

class RecordingSink final : public hp::StateSink {
 public:
  void publish(const hp::RobotStateMsg& s) override {
    std::lock_guard lock(m);
    states.push_back(s);
  }
  std::mutex m;
  std::vector<hp::RobotStateMsg> states;
};

using rt::testing::lockstepConfig;

struct RunResult {
  std::vector<hp::RobotStateMsg> states;
  rt::RuntimeStatus status;
  std::uint64_t rejected_nonfinite = 0, rejected_size = 0;
};

RunResult runLockstep(rt::RuntimeConfig cfg, const std::function<void(rt::testing::ScheduledSource&)>& setup = {},
                std::int64_t fault_at_ns = INT64_MAX) {
  rt::SimClock clock;
  rt::testing::EchoBackend hal(clock);
  rt::testing::ScheduledSource src(clock, 50 * kMs);
  if (setup) setup(src);
  RecordingSink sink;
  rt::Runtime runtime(clock, hal, &src, &sink, cfg);
  EXPECT_TRUE(runtime.start().ok());
  if (fault_at_ns != INT64_MAX) {
    while (runtime.running() && clock.nowNs() < fault_at_ns) rt::waitUntil(clock, fault_at_ns, 10 * kMs);
    hal.fault_now.store(true);
  }
  while (runtime.running()) rt::waitUntil(clock, INT64_MAX, 10 * kMs);
  runtime.stop();
  RunResult r;
  r.status = runtime.status();
  r.rejected_nonfinite = runtime.rejects()->get(hp::Reject::kNonFinite);
  r.rejected_size = runtime.rejects()->get(hp::Reject::kWrongSize);
  r.states = sink.states;
  return r;
}

TEST(RuntimeLockstep, TracksPoliciesRepeatably) {
  const RunResult a = runLockstep(lockstepConfig(398));
  const RunResult b = runLockstep(lockstepConfig(398));
  ASSERT_EQ(a.states.size(), 398u);
  ASSERT_EQ(b.states.size(), 398u);
  EXPECT_EQ(a.status.loop.ticks, 398u);
  EXPECT_EQ(a.status.loop.overruns, 0u);
  EXPECT_EQ(a.status.receiver.accepted, 40u);  // 20 Hz for 1.99 s
  EXPECT_EQ(a.status.receiver.rejected, 0u);
  EXPECT_EQ(a.states.back().mode, RuntimeMode::kTracking);
  for (std::size_t i = 0; i < a.states.size(); ++i) {
    ASSERT_EQ(a.states[i].q, b.states[i].q) << "tick " << i;
    ASSERT_EQ(a.states[i].active_policy_seq, b.states[i].active_policy_seq) << "tick " << i;
  }
  // Policy k is produced at (k-1) x 50 ms and first used by the next tick.
  for (const auto& st : a.states) {
    const std::uint64_t expect = static_cast<std::uint64_t>((st.stamp_ns - 5 * kMs) / (50 * kMs)) + 1;
    ASSERT_EQ(st.active_policy_seq, expect) << "at " << st.stamp_ns;
  }
}

TEST(RuntimeLockstep, WatchdogHoldsAtT1DampsAtT2AndWaitsForRearm) {
  auto cfg = lockstepConfig(1198);
  cfg.watchdog.fallback = rt::FallbackKind::kDamping;  // the setting for a robot on a crane
  const RunResult r = runLockstep(cfg, [](rt::testing::ScheduledSource& s) {
    s.gap_from_ns = 1000 * kMs;
    s.gap_to_ns = 4000 * kMs;
  });
  std::int64_t hold_at = -1, damp_at = -1;
  std::array<double, hrp2::policy::kNq> held{};
  for (const auto& s : r.states) {
    if (hold_at < 0 && s.mode == RuntimeMode::kHold) {
      hold_at = s.stamp_ns;
      held = s.q;
    }
    if (damp_at < 0 && s.mode == RuntimeMode::kDamping) damp_at = s.stamp_ns;
    if (s.mode == RuntimeMode::kHold) {
      for (int j = 7; j < hrp2::policy::kNq; ++j) ASSERT_DOUBLE_EQ(s.q[static_cast<std::size_t>(j)], held[static_cast<std::size_t>(j)]);
    }
  }
  // The last policy was measured at 950 ms: hold once its age passes 400 ms.
  EXPECT_GT(hold_at, 1350 * kMs);
  EXPECT_LE(hold_at, 1355 * kMs);
  EXPECT_GT(damp_at, 2950 * kMs);
  EXPECT_LE(damp_at, 2955 * kMs);
  // Policies came back at 4 s, but without a re-arm the robot stays passive.
  EXPECT_EQ(r.states.back().mode, RuntimeMode::kDamping);
  EXPECT_GT(r.status.receiver.accepted, 50u);
  EXPECT_EQ(r.status.watchdog.trips_stale, 1u);
}

TEST(RuntimeLockstep, AutoRearmResumesTrackingWhenPoliciesReturn) {
  auto cfg = lockstepConfig(1198);
  cfg.watchdog.auto_rearm = true;
  const RunResult r = runLockstep(cfg, [](rt::testing::ScheduledSource& s) {
    s.gap_from_ns = 1000 * kMs;
    s.gap_to_ns = 4000 * kMs;
  });
  EXPECT_EQ(r.states.back().mode, RuntimeMode::kTracking);
  EXPECT_EQ(r.status.watchdog.rearms, 1u);
  std::int64_t resumed = -1;
  for (const auto& s : r.states) {
    if (s.stamp_ns > 3000 * kMs && s.mode == RuntimeMode::kTracking) {
      resumed = s.stamp_ns;
      break;
    }
  }
  EXPECT_GT(resumed, 4000 * kMs);
  EXPECT_LE(resumed, 4005 * kMs);
}

TEST(RuntimeLockstep, RefusedPoliciesAreCountedAndNeverActive) {
  const RunResult r = runLockstep(lockstepConfig(598), [](rt::testing::ScheduledSource& s) {
    s.damage = [](std::uint64_t seq, hp::Policy& p) {
      if (seq % 3 == 0) p.uAt(4)[7] = std::nan("");
      else if (seq % 5 == 0) p.K.pop_back();
    };
  });
  EXPECT_EQ(r.status.receiver.accepted + r.status.receiver.rejected, 60u);
  EXPECT_EQ(r.rejected_nonfinite, 20u);  // 3, 6, ..., 60
  EXPECT_EQ(r.rejected_size, 8u);        // 5, 10, 20, 25, 35, 40, 50, 55
  for (const auto& s : r.states) {
    ASSERT_FALSE(s.active_policy_seq != 0 && s.active_policy_seq % 3 == 0) << s.active_policy_seq;
    ASSERT_FALSE(s.active_policy_seq != 0 && s.active_policy_seq % 5 == 0) << s.active_policy_seq;
  }
  EXPECT_EQ(r.states.back().mode, RuntimeMode::kTracking);
  EXPECT_EQ(r.states.back().policies_rejected, 28u);
}

TEST(RuntimeLockstep, HalFaultNamesTheJointAndHoldsSafe) {
  const RunResult r = runLockstep(lockstepConfig(398), {}, 1000 * kMs);
  EXPECT_EQ(r.status.mode, RuntimeMode::kFault);
  EXPECT_EQ(r.status.hal_state, hrp2::hal::Lifecycle::kError);
  EXPECT_EQ(r.status.hal_fault.joint, 19);
  EXPECT_EQ(r.status.hal_fault.cause, hrp2::hal::FaultCause::kNoResponse);
  EXPECT_GT(r.status.hal_refused, 0u);
  EXPECT_EQ(r.states.back().mode, RuntimeMode::kFault);
}

// The tick with the estimator on its whole path (IMU and F/T valid) and
// on its fallback (the model backend has neither).
void expectNoAllocationsNoPageFaults(hrp2::hal::Backend& hal, rt::WallClock& clock) {
  rt::testing::ScheduledSource src(clock, 20 * kMs);  // 50 Hz
  rt::RuntimeConfig cfg;
  cfg.loop.period_ns = kMs;  // 1 kHz
  cfg.loop.max_ticks = 3000;
  cfg.loop.warmup_ticks = 200;
  rt::Runtime runtime(clock, hal, &src, nullptr, cfg);
  ASSERT_TRUE(runtime.start().ok());
  while (runtime.running()) rt::waitUntil(clock, INT64_MAX, 10 * kMs);
  runtime.stop();
  const auto s = runtime.status();
  EXPECT_EQ(s.loop.ticks, 3000u);
  EXPECT_GE(s.receiver.accepted, 10u);  // many policies arrived while the loop ran
  EXPECT_EQ(s.receiver.rejected, 0u);
  EXPECT_EQ(s.wakeup.count, 3000u);
  EXPECT_EQ(s.duration.count, 3000u);
  ASSERT_TRUE(hrp2::rt::alloc_guard::interposed()) << "the allocation counting is not linked: nothing would be measured";
  EXPECT_EQ(s.rt_allocations, 0u);
  EXPECT_EQ(s.rt_frees, 0u);
  rt::testing::expectNoPageFaultsAfterWarmup(s.loop);
}

TEST(RuntimeWallClock, NoAllocationsNoPageFaultsWhilePoliciesArrive) {
  rt::WallClock clock;
  hrp2::hal::BackendContext ctx{&clock, kMs};
  auto hal = hrp2::hal::makeModelBackend("", ctx);
  ASSERT_TRUE(hal.ok());
  expectNoAllocationsNoPageFaults(*hal.value(), clock);
}

TEST(RuntimeWallClock, NoAllocationsNoPageFaultsWithTheEstimatorOnImuAndFt) {
  rt::WallClock clock;
  rt::testing::EchoBackend hal(clock, /*sensors=*/true);
  expectNoAllocationsNoPageFaults(hal, clock);
}

// The state the runtime sends the solver is the estimator's: a robot
// standing in half-sitting is where halfSittingQ() puts it, estimated.
TEST(RuntimeLockstep, TheStateSentIsTheEstimatorsBase) {
  rt::SimClock clock;
  rt::testing::EchoBackend hal(clock, /*sensors=*/true);
  RecordingSink sink;
  rt::Runtime runtime(clock, hal, nullptr, &sink, lockstepConfig(50));
  ASSERT_TRUE(runtime.start().ok());
  while (runtime.running()) rt::waitUntil(clock, INT64_MAX, 10 * kMs);
  runtime.stop();
  ASSERT_FALSE(sink.states.empty());
  const auto q0 = hrp2::hal::halfSittingQ();
  const auto& s = sink.states.back();
  EXPECT_TRUE(s.base_measured);
  for (int k = 0; k < 7; ++k) EXPECT_NEAR(s.q[static_cast<std::size_t>(k)], q0[static_cast<std::size_t>(k)], 1e-6) << k;
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(s.v[static_cast<std::size_t>(k)], 0.0, 1e-6) << k;
}

}  // namespace
