// offboard/mpc/lag_estimator.h — the expected policy lag τ̄.
//
// Owns τ̄, fixed or estimated online from the lags the robot reports. A
// robot state names the policy active on the robot (seq and the
// measurement stamp it was computed from); the first state in which a new
// policy is active gives one lag sample, stamp - t_measured (an upper
// bound within one publish period). The estimate is an exponential moving
// average of the samples, clamped to [min, max]. Header-only, no allocation.
#pragma once

#include <algorithm>
#include <cstdint>

#include "policy/messages.h"

namespace hrp2::mpc {

class LagEstimator {
 public:
  LagEstimator(double initial_s, bool adaptive, double smoothing = 0.2, double min_s = 0.0, double max_s = 0.5)
      : tau_(initial_s), adaptive_(adaptive), alpha_(smoothing), min_(min_s), max_(max_s) {}

  // Returns true when msg carried a new lag sample.
  bool observe(const policy::RobotStateMsg& msg) noexcept {
    if (msg.active_policy_seq == 0 || msg.active_policy_seq == last_seq_ || msg.active_policy_measured_ns <= 0)
      return false;
    last_seq_ = msg.active_policy_seq;
    last_sample_ = static_cast<double>(msg.stamp_ns - msg.active_policy_measured_ns) * 1e-9;
    ++samples_;
    if (adaptive_) tau_ = std::clamp(samples_ == 1 ? last_sample_ : (1 - alpha_) * tau_ + alpha_ * last_sample_, min_, max_);
    return true;
  }
  double tau() const noexcept { return tau_; }
  double lastSample() const noexcept { return last_sample_; }
  std::uint64_t samples() const noexcept { return samples_; }
  bool adaptive() const noexcept { return adaptive_; }

 private:
  double tau_;
  bool adaptive_;
  double alpha_, min_, max_;
  std::uint64_t last_seq_ = 0;
  double last_sample_ = 0;
  std::uint64_t samples_ = 0;
};

}  // namespace hrp2::mpc
