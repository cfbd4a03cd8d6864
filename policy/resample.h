// policy/resample.h — from knots to control ticks (receiver thread).
//
// Owns the conversion of a validated Policy into a TickPlan on the control
// period, starting at `now`. When the new policy applies only later
// (t_apply > now: the expected lag τ̄ was longer than the actual one), the
// ticks before t_apply are taken from the previous policy, so the switch
// happens at t_apply as the paper's state prediction intends (section II-E);
// ticks of a late policy that lie in the past are simply never indexed.
// Allocation-free; the caller owns both policies and the output slot.
#pragma once

#include <cstdint>

#include "policy/policy.h"
#include "policy/tick_plan.h"

namespace hrp2::policy {

struct ResampleInfo {
  int n_ticks = 0;
  int spliced_ticks = 0;   // ticks taken from the previous policy
  bool truncated = false;  // the horizon was longer than kMaxTicks periods
};

ResampleInfo resample(const Policy& next, const Policy* previous, std::int64_t now_ns, std::int64_t period_ns,
                      TickPlan& out) noexcept;

// Interpolates a policy's state and control at time t (clamped to its
// knots), writing q (37), v (36), u (nu) and the index of the knot whose
// gains apply. Shared by resampling and the solver's state prediction.
void interpolateAt(const Policy& p, std::int64_t t_ns, double* q, double* v, double* u, int* gain_knot) noexcept;

}  // namespace hrp2::policy
