// Scripted link outages (rt/robot/link_outage.h): the flag's text, the
// decorators alone (what they drop and count, what they pass on), and the
// robot through one (lockstep: exact): the policies arriving in the window
// are lost, no state goes out meanwhile, the robot holds and resumes; hold
// and the fallback after such a gap allocate nothing on the RT thread.
#include <gtest/gtest.h>

#include <mutex>
#include <vector>

#include "hal/model_backend.h"
#include "rt/core/alloc_guard.h"
#include "rt/robot/link_outage.h"
#include "rt/robot/robot.h"
#include "tests/robot/link_fakes.h"
#include "tests/runtime/runtime_fixtures.h"

namespace {

using hrp2::policy::RuntimeMode;
namespace rt = hrp2::rt;
namespace hp = hrp2::policy;
namespace hal = hrp2::hal;
constexpr std::int64_t kMs = 1'000'000;

rt::RobotConfig lockstep(std::uint64_t ticks) {
  rt::RobotConfig c;
  c.runtime = rt::testing::lockstepConfig(ticks);
  c.lockstep = true;
  return c;
}

struct Tick {
  std::int64_t t;
  RuntimeMode mode;
};

class ModeSink final : public hp::StateSink {
 public:
  void publish(const hp::RobotStateMsg& s) override {
    std::lock_guard lock(m);
    ticks.push_back({s.stamp_ns, s.mode});
  }
  std::mutex m;
  std::vector<Tick> ticks;
};

std::int64_t firstAfter(const std::vector<Tick>& ticks, std::int64_t t, RuntimeMode m) {
  for (const auto& k : ticks)
    if (k.t > t && k.mode == m) return k.t;
  return -1;
}

using hrp2::rt::testing::standStill;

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

TEST(LinkOutage, TheDecoratorsDropWhatArrivesInAWindowAndPassTheRestOn) {
  using Kind = hp::SourceEvent::Kind;
  rt::SimClock clock(0);
  rt::LinkOutage outage;
  ASSERT_TRUE(outage.add({100 * kMs, 50 * kMs}));
  outage.start(0);
  rt::testing::ScriptedSource src;
  src.next_gen_ns = 777;
  rt::OutageSource source(src, outage, clock, nullptr);
  EXPECT_EQ(source.nextGenNs(), 777);  // the link's schedule, passed on
  src.peer_gone = true;
  EXPECT_TRUE(source.peerGone());
  hp::Policy p;
  src.steps.push_back({Kind::kPolicy, 0});
  EXPECT_EQ(source.next(p, 0).kind, Kind::kPolicy);  // arrives at 0: up
  clock.sleepUntil(120 * kMs);
  src.steps.push_back({Kind::kPolicy, 115 * kMs});
  EXPECT_EQ(source.next(p, 0).kind, Kind::kDropped);  // arrives in the window
  EXPECT_EQ(p.t_measured_ns, 115 * kMs);             // the lost one, for whoever answers it
  EXPECT_EQ(outage.policiesLost(), 1u);
  src.steps.push_back({Kind::kPeerLost, 0});
  EXPECT_EQ(source.next(p, 0).kind, Kind::kPeerLost);  // other events pass
  clock.sleepUntil(150 * kMs);
  src.steps.push_back({Kind::kPolicy, 150 * kMs});
  EXPECT_EQ(source.next(p, 0).kind, Kind::kPolicy);  // the window is over

  rt::testing::CountingSink link;
  rt::OutageSink sink(link, outage, nullptr);
  hp::RobotStateMsg m;
  for (const std::int64_t t : {90 * kMs, 100 * kMs, 149 * kMs, 150 * kMs}) {
    m.stamp_ns = t;
    sink.publish(m);
  }
  sink.poll();
  EXPECT_EQ(link.stamps, (std::vector<std::int64_t>{90 * kMs, 150 * kMs}));
  EXPECT_EQ(outage.statesLost(), 2u);
  EXPECT_EQ(link.polls, 1);
}

TEST(RobotOutage, AScriptedLinkOutageLosesThePoliciesArrivingInIt) {
  rt::RobotConfig cfg = lockstep(598);
  cfg.link.outages.push_back({1000 * kMs, 500 * kMs});
  rt::SimClock clock;
  rt::testing::EchoBackend hal(clock);
  rt::testing::ScheduledSource src(clock, 50 * kMs);
  src.damage = standStill;
  ModeSink sink;
  rt::Robot robot(clock, hal, &src, &sink, /*answers_states=*/false, cfg);
  ASSERT_TRUE(robot.start().ok());
  while (robot.running()) rt::waitUntil(clock, INT64_MAX, 10 * kMs);
  robot.stop();
  const rt::RobotStatus s = robot.status();
  EXPECT_FALSE(s.link.lockstep);                 // no solver: no cadence
  EXPECT_EQ(s.link.outage_policies_lost, 10u);  // 1.00 .. 1.45 s at 20 Hz
  EXPECT_EQ(s.link.outage_states_lost, 100u);   // and no state goes out meanwhile (200 Hz)
  // The first state after the window: the robot holds; the first policy
  // after it (produced at 1.5 s) resumes on the next tick.
  const std::int64_t hold = firstAfter(sink.ticks, 995 * kMs, RuntimeMode::kHold);
  EXPECT_EQ(hold, 1500 * kMs);
  EXPECT_EQ(firstAfter(sink.ticks, 995 * kMs, RuntimeMode::kTracking), 1505 * kMs);
  EXPECT_EQ(s.runtime.watchdog.resumes, 1u);
}

// Hold, the resume check, the fallback's entry and its ramp run on the RT
// thread too: no allocation and no page fault there either (1 kHz; lockstep,
// so the outage lands the same way under an emulator).
TEST(RobotOutage, HoldAndFallbackAllocateNothing) {
  rt::SimClock clock;
  hal::BackendContext ctx{&clock, kMs};
  auto backend = hal::makeModelBackend("", ctx);
  ASSERT_TRUE(backend.ok());
  rt::testing::ScheduledSource src(clock, 20 * kMs);
  rt::RobotConfig cfg = lockstep(4000);
  cfg.runtime.loop.period_ns = kMs;
  cfg.runtime.loop.warmup_ticks = 200;
  cfg.runtime.watchdog.fallback = rt::FallbackKind::kHalfSitting;
  cfg.runtime.halfsit_ns = 500 * kMs;
  cfg.link.outages.push_back({500 * kMs, 2600 * kMs});  // hold at 0.9 s, fallback at 2.5 s
  rt::Robot robot(clock, *backend.value(), &src, nullptr, /*answers_states=*/false, cfg);
  ASSERT_TRUE(robot.start().ok());
  while (robot.running()) rt::waitUntil(clock, INT64_MAX, 10 * kMs);
  robot.stop();
  const rt::RobotStatus s = robot.status();
  EXPECT_EQ(s.runtime.loop.ticks, 4000u);
  EXPECT_EQ(s.runtime.watchdog.trips_stale, 1u);
  EXPECT_EQ(s.runtime.watchdog.fallbacks, 1u);
  EXPECT_EQ(s.runtime.mode, RuntimeMode::kFallback);  // policies came back at 3.1 s: no re-arm, it stays
  EXPECT_EQ(s.link.outage_policies_lost, 130u);       // 2.6 s at 50 Hz
  ASSERT_TRUE(rt::alloc_guard::interposed()) << "the allocation counting is not linked: nothing would be measured";
  EXPECT_EQ(s.runtime.rt_allocations, 0u);
  EXPECT_EQ(s.runtime.rt_frees, 0u);
  rt::testing::expectNoPageFaultsAfterWarmup(s.runtime.loop);
}

}  // namespace
