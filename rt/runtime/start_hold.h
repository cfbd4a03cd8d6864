// rt/runtime/start_hold.h — what the robot holds from its first tick.
//
// Owns the posture the runtime commands while it waits for the first policy.
// A robot standing on position servos sits below its targets by the servos'
// deflection under load; holding the measured posture instead would drop
// that deflection and let the robot sag into a new one at takeover (issue
// 20: the start kick, the first policy restoring it at the rate limit). So
// the runtime holds the drives' own targets where the backend reports them
// (hal::JointState::target) and they are plausible: finite, each within
// hal::kMaxServoDeflectionRad of its joint's measurement. Otherwise (no targets,
// or one implausible: a corrupt or hostile report never moves the robot)
// it holds the measured posture. Header-only, allocation-free, RT-safe.
#pragma once

#include <array>
#include <cmath>

#include "hal/hal.h"

namespace hrp2::rt {

// Writes the posture to hold into `hold`; returns true when it is the
// drives' targets, false for the measured posture.
inline bool startHold(const hal::JointState& j, std::array<double, hal::kNumJoints>& hold) noexcept {
  bool targets = j.has_target;
  for (std::size_t k = 0; targets && k < j.q.size(); ++k)
    targets = std::isfinite(j.target[k]) && std::abs(j.target[k] - j.q[k]) <= hal::kMaxServoDeflectionRad;
  hold = targets ? j.target : j.q;
  return targets;
}

}  // namespace hrp2::rt
