// rt/core/clock.h — the runtime's notion of time.
//
// Owns the two clocks behind one interface: WallClock (CLOCK_MONOTONIC and
// clock_nanosleep with absolute deadlines: the robot, real-time demos) and
// SimClock (lockstep tests: time is a counter that advances only when the RT
// loop sleeps until its next deadline, and only once every registered gate
// allows it). All stamps in the system are nanoseconds on one of these
// clocks; messages carry them so policy lag is measured per cycle in both.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>

namespace hrp2::rt {

inline constexpr std::int64_t kNsPerSec = 1'000'000'000;
inline constexpr std::int64_t kNsPerMs = 1'000'000;
inline constexpr std::int64_t kNsPerUs = 1'000;

// CLOCK_MONOTONIC in ns, for measuring real compute time in any mode.
std::int64_t monotonicNowNs() noexcept;
// Sleeps ns of real time (relative; returns early on a signal). For the
// non-RT threads' polling pauses, whatever the runtime's clock.
void sleepForNs(std::int64_t ns) noexcept;

class TimeGate;

class Clock {
 public:
  virtual ~Clock() = default;
  virtual std::int64_t nowNs() const noexcept = 0;
  // Returns once nowNs() >= t_ns (or when cancelled). Wall: sleeps; sim:
  // waits for the gates, then advances the clock to t_ns.
  virtual void sleepUntil(std::int64_t t_ns) noexcept = 0;
  virtual bool simulated() const noexcept = 0;
  // Makes pending and future sleeps return at once (shutdown).
  virtual void cancel() noexcept = 0;
  // Holds time back until `gate` allows it (TimeGate, below): a simulated
  // clock registers it and returns true; the wall clock waits for no one
  // and returns false. Register before the loop starts, in the order the
  // gates are to be asked; not thread-safe against sleepUntil.
  virtual bool addGate(const TimeGate* gate) noexcept {
    (void)gate;
    return false;
  }
};

class WallClock final : public Clock {
 public:
  std::int64_t nowNs() const noexcept override { return monotonicNowNs(); }
  void sleepUntil(std::int64_t t_ns) noexcept override;
  bool simulated() const noexcept override { return false; }
  void cancel() noexcept override { cancelled_.store(true, std::memory_order_relaxed); }

 private:
  std::atomic<bool> cancelled_{false};
};

// A gate holds simulated time back until some condition is met (e.g. the
// policy computed from the measurement at t_i has arrived before the plant
// passes t_i + lag). allows() is polled from the thread that sleeps.
class TimeGate {
 public:
  virtual ~TimeGate() = default;
  virtual bool allows(std::int64_t t_ns) const noexcept = 0;
};

class SimClock final : public Clock {
 public:
  static constexpr int kMaxGates = 4;
  explicit SimClock(std::int64_t start_ns = 0) : now_(start_ns) {}

  std::int64_t nowNs() const noexcept override { return now_.load(std::memory_order_acquire); }
  void sleepUntil(std::int64_t t_ns) noexcept override;
  bool simulated() const noexcept override { return true; }
  void cancel() noexcept override { cancelled_.store(true, std::memory_order_release); }
  bool cancelled() const noexcept { return cancelled_.load(std::memory_order_acquire); }

  // At most kMaxGates; asked in the order registered.
  bool addGate(const TimeGate* gate) noexcept override;
  // Total real time sleepUntil spent waiting on gates (ns).
  std::int64_t gateWaitNs() const noexcept { return gate_wait_ns_.load(std::memory_order_relaxed); }

 private:
  bool gatesAllow(std::int64_t t_ns) const noexcept;
  std::atomic<std::int64_t> now_;
  std::atomic<bool> cancelled_{false};
  std::array<const TimeGate*, kMaxGates> gates_{};
  int n_gates_ = 0;
  std::atomic<std::int64_t> gate_wait_ns_{0};
};

// For non-RT threads: waits until clock.nowNs() >= t_ns or until
// `real_timeout_ns` of real time passed; true when t_ns was reached. Never
// advances a SimClock (only the RT loop does that): it polls it.
bool waitUntil(const Clock& clock, std::int64_t t_ns, std::int64_t real_timeout_ns) noexcept;

}  // namespace hrp2::rt
