// policy/validate.h — checking every incoming policy before it can act.
//
// Owns the rules a policy must pass before the receiver resamples it, and
// the named, counted reasons for refusing one. A refused policy never
// replaces the active one. Checked, in order: schema version; sizes
// (nq, nv, nu, knots, array lengths, actuated joint indices); finite
// numbers; strictly increasing knot times; a start before the end; an end
// not in the past; not older than the active policy; commands inside the
// joint limits (position controls and q*) and torques inside the effort
// limits, each with a margin; gains below an absurdity bound; a measurement
// stamp not too old.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <string_view>

#include "policy/policy.h"

namespace hrp2::policy {

enum class Reject : std::uint8_t {
  kNone = 0,
  kWrongSchema,
  kWrongSize,
  kNonFinite,
  kTimesNotIncreasing,
  kStartsAfterEnd,
  kEndsInPast,
  kOutOfOrder,         // not newer than the active policy (measurement stamp, then seq)
  kStale,              // computed from a measurement older than max_age
  kCommandOutOfRange,
  kGainsAbsurd,
  kMalformed,          // undecodable on the wire (set by transports)
  kUnauthorised,       // failed the transport's access control (set by transports)
  kCount
};
inline constexpr int kNumRejectReasons = static_cast<int>(Reject::kCount);
std::string_view toString(Reject r) noexcept;

struct ValidationLimits {
  double joint_margin_rad = 0.05;    // q* may exceed the joint limits by this much (soft limits)
  // Position commands u* may exceed them by more: a servo target that
  // presses a joint against its limit, or the target that makes the servo
  // produce a planned torque, lies beyond it. The runtime clamps every
  // command to the limits; this only refuses absurd ones.
  double command_margin_rad = 0.2;
  double effort_margin = 1.5;        // torques up to margin x max_effort
  double max_abs_gain = 1e4;         // |K_ij| bound
  std::int64_t max_age_ns = 1'000'000'000;  // now - t_measured
  int max_knots = kMaxKnots;
};

struct Verdict {
  Reject reason = Reject::kNone;
  int index = -1;           // the joint (command-out-of-range), knot (times, gains) or control (sizes) involved
  bool ok() const { return reason == Reject::kNone; }
};

// `active_seq`/`active_measured_ns`: the policy now in force (0 if none).
Verdict validate(const Policy& p, std::int64_t now_ns, const ValidationLimits& limits,
                 std::uint64_t active_seq, std::int64_t active_measured_ns);

// Per-reason counters: written by the receiver and the transports, read by
// the status line and telemetry; not used on the RT thread.
class RejectCounters {
 public:
  void count(Reject r) noexcept;
  std::uint64_t get(Reject r) const noexcept;
  std::uint64_t total() const noexcept;

 private:
  std::array<std::atomic<std::uint64_t>, kNumRejectReasons> n_{};
};

}  // namespace hrp2::policy
