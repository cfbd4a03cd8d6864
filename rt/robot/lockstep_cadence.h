// rt/robot/lockstep_cadence.h — lockstep with a solver in another thread or process.
//
// Owns the protocol that makes a simulated-time run with a real solver
// repeat exactly, whatever the machine's load (the paper's section II-E
// timing, with the lag τ fixed):
//   - the runtime publishes a state only at measurement instants: the first
//     tick t_0, then t_{i+1} = the first tick at or after t_i + τ;
//   - the tick at t_{i+1} runs only once the policy computed from t_i is
//     accepted, and no tick after t_{i+1} runs before t_{i+1} was published
//     (this is a TimeGate on the SimClock);
// so the solver always sees exactly the states t_0, t_1, ... and its policy
// for t_i is in force from the tick at t_i + τ, as on the robot with a lag
// of τ (rounded up to the control period); with a RequestDelay, from
// t_i + τ + d(t_i) (a link impairment's delay: the lag varies per request). A refused policy answers the
// request too (the robot goes on with the plan it has, as it would on
// hardware). If no answer comes within `give_up_real_ns` of real time (a
// dead solver), the gate stops holding time until the next answer, counts
// it, and the watchdog takes over in simulated time. The runtime knows none
// of this: the decorators of rt/robot/lockstep_link.h around its link ask
// shouldPublish() (the publisher's thread) and report answered() (the
// receiver's); the RT thread's clock asks allows(). All lock-free.
#pragma once

#include <atomic>
#include <climits>
#include <cstdint>

#include "rt/core/clock.h"

namespace hrp2::rt {

// How much later than τ the answer to one request comes into force (a link
// impairment's delay, rt/robot/link_impairment.h): the lag varies per
// request, t_{i+1} = the first tick at or after t_i + τ + d(t_i).
class RequestDelay {
 public:
  virtual ~RequestDelay() = default;
  virtual std::int64_t delayNs(std::int64_t request_ns) const noexcept = 0;
};

class LockstepCadence final : public TimeGate {
 public:
  // `start_ns`: the clock when the loop starts (its first tick is start + period).
  // `delay` (optional): a per-request lag on top of τ.
  static constexpr std::int64_t kGiveUpRealNs = 10'000'000'000;  // a dead solver: 10 s of real time
  LockstepCadence(std::int64_t lag_ns, std::int64_t period_ns, std::int64_t start_ns,
                  std::int64_t give_up_real_ns = kGiveUpRealNs, const RequestDelay* delay = nullptr)
      : lag_ns_(lag_ns), period_ns_(period_ns), first_tick_ns_(start_ns + period_ns), give_up_ns_(give_up_real_ns),
        delay_(delay) {}

  // Publisher thread: true when the state stamped `stamp_ns` is the next
  // measurement instant (and then it becomes the outstanding request).
  bool shouldPublish(std::int64_t stamp_ns) noexcept;
  // Receiver thread: a policy computed from the measurement at t_measured_ns
  // was accepted or refused.
  void answered(std::int64_t t_measured_ns) noexcept;
  // RT thread (SimClock): may simulated time move to t_ns?
  bool allows(std::int64_t t_ns) const noexcept override;

  std::int64_t lagNs() const noexcept { return lag_ns_; }
  std::int64_t requestNs() const noexcept { return request_ns_.load(std::memory_order_acquire); }
  // The measurement instant after `request`: the first tick at or after
  // request + lag (+ the request's delay).
  std::int64_t nextInstant(std::int64_t request_ns) const noexcept {
    const std::int64_t lag = lag_ns_ + (delay_ != nullptr ? delay_->delayNs(request_ns) : 0);
    const std::int64_t k = (lag + period_ns_ - 1) / period_ns_;
    return request_ns + (k < 1 ? 1 : k) * period_ns_;
  }
  std::uint64_t requests() const noexcept { return requests_.load(std::memory_order_relaxed); }
  std::uint64_t givenUp() const noexcept { return given_up_.load(std::memory_order_relaxed); }
  // The gate gave up on a silent solver and no answer has come since: the
  // lockstep form of "peer lost", decided in simulated time (the link's own
  // deadlines run on real time and would make a run depend on the load).
  bool solverGone() const noexcept { return solver_gone_.load(std::memory_order_acquire); }
  // A request is out and unanswered: the publisher repeats it (a state sent
  // before the link matched the solver would otherwise be lost for good).
  bool awaitingAnswer() const noexcept {
    return request_ns_.load(std::memory_order_acquire) != INT64_MIN && !answered_.load(std::memory_order_acquire);
  }

 private:
  const std::int64_t lag_ns_, period_ns_, first_tick_ns_, give_up_ns_;
  const RequestDelay* delay_;
  std::atomic<std::int64_t> request_real_ns_{0};  // real time the request went out
  mutable std::atomic<std::uint64_t> given_up_{0};
  std::atomic<std::int64_t> request_ns_{INT64_MIN};  // the outstanding measurement instant
  std::atomic<bool> answered_{true};
  mutable std::atomic<bool> solver_gone_{false};  // set by allows() when giving up, cleared by an answer
  std::atomic<std::uint64_t> requests_{0};
};

}  // namespace hrp2::rt
