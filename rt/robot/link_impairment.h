// rt/robot/link_impairment.h — a congested link, simulated (fault injection for tests).
//
// Owns `--link-impairment=loss_pct=P,delay_ms=D,jitter_ms=J[,seed=S]` and
// the decorator that applies it to the policies reaching the robot, as over
// a congested Wi-Fi link: each policy is lost with probability P/100
// (counted), otherwise it reaches the robot D ± J ms later (J uniform in
// [-J, J], J <= D) and in the order it was sent: a policy whose delay would
// let it overtake the one before waits behind it, as in a link's queue.
// States go out unimpaired (their delay would only add to the policy's).
// Every draw is a function of the seed and of the measurement the policy
// answers (t_measured), never of when or in which order it arrived, so a
// run repeats, and in lockstep the delay of the answer to the state at t_i
// is known when that state goes out:
//   wall clock: ImpairedSource holds each policy for its delay on the
//     runtime's clock, in a queue of kImpairmentQueue policies reserved once
//     (one arriving with the queue full is lost: tail drop, counted);
//   lockstep with a solver: the delay is the cadence's (a RequestDelay of
//     rt/robot/lockstep_cadence.h): the policy computed from t_i comes into
//     force at t_i + τ + d_i, rounded up to a control period, instead of
//     t_i + τ, and the next measurement instant moves with it, so time
//     never waits for a policy that is still on its way; ImpairedSource
//     only drops.
// Lockstep without a solver has no cadence to carry a delay: only the loss
// applies there, and a delay is refused (LinkGates::check). The receiver's
// thread calls next(); the counters are atomics; no allocation after
// construction.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string_view>

#include "policy/link.h"
#include "rt/core/clock.h"
#include "rt/core/error.h"
#include "rt/robot/lockstep_cadence.h"

namespace hrp2::rt {

struct ImpairmentSpec {
  double loss_pct = 0.0;   // [0, 100]
  double delay_ms = 0.0;   // D, [0, 1000]
  double jitter_ms = 0.0;  // J, [0, D]
  std::uint64_t seed = 1;
  bool active() const noexcept { return loss_pct > 0 || delay_ms > 0 || jitter_ms > 0; }
  bool delays() const noexcept { return delay_ms > 0 || jitter_ms > 0; }
};

// The flag's ARGS, checked (rt/core/spec_args.h: known keys, no repeats,
// finite numbers in range, an integral seed).
Expected<ImpairmentSpec> parseImpairment(std::string_view args);

// The draws, per measurement stamp.
class LinkImpairment final : public RequestDelay {
 public:
  explicit LinkImpairment(const ImpairmentSpec& spec) : spec_(spec) {}
  // Is the policy computed from `t_measured_ns` lost on the way?
  bool lost(std::int64_t t_measured_ns) const noexcept;
  // How much later than sent it reaches the robot: D + U(-J, J), >= 0.
  std::int64_t delayNs(std::int64_t t_measured_ns) const noexcept override;
  const ImpairmentSpec& spec() const noexcept { return spec_; }

 private:
  // Uniform in [0, 1), from the seed, the stamp and which draw.
  double uniform(std::int64_t t_measured_ns, std::uint64_t stream) const noexcept;
  ImpairmentSpec spec_;
};

inline constexpr int kImpairmentQueue = 8;

struct ImpairmentCounters {
  std::uint64_t lost = 0;       // drawn lost
  std::uint64_t overflow = 0;   // lost because the queue was full (wall clock)
  std::uint64_t delayed = 0;    // passed on with a delay > 0 (wall clock: queued)
  double delay_mean_ms = 0.0, delay_max_ms = 0.0;  // of those delays (wall clock: queueing included)
};

class ImpairedSource final : public policy::PolicySource {
 public:
  // `hold`: delay the policies here, on `clock` (the wall clock); false in
  // lockstep with a solver, where the cadence carries the delay.
  ImpairedSource(policy::PolicySource& next, const LinkImpairment& impairment, const Clock& clock, bool hold);

  policy::SourceEvent next(policy::Policy& out, std::int64_t timeout_ns) override;
  std::string_view describe() const override { return next_.describe(); }
  std::int64_t nextGenNs() const noexcept override { return next_.nextGenNs(); }
  bool peerGone() const noexcept override { return next_.peerGone(); }

  ImpairmentCounters counters() const noexcept;

 private:
  struct Held {
    policy::Policy policy;
    std::int64_t due_ns = 0;
  };
  void noteDelayed(std::int64_t delay_ns) noexcept;

  policy::PolicySource& next_;
  const LinkImpairment& impairment_;
  const Clock& clock_;
  const bool hold_;
  // The wall clock's queue (allocated only when holding): a ring of policies in sending order.
  std::unique_ptr<std::array<Held, kImpairmentQueue>> queue_;
  std::unique_ptr<policy::Policy> scratch_;
  int head_ = 0, count_ = 0;
  std::int64_t last_due_ns_ = 0;
  std::atomic<std::uint64_t> lost_{0}, overflow_{0}, delayed_{0};
  std::atomic<std::int64_t> delay_sum_ns_{0}, delay_max_ns_{0};
};

}  // namespace hrp2::rt
