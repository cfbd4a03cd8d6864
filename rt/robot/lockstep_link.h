// rt/robot/lockstep_link.h — the lockstep cadence as decorators of the robot's link.
//
// Owns the two places where the cadence of rt/robot/lockstep_cadence.h
// meets the link, so that the runtime's receiver and publisher never hear
// of it:
//   CadencedSink    (in front of the state sink) lets a state through only
//                   at a measurement instant (shouldPublish), and from
//                   poll() sends the outstanding request again when it has
//                   gone unanswered for 200 ms of real time (a state sent
//                   before the link had matched the solver would otherwise
//                   be lost for good);
//   CadencedSource  (in front of the policy source) hands a policy to the
//                   receiver once simulated time is at the tick before the
//                   instant it answers (t_i + τ, rounded up: the tick that
//                   sees it is exactly the instant, however fast the solver
//                   was), answers the cadence for it when the receiver asks
//                   for the next one (accepted or refused, it has been
//                   handled), answers at once for a policy a decorator below
//                   dropped, and decides "peer lost" on the simulated clock
//                   (peerGone: the cadence gave up on a silent solver); the
//                   link's own kPeerLost, decided on real time, would make
//                   a run depend on the machine's load and is not passed on.
// Built only for a simulated clock and a link whose policies answer its
// states (rt/robot/link_gates.h). Lock-free and allocation-free: a policy
// held back is swapped into a buffer reserved once.
#pragma once

#include <atomic>
#include <cstdint>
#include <string_view>

#include "policy/link.h"
#include "rt/core/clock.h"
#include "rt/robot/lockstep_cadence.h"

namespace hrp2::rt {

class CadencedSink final : public policy::StateSink {
 public:
  CadencedSink(policy::StateSink& next, LockstepCadence& cadence) : next_(next), cadence_(cadence) {}

  void publish(const policy::RobotStateMsg& state) override;
  void poll() override;

  std::uint64_t repeats() const noexcept { return repeats_.load(std::memory_order_relaxed); }

 private:
  policy::StateSink& next_;
  LockstepCadence& cadence_;
  policy::RobotStateMsg last_;  // the outstanding request, repeated while unanswered
  bool have_last_ = false;
  std::int64_t last_real_ns_ = 0;
  std::atomic<std::uint64_t> repeats_{0};
};

class CadencedSource final : public policy::PolicySource {
 public:
  // `period_ns`: the control period (the tick before an instant).
  CadencedSource(policy::PolicySource& next, LockstepCadence& cadence, const Clock& clock, std::int64_t period_ns)
      : next_(next), cadence_(cadence), clock_(clock), period_ns_(period_ns) {}

  policy::SourceEvent next(policy::Policy& out, std::int64_t timeout_ns) override;
  std::string_view describe() const override { return next_.describe(); }
  std::int64_t nextGenNs() const noexcept override { return next_.nextGenNs(); }
  bool peerGone() const noexcept override { return cadence_.solverGone(); }

 private:
  // Waits (real time, at most until `deadline_real_ns`) for simulated time
  // to reach the tick before the instant `p` answers; false on timeout.
  bool waitForInstant(const policy::Policy& p, std::int64_t deadline_real_ns) const;

  policy::PolicySource& next_;
  LockstepCadence& cadence_;
  const Clock& clock_;
  const std::int64_t period_ns_;
  policy::Policy held_;         // a policy waiting for its instant (swapped, never copied)
  bool holding_ = false;
  bool answer_pending_ = false;  // the policy handed out last: answered on the next call
  std::int64_t pending_measured_ns_ = 0;
};

}  // namespace hrp2::rt
