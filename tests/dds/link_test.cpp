// tests/dds/link_test.cpp — the robot and solver links in one process, over
// real DDS (two participants, loopback config, one domain per test): what
// each seam delivers, keep-last-1 behaviour, peer loss and closing.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "drivers/dds/dds_link.h"
#include "policy/validate.h"
#include "tests/dds/dds_test_util.h"
#include "tests/dds/test_domains.h"
#include "tests/policy/policy_fixtures.h"

namespace hrp2::dds {
namespace {

using policy::SourceEvent;
using testing::loopback;
namespace domain = testing::domain;

struct Pair {
  std::unique_ptr<DdsRobotLink> robot;
  std::unique_ptr<DdsSolverLink> solver;
};

Pair makePair(unsigned dom) {
  Pair p;
  auto r = makeDdsRobotLink(loopback(dom));
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
  auto s = makeDdsSolverLink(loopback(dom));
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().message);
  if (r.ok()) p.robot = std::move(*r);
  if (s.ok()) p.solver = std::move(*s);
  return p;
}

// Sends `p` until the robot's next() returns a policy (the first writes may
// precede the match).
SourceEvent sendUntilReceived(Pair& pr, const policy::Policy& p, policy::Policy& out) {
  const auto end = std::chrono::steady_clock::now() + testing::kDiscovery;
  while (std::chrono::steady_clock::now() < end) {
    pr.solver->send(p);
    SourceEvent e = pr.robot->next(out, 50'000'000);
    if (e.kind != SourceEvent::Kind::kTimeout) return e;
  }
  return {};
}

TEST(DdsLink, FullPolicyArrivesIntact) {
  Pair pr = makePair(domain::kLinkPolicy);
  ASSERT_TRUE(pr.robot && pr.solver);
  const policy::Policy sent = policy::testing::makeWavePolicy(rt::monotonicNowNs(), 7);
  policy::Policy got;
  const SourceEvent e = sendUntilReceived(pr, sent, got);
  ASSERT_EQ(e.kind, SourceEvent::Kind::kPolicy);
  EXPECT_EQ(got.seq, sent.seq);
  EXPECT_EQ(got.n_knots, sent.n_knots);
  EXPECT_EQ(got.nu, sent.nu);
  EXPECT_EQ(got.t_measured_ns, sent.t_measured_ns);
  EXPECT_EQ(got.t_apply_ns, sent.t_apply_ns);
  EXPECT_EQ(got.kind, sent.kind);
  EXPECT_EQ(got.actuated, sent.actuated);
  EXPECT_EQ(got.knot_ns, sent.knot_ns);
  EXPECT_EQ(got.q, sent.q);
  EXPECT_EQ(got.v, sent.v);
  EXPECT_EQ(got.u, sent.u);
  EXPECT_EQ(got.K, sent.K);
  EXPECT_EQ(got.K.size(), 25u * 30u * 72u);
  // And it passes the same validation as before it was sent.
  EXPECT_TRUE(policy::validate(got, sent.t_measured_ns, {}, 0, 0).ok());
  EXPECT_EQ(pr.robot->rejects().total(), 0u);
}

TEST(DdsLink, DecodingIntoAReservedPolicyKeepsItsStorage) {
  Pair pr = makePair(domain::kLinkKeepLast);
  ASSERT_TRUE(pr.robot && pr.solver);
  policy::Policy got;  // reserved for kMaxKnots x kMaxControls
  const double* k_storage = got.K.data();
  const double* q_storage = got.q.data();
  const policy::Policy sent = policy::testing::makeWavePolicy(rt::monotonicNowNs(), 1);
  ASSERT_EQ(sendUntilReceived(pr, sent, got).kind, SourceEvent::Kind::kPolicy);
  EXPECT_EQ(got.K.data(), k_storage);  // decoded in place: no reallocation
  EXPECT_EQ(got.q.data(), q_storage);
  // Keep-last 1: of a burst written while nobody reads, only the newest is
  // delivered.
  for (std::uint64_t s = 10; s < 20; ++s) {
    policy::Policy p = policy::testing::makeWavePolicy(rt::monotonicNowNs(), s);
    pr.solver->send(p);
  }
  // Read until the newest arrives (slow machines: give it time); what came
  // before it can only be copies of seq 1 still in flight from the match
  // loop above, never a whole burst.
  std::uint64_t last = 0;
  int burst_seen = 0;
  const auto end = std::chrono::steady_clock::now() + testing::kDiscovery;
  while (last != 19 && std::chrono::steady_clock::now() < end) {
    if (pr.robot->next(got, 1'000'000'000).kind != SourceEvent::Kind::kPolicy) continue;
    last = got.seq;
    if (got.seq >= 10) ++burst_seen;
  }
  EXPECT_EQ(last, 19u);
  EXPECT_LT(burst_seen, 10);
}

TEST(DdsLink, StatesReachTheSolverNewestFirst) {
  Pair pr = makePair(domain::kLinkState);
  ASSERT_TRUE(pr.robot && pr.solver);
  policy::RobotStateMsg s;
  s.q = hal::halfSittingQ();
  s.mode = policy::RuntimeMode::kTracking;
  s.active_policy_seq = 3;
  s.stamp_ns = 12345;
  policy::RobotStateMsg got;
  bool ok = false;
  const auto end = std::chrono::steady_clock::now() + testing::kDiscovery;
  std::uint64_t seq = 0;
  while (!ok && std::chrono::steady_clock::now() < end) {
    s.seq = ++seq;
    pr.robot->publish(s);
    ok = pr.solver->waitNewer(0, got, 20'000'000);
  }
  ASSERT_TRUE(ok);
  EXPECT_EQ(got.q, s.q);
  EXPECT_EQ(got.mode, policy::RuntimeMode::kTracking);
  EXPECT_EQ(got.active_policy_seq, 3u);
  EXPECT_EQ(got.stamp_ns, 12345);
  // Nothing newer than what it has: times out, returns false.
  EXPECT_FALSE(pr.solver->waitNewer(got.seq, got, 30'000'000));
  s.seq = got.seq + 5;
  pr.robot->publish(s);
  ASSERT_TRUE(pr.solver->waitNewer(got.seq, got, 2'000'000'000));
  EXPECT_EQ(got.seq, s.seq);
  EXPECT_GE(pr.robot->statesPublished(), 2u);
  EXPECT_EQ(pr.solver->stateRejects().total(), 0u);
}

TEST(DdsLink, TargetsArriveAndALateSolverStillGetsTheLast) {
  auto w = DdsTargetWriter::create(loopback(domain::kLinkTarget));
  ASSERT_TRUE(w.ok()) << w.error().message;
  policy::TargetMsg t;
  t.seq = 4;
  t.n = 1;
  std::snprintf(t.targets[0].name.data(), t.targets[0].name.size(), "right_hand");
  t.targets[0].pos = {0.3, -0.2, 1.0};
  ASSERT_TRUE((*w)->send(t));
  // The solver starts after the target was written (transient-local).
  auto s = makeDdsSolverLink(loopback(domain::kLinkTarget));
  ASSERT_TRUE(s.ok()) << s.error().message;
  policy::TargetMsg got;
  ASSERT_TRUE(testing::waitFor([&] { return (*s)->poll(got); }, testing::kDiscovery));
  EXPECT_EQ(got.seq, 4u);
  EXPECT_EQ(got.n, 1);
  EXPECT_STREQ(got.targets[0].name.data(), "right_hand");
  EXPECT_EQ(got.targets[0].pos[1], -0.2);
  EXPECT_FALSE((*s)->poll(got));  // consumed
}

TEST(DdsLink, SolverGoingAwayIsReportedOnceAsPeerLost) {
  Pair pr = makePair(domain::kLinkPeerLostDelete);
  ASSERT_TRUE(pr.robot && pr.solver);
  policy::Policy got;
  ASSERT_EQ(sendUntilReceived(pr, policy::testing::makeWavePolicy(rt::monotonicNowNs(), 1), got).kind,
            SourceEvent::Kind::kPolicy);
  pr.solver.reset();  // its writer disappears
  SourceEvent e = pr.robot->next(got, 5'000'000'000);
  EXPECT_EQ(e.kind, SourceEvent::Kind::kPeerLost);
  // Once: afterwards the robot just times out.
  EXPECT_EQ(pr.robot->next(got, 300'000'000).kind, SourceEvent::Kind::kTimeout);
  EXPECT_EQ(pr.robot->peerLostEvents(), 1u);
  // A new solver re-arms it.
  auto s2 = makeDdsSolverLink(loopback(domain::kLinkPeerLostDelete));
  ASSERT_TRUE(s2.ok());
  pr.solver = std::move(*s2);
  EXPECT_EQ(sendUntilReceived(pr, policy::testing::makeWavePolicy(rt::monotonicNowNs(), 2), got).kind,
            SourceEvent::Kind::kPolicy);
  EXPECT_EQ(got.seq, 2u);
}

TEST(DdsLink, SilentSolverIsLostAfterTheDeadline) {
  DdsOptions o = loopback(domain::kLinkPeerLostSilent);
  o.peer_deadline_ns = 200'000'000;
  o.offered_deadline_ns = 150'000'000;  // must stay within what the reader requests
  auto r = makeDdsRobotLink(o);
  auto s = makeDdsSolverLink(o);
  ASSERT_TRUE(r.ok() && s.ok());
  Pair pr{std::move(*r), std::move(*s)};
  policy::Policy got;
  ASSERT_EQ(sendUntilReceived(pr, policy::testing::makeWavePolicy(rt::monotonicNowNs(), 1), got).kind,
            SourceEvent::Kind::kPolicy);
  // The solver process lives on but stops sending.
  const std::int64_t t0 = rt::monotonicNowNs();
  SourceEvent e = pr.robot->next(got, 5'000'000'000);
  EXPECT_EQ(e.kind, SourceEvent::Kind::kPeerLost);
  EXPECT_GE(rt::monotonicNowNs() - t0, 150'000'000);  // not before (most of) the deadline
  EXPECT_TRUE(pr.robot->solverMatched());             // still there: silent, not gone
}

TEST(DdsLink, CloseWakesABlockedReceiver) {
  auto r = makeDdsRobotLink(loopback(domain::kLinkClose));
  ASSERT_TRUE(r.ok());
  DdsRobotLink& robot = **r;
  std::atomic<int> kind{-1};
  std::thread t([&] {
    policy::Policy p;
    kind = static_cast<int>(robot.next(p, 30'000'000'000).kind);
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  robot.close();
  t.join();
  EXPECT_EQ(kind.load(), static_cast<int>(SourceEvent::Kind::kClosed));
}

TEST(DdsLink, HeartbeatsCarryEachSidesStatus) {
  Pair pr = makePair(domain::kLinkHeartbeat);
  ASSERT_TRUE(pr.robot && pr.solver);
  pr.solver->setDegraded(true);
  policy::RobotStateMsg s;
  s.q = hal::halfSittingQ();
  s.mode = policy::RuntimeMode::kHold;
  policy::RobotStateMsg got;
  policy::Policy pol;
  const bool ok = testing::waitFor(
      [&] {
        s.seq++;
        pr.robot->publish(s);
        (void)pr.solver->waitNewer(s.seq - 1, got, 10'000'000);
        (void)pr.robot->next(pol, 10'000'000);
        return pr.solver->robotHeartbeat().seen && pr.robot->solverHeartbeat().seen &&
               pr.robot->solverHeartbeat().last.status == 1;
      },
      testing::kDiscovery);
  ASSERT_TRUE(ok);
  EXPECT_EQ(pr.solver->robotHeartbeat().last.status, static_cast<std::uint8_t>(policy::RuntimeMode::kHold));
  EXPECT_EQ(pr.robot->solverHeartbeat().last.side, 1);
  EXPECT_EQ(pr.solver->heartbeatRejects(), 0u);
}

}  // namespace
}  // namespace hrp2::dds
