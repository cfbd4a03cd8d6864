// The runtime through solver outages (lockstep: exact and repeatable): a
// short gap holds and resumes by itself, counted; a resume is refused when
// the plan disagrees with the measured state; past T2 the fallback takes
// over and stays (hold keeps the targets, half-sitting ramps there within
// the rate limit); scripted link outages drop what they
// should; the outage flag's text.
#include <gtest/gtest.h>

#include <mutex>
#include <vector>

#include "hal/model_backend.h"
#include "rt/core/alloc_guard.h"
#include "rt/runtime/link_outage.h"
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

// Policies that hold half-sitting (so a hold and the plan agree).
void standStill(std::uint64_t, hp::Policy& p) {
  const auto hs = hal::halfSittingQ();
  for (int k = 0; k < p.n_knots; ++k) {
    std::copy(hs.begin(), hs.end(), p.qAt(k));
    std::fill(p.vAt(k), p.vAt(k) + hp::kNv, 0.0);
    for (int c = 0; c < p.nu; ++c) p.uAt(k)[c] = hs[static_cast<std::size_t>(hal::kJointQ0 + p.actuated[static_cast<std::size_t>(c)])];
  }
}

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

TEST(RuntimeOutage, AScriptedLinkOutageLosesThePoliciesArrivingInIt) {
  auto cfg = config(598);
  cfg.outages.push_back({1000 * kMs, 500 * kMs});
  const OutageRun r = run(cfg, INT64_MAX, INT64_MAX, standStill);
  EXPECT_EQ(r.status.outage_policies_lost, 10u);  // 1.00 .. 1.45 s at 20 Hz
  EXPECT_EQ(r.status.outage_states_lost, 100u);   // and no state goes out meanwhile (200 Hz)
  // The first state after the window: the robot holds; the first policy
  // after it (produced at 1.5 s) resumes on the next tick.
  const std::int64_t hold = firstAfter(r.ticks, 995 * kMs, RuntimeMode::kHold);
  EXPECT_EQ(hold, 1500 * kMs);
  EXPECT_EQ(firstAfter(r.ticks, 995 * kMs, RuntimeMode::kTracking), 1505 * kMs);
  EXPECT_EQ(r.status.watchdog.resumes, 1u);
}

// Hold, the resume check, the fallback's entry and its ramp run on the RT
// thread too: no allocation and no page fault there either (1 kHz; lockstep,
// so the outage lands the same way under an emulator).
TEST(RuntimeOutage, HoldAndFallbackAllocateNothing) {
  rt::SimClock clock;
  hal::BackendContext ctx{&clock, kMs};
  auto backend = hal::makeModelBackend("", ctx);
  ASSERT_TRUE(backend.ok());
  rt::testing::ScheduledSource src(clock, 20 * kMs);
  rt::RuntimeConfig cfg = config(4000);
  cfg.loop.period_ns = kMs;
  cfg.loop.warmup_ticks = 200;
  cfg.watchdog.fallback = rt::FallbackKind::kHalfSitting;
  cfg.halfsit_ns = 500 * kMs;
  cfg.outages.push_back({500 * kMs, 2600 * kMs});  // hold at 0.9 s, fallback at 2.5 s
  rt::Runtime runtime(clock, *backend.value(), &src, nullptr, cfg);
  ASSERT_TRUE(runtime.start().ok());
  while (runtime.running()) rt::waitUntil(clock, INT64_MAX, 10 * kMs);
  runtime.stop();
  const auto s = runtime.status();
  EXPECT_EQ(s.loop.ticks, 4000u);
  EXPECT_EQ(s.watchdog.trips_stale, 1u);
  EXPECT_EQ(s.watchdog.fallbacks, 1u);
  EXPECT_EQ(s.mode, RuntimeMode::kFallback);  // policies came back at 3.1 s: no re-arm, it stays
  EXPECT_EQ(s.outage_policies_lost, 130u);     // 2.6 s at 50 Hz
  ASSERT_TRUE(rt::alloc_guard::interposed()) << "the allocation counting is not linked: nothing would be measured";
  EXPECT_EQ(s.rt_allocations, 0u);
  EXPECT_EQ(s.rt_frees, 0u);
  rt::testing::expectNoPageFaultsAfterWarmup(s.loop);
}

TEST(LinkOutage, ParsesWindowsAndRefusesNonsense) {
  auto w = rt::LinkOutage::parse("9.5:1000");
  ASSERT_TRUE(w.ok());
  EXPECT_EQ(w->from_ns, 9500 * kMs);
  EXPECT_EQ(w->duration_ns, 1000 * kMs);
  auto forever = rt::LinkOutage::parse("4:inf");
  ASSERT_TRUE(forever.ok());
  EXPECT_EQ(forever->duration_ns, INT64_MAX);
  for (const char* bad : {"", "5", "x:100", "5:", "5:-1", "5:0", "-1:100", "5:100:3", "5:nan"}) {
    EXPECT_FALSE(rt::LinkOutage::parse(bad).ok()) << bad;
  }
  rt::LinkOutage o;
  ASSERT_TRUE(o.add(*w));
  o.start(100 * kMs);
  EXPECT_FALSE(o.down(9599 * kMs));
  EXPECT_TRUE(o.down(9600 * kMs));
  EXPECT_TRUE(o.down(10599 * kMs));
  EXPECT_FALSE(o.down(10600 * kMs));
  EXPECT_TRUE(o.stateLost(9590 * kMs, 10 * kMs));  // its answer would arrive in the window
  EXPECT_EQ(o.statesLost(), 1u);
}

}  // namespace
