// rt/runtime/policy_receiver.cpp — the receiver thread.
#include "rt/runtime/policy_receiver.h"

#include <pthread.h>

#include <climits>

#include <utility>

#include "policy/resample.h"
#include "rt/core/saturating.h"

namespace hrp2::rt {

PolicyReceiver::PolicyReceiver(Clock& clock, policy::PolicySource& source, PlanBuffer& plans, ReceiverConfig cfg,
                               const std::atomic<std::int64_t>* rt_done_ns)
    : clock_(clock), source_(source), plans_(plans), cfg_(cfg), rt_done_ns_(rt_done_ns),
      hold_until_(source.nextGenNs()) {}

bool PolicyReceiver::allows(std::int64_t) const noexcept {
  return clock_.nowNs() < hold_until_.load(std::memory_order_acquire);
}

void PolicyReceiver::waitForRtTick() const {
  if (rt_done_ns_ == nullptr || !clock_.simulated()) return;
  const std::int64_t now = clock_.nowNs();
  while (rt_done_ns_->load(std::memory_order_acquire) < now && !stop_.load(std::memory_order_acquire)) {
    sleepForNs(20'000);
  }
}

PolicyReceiver::~PolicyReceiver() { stop(); }

void PolicyReceiver::start() {
  stop_.store(false);
  thread_ = std::thread([this] {
    pthread_setname_np(pthread_self(), "hrp2-rt-recv");
    while (!stop_.load(std::memory_order_acquire) && !closed_.load(std::memory_order_acquire)) {
      handleOne(cfg_.poll_timeout_ns);
    }
  });
}

void PolicyReceiver::stop() {
  stop_.store(true, std::memory_order_release);
  if (thread_.joinable()) thread_.join();
}

void PolicyReceiver::handleOne(std::int64_t timeout_ns) {
  const policy::SourceEvent ev = source_.next(incoming_, timeout_ns);
  // Whatever happened to this one, the hold moves on to the next policy.
  struct MoveHold {
    PolicyReceiver& r;
    bool active;
    ~MoveHold() {
      if (active) r.hold_until_.store(r.source_.nextGenNs(), std::memory_order_release);
    }
  } move_hold{*this, ev.kind != policy::SourceEvent::Kind::kTimeout};
  if (ev.kind == policy::SourceEvent::Kind::kClosed) hold_until_.store(INT64_MAX, std::memory_order_release);
  switch (ev.kind) {
    case policy::SourceEvent::Kind::kPolicy: {
      const std::int64_t now = clock_.nowNs();
      if (reset_order_.exchange(false, std::memory_order_acq_rel)) order_seq_ = 0;
      const policy::Verdict v = policy::validate(incoming_, now, cfg_.limits, order_seq_, order_measured_ns_);
      if (!v.ok()) {
        rejects_.count(v.reason);
        last_reject_.store(static_cast<std::uint8_t>(v.reason), std::memory_order_relaxed);
        last_reject_index_.store(v.index, std::memory_order_relaxed);
        return;
      }
      accept();
      return;
    }
    case policy::SourceEvent::Kind::kDropped:  // counted where it was dropped
      return;
    case policy::SourceEvent::Kind::kRejected:
      rejects_.count(ev.reason);
      last_reject_.store(static_cast<std::uint8_t>(ev.reason), std::memory_order_relaxed);
      last_reject_index_.store(-1, std::memory_order_relaxed);
      return;
    case policy::SourceEvent::Kind::kPeerLost:
      peer_lost_.store(true, std::memory_order_release);
      return;
    case policy::SourceEvent::Kind::kClosed:
      closed_.store(true, std::memory_order_release);
      move_hold.active = false;
      return;
    case policy::SourceEvent::Kind::kTimeout:
      return;
  }
}

void PolicyReceiver::accept() {
  const std::int64_t t0 = monotonicNowNs();
  const std::int64_t now = clock_.nowNs();
  policy::TickPlan& slot = plans_.writeSlot();
  const policy::ResampleInfo info = policy::resample(incoming_, have_active_ ? &active_ : nullptr, now, cfg_.period_ns, slot);
  slot.received_ns = now;
  waitForRtTick();
  plans_.publish();
  std::swap(active_, incoming_);  // swaps buffers: no allocation
  have_active_ = true;
  order_seq_ = active_.seq == 0 ? 1 : active_.seq;
  order_measured_ns_ = policy::orderAfterAccepting(active_, now);
  peer_lost_.store(false, std::memory_order_release);

  const std::int64_t lag = satSub(now, active_.t_measured_ns);
  accepted_.fetch_add(1, std::memory_order_relaxed);
  if (info.spliced_ticks > 0) spliced_.fetch_add(1, std::memory_order_relaxed);
  if (info.truncated) truncated_.fetch_add(1, std::memory_order_relaxed);
  last_seq_.store(active_.seq, std::memory_order_relaxed);
  last_lag_.store(lag, std::memory_order_relaxed);
  if (lag > max_lag_.load(std::memory_order_relaxed)) max_lag_.store(lag, std::memory_order_relaxed);
  resample_ns_.store(monotonicNowNs() - t0, std::memory_order_relaxed);
}

ReceiverStats PolicyReceiver::stats() const noexcept {
  ReceiverStats s;
  s.accepted = accepted_.load(std::memory_order_relaxed);
  s.rejected = rejects_.total();
  s.spliced = spliced_.load(std::memory_order_relaxed);
  s.truncated = truncated_.load(std::memory_order_relaxed);
  s.last_seq = last_seq_.load(std::memory_order_relaxed);
  s.last_lag_ns = last_lag_.load(std::memory_order_relaxed);
  s.max_lag_ns = max_lag_.load(std::memory_order_relaxed);
  s.last_resample_ns = resample_ns_.load(std::memory_order_relaxed);
  s.source_closed = closed_.load(std::memory_order_relaxed);
  s.peer_lost = peerLost();
  s.last_reject = static_cast<policy::Reject>(last_reject_.load(std::memory_order_relaxed));
  s.last_reject_index = last_reject_index_.load(std::memory_order_relaxed);
  return s;
}

}  // namespace hrp2::rt
