// Link impairment (rt/robot/link_impairment.h): the flag's text; the draws
// (per measurement stamp: seeded, repeatable, at the rates asked for); the
// decorator on a runtime clock the test moves (held for the delay, in
// sending order, lost and overflowing policies counted and handed back as
// dropped); in lockstep only the loss, the delay being the cadence's; and a
// lockstep run with a solver thread and a jittered lag: the solver sees
// t_{i+1} = t_i + τ + d_i (rounded up to a tick), each policy is in force
// from that instant, and two runs with different solver timings agree.
#include "rt/robot/link_impairment.h"

#include <gtest/gtest.h>

#include <vector>

#include "tests/robot/link_fakes.h"
#include "tests/robot/solver_thread.h"

namespace {

namespace rt = hrp2::rt;
namespace hp = hrp2::policy;
using Kind = hp::SourceEvent::Kind;
constexpr std::int64_t kMs = 1'000'000;

rt::ImpairmentSpec spec(const char* text) {
  auto s = rt::parseImpairment(text);
  EXPECT_TRUE(s) << (s ? "" : s.error().message);
  return s ? *s : rt::ImpairmentSpec{};
}

TEST(LinkImpairment, ParsesItsSettingsAndRefusesNonsenseInOneLine) {
  const rt::ImpairmentSpec s = spec("loss_pct=5,delay_ms=10,jitter_ms=5,seed=7");
  EXPECT_EQ(s.loss_pct, 5.0);
  EXPECT_EQ(s.delay_ms, 10.0);
  EXPECT_EQ(s.jitter_ms, 5.0);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_TRUE(s.active());
  EXPECT_TRUE(s.delays());
  EXPECT_FALSE(spec("loss_pct=3").delays());
  EXPECT_FALSE(spec("").active());
  const auto error = [](const char* text) {
    auto parsed = rt::parseImpairment(text);
    EXPECT_FALSE(parsed) << text;
    return parsed ? std::string() : parsed.error().message;
  };
  EXPECT_EQ(error("delay_ms=1,jitter_ms=5"),
            "--link-impairment: jitter_ms (5) must not exceed delay_ms (1): a policy cannot arrive before it was sent");
  EXPECT_EQ(error("lag=3").rfind("--link-impairment: unknown argument 'lag'", 0), 0u);
  EXPECT_EQ(error("loss_pct=101"), "--link-impairment: argument loss_pct=101 is outside [0, 100]");
  for (const char* bad : {"delay_ms=-1", "delay_ms=nan", "delay_ms=2000", "seed=1.5", "seed=-1", "loss_pct=5,loss_pct=6",
                          "jitter_ms=1", "10"}) {
    EXPECT_FALSE(rt::parseImpairment(bad)) << bad;
  }
}

TEST(LinkImpairment, DrawsArePerStampSeededAndAtTheRatesAskedFor) {
  const rt::LinkImpairment a(spec("loss_pct=20,delay_ms=10,jitter_ms=5,seed=3"));
  const rt::LinkImpairment same(spec("loss_pct=20,delay_ms=10,jitter_ms=5,seed=3"));
  const rt::LinkImpairment other(spec("loss_pct=20,delay_ms=10,jitter_ms=5,seed=4"));
  int lost = 0, differ = 0;
  double sum = 0;
  std::int64_t lo = INT64_MAX, hi = 0;
  constexpr int kN = 20000;
  for (int i = 0; i < kN; ++i) {
    const std::int64_t t = 5 * kMs * i;
    EXPECT_EQ(a.lost(t), same.lost(t));
    EXPECT_EQ(a.delayNs(t), same.delayNs(t));
    differ += a.delayNs(t) != other.delayNs(t);
    lost += a.lost(t);
    const std::int64_t d = a.delayNs(t);
    sum += static_cast<double>(d);
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  EXPECT_NEAR(static_cast<double>(lost) / kN, 0.20, 0.02);
  EXPECT_GE(lo, 5 * kMs);
  EXPECT_LE(hi, 15 * kMs);
  EXPECT_LT(lo, 5 * kMs + kMs / 10);  // the whole [D - J, D + J] is drawn
  EXPECT_GT(hi, 15 * kMs - kMs / 10);
  EXPECT_NEAR(sum / kN, 10.0 * kMs, 0.1 * kMs);
  EXPECT_GT(differ, kN * 9 / 10);  // another seed, other draws
  const rt::LinkImpairment fixed(spec("delay_ms=7"));
  EXPECT_EQ(fixed.delayNs(123), 7 * kMs);
  EXPECT_FALSE(fixed.lost(123));
  const rt::LinkImpairment all(spec("loss_pct=100"));
  EXPECT_TRUE(all.lost(0));
  EXPECT_EQ(all.delayNs(0), 0);
}

// Two stamps 5 ms apart whose draws would have the second overtake the first.
std::pair<std::int64_t, std::int64_t> anOvertakingPair(const rt::LinkImpairment& imp) {
  for (std::int64_t t = 0;; t += 5 * kMs) {
    if (imp.delayNs(t + 5 * kMs) + 5 * kMs < imp.delayNs(t)) return {t, t + 5 * kMs};
  }
}

TEST(ImpairedSource, HoldsEachPolicyForItsDelayAndNeverLetsOneOvertake) {
  rt::SimClock clock(0);  // the runtime clock, moved by the test
  const rt::LinkImpairment imp(spec("delay_ms=10,jitter_ms=5,seed=11"));
  rt::testing::ScriptedSource link;
  rt::ImpairedSource source(link, imp, clock, /*hold=*/true);
  const auto [t1, t2] = anOvertakingPair(imp);
  clock.sleepUntil(t1);
  link.steps.push_back({Kind::kPolicy, t1});
  hp::Policy p;
  EXPECT_EQ(source.next(p, kMs).kind, Kind::kTimeout);  // arrived at t1, held
  clock.sleepUntil(t2);
  link.steps.push_back({Kind::kPolicy, t2});
  EXPECT_EQ(source.next(p, kMs).kind, Kind::kTimeout);  // arrived at t2, held behind the first
  const std::int64_t due1 = t1 + imp.delayNs(t1);
  ASSERT_GT(due1, t2 + imp.delayNs(t2));  // its own delay would have it out first
  clock.sleepUntil(due1 - 1);
  EXPECT_EQ(source.next(p, kMs).kind, Kind::kTimeout);
  clock.sleepUntil(due1);
  ASSERT_EQ(source.next(p, kMs).kind, Kind::kPolicy);
  EXPECT_EQ(p.t_measured_ns, t1);
  ASSERT_EQ(source.next(p, kMs).kind, Kind::kPolicy);  // due as soon as the one ahead of it is out
  EXPECT_EQ(p.t_measured_ns, t2);
  const rt::ImpairmentCounters c = source.counters();
  EXPECT_EQ(c.delayed, 2u);
  EXPECT_EQ(c.lost, 0u);
  EXPECT_DOUBLE_EQ(c.delay_max_ms, static_cast<double>(due1 - t1) * 1e-6);
}

TEST(ImpairedSource, LostAndOverflowingPoliciesAreCountedAndHandedBackAsDropped) {
  rt::SimClock clock(0);
  const rt::LinkImpairment lossy(spec("loss_pct=100,delay_ms=10"));
  rt::testing::ScriptedSource link;
  rt::ImpairedSource source(link, lossy, clock, /*hold=*/true);
  link.steps.push_back({Kind::kPolicy, 42});
  hp::Policy p;
  EXPECT_EQ(source.next(p, kMs).kind, Kind::kDropped);
  EXPECT_EQ(p.t_measured_ns, 42);  // which one was lost (a cadence answers it)
  EXPECT_EQ(source.counters().lost, 1u);

  const rt::LinkImpairment slow(spec("delay_ms=500"));
  rt::ImpairedSource queue(link, slow, clock, /*hold=*/true);
  for (int i = 0; i < rt::kImpairmentQueue; ++i) {
    link.steps.push_back({Kind::kPolicy, i * 5 * kMs});
    EXPECT_EQ(queue.next(p, 0).kind, Kind::kTimeout) << i;
  }
  link.steps.push_back({Kind::kPolicy, 1000 * kMs});
  EXPECT_EQ(queue.next(p, kMs).kind, Kind::kDropped);  // the queue is full: tail drop
  EXPECT_EQ(p.t_measured_ns, 1000 * kMs);
  EXPECT_EQ(queue.counters().overflow, 1u);
  clock.sleepUntil(500 * kMs);
  for (int i = 0; i < rt::kImpairmentQueue; ++i) {
    ASSERT_EQ(queue.next(p, kMs).kind, Kind::kPolicy) << i;
    EXPECT_EQ(p.t_measured_ns, i * 5 * kMs);
  }
  link.steps.push_back({Kind::kClosed, 0});
  EXPECT_EQ(queue.next(p, kMs).kind, Kind::kClosed);  // other events pass at once
}

TEST(ImpairedSource, InLockstepItOnlyDropsAndTheCadenceCarriesTheDelay) {
  rt::SimClock clock(0);
  const rt::LinkImpairment imp(spec("loss_pct=50,delay_ms=10,jitter_ms=5,seed=5"));
  rt::testing::ScriptedSource link;
  rt::ImpairedSource source(link, imp, clock, /*hold=*/false);
  hp::Policy p;
  int lost = 0;
  for (int i = 0; i < 200; ++i) {
    const std::int64_t t = i * 5 * kMs;
    link.steps.push_back({Kind::kPolicy, t});
    const Kind k = source.next(p, 0).kind;  // at once: no holding here
    EXPECT_EQ(k, imp.lost(t) ? Kind::kDropped : Kind::kPolicy) << i;
    lost += k == Kind::kDropped;
  }
  EXPECT_EQ(source.counters().lost, static_cast<std::uint64_t>(lost));
  EXPECT_EQ(source.counters().delayed, static_cast<std::uint64_t>(200 - lost));
  // The cadence: the answer to t_i comes into force at t_i + τ + d_i, rounded up to a tick.
  const rt::LockstepCadence c(40 * kMs, 5 * kMs, 0, rt::LockstepCadence::kGiveUpRealNs, &imp);
  for (std::int64_t t = 0; t < 100 * kMs; t += 5 * kMs) {
    const std::int64_t lag = 40 * kMs + imp.delayNs(t);
    EXPECT_EQ(c.nextInstant(t), t + (lag + 5 * kMs - 1) / (5 * kMs) * 5 * kMs) << t;
  }
}

// The lockstep run: a solver thread answering every state after a random
// real-time delay, policies in force from the jittered instant.
using Trace = rt::testing::SolverTrace;

Trace runJittered(unsigned solver_seed, const char* impairment) {
  rt::RobotConfig cfg;
  cfg.runtime = rt::testing::lockstepConfig(300);
  cfg.lockstep = true;
  cfg.link.lockstep_lag_ns = 40 * kMs;
  cfg.link.impairment = spec(impairment);
  return rt::testing::runAgainstSolver(cfg, solver_seed, 2000);
}

TEST(ImpairedLockstep, TheLagVariesPerRequestAndRunsRepeat) {
  const char* kJitter = "delay_ms=10,jitter_ms=5,seed=9";
  const Trace a = runJittered(1, kJitter);
  const Trace b = runJittered(2, kJitter);
  const rt::LinkImpairment imp(spec(kJitter));
  ASSERT_GE(a.solver_saw.size(), 20u);  // 1.5 s / (40 + 10 ± 5 ms): no deadlock
  EXPECT_EQ(a.solver_saw.front(), 5 * kMs);
  for (std::size_t i = 1; i < a.solver_saw.size(); ++i) {
    const std::int64_t t = a.solver_saw[i - 1], lag = 40 * kMs + imp.delayNs(t);
    EXPECT_EQ(a.solver_saw[i], t + (lag + 5 * kMs - 1) / (5 * kMs) * 5 * kMs) << i;
    EXPECT_EQ(a.active_seq[i], i) << i;  // the answer to t_{i-1} is in force at t_i
  }
  EXPECT_EQ(a.solver_saw, b.solver_saw);
  EXPECT_EQ(a.active_seq, b.active_seq);
  EXPECT_EQ(a.q, b.q);
  EXPECT_TRUE(a.status.link.lockstep);
  // Every answer was delayed; the last may still be on its way when the run ends.
  EXPECT_GE(a.status.link.impairment.delayed, a.status.runtime.receiver.accepted);
  EXPECT_LE(a.status.link.impairment.delayed, a.status.runtime.receiver.accepted + 1);
  EXPECT_GT(a.status.link.impairment.delay_mean_ms, 5.0);
  EXPECT_LE(a.status.link.impairment.delay_max_ms, 15.0);
  EXPECT_EQ(a.status.runtime.receiver.rejected, 0u);

  // With loss too: a lost answer lets time go on (no deadlock), the robot keeps its plan.
  const Trace lossy = runJittered(3, "loss_pct=30,delay_ms=10,jitter_ms=5,seed=9");
  const Trace lossy2 = runJittered(4, "loss_pct=30,delay_ms=10,jitter_ms=5,seed=9");
  EXPECT_GE(lossy.solver_saw.size(), 20u);
  EXPECT_GT(lossy.status.link.impairment.lost, 0u);
  EXPECT_EQ(lossy.solver_saw, lossy2.solver_saw);
  EXPECT_EQ(lossy.q, lossy2.q);
}

}  // namespace
