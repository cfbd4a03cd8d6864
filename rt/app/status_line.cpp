// rt/app/status_line.cpp — status and summary text.
#include "rt/app/status_line.h"

#include <cstdio>

#include "hal/robot_description.h"
#include "rt/robot/robot_summary.h"

namespace hrp2::rt {

std::string rejectsText(const policy::RejectCounters* rejects) {
  if (rejects == nullptr || rejects->total() == 0) return "none";
  std::string out;
  for (int i = 1; i < policy::kNumRejectReasons; ++i) {
    const auto r = static_cast<policy::Reject>(i);
    const std::uint64_t n = rejects->get(r);
    if (n == 0) continue;
    if (!out.empty()) out += ' ';
    out += std::string(policy::toString(r)) + "=" + std::to_string(n);
  }
  return out;
}

namespace {

// "resumes=N (last after 1.23 s in hold)", plus refusals when there were any.
std::string resumeText(const RuntimeStatus& s) {
  const WatchdogCounters& w = s.watchdog;
  std::string out = " resumes=" + std::to_string(w.resumes);
  char buf[96];
  if (w.resumes > 0 && w.last_resume_hold_ns >= 0) {
    std::snprintf(buf, sizeof buf, " (last after %.2f s in hold, joints %.3f rad off the plan)",
                  static_cast<double>(w.last_resume_hold_ns) * 1e-9, w.last_resume_joint_gap_rad);
    out += buf;
  }
  if (w.resumes_refused > 0) {
    std::snprintf(buf, sizeof buf, " resume_refused=%llu (state %.3f rad off)",
                  static_cast<unsigned long long>(w.resumes_refused), s.resume_joint_gap_rad);
    out += buf;
  }
  return out;
}

}  // namespace

std::string statusLine(const RobotStatus& robot, const policy::RejectCounters* rejects) {
  const RuntimeStatus& s = robot.runtime;
  char age[32];
  if (s.policy_age_ns < 0) {
    std::snprintf(age, sizeof age, "-");
  } else {
    std::snprintf(age, sizeof age, "%.0fms", static_cast<double>(s.policy_age_ns) * 1e-6);
  }
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "[hrp2-rt] ticks=%llu overruns=%llu wake_p99=%.0fus wake_max=%.0fus tick_p99=%.1fus mode=%s(%s) "
                "policy_age=%s accepted=%llu rejected=%s allocs=%s",
                static_cast<unsigned long long>(s.loop.ticks), static_cast<unsigned long long>(s.loop.overruns),
                s.wakeup.p99_us, s.wakeup.max_us, s.duration.p99_us, policy::toString(s.mode).data(),
                policy::toString(s.tracking).data(), age, static_cast<unsigned long long>(s.receiver.accepted),
                rejectsText(rejects).c_str(),
                s.allocations_measured ? std::to_string(s.rt_allocations).c_str() : "unmeasured");
  std::string line = buf;
  line += resumeText(s);
  if (s.mode == policy::RuntimeMode::kFallback) line += " fallback=" + std::string(toString(s.fallback));
  if (robot.link.outage_policies_lost + robot.link.outage_states_lost > 0) {
    line += " outage: " + std::to_string(robot.link.outage_states_lost) + " states, " +
            std::to_string(robot.link.outage_policies_lost) + " policies lost";
  }
  if (const ImpairmentCounters& i = robot.link.impairment; i.lost + i.overflow + i.delayed > 0) {
    line += " impairment: " + std::to_string(i.lost + i.overflow) + " policies lost, " + std::to_string(i.delayed) +
            " delayed";
  }
  if (s.receiver.last_reject != policy::Reject::kNone) {
    line += " (last refusal: " + std::string(policy::toString(s.receiver.last_reject));
    const int i = s.receiver.last_reject_index;
    const bool joint_reason = s.receiver.last_reject == policy::Reject::kCommandOutOfRange;
    if (i >= 0) {
      line += joint_reason && i < hal::kNumJoints ? " at " + std::string(hal::joint(i).name)
                                                  : " at index " + std::to_string(i);
    }
    line += ")";
  }
  if (s.hal_state == hal::Lifecycle::kError) {
    line += " HAL-FAULT joint=" + std::to_string(s.hal_fault.joint) + " cause=" +
            std::string(hal::toString(s.hal_fault.cause)) + " (" + s.hal_fault.detail + ")";
  }
  return line;
}

std::string exitSummary(const RobotStatus& s, const policy::RejectCounters* rejects, double rate_hz,
                        double seconds) {
  const SummaryFields f = robotSummary(s, rejects, rate_hz, seconds);
  return humanSummary(f, s) + f.line("RTSUMMARY") + "\n";
}

}  // namespace hrp2::rt
