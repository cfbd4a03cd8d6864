// rt/runtime/runtime.cpp — the tick and the threads around it.
#include "rt/runtime/runtime.h"

#include <algorithm>
#include <cmath>

#include "rt/core/alloc_guard.h"
#include "rt/core/saturating.h"
#include "rt/runtime/start_hold.h"

namespace hrp2::rt {

using policy::RuntimeMode;

Runtime::Runtime(Clock& clock, hal::Backend& hal, policy::PolicySource* source, policy::StateSink* sink,
                 RuntimeConfig cfg)
    : clock_(clock),
      hal_(hal),
      source_(source),
      cfg_(std::move(cfg)),
      plans_(std::make_unique<PlanBuffer>()),
      ring_(std::make_unique<TelemetryRing>()),
      watchdog_(cfg_.watchdog),
      fallback_(cfg_.watchdog.fallback, cfg_.halfsit_ns),
      loop_(clock, cfg_.loop),
      mode_(cfg_.mode),
      estimator_(cfg_.estimator) {
  cfg_.receiver.period_ns = cfg_.loop.period_ns;
  if (source_ != nullptr) {
    receiver_ = std::make_unique<PolicyReceiver>(clock_, *source_, *plans_, cfg_.receiver, &rt_done_ns_);
    (void)clock_.addGate(receiver_.get());  // a simulated clock waits for it; the wall clock does not
  }
  publisher_ = std::make_unique<StatePublisher>(*ring_, sink, cfg_.publisher, [this](policy::RobotStateMsg& m) {
    m.policies_rejected = receiver_ ? receiver_->rejects().total() : 0;
  });
}

Runtime::~Runtime() { stop(); }

Status Runtime::start() {
  if (hal_.state() == hal::Lifecycle::kUnconfigured) {
    if (Status s = hal_.configure(); !s) return s;
  }
  if (hal_.state() == hal::Lifecycle::kInactive) {
    if (Status s = hal_.activate(); !s) return s;
  }
  if (hal_.state() != hal::Lifecycle::kActive) {
    return makeError(std::string(hal_.name()) + ": not active (" + std::string(hal::toString(hal_.state())) + ")");
  }
  if (Status s = publisher_->start(); !s) return s;
  if (receiver_) receiver_->start();
  stopped_ = false;
  first_tick_ = true;
  rt_done_ns_.store(clock_.nowNs(), std::memory_order_release);  // no tick is due at the start instant
  if (Status s = loop_.start([this](const TickInfo& info) { return tick(info); }); !s) {
    stop();
    return s;
  }
  return Status::Ok();
}

void Runtime::requestStop() noexcept {
  loop_.requestStop();
  clock_.cancel();
}

void Runtime::stop() {
  if (stopped_) return;
  requestStop();
  loop_.join();
  if (receiver_) receiver_->stop();
  publisher_->stop();
  if (hal_.state() == hal::Lifecycle::kActive) (void)hal_.deactivate();
  stopped_ = true;
}

// The state the feedback and the solver use: the joints as measured, the
// base as the onboard estimator has it (never the plan's, never ground
// truth). A failed read leaves the frame stale: the estimate stays.
void Runtime::estimate(const hal::SensorFrame& f, bool frame_ok) noexcept {
  for (int j = 0; j < hal::kNumJoints; ++j) {
    x_.q[static_cast<std::size_t>(hal::kJointQ0 + j)] = f.joints.q[static_cast<std::size_t>(j)];
    x_.v[static_cast<std::size_t>(hal::kJointV0 + j)] = f.joints.qd[static_cast<std::size_t>(j)];
  }
  if (first_tick_) {
    estimator_.reset();
    last_frame_ns_ = 0;
  }
  if (frame_ok) {
    // dt from the frames' stamps (the wall clock's ticks jitter), within
    // reason; the control period on the first tick.
    const double period = static_cast<double>(cfg_.loop.period_ns) * 1e-9;
    double dt = last_frame_ns_ != 0 ? static_cast<double>(f.stamp_ns - last_frame_ns_) * 1e-9 : period;
    if (!(dt >= 0.2 * period && dt <= 5.0 * period)) dt = period;
    last_frame_ns_ = f.stamp_ns;
    estimator_.update(f, dt);
    const estimator::EstimatorCounters& c = estimator_.counters();
    est_touchdowns_.store(c.touchdowns, std::memory_order_relaxed);
    est_yaw_slips_.store(c.yaw_slips, std::memory_order_relaxed);
    est_no_anchor_.store(c.no_anchor, std::memory_order_relaxed);
    est_without_imu_.store(c.without_imu, std::memory_order_relaxed);
    est_without_ft_.store(c.without_ft, std::memory_order_relaxed);
  }
  const estimator::BaseEstimate& b = estimator_.estimate();
  for (int i = 0; i < 3; ++i) {
    const auto k = static_cast<std::size_t>(i);
    x_.q[k] = b.pos[k];
    x_.v[k] = b.linvel[k];
    x_.v[3 + k] = b.angvel[k];
  }
  for (int i = 0; i < 4; ++i) x_.q[3 + static_cast<std::size_t>(i)] = b.quat[static_cast<std::size_t>(i)];
  x_.has_orientation = b.valid;
  x_.has_position = b.valid;
}

namespace {

// How far the measured state is from the plan's (the resume check):
// the largest joint position difference and the base orientation's angle.
void stateGap(const policy::MeasuredState& x, const double* q_ref, double* joint_gap, double* tilt_gap) noexcept {
  double g = 0.0;
  for (int j = 0; j < hal::kNumJoints; ++j) {
    const auto i = static_cast<std::size_t>(hal::kJointQ0 + j);
    const double d = std::abs(x.q[i] - q_ref[i]);
    if (!(d <= g)) g = d;  // a NaN wins: it never agrees
  }
  *joint_gap = g;
  *tilt_gap = 0.0;
  if (x.has_orientation) {
    double dot = 0.0;
    for (int k = 3; k < 7; ++k) dot += x.q[static_cast<std::size_t>(k)] * q_ref[k];
    *tilt_gap = 2.0 * std::acos(std::min(1.0, std::abs(dot)));
  }
}

}  // namespace

bool Runtime::tick(const TickInfo& info) noexcept {
  const std::int64_t t_start = monotonicNowNs();
  const hal::IoStatus rs = hal_.read(frame_);
  const bool hal_fault = rs == hal::IoStatus::kFault || hal_.state() == hal::Lifecycle::kError;
  const std::int64_t now = clock_.nowNs();

  if (plans_->update()) have_plan_ = true;
  const policy::TickPlan* plan = have_plan_ ? &plans_->readSlot() : nullptr;
  const int raw_tick = plan ? plan->tickAt(now) : -1;
  const bool covers = plan != nullptr && raw_tick >= 0 && raw_tick < plan->n_ticks;
  const int plan_tick = plan ? std::clamp(raw_tick, 0, plan->n_ticks - 1) : 0;

  estimate(frame_, rs == hal::IoStatus::kOk);
  if (first_tick_) {
    held_targets_.store(startHold(frame_.joints, last_cmd_), std::memory_order_relaxed);  // start_hold.h
    first_tick_ = false;
  }

  WatchdogInput wi;
  wi.now_ns = now;
  wi.hal_fault = hal_fault;
  wi.have_plan = plan != nullptr;
  wi.plan_seq = plan ? plan->seq : 0;
  wi.plan_measured_ns = plan ? plan->t_measured_ns : 0;
  wi.plan_apply_ns = plan ? plan->t_apply_ns : 0;
  wi.plan_covers_now = covers;
  // Lockstep: the source's decorator decides in simulated time that the solver is gone.
  wi.peer_lost = receiver_ && receiver_->peerLost();
  if (plan != nullptr) stateGap(x_, plan->qAt(plan_tick), &wi.joint_gap_rad, &wi.tilt_gap_rad);
  const std::uint64_t refused_before = watchdog_.counters().resumes_refused;
  const RuntimeMode m = watchdog_.update(wi);
  if (watchdog_.counters().resumes_refused != refused_before) refused_gap_.store(wi.joint_gap_rad, std::memory_order_relaxed);
  if (watchdog_.enteredFallback()) fallback_.enter(now, last_cmd_);
  policy_age_.store(plan ? satSub(now, plan->t_measured_ns) : -1, std::memory_order_relaxed);

  policy::TrackingMode applied = mode_.load(std::memory_order_relaxed);
  switch (m) {
    case RuntimeMode::kTracking:
      policy::evaluateTick(*plan, plan_tick, applied, x_, dx_.data(), eval_);
      applied = eval_.applied;
      cmd_.q = eval_.q_cmd;
      cmd_.qd = eval_.qd_cmd;
      break;
    case RuntimeMode::kDamping:   // follow the measurement: the servo's P term vanishes
    case RuntimeMode::kFallback:  // the standing fallback
      fallback_.command(now, frame_, cmd_);
      break;
    case RuntimeMode::kWaiting:  // hold what was held at start (start_hold.h)
    case RuntimeMode::kHold:     // freeze the targets
    case RuntimeMode::kFault:
    case RuntimeMode::kStopped:
      cmd_.q = last_cmd_;
      cmd_.qd.fill(0.0);
      break;
  }
  const double dt = static_cast<double>(cfg_.loop.period_ns) * 1e-9;
  const policy::CommandLimitStats lim = policy::limitCommand(cmd_.q, last_cmd_, dt);
  if (lim.clamped_to_limits + lim.rate_limited > 0) clamped_ticks_.fetch_add(1, std::memory_order_relaxed);
  (void)hal_.write(cmd_);
  last_cmd_ = cmd_.q;

  rec_.tick = info.index;
  // A failed read leaves the frame stale: stamp the record with the clock.
  rec_.stamp_ns = rs == hal::IoStatus::kOk && frame_.stamp_ns != 0 ? frame_.stamp_ns : now;
  rec_.q = x_.q;
  rec_.v = x_.v;
  rec_.base_measured = x_.has_position && x_.has_orientation;
  rec_.anchoring = estimator_.estimate().anchoring;
  rec_.cmd = cmd_.q;
  rec_.mode = m;
  rec_.applied = applied;
  rec_.plan_seq = plan ? plan->seq : 0;
  rec_.plan_measured_ns = plan ? plan->t_measured_ns : 0;
  rec_.plan_tick = plan ? raw_tick : -1;
  rec_.clamped = lim.clamped_to_limits + lim.rate_limited;
  rec_.compute_us = static_cast<float>(static_cast<double>(monotonicNowNs() - t_start) * 1e-3);
  (void)ring_->tryPush(rec_);
  rt_done_ns_.store(now, std::memory_order_release);
  return true;
}

RuntimeStatus Runtime::status() const {
  RuntimeStatus s;
  s.loop = loop_.counters();
  s.wakeup = loop_.wakeupLatency().summary();
  s.duration = loop_.tickDuration().summary();
  s.mode = watchdog_.mode();
  s.last_trip = watchdog_.lastTrip();
  s.watchdog = watchdog_.counters();
  if (receiver_) s.receiver = receiver_->stats();
  const alloc_guard::Counts c = alloc_guard::counts();
  s.rt_allocations = c.allocations;
  s.rt_frees = c.frees;
  s.allocations_measured = alloc_guard::interposed();
  s.telemetry_dropped = ring_->dropped();
  s.hal_refused = hal_.refusedWrites();
  s.clamped_ticks = clamped_ticks_.load(std::memory_order_relaxed);
  s.start_held_targets = held_targets_.load(std::memory_order_relaxed);
  s.hal_state = hal_.state();
  if (s.hal_state == hal::Lifecycle::kError) s.hal_fault = hal_.fault();
  s.tracking = mode_.load(std::memory_order_relaxed);
  s.policy_age_ns = policy_age_.load(std::memory_order_relaxed);
  s.fallback = fallback_.kind();
  s.resume_joint_gap_rad = refused_gap_.load(std::memory_order_relaxed);
  s.est_touchdowns = est_touchdowns_.load(std::memory_order_relaxed);
  s.est_yaw_slips = est_yaw_slips_.load(std::memory_order_relaxed);
  s.est_no_anchor = est_no_anchor_.load(std::memory_order_relaxed);
  s.est_without_imu = est_without_imu_.load(std::memory_order_relaxed);
  s.est_without_ft = est_without_ft_.load(std::memory_order_relaxed);
  return s;
}

}  // namespace hrp2::rt
