// Test sources and backends for the runtime tests.
#pragma once

#include <algorithm>
#include <atomic>
#include <climits>
#include <cstdlib>
#include <functional>

#include <gtest/gtest.h>

#include "hal/hal.h"
#include "hal/robot_description.h"
#include "policy/link.h"
#include "policy/wave_policy.h"
#include "rt/core/clock.h"
#include "rt/runtime/runtime.h"

namespace hrp2::rt::testing {

// The RT thread's page faults after warm-up are zero: asserted in the plain
// build, reported and not asserted under a sanitizer, whose runtime maps its
// own memory lazily, so that the first touch of a new page of it faults on
// whichever thread makes it, the RT thread included, outside the project's
// code. Seen under ThreadSanitizer (perf record -e page-faults on the RT
// thread): 3 faults at the thread's first blocking call (its signal context
// is mapped and its shadow reset then; a loop on a SimClock first sleeps
// for real when a gate holds it, which may be after warm-up), and 1 when it
// first stores a new stack in TSan's global stack depot (a synchronisation
// from a new call stack, the fallback's entry; which page is new depends on
// what the whole process stored before, so the count changes with the
// tests that ran first). There the count says nothing about the RT path.
// Call it last: under a sanitizer it marks the test skipped (after every
// other assertion ran), with the counts it saw and why.
inline void expectNoPageFaultsAfterWarmup(const LoopCounters& c) {
#if defined(__SANITIZE_THREAD__) || defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "RT page faults after warm-up not asserted in a sanitizer build (saw minor=" << c.minor_faults_after_warmup
               << " major=" << c.major_faults_after_warmup
               << "): the sanitizer maps its own memory (a thread's signal context, its stack depot, shadow) lazily "
                  "and the first touches fault on the RT thread outside the project's code; the plain build asserts 0";
#else
  if (const char* e = std::getenv("HRP2_UNDER_EMULATOR"); e != nullptr && *e != '\0') {
    GTEST_SKIP() << "RT page faults after warm-up not asserted under an emulator (saw minor=" << c.minor_faults_after_warmup
                 << " major=" << c.major_faults_after_warmup
                 << "): qemu-user counts its own on the thread, translating a path the first time it runs (a hold, "
                    "the fallback's entry after warm-up) into pages it touches then; natively (the onboard computer "
                    "too) this asserts 0";
  }
  EXPECT_EQ(c.minor_faults_after_warmup, 0);
  EXPECT_EQ(c.major_faults_after_warmup, 0);
#endif
}

// A 200 Hz lockstep run of `ticks` ticks, no RT scheduling. Tests end it on
// the tick before a policy is due, so what the receiver handles is exact.
inline RuntimeConfig lockstepConfig(std::uint64_t ticks) {
  RuntimeConfig cfg;
  cfg.loop.period_ns = 5'000'000;
  cfg.loop.realtime = false;
  cfg.loop.lock_memory = false;
  cfg.loop.max_ticks = ticks;
  return cfg;
}

// A ScheduledSource damage: policies that hold half-sitting (so a hold and the plan agree).
inline void standStill(std::uint64_t, policy::Policy& p) {
  const auto hs = hal::halfSittingQ();
  for (int k = 0; k < p.n_knots; ++k) {
    std::copy(hs.begin(), hs.end(), p.qAt(k));
    std::fill(p.vAt(k), p.vAt(k) + policy::kNv, 0.0);
    for (int c = 0; c < p.nu; ++c) {
      p.uAt(k)[c] = hs[static_cast<std::size_t>(hal::kJointQ0 + p.actuated[static_cast<std::size_t>(c)])];
    }
  }
}

// Wave policies every `period_ns` on the runtime clock, except inside
// [gap_from_ns, gap_to_ns); `damage(seq, policy)` may spoil some.
class ScheduledSource final : public policy::PolicySource {
 public:
  ScheduledSource(Clock& clock, std::int64_t period_ns) : clock_(clock), period_(period_ns), due_(clock.nowNs()) {}
  std::int64_t gap_from_ns = INT64_MAX, gap_to_ns = INT64_MAX;
  std::function<void(std::uint64_t, policy::Policy&)> damage;
  std::atomic<std::uint64_t> produced{0};

  policy::SourceEvent next(policy::Policy& out, std::int64_t timeout_ns) override {
    skipGap();
    if (!waitUntil(clock_, due_, timeout_ns)) return {policy::SourceEvent::Kind::kTimeout, policy::Reject::kNone};
    const std::int64_t now = clock_.nowNs();
    policy::makeWavePolicy({}, now, 0, ++seq_, out);
    if (damage) damage(seq_, out);
    due_ += period_;
    produced.fetch_add(1);
    return {policy::SourceEvent::Kind::kPolicy, policy::Reject::kNone};
  }
  std::string_view describe() const override { return "scheduled"; }
  std::int64_t nextGenNs() const noexcept override {
    return (due_ >= gap_from_ns && due_ < gap_to_ns) ? gap_to_ns : due_;
  }

 private:
  void skipGap() {
    if (due_ >= gap_from_ns && due_ < gap_to_ns) due_ = gap_to_ns;
  }
  Clock& clock_;
  std::int64_t period_, due_;
  std::uint64_t seq_ = 0;
};

// A backend that follows commands exactly and faults on request; with
// `sensors`, its frames also carry what a robot standing still measures (a
// level, resting chest IMU; each ankle carrying half the weight), so the
// estimator runs its whole path.
class EchoBackend final : public hal::Backend {
 public:
  explicit EchoBackend(Clock& clock, bool sensors = false) : clock_(clock), sensors_(sensors) {
    q_ = hal::halfSittingJoints();
  }
  std::string_view name() const noexcept override { return "echo"; }
  std::atomic<bool> fault_now{false};
  std::atomic<std::uint64_t> writes{0};

 protected:
  Status onConfigure() override { return Status::Ok(); }
  Status onActivate() override { return Status::Ok(); }
  Status onDeactivate() override { return Status::Ok(); }
  Status onRecover() override { return Status::Ok(); }
  hal::IoStatus doRead(hal::SensorFrame& f) noexcept override {
    if (fault_now.load()) raiseFault(hal::FaultCause::kNoResponse, 19, 0, "test: drive silent");
    f.stamp_ns = clock_.nowNs();
    f.joints.q = q_;
    f.joints.qd.fill(0.0);
    f.imu.valid = sensors_;
    f.imu.stamp_ns = f.stamp_ns;
    f.imu.gyro = {0.0, 0.0, 0.0};
    f.imu.accel = {0.0, 0.0, 9.80665};
    f.imu.quat = {1.0, 0.0, 0.0, 0.0};
    for (std::size_t i = 0; i < f.ft.size(); ++i) {
      f.ft[i].valid = sensors_;
      f.ft[i].stamp_ns = f.stamp_ns;
      f.ft[i].force = {0.0, 0.0, i < 2 ? 0.5 * 55.0 * 9.81 : -5.0};
    }
    return hal::IoStatus::kOk;
  }
  hal::IoStatus doWrite(const hal::JointCommand& c) noexcept override {
    q_ = c.q;
    writes.fetch_add(1, std::memory_order_relaxed);
    return hal::IoStatus::kOk;
  }

 private:
  Clock& clock_;
  bool sensors_;
  std::array<double, hal::kNumJoints> q_{};
};

}  // namespace hrp2::rt::testing
