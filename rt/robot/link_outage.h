// rt/robot/link_outage.h — scripted link outages (fault injection for tests).
//
// Owns a short list of windows of runtime-clock time in which the link to
// the solver is down, a Wi-Fi stall or a stalled solver that a test can
// place exactly: no policy reaches the robot in [from, until) — and the two
// decorators that apply them around the robot's link, so the runtime's
// receiver and publisher never hear of it:
//   OutageSource  drops a policy whose arrival falls in a window (kDropped);
//   OutageSink    does not send a state whose answer would arrive in one
//                 (stamp + answer lag: the lockstep cadence's τ, 0 on the
//                 wall clock), so the solver sees the gap a real stall leaves.
// In lockstep the arrival of a policy is the tick it comes into force (the
// cadence's next instant), and a state not sent counts as answered, so
// simulated time runs through the window and the run repeats bit for bit.
// Windows are given relative to the run's start and anchored by start().
// Read from the receiver and publisher threads; the counters are atomics;
// no allocation after construction.
#pragma once

#include <array>
#include <atomic>
#include <climits>
#include <cstdint>
#include <string_view>

#include "policy/link.h"
#include "rt/core/clock.h"
#include "rt/core/error.h"

namespace hrp2::rt {

struct OutageWindow {
  std::int64_t from_ns = 0;             // after the run's start
  std::int64_t duration_ns = INT64_MAX; // INT64_MAX: for the rest of the run
};

inline constexpr int kMaxOutages = 8;

class LinkOutage {
 public:
  // Parses "START_S:DURATION_MS" (DURATION "inf": for good), one window.
  static Expected<OutageWindow> parse(std::string_view text);

  // False when the table is full.
  bool add(OutageWindow w) noexcept;
  bool empty() const noexcept { return n_ == 0; }
  // The run's start on the runtime clock (windows are relative to it).
  void start(std::int64_t t0_ns) noexcept { t0_ns_.store(t0_ns, std::memory_order_release); }

  bool down(std::int64_t t_ns) const noexcept;
  // Receiver: a policy reaching the robot at `arrival_ns` is lost (counted).
  bool policyLost(std::int64_t arrival_ns) noexcept;
  // Publisher: a state stamped `stamp_ns` whose answer would arrive
  // `answer_lag_ns` later is not sent (counted).
  bool stateLost(std::int64_t stamp_ns, std::int64_t answer_lag_ns) noexcept;

  std::uint64_t policiesLost() const noexcept { return policies_lost_.load(std::memory_order_relaxed); }
  std::uint64_t statesLost() const noexcept { return states_lost_.load(std::memory_order_relaxed); }

 private:
  std::array<OutageWindow, kMaxOutages> w_{};
  int n_ = 0;
  std::atomic<std::int64_t> t0_ns_{0};
  std::atomic<std::uint64_t> policies_lost_{0}, states_lost_{0};
};

class LockstepCadence;

class OutageSource final : public policy::PolicySource {
 public:
  // `cadence` (lockstep only, else null): when a policy comes into force.
  OutageSource(policy::PolicySource& next, LinkOutage& outage, const Clock& clock, const LockstepCadence* cadence)
      : next_(next), outage_(outage), clock_(clock), cadence_(cadence) {}
  policy::SourceEvent next(policy::Policy& out, std::int64_t timeout_ns) override;
  std::string_view describe() const override { return next_.describe(); }
  std::int64_t nextGenNs() const noexcept override { return next_.nextGenNs(); }
  bool peerGone() const noexcept override { return next_.peerGone(); }

 private:
  policy::PolicySource& next_;
  LinkOutage& outage_;
  const Clock& clock_;
  const LockstepCadence* cadence_;
};

class OutageSink final : public policy::StateSink {
 public:
  // `cadence` (lockstep only, else null): answered for a state not sent.
  OutageSink(policy::StateSink& next, LinkOutage& outage, LockstepCadence* cadence)
      : next_(next), outage_(outage), cadence_(cadence) {}
  void publish(const policy::RobotStateMsg& state) override;
  void poll() override { next_.poll(); }

 private:
  policy::StateSink& next_;
  LinkOutage& outage_;
  LockstepCadence* cadence_;
};

}  // namespace hrp2::rt
