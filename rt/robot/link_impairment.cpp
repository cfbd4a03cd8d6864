// rt/robot/link_impairment.cpp — loss and delay of the policies, drawn per measurement.
#include "rt/robot/link_impairment.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "rt/core/spec_args.h"

namespace hrp2::rt {
namespace {

// SplitMix64's finaliser: a well-mixed 64-bit hash of a 64-bit input.
constexpr std::uint64_t mix(std::uint64_t z) noexcept {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

Error invalid(std::string message) { return makeError(ErrorCode::kInvalid, std::move(message)); }

}  // namespace

Expected<ImpairmentSpec> parseImpairment(std::string_view args) {
  auto a = parseSpecArgs(args, "--link-impairment");
  if (!a) return a.error();
  if (Status st = a->onlyKeys({"loss_pct", "delay_ms", "jitter_ms", "seed"}); !st) return st.error();
  if (!a->positional.empty()) {
    return invalid("--link-impairment: unexpected '" + a->positional.front() +
                   "' (loss_pct=P,delay_ms=D,jitter_ms=J[,seed=S])");
  }
  ImpairmentSpec s;
  auto loss = a->number("loss_pct", 0.0, 0.0, 100.0);
  if (!loss) return loss.error();
  auto delay = a->number("delay_ms", 0.0, 0.0, 1000.0);
  if (!delay) return delay.error();
  auto jitter = a->number("jitter_ms", 0.0, 0.0, 1000.0);
  if (!jitter) return jitter.error();
  auto seed = a->integer("seed", 1, 0, kMaxSpecInteger);
  if (!seed) return seed.error();
  if (*jitter > *delay) {
    return invalid("--link-impairment: jitter_ms (" + a->text("jitter_ms") + ") must not exceed delay_ms (" +
                   a->text("delay_ms", "0") + "): a policy cannot arrive before it was sent");
  }
  s.loss_pct = *loss;
  s.delay_ms = *delay;
  s.jitter_ms = *jitter;
  s.seed = static_cast<std::uint64_t>(*seed);
  return s;
}

double LinkImpairment::uniform(std::int64_t t_measured_ns, std::uint64_t stream) const noexcept {
  const std::uint64_t h = mix(mix(spec_.seed ^ (stream * 0xd1b54a32d192ed03ULL)) ^ static_cast<std::uint64_t>(t_measured_ns));
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

bool LinkImpairment::lost(std::int64_t t_measured_ns) const noexcept {
  return spec_.loss_pct > 0 && uniform(t_measured_ns, 0) * 100.0 < spec_.loss_pct;
}

std::int64_t LinkImpairment::delayNs(std::int64_t t_measured_ns) const noexcept {
  if (!spec_.delays()) return 0;
  const double ms = spec_.delay_ms + spec_.jitter_ms * (2.0 * uniform(t_measured_ns, 1) - 1.0);
  return std::max<std::int64_t>(0, std::llround(ms * 1e6));
}

ImpairedSource::ImpairedSource(policy::PolicySource& next, const LinkImpairment& impairment, const Clock& clock, bool hold)
    : next_(next), impairment_(impairment), clock_(clock), hold_(hold && impairment.spec().delays()) {
  if (hold_) {
    queue_ = std::make_unique<std::array<Held, kImpairmentQueue>>();
    scratch_ = std::make_unique<policy::Policy>();
  }
}

void ImpairedSource::noteDelayed(std::int64_t delay_ns) noexcept {
  if (delay_ns <= 0) return;
  delayed_.fetch_add(1, std::memory_order_relaxed);
  delay_sum_ns_.fetch_add(delay_ns, std::memory_order_relaxed);
  if (delay_ns > delay_max_ns_.load(std::memory_order_relaxed)) delay_max_ns_.store(delay_ns, std::memory_order_relaxed);
}

policy::SourceEvent ImpairedSource::next(policy::Policy& out, std::int64_t timeout_ns) {
  using Kind = policy::SourceEvent::Kind;
  if (!hold_) {  // lockstep (the cadence delays) or loss only
    const policy::SourceEvent ev = next_.next(out, timeout_ns);
    if (ev.kind != Kind::kPolicy) return ev;
    if (impairment_.lost(out.t_measured_ns)) {
      lost_.fetch_add(1, std::memory_order_relaxed);
      return {Kind::kDropped, policy::Reject::kNone};
    }
    noteDelayed(impairment_.delayNs(out.t_measured_ns));
    return ev;
  }
  std::array<Held, kImpairmentQueue>& q = *queue_;
  const std::int64_t deadline = monotonicNowNs() + timeout_ns;
  for (bool first = true;; first = false) {
    const std::int64_t now = clock_.nowNs();
    if (count_ > 0 && now >= q[static_cast<std::size_t>(head_)].due_ns) {  // the oldest one is through
      std::swap(out, q[static_cast<std::size_t>(head_)].policy);
      head_ = (head_ + 1) % kImpairmentQueue;
      --count_;
      return {Kind::kPolicy, policy::Reject::kNone};
    }
    // The link is asked at least once per call, then until the deadline or the oldest one's due time.
    std::int64_t wait = deadline - monotonicNowNs();
    if (wait <= 0 && !first) return {Kind::kTimeout, policy::Reject::kNone};
    wait = std::max<std::int64_t>(wait, 0);
    if (count_ > 0) wait = std::min(wait, q[static_cast<std::size_t>(head_)].due_ns - now);
    const policy::SourceEvent ev = next_.next(*scratch_, wait);
    if (ev.kind == Kind::kTimeout) continue;
    if (ev.kind != Kind::kPolicy) return ev;  // closed, refused by the transport, peer lost: at once
    const std::int64_t arrival = clock_.nowNs();
    if (impairment_.lost(scratch_->t_measured_ns) || count_ == kImpairmentQueue) {
      (count_ == kImpairmentQueue ? overflow_ : lost_).fetch_add(1, std::memory_order_relaxed);
      std::swap(out, *scratch_);
      return {Kind::kDropped, policy::Reject::kNone};
    }
    // In sending order: never before the one ahead of it.
    const std::int64_t due = std::max(arrival + impairment_.delayNs(scratch_->t_measured_ns), last_due_ns_);
    last_due_ns_ = due;
    Held& slot = q[static_cast<std::size_t>((head_ + count_) % kImpairmentQueue)];
    std::swap(slot.policy, *scratch_);
    slot.due_ns = due;
    ++count_;
    noteDelayed(due - arrival);
  }
}

ImpairmentCounters ImpairedSource::counters() const noexcept {
  ImpairmentCounters c;
  c.lost = lost_.load(std::memory_order_relaxed);
  c.overflow = overflow_.load(std::memory_order_relaxed);
  c.delayed = delayed_.load(std::memory_order_relaxed);
  const std::uint64_t n = c.delayed;
  if (n > 0) c.delay_mean_ms = static_cast<double>(delay_sum_ns_.load(std::memory_order_relaxed)) * 1e-6 / static_cast<double>(n);
  c.delay_max_ms = static_cast<double>(delay_max_ns_.load(std::memory_order_relaxed)) * 1e-6;
  return c;
}

}  // namespace hrp2::rt
