// RTSUMMARY: the keys scripts already read keep their names and order, every
// refusal reason and trip kind has its key, nothing has a blank, and the
// human summary says the same numbers (it is written from the same fields).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "rt/robot/robot_summary.h"

namespace {

namespace rt = hrp2::rt;
namespace hp = hrp2::policy;

rt::RobotStatus sample() {
  rt::RobotStatus robot;
  rt::RuntimeStatus& s = robot.runtime;
  s.loop.ticks = 400;
  s.loop.overruns = 2;
  s.loop.minor_faults_after_warmup = 0;
  s.loop.major_faults_after_warmup = 0;
  s.mode = hp::RuntimeMode::kFallback;
  s.last_trip = rt::TripCause::kPeerLost;
  s.watchdog.trips_stale = 3;
  s.watchdog.trips_peer_lost = 1;
  s.watchdog.fallbacks = 1;
  s.watchdog.resumes = 2;
  s.receiver.accepted = 77;
  s.receiver.rejected = 5;
  s.receiver.max_lag_ns = 41'500'000;
  s.receiver.last_reject = hp::Reject::kNonFinite;
  s.allocations_measured = true;
  s.est_yaw_slips = 4;
  s.hal_state = hrp2::hal::Lifecycle::kError;
  s.hal_fault.cause = hrp2::hal::FaultCause::kNoResponse;
  s.hal_fault.joint = 19;
  std::snprintf(s.hal_fault.detail, sizeof s.hal_fault.detail, "drive silent for 3 cycles");
  robot.link.outage_policies_lost = 6;
  return robot;
}

TEST(RuntimeSummary, KeepsTheFirstKeysInTheirOrderAndAddsOneKeyPerCount) {
  hp::RejectCounters rejects;
  rejects.count(hp::Reject::kStale);
  rejects.count(hp::Reject::kStale);
  rejects.count(hp::Reject::kNonFinite);
  const rt::SummaryFields f = rt::robotSummary(sample(), &rejects, 200, 2.0);
  // What tests/jitter, tests/hil and tests/runtime/cli_test.sh match on.
  const std::vector<std::string> first = {"ticks",       "overruns",     "wake_p50_us",  "wake_p99_us",  "wake_p999_us",
                                          "wake_max_us", "tick_p50_us",  "tick_p99_us",  "tick_p999_us", "tick_max_us",
                                          "allocs",      "minflt",       "majflt",       "accepted",     "rejected",
                                          "wake_count",  "tick_count",   "missed",       "mode",         "resumes",
                                          "resume_refused", "fallbacks", "dampings",     "fallback",     "yaw_slips"};
  ASSERT_GT(f.items().size(), first.size());
  for (std::size_t i = 0; i < first.size(); ++i) EXPECT_EQ(f.items()[i].first, first[i]) << i;

  const std::string line = f.line("RTSUMMARY");
  auto l = rt::SummaryLine::parse(line, "RTSUMMARY");  // unique, well-formed keys
  ASSERT_TRUE(l) << l.error().message;
  EXPECT_EQ(l->items().size(), f.items().size());
  for (const auto& [k, v] : f.items()) EXPECT_EQ(v.find(' '), std::string::npos) << k;
  for (int i = 1; i < hp::kNumRejectReasons; ++i) {
    EXPECT_TRUE(l->has(rt::rejectKey(static_cast<hp::Reject>(i)))) << rt::rejectKey(static_cast<hp::Reject>(i));
  }
  EXPECT_EQ(*l->integer("rejected_stale"), 2);
  EXPECT_EQ(*l->integer("rejected_non_finite"), 1);
  EXPECT_EQ(*l->integer("rejected_command_out_of_range"), 0);
  for (const char* k : {"trips_stale", "trips_exhausted", "trips_peer_lost", "trips_fault", "last_trip", "rearms",
                        "clamped_ticks", "est_touchdowns", "est_yaw_slips", "est_no_anchor", "est_without_imu",
                        "est_without_ft", "outage_states_lost", "outage_policies_lost", "spliced", "max_lag_ms",
                        "telemetry_dropped", "hal_fault", "hal_fault_joint", "seconds"}) {
    EXPECT_TRUE(l->has(k)) << k;
  }
  EXPECT_EQ(*l->integer("trips_stale"), 3);
  EXPECT_EQ(*l->text("last_trip"), "peer-lost");
  EXPECT_EQ(*l->text("mode"), "fallback");
  EXPECT_DOUBLE_EQ(*l->number("max_lag_ms"), 41.5);
  EXPECT_TRUE(*l->flag("hal_fault"));
  EXPECT_EQ(*l->integer("hal_fault_joint"), 19);
  EXPECT_EQ(*l->text("hal_fault_cause"), "no-response");
  EXPECT_DOUBLE_EQ(*l->number("seconds"), 2.0);
  EXPECT_EQ(*l->integer("outage_policies_lost"), 6);  // the link's gates' counters too
  EXPECT_FALSE(*l->flag("lockstep"));
}

TEST(RuntimeSummary, TheProseSaysTheSameNumbers) {
  hp::RejectCounters rejects;
  rejects.count(hp::Reject::kStale);
  const rt::RobotStatus s = sample();
  const rt::SummaryFields f = rt::robotSummary(s, &rejects, 200, 2.0);
  const std::string text = rt::humanSummary(f, s);
  EXPECT_EQ(text.find("{?"), std::string::npos) << text;
  // The phrases tests/hil/main_job.sh and tests/runtime/cli_test.sh read.
  EXPECT_NE(text.find("trips stale=3 exhausted=0 peer-lost=1 fault=0"), std::string::npos) << text;
  EXPECT_NE(text.find("policies accepted 77, rejected stale=1, spliced 0, max lag 41.5 ms"), std::string::npos) << text;
  EXPECT_NE(text.find("automatic resumes 2 "), std::string::npos) << text;
  EXPECT_NE(text.find("estimator: touchdowns 0, yaw slips 4 "), std::string::npos) << text;
  EXPECT_NE(text.find("HAL fault: joint 19 ("), std::string::npos) << text;
  EXPECT_NE(text.find("cause no-response: drive silent for 3 cycles"), std::string::npos) << text;
  // Nothing refused: "none".
  const rt::SummaryFields clean = rt::robotSummary(rt::RobotStatus{}, nullptr, 200, 1.0);
  EXPECT_EQ(rt::rejectsText(clean), "none");
  EXPECT_NE(rt::humanSummary(clean, rt::RobotStatus{}).find("RT allocations unmeasured"), std::string::npos);
}

}  // namespace
