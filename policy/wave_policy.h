// policy/wave_policy.h — a synthetic moving policy for demos, jitter checks
// and tests.
//
// Owns one generator: from a measurement time, 25 knots of 20 ms in which
// the arm and chest joints follow sinusoids around half-sitting (legs stay),
// with all 30 joints as position controls, consistent v*, and a dense
// feedback gain K (small stabilising diagonal on the joints plus bounded
// pseudo-random coupling) so that feedback mode does the full 30 x 72
// product. It is not a solver: it stands in for one where none runs.
#pragma once

#include <cstdint>

#include "policy/policy.h"

namespace hrp2::policy {

struct WaveOptions {
  double amplitude_rad = 0.25;
  double frequency_hz = 0.25;
  std::int64_t knot_dt_ns = 20'000'000;
  int knots = 25;
  double gain_coupling = 1e-3;  // |off-diagonal K| bound
};

// Fills `out` (resized within capacity, no allocation after the first call).
void makeWavePolicy(const WaveOptions& opt, std::int64_t t_measured_ns, std::int64_t t0_ns, std::uint64_t seq,
                    Policy& out);

}  // namespace hrp2::policy
