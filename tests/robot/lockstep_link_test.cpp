// The lockstep cadence's decorators of the link (rt/robot/lockstep_link.h),
// alone: states pass only at the measurement instants and an unanswered
// request goes out again; a policy reaches the receiver only once simulated
// time is at the tick before the instant it answers, and answers the
// cadence when the next one is asked for; a dropped policy answers at once;
// the link's real-time "peer lost" is not passed on, the cadence's is.
#include "rt/robot/lockstep_link.h"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "tests/robot/link_fakes.h"

namespace {

namespace rt = hrp2::rt;
namespace hp = hrp2::policy;
using Kind = hp::SourceEvent::Kind;
constexpr std::int64_t kMs = 1'000'000;

using rt::testing::CountingSink;
using rt::testing::ScriptedSource;

TEST(CadencedSink, PassesTheInstantsOnlyAndRepeatsAnUnansweredRequest) {
  rt::LockstepCadence c(100 * kMs, 5 * kMs, 0);
  CountingSink link;
  rt::CadencedSink sink(link, c);
  hp::RobotStateMsg m;
  for (std::int64_t t = 5 * kMs; t <= 50 * kMs; t += 5 * kMs) {
    m.stamp_ns = t;
    sink.publish(m);
  }
  EXPECT_EQ(link.stamps, (std::vector<std::int64_t>{5 * kMs}));  // the first tick; the rest wait for τ
  sink.poll();
  EXPECT_EQ(sink.repeats(), 0u);  // not yet 200 ms of real time
  std::this_thread::sleep_for(std::chrono::milliseconds(220));
  sink.poll();
  EXPECT_EQ(sink.repeats(), 1u);
  EXPECT_EQ(link.stamps, (std::vector<std::int64_t>{5 * kMs, 5 * kMs}));  // the same request again
  c.answered(5 * kMs);
  std::this_thread::sleep_for(std::chrono::milliseconds(220));
  sink.poll();
  EXPECT_EQ(sink.repeats(), 1u);  // answered: nothing more
  m.stamp_ns = 105 * kMs;
  sink.publish(m);
  EXPECT_EQ(link.stamps.back(), 105 * kMs);  // t_1 = t_0 + τ
  EXPECT_EQ(link.polls, 3);                  // poll() goes on down the chain
}

TEST(CadencedSource, APolicyComesIntoForceAtItsInstantAndAnswersOnceHandled) {
  rt::SimClock clock(0);  // no gates: the test moves time itself
  rt::LockstepCadence c(100 * kMs, 5 * kMs, 0);
  ScriptedSource link;
  rt::CadencedSource source(link, c, clock, 5 * kMs);
  ASSERT_TRUE(c.shouldPublish(5 * kMs));  // the request t_0 = 5 ms; its instant t_0 + τ = 105 ms
  clock.sleepUntil(20 * kMs);
  link.steps.push_back({Kind::kPolicy, 5 * kMs});  // a fast solver: the answer is early
  hp::Policy p;
  EXPECT_EQ(source.next(p, 1 * kMs).kind, Kind::kTimeout);  // held until the tick before the instant
  clock.sleepUntil(95 * kMs);
  EXPECT_EQ(source.next(p, 1 * kMs).kind, Kind::kTimeout);
  clock.sleepUntil(100 * kMs);
  EXPECT_EQ(source.next(p, 1 * kMs).kind, Kind::kPolicy);
  EXPECT_EQ(p.t_measured_ns, 5 * kMs);
  EXPECT_FALSE(c.allows(105 * kMs));  // the receiver has not finished with it yet
  EXPECT_EQ(source.next(p, 0).kind, Kind::kTimeout);  // asking for the next one: handled
  EXPECT_TRUE(c.allows(105 * kMs));
}

TEST(CadencedSource, ADroppedPolicyAnswersAtOnceAndThePeerIsLostOnlyInSimulatedTime) {
  rt::SimClock clock(0);
  rt::LockstepCadence c(100 * kMs, 5 * kMs, 0, /*give_up_real_ns=*/2 * kMs);
  ScriptedSource link;
  rt::CadencedSource source(link, c, clock, 5 * kMs);
  ASSERT_TRUE(c.shouldPublish(5 * kMs));
  link.steps.push_back({Kind::kDropped, 5 * kMs});
  hp::Policy p;
  EXPECT_EQ(source.next(p, 0).kind, Kind::kDropped);
  EXPECT_TRUE(c.allows(105 * kMs));  // no answer is coming: time goes on
  link.steps.push_back({Kind::kPeerLost, 0});
  EXPECT_EQ(source.next(p, 0).kind, Kind::kTimeout);  // the link's real-time verdict is not passed on
  EXPECT_FALSE(source.peerGone());
  ASSERT_TRUE(c.shouldPublish(105 * kMs));
  std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_TRUE(c.allows(210 * kMs));  // 2 ms of real time without an answer: the cadence gives up
  EXPECT_TRUE(source.peerGone());    // and that is the robot's "peer lost"
}

}  // namespace
