// rt/runtime/policy_receiver.h — the receiver thread: validate, resample, publish.
//
// Owns the non-RT thread between a PolicySource (DDS, file replay, the
// in-process link) and the RT thread. For each policy it runs the checks of
// policy/validate.h against the policy now active, and on success resamples
// it onto the control period (splicing in the previous one until t_apply)
// into the triple buffer's write slot and publishes it; on failure it counts
// the reason and the active policy stays. It also notes when the link
// reports the solver lost, which the watchdog reads. The RT thread only ever
// sees complete, validated TickPlans.
//
// Lockstep (a SimClock): the receiver is also a TimeGate. Simulated time may
// not move past the instant the source will produce its next policy
// (PolicySource::nextGenNs) until that policy has been handled, and the
// receiver publishes only once the RT tick at the current instant is done
// (the runtime's tick-done stamp), so the first tick to see a new plan is
// always the next one: runs repeat exactly, whatever the machine's load.
// What stands between it and the link (the lockstep cadence with a solver,
// scripted outages, impairment: rt/robot/) decorates the source; the
// receiver only sees a policy, a timeout, or a policy lost on the way.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <thread>

#include "policy/link.h"
#include "policy/tick_plan.h"
#include "policy/validate.h"
#include "rt/core/clock.h"
#include "rt/core/triple_buffer.h"

namespace hrp2::rt {

using PlanBuffer = TripleBuffer<policy::TickPlan>;

struct ReceiverConfig {
  std::int64_t period_ns = 5'000'000;
  policy::ValidationLimits limits;
  std::int64_t poll_timeout_ns = 100'000'000;  // how often the thread checks for stop
};

struct ReceiverStats {
  std::uint64_t accepted = 0;
  std::uint64_t rejected = 0;
  std::uint64_t spliced = 0;         // policies that started later than they arrived
  std::uint64_t truncated = 0;       // horizons cut at kMaxTicks
  std::uint64_t last_seq = 0;
  std::int64_t last_lag_ns = 0;      // arrival - t_measured of the last accepted policy
  std::int64_t max_lag_ns = 0;
  std::int64_t last_resample_ns = 0; // real time spent resampling the last one
  bool source_closed = false;
  bool peer_lost = false;
  policy::Reject last_reject = policy::Reject::kNone;  // the latest refusal and
  int last_reject_index = -1;                         // the knot/joint it named
};

class PolicyReceiver final : public TimeGate {
 public:
  // `rt_done_ns` (lockstep only): clock time of the last completed RT tick.
  PolicyReceiver(Clock& clock, policy::PolicySource& source, PlanBuffer& plans, ReceiverConfig cfg,
                 const std::atomic<std::int64_t>* rt_done_ns = nullptr);
  ~PolicyReceiver();
  PolicyReceiver(const PolicyReceiver&) = delete;
  PolicyReceiver& operator=(const PolicyReceiver&) = delete;

  void start();
  void stop();
  // Handles one event from the source; the thread's body, public for tests.
  void handleOne(std::int64_t timeout_ns);

  ReceiverStats stats() const noexcept;
  const policy::RejectCounters& rejects() const noexcept { return rejects_; }
  // The link said the solver is gone (an event), or its source knows it is
  // (PolicySource::peerGone: lockstep decides it on the simulated clock).
  bool peerLost() const noexcept { return peer_lost_.load(std::memory_order_acquire) || source_.peerGone(); }
  // Any thread (the watchdog's re-arm, SIGUSR1): the next policy is not
  // ordered against the ones before it, so a restarted or corrected solver
  // is heard whatever the last accepted policy claimed.
  void resetOrder() noexcept { reset_order_.store(true, std::memory_order_release); }
  bool allows(std::int64_t t_ns) const noexcept override;

 private:
  void accept();
  void waitForRtTick() const;

  Clock& clock_;
  policy::PolicySource& source_;
  PlanBuffer& plans_;
  ReceiverConfig cfg_;
  policy::Policy incoming_, active_;
  bool have_active_ = false;
  // What the next policy is ordered against (validate()'s active_seq /
  // active_measured_ns): the last accepted one, its measurement stamp no
  // later than when it was accepted (policy::orderAfterAccepting).
  std::uint64_t order_seq_ = 0;
  std::int64_t order_measured_ns_ = 0;
  std::atomic<bool> reset_order_{false};
  policy::RejectCounters rejects_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> peer_lost_{false};
  std::atomic<std::uint64_t> accepted_{0}, spliced_{0}, truncated_{0}, last_seq_{0};
  std::atomic<std::int64_t> last_lag_{0}, max_lag_{0}, resample_ns_{0};
  std::atomic<bool> closed_{false};
  std::atomic<std::uint8_t> last_reject_{0};
  std::atomic<int> last_reject_index_{-1};
  const std::atomic<std::int64_t>* rt_done_ns_;
  std::atomic<std::int64_t> hold_until_;
  std::thread thread_;
};

}  // namespace hrp2::rt
