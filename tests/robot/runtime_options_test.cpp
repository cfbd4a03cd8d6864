// The robot's settings (rt/robot/runtime_options.h): one binding to a
// command line for hrp2-rt and the in-process robot, one validation with
// one error line, and the defaults are the runtime's own.
#include "rt/robot/runtime_options.h"

#include <gtest/gtest.h>

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace {

namespace rt = hrp2::rt;
constexpr std::int64_t kMs = 1'000'000;

// Parses `args` with the robot's flags bound as `which` says.
rt::RuntimeOptions parse(std::vector<std::string> args, rt::RobotFlags which = rt::RobotFlags::kAll) {
  CLI::App app{"test"};
  rt::RuntimeOptions o;
  rt::bindRuntimeOptions(app, o, which);
  args.insert(args.begin(), "test");
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  app.parse(static_cast<int>(argv.size()), argv.data());
  return o;
}

TEST(RuntimeOptions, TheDefaultsAreTheRuntimesOwn) {
  auto c = rt::robotConfig(rt::RuntimeOptions{});
  ASSERT_TRUE(c) << c.error().message;
  const rt::RuntimeConfig defaults;
  EXPECT_EQ(c->runtime.loop.period_ns, defaults.loop.period_ns);
  EXPECT_EQ(c->runtime.watchdog.hold_after_ns, defaults.watchdog.hold_after_ns);
  EXPECT_EQ(c->runtime.watchdog.fallback_after_ns, defaults.watchdog.fallback_after_ns);
  EXPECT_EQ(c->runtime.watchdog.fallback, defaults.watchdog.fallback);
  EXPECT_EQ(c->runtime.watchdog.resume.enabled, defaults.watchdog.resume.enabled);
  EXPECT_EQ(c->runtime.watchdog.resume.max_joint_rad, defaults.watchdog.resume.max_joint_rad);
  EXPECT_EQ(c->runtime.watchdog.resume.max_tilt_rad, defaults.watchdog.resume.max_tilt_rad);
  EXPECT_EQ(c->runtime.watchdog.auto_rearm, defaults.watchdog.auto_rearm);
  EXPECT_EQ(c->runtime.halfsit_ns, defaults.halfsit_ns);
  EXPECT_EQ(c->runtime.receiver.limits.max_age_ns, defaults.receiver.limits.max_age_ns);
  EXPECT_EQ(c->runtime.mode, defaults.mode);
  EXPECT_EQ(c->runtime.loop.max_ticks, 0u);  // wall clock: until stopped
  EXPECT_TRUE(c->runtime.loop.realtime);
  EXPECT_FALSE(c->lockstep);
  EXPECT_TRUE(c->link.outages.empty());
}

TEST(RuntimeOptions, EveryFlagLandsInTheConfig) {
  const rt::RuntimeOptions o =
      parse({"--rate=500", "--clock=lockstep", "--duration=2", "--mode=reference", "--hold-after-ms=300",
             "--damp-after-ms=900", "--fallback=half-sitting", "--halfsit-s=1.5", "--no-auto-resume",
             "--resume-max-joint-rad=0.2", "--resume-max-tilt-rad=0.1", "--auto-rearm", "--max-policy-age-ms=250",
             "--lockstep-lag-ms=40", "--link-outage", "4.5:1000", "9:inf",
             "--link-impairment=loss_pct=2,delay_ms=10,jitter_ms=5,seed=3", "--state-every=4", "--log=/tmp/x.csv",
             "--priority=70", "--cpu=1", "--no-mlock"});
  auto c = rt::robotConfig(o);
  ASSERT_TRUE(c) << c.error().message;
  const rt::RuntimeConfig& r = c->runtime;
  EXPECT_EQ(r.loop.period_ns, 2 * kMs);
  EXPECT_TRUE(c->lockstep);
  EXPECT_EQ(r.loop.max_ticks, 1000u);
  EXPECT_FALSE(r.loop.realtime);  // lockstep: no SCHED_FIFO
  EXPECT_FALSE(r.loop.lock_memory);
  EXPECT_EQ(r.loop.priority, 70);
  EXPECT_EQ(r.loop.cpu, 1);
  EXPECT_EQ(r.mode, hrp2::policy::TrackingMode::kReference);
  EXPECT_EQ(r.watchdog.hold_after_ns, 300 * kMs);
  EXPECT_EQ(r.watchdog.fallback_after_ns, 900 * kMs);
  EXPECT_EQ(r.watchdog.fallback, rt::FallbackKind::kHalfSitting);
  EXPECT_EQ(r.halfsit_ns, 1500 * kMs);
  EXPECT_FALSE(r.watchdog.resume.enabled);
  EXPECT_DOUBLE_EQ(r.watchdog.resume.max_joint_rad, 0.2);
  EXPECT_DOUBLE_EQ(r.watchdog.resume.max_tilt_rad, 0.1);
  EXPECT_TRUE(r.watchdog.auto_rearm);
  EXPECT_EQ(r.receiver.limits.max_age_ns, 250 * kMs);
  EXPECT_EQ(r.publisher.state_every, 4);
  EXPECT_EQ(r.publisher.log_path, "/tmp/x.csv");
  EXPECT_EQ(c->link.lockstep_lag_ns, 40 * kMs);
  ASSERT_EQ(c->link.outages.size(), 2u);
  EXPECT_EQ(c->link.outages[0].from_ns, 4500 * kMs);
  EXPECT_EQ(c->link.outages[0].duration_ns, 1000 * kMs);
  EXPECT_EQ(c->link.outages[1].duration_ns, INT64_MAX);
  EXPECT_EQ(c->link.impairment.loss_pct, 2.0);
  EXPECT_EQ(c->link.impairment.delay_ms, 10.0);
  EXPECT_EQ(c->link.impairment.jitter_ms, 5.0);
  EXPECT_EQ(c->link.impairment.seed, 3u);
}

TEST(RuntimeOptions, OneErrorLineForWhatTheFlagsCannotCheckThemselves) {
  const auto error = [](std::vector<std::string> args) {
    auto c = rt::robotConfig(parse(std::move(args)));
    EXPECT_FALSE(c);
    if (c) return std::string();
    EXPECT_EQ(c.error().code, hrp2::ErrorCode::kInvalid);
    EXPECT_EQ(c.error().message.find('\n'), std::string::npos);
    return c.error().message;
  };
  EXPECT_EQ(error({"--hold-after-ms=3000", "--damp-after-ms=1000"}), "--hold-after-ms must be below --fallback-after-ms");
  EXPECT_EQ(error({"--mode=pid"}), "--mode must be feedback, feedforward or reference, not 'pid'");
  EXPECT_EQ(error({"--link-outage=5"}).rfind("--link-outage '5': no ':'", 0), 0u);
  EXPECT_EQ(error({"--link-outage", "1:1", "2:1", "3:1", "4:1", "5:1", "6:1", "7:1", "8:1", "9:1"}),
            "--link-outage: at most 8 windows");
  EXPECT_EQ(error({"--link-impairment=delay_ms=3,jitter_ms=4"}).rfind("--link-impairment: jitter_ms (4) must not exceed", 0),
            0u);
  // What CLI11 checks is refused while parsing (hrp2-rt: exit 2, one line).
  EXPECT_THROW(parse({"--fallback=crane"}), CLI::ValidationError);
  EXPECT_THROW(parse({"--rate=5000"}), CLI::ValidationError);
}

TEST(RuntimeOptions, TheInProcessRobotTakesTheRobotsSettingsButNotTheProcesssOwn) {
  const rt::RuntimeOptions o = parse({"--fallback=damping", "--hold-after-ms=200", "--link-outage=3:500", "--auto-rearm",
                                      "--max-policy-age-ms=500", "--rate=100", "--link-impairment=delay_ms=10"},
                                     rt::RobotFlags::kInProcess);
  EXPECT_EQ(o.link_impairment, "delay_ms=10");
  EXPECT_EQ(o.fallback, "damping");
  EXPECT_EQ(o.hold_after_ms, 200.0);
  EXPECT_EQ(o.link_outages, (std::vector<std::string>{"3:500"}));
  EXPECT_TRUE(o.auto_rearm);
  EXPECT_EQ(o.rate_hz, 100.0);
  // hrp2-mpc names these itself (--duration, --tracking, --plant-lag, --robot-log)
  // or they make no sense in a lockstep simulation in its process.
  for (const char* own : {"--clock=wall", "--mode=feedback", "--duration=3", "--lockstep-lag-ms=40", "--log=x.csv",
                          "--priority=50", "--cpu=0", "--no-mlock", "--no-rt", "--state-every=2"}) {
    EXPECT_THROW(parse({own}, rt::RobotFlags::kInProcess), CLI::ParseError) << own;
  }
}

}  // namespace
