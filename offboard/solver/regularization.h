// offboard/solver/regularization.h — the Levenberg-Marquardt schedule on Quu.
//
// Owns λ of Quu + λI and its rate dλ, with the schedule of Tassa, Mansard &
// Todorov (ICRA 2014): increase dλ = max(dλ f, f), λ = max(λ dλ, λ_min);
// decrease dλ = min(dλ / f, 1 / f), λ = λ dλ, and λ = 0 once it falls below
// λ_min. λ_max bounds the increase; reaching it means the iteration failed.
#pragma once

#include <algorithm>

namespace hrp2::solver {

struct RegularizationSettings {
  double initial = 1.0;
  double factor = 1.6;
  double min = 1e-6;
  double max = 1e10;
};

class Regularization {
 public:
  explicit Regularization(const RegularizationSettings& s = {}) : s_(s), lambda_(s.initial) {}
  double lambda() const noexcept { return lambda_; }
  double rate() const noexcept { return rate_; }
  void reset() noexcept {
    lambda_ = s_.initial;
    rate_ = 1.0;
  }
  // Returns false when λ would exceed λ_max (it is left at λ_max).
  bool increase() noexcept {
    rate_ = std::max(rate_ * s_.factor, s_.factor);
    lambda_ = std::max(lambda_ * rate_, s_.min);
    if (lambda_ > s_.max) {
      lambda_ = s_.max;
      return false;
    }
    return true;
  }
  void decrease() noexcept {
    rate_ = std::min(rate_ / s_.factor, 1.0 / s_.factor);
    lambda_ = lambda_ * rate_;
    if (lambda_ < s_.min) lambda_ = 0.0;
  }
  const RegularizationSettings& settings() const noexcept { return s_; }

 private:
  RegularizationSettings s_;
  double lambda_;
  double rate_ = 1.0;
};

}  // namespace hrp2::solver
