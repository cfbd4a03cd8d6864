// tests/dds/two_process_test.cpp — the robot link in this process, the
// solver (or an injector) in another one (dds_peer), over real DDS on
// loopback: a round trip, injected bad policies each refused with its
// counted reason while the good one stays, a killed and restarted solver,
// and wrong-version states refused on the solver's end.
#include <gtest/gtest.h>

#include <map>

#include "drivers/dds/dds_link.h"
#include "policy/validate.h"
#include "tests/dds/dds_test_util.h"
#include "tests/dds/inject_script.h"
#include "tests/dds/test_domains.h"
#include "tests/policy/policy_fixtures.h"

namespace hrp2::dds {
namespace {

using policy::Reject;
using policy::SourceEvent;
namespace domain = testing::domain;

const std::string kPeer = HRP2_DDS_PEER;

TEST(DdsTwoProcess, RoundTripStateToPolicy) {
  constexpr int kN = 50;
  auto link = makeDdsRobotLink(testing::loopback(domain::kTwoProcessRoundTrip));
  ASSERT_TRUE(link.ok()) << link.error().message;
  DdsRobotLink& robot = **link;
  const pid_t peer = testing::spawn(kPeer, {"solver", std::to_string(domain::kTwoProcessRoundTrip), "1000", "echo",
                                            std::to_string(kN)});
  ASSERT_GT(peer, 0);
  policy::RobotStateMsg s;
  s.q = hal::halfSittingQ();
  policy::Policy p;
  int answered = 0;
  std::uint64_t active = 0;
  std::int64_t active_meas = 0;
  const auto end = std::chrono::steady_clock::now() + 3 * testing::kDiscovery;
  while (answered < kN && std::chrono::steady_clock::now() < end) {
    if (s.seq != static_cast<std::uint64_t>(answered + 1)) {  // a new measurement; republished as is until answered
      s.seq = static_cast<std::uint64_t>(answered + 1);
      s.stamp_ns = rt::monotonicNowNs();
    }
    robot.publish(s);
    // Best-effort state: republish until this state's answer arrives.
    const SourceEvent e = robot.next(p, 50'000'000);
    if (e.kind != SourceEvent::Kind::kPolicy) continue;
    ASSERT_EQ(p.seq, 1000 + s.seq);
    ASSERT_EQ(p.t_measured_ns, s.stamp_ns);  // computed from the state we sent
    const auto v = policy::validate(p, rt::monotonicNowNs(), {}, active, active_meas);
    ASSERT_TRUE(v.ok()) << policy::toString(v.reason);
    active = p.seq;
    active_meas = p.t_measured_ns;
    ++answered;
  }
  EXPECT_EQ(answered, kN);
  EXPECT_EQ(testing::waitExit(peer, testing::kDiscovery), 0);
  EXPECT_EQ(robot.rejects().total(), 0u);
}

TEST(DdsTwoProcess, InjectedBadPoliciesAreRefusedWithTheirReasonAndTheGoodOneStays) {
  auto link = makeDdsRobotLink(testing::loopback(domain::kTwoProcessInject));
  ASSERT_TRUE(link.ok()) << link.error().message;
  DdsRobotLink& robot = **link;
  const auto script = testing::injectScript();
  const pid_t peer = testing::spawn(kPeer, {"inject", std::to_string(domain::kTwoProcessInject)});
  ASSERT_GT(peer, 0);

  // A minimal receiver: transport refusals and validate()'s, counted by
  // reason; the active policy replaced only by a valid one.
  policy::RejectCounters counted;
  policy::Policy active, incoming;
  bool has_active = false;
  std::vector<std::pair<Reject, std::uint64_t>> handled;  // reason, active seq afterwards
  policy::RobotStateMsg ack;
  ack.q = hal::halfSittingQ();
  policy::ValidationLimits limits;
  limits.max_age_ns = testing::kInjectMaxAgeNs;
  const auto end = std::chrono::steady_clock::now() + 4 * testing::kDiscovery;
  while (handled.size() < script.size() && std::chrono::steady_clock::now() < end) {
    const SourceEvent e = robot.next(incoming, 50'000'000);
    Reject why = Reject::kNone;
    if (e.kind == SourceEvent::Kind::kRejected) {
      why = e.reason;
    } else if (e.kind == SourceEvent::Kind::kPolicy) {
      why = policy::validate(incoming, rt::monotonicNowNs(), limits, has_active ? active.seq : 0,
                             has_active ? active.t_measured_ns : 0)
                .reason;
      if (why == Reject::kNone) {
        active = incoming;  // within reserved capacity
        has_active = true;
      }
    }
    if (e.kind == SourceEvent::Kind::kRejected || e.kind == SourceEvent::Kind::kPolicy) {
      if (why != Reject::kNone) counted.count(why);
      handled.emplace_back(why, has_active ? active.seq : 0);
    }
    ack.seq = handled.size();
    robot.publish(ack);  // the injector's cue (republished every turn: best-effort)
  }
  ASSERT_EQ(handled.size(), script.size());
  for (std::size_t i = 0; i < script.size(); ++i) {
    EXPECT_EQ(handled[i].first, script[i].expect) << script[i].name << ": got " << policy::toString(handled[i].first);
    EXPECT_EQ(handled[i].second, script[i].active_after) << script[i].name;
  }
  EXPECT_EQ(counted.get(Reject::kMalformed), 2u);
  EXPECT_EQ(counted.get(Reject::kWrongSize), 2u);
  EXPECT_EQ(counted.get(Reject::kWrongSchema), 1u);
  EXPECT_EQ(counted.get(Reject::kStale), 1u);
  EXPECT_EQ(counted.get(Reject::kNonFinite), 1u);
  EXPECT_EQ(counted.get(Reject::kOutOfOrder), 1u);
  // The transport counted its own refusals too (the wire-level ones).
  EXPECT_EQ(robot.rejects().get(Reject::kMalformed), 2u);
  EXPECT_EQ(robot.rejects().get(Reject::kWrongSize), 2u);
  EXPECT_EQ(robot.rejects().get(Reject::kWrongSchema), 1u);
  // The final active policy is the newer good one, intact.
  EXPECT_EQ(active.seq, 20u);
  EXPECT_EQ(active.K, policy::testing::makeWavePolicy(active.knot_ns[0], 20, 2).K);
  EXPECT_EQ(testing::waitExit(peer, testing::kDiscovery), 0);
}

TEST(DdsTwoProcess, KilledSolverIsLostAndARestartedOneIsHeardAgain) {
  // A deadline a loaded machine (or qemu) keeps while the solver is alive.
  DdsOptions o = testing::loopback(domain::kTwoProcessKill);
  o.peer_deadline_ns = 1'000'000'000;
  auto link = makeDdsRobotLink(o);
  ASSERT_TRUE(link.ok()) << link.error().message;
  DdsRobotLink& robot = **link;
  const std::string dom = std::to_string(domain::kTwoProcessKill);
  pid_t peer = testing::spawn(kPeer, {"solver", dom, "1", "forever", "20"});
  ASSERT_GT(peer, 0);
  policy::Policy p;
  auto receive = [&](int n) {
    int got = 0;
    const auto end = std::chrono::steady_clock::now() + 2 * testing::kDiscovery;
    while (got < n && std::chrono::steady_clock::now() < end) {
      if (robot.next(p, 100'000'000).kind == SourceEvent::Kind::kPolicy) ++got;
    }
    return got;
  };
  ASSERT_EQ(receive(10), 10);
  const std::uint64_t lost_before = robot.peerLostEvents();
  testing::killNow(peer);  // SIGKILL: no goodbye on the wire
  // Drain what was in flight, then the loss must be reported.
  SourceEvent e;
  const auto end = std::chrono::steady_clock::now() + testing::kDiscovery;
  do {
    e = robot.next(p, 5'000'000'000);
  } while (e.kind == SourceEvent::Kind::kPolicy && std::chrono::steady_clock::now() < end);
  EXPECT_EQ(e.kind, SourceEvent::Kind::kPeerLost);
  EXPECT_EQ(robot.peerLostEvents(), lost_before + 1);
  EXPECT_EQ(robot.next(p, 300'000'000).kind, SourceEvent::Kind::kTimeout);  // nothing after it
  // Restart: policies flow again (the new process counts seq from 500).
  peer = testing::spawn(kPeer, {"solver", dom, "500", "forever", "20"});
  ASSERT_GT(peer, 0);
  ASSERT_GE(receive(5), 5);
  EXPECT_GE(p.seq, 500u);
  testing::killNow(peer);
}

TEST(DdsTwoProcess, WrongVersionAndMalformedStatesAreRefusedOnTheSolverEnd) {
  auto link = makeDdsSolverLink(testing::loopback(domain::kTwoProcessWrongVersionState));
  ASSERT_TRUE(link.ok()) << link.error().message;
  DdsSolverLink& solver = **link;
  const pid_t peer = testing::spawn(kPeer, {"inject-state", std::to_string(domain::kTwoProcessWrongVersionState)});
  ASSERT_GT(peer, 0);
  policy::RobotStateMsg s;
  const bool ok = testing::waitFor(
      [&] {
        (void)solver.waitNewer(0, s, 20'000'000);
        return s.seq == 42 && solver.stateRejects().get(Reject::kWrongSchema) > 0 &&
               solver.stateRejects().get(Reject::kMalformed) > 0;
      },
      2 * testing::kDiscovery);
  testing::killNow(peer);
  EXPECT_TRUE(ok);
  EXPECT_EQ(s.seq, 42u);  // only the good state ever reached the solver
  EXPECT_EQ(solver.stateRejects().get(Reject::kNone), 0u);
}

}  // namespace
}  // namespace hrp2::dds
