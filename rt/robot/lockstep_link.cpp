// rt/robot/lockstep_link.cpp — the cadence's decorators of the link.
#include "rt/robot/lockstep_link.h"

#include <utility>

namespace hrp2::rt {

namespace {
constexpr std::int64_t kRepeatNs = 200'000'000;  // real time before an unanswered request goes out again
}

void CadencedSink::publish(const policy::RobotStateMsg& state) {
  if (!cadence_.shouldPublish(state.stamp_ns)) return;
  last_ = state;
  have_last_ = true;
  last_real_ns_ = monotonicNowNs();
  next_.publish(state);
}

void CadencedSink::poll() {
  if (have_last_ && cadence_.awaitingAnswer() && monotonicNowNs() - last_real_ns_ > kRepeatNs) {
    next_.publish(last_);
    last_real_ns_ = monotonicNowNs();
    repeats_.fetch_add(1, std::memory_order_relaxed);
  }
  next_.poll();
}

bool CadencedSource::waitForInstant(const policy::Policy& p, std::int64_t deadline_real_ns) const {
  const std::int64_t due = cadence_.nextInstant(p.t_measured_ns) - period_ns_;
  while (clock_.nowNs() < due) {
    if (monotonicNowNs() >= deadline_real_ns) return false;
    sleepForNs(20'000);
  }
  return true;
}

policy::SourceEvent CadencedSource::next(policy::Policy& out, std::int64_t timeout_ns) {
  using Kind = policy::SourceEvent::Kind;
  // The receiver asks for the next policy: the one before has been handled.
  if (answer_pending_) {
    cadence_.answered(pending_measured_ns_);
    answer_pending_ = false;
  }
  const std::int64_t deadline = monotonicNowNs() + timeout_ns;
  if (!holding_) {
    const policy::SourceEvent ev = next_.next(out, timeout_ns);
    switch (ev.kind) {
      case Kind::kPolicy: break;
      case Kind::kDropped:  // lost on the way: no answer is coming, time goes on
        cadence_.answered(out.t_measured_ns);
        return ev;
      case Kind::kPeerLost:  // decided on real time: the cadence decides in simulated time
        return {Kind::kTimeout, policy::Reject::kNone};
      case Kind::kTimeout:
      case Kind::kClosed:
      case Kind::kRejected:
        return ev;
    }
    std::swap(out, held_);
    holding_ = true;
  }
  if (!waitForInstant(held_, deadline)) return {Kind::kTimeout, policy::Reject::kNone};
  std::swap(out, held_);
  holding_ = false;
  answer_pending_ = true;
  pending_measured_ns_ = out.t_measured_ns;
  return {Kind::kPolicy, policy::Reject::kNone};
}

}  // namespace hrp2::rt
