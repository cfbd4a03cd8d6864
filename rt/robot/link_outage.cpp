// rt/robot/link_outage.cpp — outage windows and the decorators that apply them.
#include "rt/robot/link_outage.h"

#include "rt/robot/lockstep_cadence.h"

#include <cmath>
#include <cstdlib>
#include <string>

namespace hrp2::rt {
namespace {

bool parseNumber(std::string_view text, double* out) {
  const std::string s(text);
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v)) return false;
  *out = v;
  return true;
}

}  // namespace

Expected<OutageWindow> LinkOutage::parse(std::string_view text) {
  const auto bad = [&](const char* why) {
    return makeError("--link-outage '" + std::string(text) + "': " + why + " (START_S:DURATION_MS, DURATION 'inf' for good)");
  };
  const auto colon = text.find(':');
  if (colon == std::string_view::npos) return bad("no ':'");
  double start = 0, ms = 0;
  if (!parseNumber(text.substr(0, colon), &start) || start < 0 || start > 1e6) return bad("START_S must be in [0, 1e6] s");
  const std::string_view d = text.substr(colon + 1);
  OutageWindow w;
  w.from_ns = static_cast<std::int64_t>(std::llround(start * 1e9));
  if (d == "inf") return w;
  if (!parseNumber(d, &ms) || ms <= 0 || ms > 1e9) return bad("DURATION_MS must be in (0, 1e9] ms or 'inf'");
  w.duration_ns = static_cast<std::int64_t>(std::llround(ms * 1e6));
  return w;
}

bool LinkOutage::add(OutageWindow w) noexcept {
  if (n_ >= kMaxOutages) return false;
  w_[static_cast<std::size_t>(n_++)] = w;
  return true;
}

bool LinkOutage::down(std::int64_t t_ns) const noexcept {
  const std::int64_t t = t_ns - t0_ns_.load(std::memory_order_acquire);
  for (int i = 0; i < n_; ++i) {
    const OutageWindow& w = w_[static_cast<std::size_t>(i)];
    if (t >= w.from_ns && (w.duration_ns == INT64_MAX || t - w.from_ns < w.duration_ns)) return true;
  }
  return false;
}

bool LinkOutage::policyLost(std::int64_t arrival_ns) noexcept {
  if (!down(arrival_ns)) return false;
  policies_lost_.fetch_add(1, std::memory_order_relaxed);
  return true;
}

bool LinkOutage::stateLost(std::int64_t stamp_ns, std::int64_t answer_lag_ns) noexcept {
  if (!down(stamp_ns + answer_lag_ns)) return false;
  states_lost_.fetch_add(1, std::memory_order_relaxed);
  return true;
}

policy::SourceEvent OutageSource::next(policy::Policy& out, std::int64_t timeout_ns) {
  const policy::SourceEvent ev = next_.next(out, timeout_ns);
  if (ev.kind != policy::SourceEvent::Kind::kPolicy) return ev;
  // Lockstep: the policy arrives at the tick it comes into force.
  const std::int64_t arrival = cadence_ != nullptr ? cadence_->nextInstant(out.t_measured_ns) : clock_.nowNs();
  if (outage_.policyLost(arrival)) return {policy::SourceEvent::Kind::kDropped, policy::Reject::kNone};
  return ev;
}

void OutageSink::publish(const policy::RobotStateMsg& state) {
  const std::int64_t answer_lag = cadence_ != nullptr ? cadence_->nextInstant(state.stamp_ns) - state.stamp_ns : 0;
  if (outage_.stateLost(state.stamp_ns, answer_lag)) {
    if (cadence_ != nullptr) cadence_->answered(state.stamp_ns);  // no answer is coming: time goes on
    return;
  }
  next_.publish(state);
}

}  // namespace hrp2::rt
