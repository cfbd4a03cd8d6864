// offboard/mpc/apply_time.h — where each policy's first knot lands.
//
// Owns the apply time t_apply of the policy computed from the measurement
// at t_i with the expected lag τ̄: the first instant at or after t_i + τ̄ on
// the knot grid origin + j dt that the first policy laid down. Every policy
// then starts on a knot of the one before it, and the warm start shifts the
// previous solution by whole knots. Why: the planning model steps 20 ms
// with its controls held over each knot, so its trajectory is not the same
// motion when the knots move by a fraction of a knot; a warm start
// re-gridded by τ̄ mod dt every cycle perturbed the solution the robot was
// executing (issue 20: upper-body reaching without state update failed at
// a 10 ms lag, feet 2.92 cm, and passed on the grid, 0.18 cm). The cost is
// up to one knot of extra prediction: the robot keeps the previous policy
// until t_apply (policy/resample.h splices it), the state prediction covers
// the longer lead.
#pragma once

#include <cstdint>

namespace hrp2::mpc {

// The first origin + j dt (j integer, of either sign) at or after `earliest`.
inline std::int64_t applyTimeOnGrid(std::int64_t earliest_ns, std::int64_t origin_ns, std::int64_t dt_ns) noexcept {
  if (dt_ns <= 0) return earliest_ns;
  const std::int64_t rel = earliest_ns - origin_ns;
  std::int64_t j = rel / dt_ns;  // toward zero: the ceiling for rel <= 0
  if (j * dt_ns < rel) ++j;
  return origin_ns + j * dt_ns;
}

}  // namespace hrp2::mpc
