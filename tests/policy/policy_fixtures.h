// Shared test fixtures: a valid moving policy with dense random gains.
#pragma once

#include <cmath>
#include <random>

#include "policy/policy.h"

namespace hrp2::policy::testing {

// 25 knots of 20 ms from t0, all 30 joints as position controls, arms
// waving, K dense and bounded.
inline Policy makeWavePolicy(std::int64_t t0_ns, std::uint64_t seq, unsigned seed = 1) {
  const auto q0 = hal::halfSittingQ();
  Policy p = makeHoldPolicy(q0.data(), t0_ns, 24 * 20'000'000LL, 20'000'000LL, seq);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> g(-1.0, 1.0);
  for (int k = 0; k < p.n_knots; ++k) {
    const double t = 0.02 * k;
    for (int j = 16; j < 30; ++j) {
      const double dq = 0.2 * std::sin(2.0 * t + j);
      p.qAt(k)[hal::kJointQ0 + j] += dq;
      p.uAt(k)[j] += dq;
      p.vAt(k)[hal::kJointV0 + j] = 0.4 * std::cos(2.0 * t + j);
    }
  }
  for (double& x : p.K) x = g(rng);
  return p;
}

}  // namespace hrp2::policy::testing
