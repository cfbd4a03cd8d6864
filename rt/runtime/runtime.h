// rt/runtime/runtime.h — the robot-side runtime: one RT loop and its helpers.
//
// Owns the composition the design card draws: the RT thread (PeriodicLoop)
// running, each tick,
//     HAL read -> estimate (the base from the IMU, the leg kinematics and
//     the feet's contacts: rt/estimator) -> take the newest plan (triple buffer) ->
//     watchdog -> policy evaluation (tracking mode) -> command limits ->
//     HAL write -> telemetry into the SPSC ring,
// the fallback's targets once the solver has been away (Fallback), the
// receiver thread (PolicyReceiver: validate + resample), and the
// publisher thread (StatePublisher: ring -> link, log). Everything the tick
// touches is allocated in the constructor; the tick never allocates, locks,
// prints or calls the link. Other threads talk to it only through atomics
// (tracking mode, re-arm, stop) and read its counters for the status line.
// What stands between it and the link in a test or a simulation (the
// lockstep cadence, scripted outages, impairment) is assembled around the
// source and the sink outside it (rt/robot/robot.h); it sees a Clock, whose
// gates it adds its receiver to, and no concrete clock type.
#pragma once

#include <atomic>
#include <climits>
#include <cstdint>
#include <memory>

#include "hal/hal.h"
#include "policy/evaluate.h"
#include "policy/link.h"
#include "rt/estimator/base_estimator.h"
#include "rt/core/clock.h"
#include "rt/runtime/fallback.h"
#include "rt/core/periodic_loop.h"
#include "rt/runtime/policy_receiver.h"
#include "rt/runtime/state_publisher.h"
#include "rt/runtime/telemetry.h"
#include "rt/runtime/watchdog.h"

namespace hrp2::rt {

struct RuntimeConfig {
  LoopOptions loop;                       // period, priority, affinity, ...
  policy::TrackingMode mode = policy::TrackingMode::kFeedback;
  WatchdogConfig watchdog;
  ReceiverConfig receiver;                // period is set from loop.period_ns
  PublisherConfig publisher;
  estimator::EstimatorConfig estimator;   // the onboard base estimator's tuning
  std::int64_t halfsit_ns = 3'000'000'000;  // fallback half-sitting: the ramp's length
};

struct RuntimeStatus {
  LoopCounters loop;
  LatencySummary wakeup, duration;
  policy::RuntimeMode mode = policy::RuntimeMode::kWaiting;
  TripCause last_trip = TripCause::kNone;
  WatchdogCounters watchdog;
  ReceiverStats receiver;
  std::uint64_t rt_allocations = 0, rt_frees = 0;
  bool allocations_measured = false;
  std::uint64_t telemetry_dropped = 0;
  std::uint64_t hal_refused = 0;
  std::uint64_t clamped_ticks = 0;
  bool start_held_targets = false;         // waiting, it held the drives' targets, not the measurement
  hal::Lifecycle hal_state = hal::Lifecycle::kUnconfigured;
  hal::Fault hal_fault;
  policy::TrackingMode tracking = policy::TrackingMode::kFeedback;
  std::int64_t policy_age_ns = -1;         // at the last tick; -1 without a plan
  FallbackKind fallback = FallbackKind::kHold;  // what the fallback after T2 does
  double resume_joint_gap_rad = 0;         // at the last resume check that refused
  // The base estimator's events (rt/estimator): what the legs could not tell it.
  std::uint64_t est_touchdowns = 0, est_yaw_slips = 0, est_no_anchor = 0, est_without_imu = 0, est_without_ft = 0;
};

class Runtime {
 public:
  // `source` and `sink` may be null (no policies: the robot holds; no link).
  Runtime(Clock& clock, hal::Backend& hal, policy::PolicySource* source, policy::StateSink* sink, RuntimeConfig cfg);
  ~Runtime();
  Runtime(const Runtime&) = delete;
  Runtime& operator=(const Runtime&) = delete;

  // Configures and activates the HAL, starts the threads. On failure nothing runs.
  Status start();
  void requestStop() noexcept;
  // Stops the loop, then the receiver and publisher (which drains), then
  // deactivates the HAL. Safe to call twice.
  void stop();
  bool running() const noexcept { return loop_.running(); }

  // Re-arms the watchdog and lets the next policy in whatever the last one claimed (any thread).
  void requestRearm() noexcept {
    watchdog_.requestRearm();
    if (receiver_) receiver_->resetOrder();
  }
  void setTrackingMode(policy::TrackingMode m) noexcept { mode_.store(m, std::memory_order_relaxed); }

  RuntimeStatus status() const;
  const PeriodicLoop& loop() const noexcept { return loop_; }
  PeriodicLoop& loop() noexcept { return loop_; }
  StatePublisher& publisher() noexcept { return *publisher_; }
  const policy::RejectCounters* rejects() const noexcept { return receiver_ ? &receiver_->rejects() : nullptr; }
  const RuntimeConfig& config() const noexcept { return cfg_; }

 private:
  bool tick(const TickInfo& info) noexcept;
  void estimate(const hal::SensorFrame& f, bool frame_ok) noexcept;

  Clock& clock_;
  hal::Backend& hal_;
  policy::PolicySource* source_;
  RuntimeConfig cfg_;
  std::unique_ptr<PlanBuffer> plans_;
  std::unique_ptr<TelemetryRing> ring_;
  std::unique_ptr<PolicyReceiver> receiver_;
  std::unique_ptr<StatePublisher> publisher_;
  Watchdog watchdog_;
  Fallback fallback_;
  PeriodicLoop loop_;
  std::atomic<policy::TrackingMode> mode_;
  bool stopped_ = true;

  // RT-thread state (preallocated, owned by the tick).
  hal::SensorFrame frame_;
  estimator::BaseEstimator estimator_;
  std::int64_t last_frame_ns_ = 0;
  policy::MeasuredState x_;
  policy::EvalOutput eval_;
  hal::JointCommand cmd_;
  std::array<double, hal::kNumJoints> last_cmd_{};
  std::array<double, policy::kNdx> dx_{};
  TickRecord rec_;
  bool have_plan_ = false;
  bool first_tick_ = true;

  // Counters written by the tick, read by status().
  std::atomic<std::uint64_t> clamped_ticks_{0};
  std::atomic<bool> held_targets_{false};  // the first tick held the drives' targets (start_hold.h)
  // The estimator's counters, copied out by the RT thread after each update
  // (read by status() on another thread).
  std::atomic<std::uint64_t> est_touchdowns_{0}, est_yaw_slips_{0}, est_no_anchor_{0}, est_without_imu_{0},
      est_without_ft_{0};
  std::atomic<std::int64_t> policy_age_{-1};
  std::atomic<double> refused_gap_{0.0};
  std::atomic<std::int64_t> rt_done_ns_{INT64_MIN};  // clock time of the last finished tick
};

}  // namespace hrp2::rt
