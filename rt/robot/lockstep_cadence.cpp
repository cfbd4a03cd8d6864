// rt/robot/lockstep_cadence.cpp — measurement instants and the time gate.
#include "rt/robot/lockstep_cadence.h"

namespace hrp2::rt {

bool LockstepCadence::shouldPublish(std::int64_t stamp_ns) noexcept {
  const std::int64_t req = request_ns_.load(std::memory_order_acquire);
  const bool waiting = !answered_.load(std::memory_order_acquire) && !solver_gone_.load(std::memory_order_acquire);
  if (req != INT64_MIN && (waiting || stamp_ns < nextInstant(req))) return false;
  answered_.store(false, std::memory_order_release);
  request_real_ns_.store(monotonicNowNs(), std::memory_order_release);
  request_ns_.store(stamp_ns, std::memory_order_release);
  requests_.fetch_add(1, std::memory_order_relaxed);
  return true;
}

void LockstepCadence::answered(std::int64_t t_measured_ns) noexcept {
  solver_gone_.store(false, std::memory_order_release);
  if (t_measured_ns == request_ns_.load(std::memory_order_acquire)) answered_.store(true, std::memory_order_release);
}

bool LockstepCadence::allows(std::int64_t t_ns) const noexcept {
  const std::int64_t req = request_ns_.load(std::memory_order_acquire);
  if (req == INT64_MIN) return t_ns <= first_tick_ns_;  // the first tick makes the first request
  const std::int64_t next = nextInstant(req);
  if (solver_gone_.load(std::memory_order_acquire)) return true;
  if (t_ns < next || (t_ns == next && answered_.load(std::memory_order_acquire))) return true;
  if (!answered_.load(std::memory_order_acquire) &&
      monotonicNowNs() - request_real_ns_.load(std::memory_order_acquire) > give_up_ns_) {
    // The solver is gone: stop holding simulated time until it answers again.
    solver_gone_.store(true, std::memory_order_release);
    given_up_.fetch_add(1, std::memory_order_relaxed);
    return true;
  }
  return false;
}

}  // namespace hrp2::rt
