// The runtime through solver outages (lockstep: exact and repeatable): a
// short gap holds and resumes by itself, counted; a resume is refused when
// the plan disagrees with the measured state; past T2 the fallback takes
// over and stays (hold keeps the targets, half-sitting ramps there within
// the rate limit). Scripted link outages: tests/robot/link_outage_test.cpp.
#include <gtest/gtest.h>

#include <mutex>
#include <vector>

#include "rt/runtime/runtime.h"
#include "runtime_fixtures.h"

namespace {

using hrp2::policy::RuntimeMode;
namespace rt = hrp2::rt;
namespace hp = hrp2::policy;
namespace hal = hrp2::hal;
constexpr std::int64_t kMs = 1'000'000;

struct Tick {
  std::int64_t t;
  RuntimeMode mode;
  std::array<double, hal::kNumJoints> q;
};

class ModeSink final : public hp::StateSink {
 public:
  void publish(const hp::RobotStateMsg& s) override {
    std::lock_guard lock(m);
    Tick t{s.stamp_ns, s.mode, {}};
    for (int j = 0; j < hal::kNumJoints; ++j) t.q[static_cast<std::size_t>(j)] = s.q[static_cast<std::size_t>(hal::kJointQ0 + j)];
    ticks.push_back(t);
  }
  std::mutex m;
  std::vector<Tick> ticks;
};

rt::RuntimeConfig config(std::uint64_t ticks) { return rt::testing::lockstepConfig(ticks); }

using hrp2::rt::testing::standStill;

struct OutageRun {
  std::vector<Tick> ticks;
  rt::RuntimeStatus status;
};

OutageRun run(rt::RuntimeConfig cfg, std::int64_t gap_from, std::int64_t gap_to, std::function<void(std::uint64_t, hp::Policy&)> damage) {
  rt::SimClock clock;
  rt::testing::EchoBackend hal(clock);
  rt::testing::ScheduledSource src(clock, 50 * kMs);
  src.gap_from_ns = gap_from;
  src.gap_to_ns = gap_to;
  src.damage = std::move(damage);
  ModeSink sink;
  rt::Runtime runtime(clock, hal, &src, &sink, cfg);
  EXPECT_TRUE(runtime.start().ok());
  while (runtime.running()) rt::waitUntil(clock, INT64_MAX, 10 * kMs);
  runtime.stop();
  return {sink.ticks, runtime.status()};
}

std::int64_t firstAfter(const std::vector<Tick>& ticks, std::int64_t t, RuntimeMode m) {
  for (const auto& k : ticks)
    if (k.t > t && k.mode == m) return k.t;
  return -1;
}

TEST(RuntimeOutage, AShortGapHoldsThenResumesByItself) {
  const OutageRun a = run(config(598), 1000 * kMs, 1600 * kMs, standStill);
  const OutageRun b = run(config(598), 1000 * kMs, 1600 * kMs, standStill);
  // The last policy before the gap was measured at 950 ms: hold past 1350 ms.
  const std::int64_t hold = firstAfter(a.ticks, 0, RuntimeMode::kHold);
  EXPECT_GT(hold, 1350 * kMs);
  EXPECT_LE(hold, 1355 * kMs);
  // The first policy after it (measured at 1600 ms) resumes on the next tick.
  const std::int64_t resumed = firstAfter(a.ticks, hold, RuntimeMode::kTracking);
  EXPECT_GT(resumed, 1600 * kMs);
  EXPECT_LE(resumed, 1605 * kMs);
  EXPECT_EQ(a.status.watchdog.resumes, 1u);
  EXPECT_EQ(a.status.watchdog.rearms, 0u);
  EXPECT_EQ(a.status.watchdog.fallbacks, 0u);
  EXPECT_EQ(a.status.watchdog.last_resume_hold_ns, resumed - hold);
  EXPECT_EQ(a.status.mode, RuntimeMode::kTracking);
  ASSERT_EQ(a.ticks.size(), b.ticks.size());
  for (std::size_t i = 0; i < a.ticks.size(); ++i) {
    ASSERT_EQ(a.ticks[i].mode, b.ticks[i].mode) << i;
    ASSERT_EQ(a.ticks[i].q, b.ticks[i].q) << i;
  }
}

TEST(RuntimeOutage, AResumeIsRefusedWhenThePlanDisagreesWithTheMeasuredState) {
  // After the gap the plans put the joints 0.3 rad away from where the robot holds.
  const OutageRun r = run(config(798), 1000 * kMs, 1600 * kMs, [](std::uint64_t seq, hp::Policy& p) {
    standStill(seq, p);
    if (seq <= 20) return;
    for (int k = 0; k < p.n_knots; ++k) p.qAt(k)[hal::kJointQ0 + 25] += 0.3;  // the left elbow
  });
  EXPECT_EQ(r.status.watchdog.resumes, 0u);
  EXPECT_GE(r.status.watchdog.resumes_refused, 10u);  // one per policy
  EXPECT_NEAR(r.status.resume_joint_gap_rad, 0.3, 1e-9);
  // Past T2 (the last good policy at 950 ms): the fallback, which stays.
  const std::int64_t fb = firstAfter(r.ticks, 0, RuntimeMode::kFallback);
  EXPECT_GT(fb, 2950 * kMs);
  EXPECT_LE(fb, 2955 * kMs);
  EXPECT_EQ(r.status.mode, RuntimeMode::kFallback);
  EXPECT_EQ(r.status.fallback, rt::FallbackKind::kHold);
  // Hold: the targets of the last tracked tick, unchanged to the end.
  const Tick* first = nullptr;
  for (const auto& k : r.ticks) {
    if (k.mode != RuntimeMode::kHold && k.mode != RuntimeMode::kFallback) continue;
    if (first == nullptr) first = &k;
    ASSERT_EQ(k.q, first->q) << k.t;
  }
}

TEST(RuntimeOutage, HalfSittingFallbackRampsThereWithinTheRateLimit) {
  auto cfg = config(998);
  cfg.watchdog.fallback = rt::FallbackKind::kHalfSitting;
  cfg.halfsit_ns = 1000 * kMs;
  // Wave policies (arms moving) until 1 s, then none.
  const OutageRun r = run(cfg, 1000 * kMs, INT64_MAX, {});
  const std::int64_t fb = firstAfter(r.ticks, 0, RuntimeMode::kFallback);
  ASSERT_GT(fb, 2950 * kMs);
  const auto hs = hal::halfSittingJoints();
  const Tick* entry = nullptr;
  bool moved = false;
  for (std::size_t i = 1; i < r.ticks.size(); ++i) {
    const Tick& k = r.ticks[i];
    if (k.t < fb) continue;
    if (entry == nullptr) entry = &r.ticks[i];
    for (int j = 0; j < hal::kNumJoints; ++j) {
      const auto jj = static_cast<std::size_t>(j);
      const double step = std::abs(k.q[jj] - r.ticks[i - 1].q[jj]);
      ASSERT_LE(step, hal::joints()[jj].max_velocity_rad_s * 0.005 + 1e-12) << "joint " << j << " at " << k.t;
      moved = moved || std::abs(k.q[jj] - entry->q[jj]) > 1e-3;
    }
  }
  EXPECT_TRUE(moved);  // the wave had moved the arms away from half-sitting
  // 1 s of ramp after the fallback began: the echo backend is at half-sitting.
  for (int j = 0; j < hal::kNumJoints; ++j) {
    EXPECT_NEAR(r.ticks.back().q[static_cast<std::size_t>(j)], hs[static_cast<std::size_t>(j)], 1e-9) << j;
  }
}

}  // namespace
