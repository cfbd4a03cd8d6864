// rt/robot/robot_summary.cpp — RTSUMMARY's fields and the prose written from them.
#include "rt/robot/robot_summary.h"

#include "hal/robot_description.h"

namespace hrp2::rt {

std::string rejectKey(policy::Reject r) {
  std::string k = "rejected_" + std::string(policy::toString(r));
  for (char& c : k)
    if (c == '-') c = '_';
  return k;
}

SummaryFields robotSummary(const RobotStatus& robot, const policy::RejectCounters* rejects, double rate_hz,
                           double seconds) {
  SummaryFields f;
  const RuntimeStatus& s = robot.runtime;
  const LinkGateStatus& link = robot.link;
  const WatchdogCounters& w = s.watchdog;
  // The keys of the first RTSUMMARY, in their order (scripts match on it).
  f.add("ticks", s.loop.ticks);
  f.add("overruns", s.loop.overruns);
  f.add("wake_p50_us", s.wakeup.p50_us, 0);
  f.add("wake_p99_us", s.wakeup.p99_us, 0);
  f.add("wake_p999_us", s.wakeup.p999_us, 0);
  f.add("wake_max_us", s.wakeup.max_us, 1);
  f.add("tick_p50_us", s.duration.p50_us, 0);
  f.add("tick_p99_us", s.duration.p99_us, 0);
  f.add("tick_p999_us", s.duration.p999_us, 0);
  f.add("tick_max_us", s.duration.max_us, 1);
  f.add("allocs", s.allocations_measured ? static_cast<long long>(s.rt_allocations) : -1LL);  // -1: unmeasured
  f.add("minflt", s.loop.minor_faults_after_warmup);
  f.add("majflt", s.loop.major_faults_after_warmup);
  f.add("accepted", s.receiver.accepted);
  f.add("rejected", s.receiver.rejected);
  f.add("wake_count", s.wakeup.count);
  f.add("tick_count", s.duration.count);
  f.add("missed", s.loop.missed_periods);
  f.add("mode", policy::toString(s.mode));
  f.add("resumes", w.resumes);
  f.add("resume_refused", w.resumes_refused);
  f.add("fallbacks", w.fallbacks);
  f.add("dampings", w.dampings);
  f.add("fallback", toString(s.fallback));
  f.add("yaw_slips", s.est_yaw_slips);
  // The run.
  f.add("seconds", seconds, 3);
  f.add("rate_hz", rate_hz, 0);
  f.add("tracking", policy::toString(s.tracking));
  f.add("wake_min_us", s.wakeup.min_us, 1);
  f.add("wake_mean_us", s.wakeup.mean_us, 1);
  f.add("tick_min_us", s.duration.min_us, 1);
  f.add("tick_mean_us", s.duration.mean_us, 1);
  // The watchdog.
  f.add("last_trip", toString(s.last_trip));
  f.add("trips_stale", w.trips_stale);
  f.add("trips_exhausted", w.trips_exhausted);
  f.add("trips_peer_lost", w.trips_peer_lost);
  f.add("trips_fault", w.trips_fault);
  f.add("rearms", w.rearms);
  f.add("resume_last_hold_ms", w.last_resume_hold_ns >= 0 ? static_cast<double>(w.last_resume_hold_ns) * 1e-6 : -1.0, 0);
  f.add("resume_last_gap_rad", w.last_resume_joint_gap_rad, 3);
  f.add("resume_refused_gap_rad", s.resume_joint_gap_rad, 3);
  // The policies.
  f.add("spliced", s.receiver.spliced);
  f.add("truncated", s.receiver.truncated);
  f.add("max_lag_ms", static_cast<double>(s.receiver.max_lag_ns) * 1e-6, 1);
  f.add("last_lag_ms", static_cast<double>(s.receiver.last_lag_ns) * 1e-6, 1);
  for (int i = 1; i < policy::kNumRejectReasons; ++i) {
    const auto r = static_cast<policy::Reject>(i);
    f.add(rejectKey(r), rejects != nullptr ? rejects->get(r) : std::uint64_t{0});
  }
  f.add("last_reject", policy::toString(s.receiver.last_reject));
  f.add("last_reject_index", s.receiver.last_reject_index);
  f.add("source_closed", s.receiver.source_closed);
  f.add("outage_states_lost", link.outage_states_lost);
  f.add("outage_policies_lost", link.outage_policies_lost);
  // The tick and its helpers.
  f.add("clamped_ticks", s.clamped_ticks);
  f.add("start_hold", s.start_held_targets ? "drive_targets" : "measured_posture");  // rt/runtime/start_hold.h
  f.add("telemetry_dropped", s.telemetry_dropped);
  f.add("hal_refused", s.hal_refused);
  f.add("hal_state", hal::toString(s.hal_state));
  f.add("hal_fault", s.hal_state == hal::Lifecycle::kError);
  f.add("hal_fault_joint", s.hal_state == hal::Lifecycle::kError ? s.hal_fault.joint : -1);
  f.add("hal_fault_cause", hal::toString(s.hal_state == hal::Lifecycle::kError ? s.hal_fault.cause : hal::FaultCause::kNone));
  // The base estimator.
  f.add("est_touchdowns", s.est_touchdowns);
  f.add("est_yaw_slips", s.est_yaw_slips);
  f.add("est_no_anchor", s.est_no_anchor);
  f.add("est_without_imu", s.est_without_imu);
  f.add("est_without_ft", s.est_without_ft);
  // The link's gates (rt/robot/link_gates.h).
  f.add("lockstep", link.lockstep);
  f.add("lockstep_requests", link.lockstep_requests);
  f.add("lockstep_given_up", link.lockstep_given_up);
  f.add("lockstep_repeats", link.lockstep_repeats);
  f.add("impair_lost", link.impairment.lost);
  f.add("impair_overflow", link.impairment.overflow);
  f.add("impair_delayed", link.impairment.delayed);
  f.add("impair_delay_mean_ms", link.impairment.delay_mean_ms, 2);
  f.add("impair_delay_max_ms", link.impairment.delay_max_ms, 2);
  return f;
}

std::string rejectsText(const SummaryFields& f) {
  std::string out;
  for (int i = 1; i < policy::kNumRejectReasons; ++i) {
    const auto r = static_cast<policy::Reject>(i);
    const std::string* n = f.find(rejectKey(r));
    if (n == nullptr || *n == "0") continue;
    if (!out.empty()) out += ' ';
    out += std::string(policy::toString(r)) + "=" + *n;
  }
  return out.empty() ? "none" : out;
}

std::string humanSummary(const SummaryFields& f, const RobotStatus& robot) {
  const RuntimeStatus& s = robot.runtime;
  const std::string* allocs = f.find("allocs");
  std::string out = f.expand(
      "hrp2-rt summary: {seconds} s at {rate_hz} Hz, {ticks} ticks, {overruns} overruns ({missed} missed periods)\n"
      "  wakeup latency us: min {wake_min_us} mean {wake_mean_us} p50 {wake_p50_us} p99 {wake_p99_us} "
      "p99.9 {wake_p999_us} max {wake_max_us}\n"
      "  tick compute us:   min {tick_min_us} mean {tick_mean_us} p50 {tick_p50_us} p99 {tick_p99_us} "
      "p99.9 {tick_p999_us} max {tick_max_us}\n"
      "  mode {mode}, last trip {last_trip}, trips stale={trips_stale} exhausted={trips_exhausted} "
      "peer-lost={trips_peer_lost} fault={trips_fault}, dampings={dampings}, rearms={rearms}\n"
      "  automatic resumes {resumes} (refused {resume_refused}; the last {resume_last_gap_rad} rad off the plan), "
      "fallbacks {fallbacks} (--fallback={fallback}), outage: {outage_states_lost} states and {outage_policies_lost} "
      "policies lost\n");
  out += "  policies accepted " + f.expand("{accepted}") + ", rejected " + rejectsText(f) +
         f.expand(", spliced {spliced}, max lag {max_lag_ms} ms\n");
  out += "  RT allocations " + (allocs == nullptr || *allocs == "-1" ? std::string("unmeasured") : *allocs);
  out += f.expand(
      ", RT page faults after warm-up minor={minflt} major={majflt}, telemetry dropped {telemetry_dropped}, "
      "clamped ticks {clamped_ticks}, held at the start: {start_hold}\n"
      "  estimator: touchdowns {est_touchdowns}, yaw slips {est_yaw_slips} (the feet turned on the floor), ticks with "
      "no foot anchoring {est_no_anchor}, without IMU {est_without_imu}, without F/T {est_without_ft}\n");
  if (const std::string* l = f.find("lockstep"); l != nullptr && *l == "1") {
    out += f.expand("  lockstep: {lockstep_requests} requests, {lockstep_repeats} repeated, given up on the solver "
                    "{lockstep_given_up} times\n");
  }
  if (robot.link.impairment.lost + robot.link.impairment.overflow + robot.link.impairment.delayed > 0) {
    out += f.expand("  link impairment: {impair_lost} policies lost ({impair_overflow} more to a full queue), "
                    "{impair_delayed} delayed by {impair_delay_mean_ms} ms on average (max {impair_delay_max_ms} ms)\n");
  }
  if (const std::string* fault = f.find("hal_fault"); fault != nullptr && *fault == "1") {
    out += f.expand("  HAL fault: joint {hal_fault_joint} (") +
           (s.hal_fault.joint >= 0 && s.hal_fault.joint < hal::kNumJoints ? std::string(hal::joint(s.hal_fault.joint).name)
                                                                          : "-") +
           f.expand("), cause {hal_fault_cause}: ") + s.hal_fault.detail + "\n";
  }
  return out;
}

}  // namespace hrp2::rt
