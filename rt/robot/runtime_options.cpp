// rt/robot/runtime_options.cpp — the robot's flags, and what they make.
#include "rt/robot/runtime_options.h"

#include <CLI/CLI.hpp>

#include <cmath>

namespace hrp2::rt {
namespace {

std::int64_t msToNs(double ms) { return static_cast<std::int64_t>(std::llround(ms * 1e6)); }

}  // namespace

std::vector<CLI::Option*> bindRuntimeOptions(CLI::App& app, RuntimeOptions& o, RobotFlags which) {
  const bool all = which == RobotFlags::kAll;
  std::vector<CLI::Option*> added;
  const auto add = [&](CLI::Option* opt) {
    added.push_back(opt);
    return opt;
  };
  add(app.add_option("--rate", o.rate_hz, "RT loop rate in Hz"))->check(CLI::Range(1.0, 1000.0))->capture_default_str();
  if (all) {
    add(app.add_option("--state-every", o.state_every, "publish one state per N ticks"))->check(CLI::Range(1, 1000));
    add(app.add_option("--mode", o.tracking, "tracking mode: feedback | feedforward | reference"))->capture_default_str();
    add(app.add_option("--clock", o.clock, "wall (real time) | lockstep (simulated time, as fast as possible)"))
        ->check(CLI::IsMember({"wall", "lockstep"}))
        ->capture_default_str();
    add(app.add_option("--lockstep-lag-ms", o.lockstep_lag_ms,
                       "lockstep with a solver link: the simulated policy lag tau (rt/robot/lockstep_cadence.h)"))
        ->check(CLI::Range(1.0, 1000.0))
        ->capture_default_str();
    add(app.add_option("--duration", o.duration_s, "seconds to run (clock time); 0 = until SIGINT/SIGTERM"))
        ->check(CLI::NonNegativeNumber);
  }
  add(app.add_option("--hold-after-ms", o.hold_after_ms, "watchdog T1: policy age that freezes the targets"))
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  add(app.add_option("--fallback-after-ms,--damp-after-ms", o.fallback_after_ms,
                     "watchdog T2: policy age that switches to the fallback"))
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  add(app.add_option("--fallback", o.fallback,
                     "after T2: hold (the targets frozen) | half-sitting (back to half-sitting under the servos) | "
                     "damping (targets follow the joints: for a robot hanging from a crane)"))
      ->check(CLI::IsMember({"hold", "half-sitting", "damping"}))
      ->capture_default_str();
  add(app.add_option("--halfsit-s", o.halfsit_s, "fallback half-sitting: seconds of the ramp"))
      ->check(CLI::Range(0.1, 60.0))
      ->capture_default_str();
  add(app.add_flag("--no-auto-resume", o.no_auto_resume,
                   "a hold is left only by a re-arm (default: a fresh, consistent policy resumes)"));
  add(app.add_option("--resume-max-joint-rad", o.resume_max_joint_rad,
                     "auto resume: largest |q - q*| of a joint at the resume tick"))
      ->check(CLI::Range(0.0, 3.2))
      ->capture_default_str();
  add(app.add_option("--resume-max-tilt-rad", o.resume_max_tilt_rad,
                     "auto resume: largest angle between measured and planned base orientation"))
      ->check(CLI::Range(0.0, 3.2))
      ->capture_default_str();
  add(app.add_option("--link-outage", o.link_outages,
                     "test: no policy reaches the robot during START_S:DURATION_MS (from the start; DURATION 'inf': "
                     "for good); repeatable"))
      ->take_all();
  add(app.add_option("--link-impairment", o.link_impairment,
                     "test: a congested link: each policy lost with probability P %, else reaching the robot D +- J ms "
                     "later, in order (loss_pct=P,delay_ms=D,jitter_ms=J[,seed=S]; in lockstep the lag of each answer "
                     "is tau + D +- J)"));
  add(app.add_flag("--auto-rearm", o.auto_rearm,
                   "leave fallback/damping when a fresh policy newer than the trip arrives (default: SIGUSR1 only)"));
  add(app.add_option("--max-policy-age-ms", o.max_policy_age_ms, "refuse policies computed from older measurements"))
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  if (all) {
    add(app.add_option("--priority", o.priority, "SCHED_FIFO priority of the RT thread"))
        ->check(CLI::Range(1, 89))
        ->capture_default_str();
    add(app.add_option("--cpu", o.cpu, "pin the RT thread to this CPU (-1: no pinning)"));
    add(app.add_flag("--no-mlock", o.no_mlock, "do not lock memory"));
    add(app.add_flag("--no-rt", o.no_rt, "do not ask for SCHED_FIFO"));
    add(app.add_option("--log", o.log_path, "CSV log of every tick"));
  }
  return added;
}

Expected<RobotConfig> robotConfig(const RuntimeOptions& o) {
  const auto bad = [](std::string why) { return makeError(ErrorCode::kInvalid, std::move(why)); };
  if (!(o.rate_hz >= 1.0 && o.rate_hz <= 1000.0)) return bad("--rate must be in [1, 1000] Hz");
  if (o.clock != "wall" && o.clock != "lockstep") return bad("--clock must be wall or lockstep, not '" + o.clock + "'");
  if (!(o.duration_s >= 0.0)) return bad("--duration must not be negative");
  if (o.hold_after_ms >= o.fallback_after_ms) return bad("--hold-after-ms must be below --fallback-after-ms");
  RobotConfig c;
  c.lockstep = o.clock == "lockstep";
  RuntimeConfig& r = c.runtime;
  if (!policy::parseTrackingMode(o.tracking, &r.mode)) {
    return bad("--mode must be feedback, feedforward or reference, not '" + o.tracking + "'");
  }
  if (!parseFallbackKind(o.fallback, &r.watchdog.fallback)) return bad("--fallback '" + o.fallback + "'");
  for (const std::string& t : o.link_outages) {
    auto w = LinkOutage::parse(t);
    if (!w) return bad(w.error().message);
    c.link.outages.push_back(*w);
  }
  if (c.link.outages.size() > static_cast<std::size_t>(kMaxOutages)) {
    return bad("--link-outage: at most " + std::to_string(kMaxOutages) + " windows");
  }
  if (!o.link_impairment.empty()) {
    auto imp = parseImpairment(o.link_impairment);
    if (!imp) return bad(imp.error().message);
    c.link.impairment = *imp;
  }

  r.loop.period_ns = static_cast<std::int64_t>(1e9 / o.rate_hz + 0.5);
  r.loop.priority = o.priority;
  r.loop.cpu = o.cpu;
  r.loop.lock_memory = !o.no_mlock;
  r.loop.realtime = !o.no_rt && !c.lockstep;
  if (c.lockstep && o.duration_s > 0) r.loop.max_ticks = static_cast<std::uint64_t>(o.duration_s * o.rate_hz + 0.5);
  r.watchdog.hold_after_ns = msToNs(o.hold_after_ms);
  r.watchdog.fallback_after_ns = msToNs(o.fallback_after_ms);
  r.watchdog.auto_rearm = o.auto_rearm;
  r.watchdog.resume.enabled = !o.no_auto_resume;
  r.watchdog.resume.max_joint_rad = o.resume_max_joint_rad;
  r.watchdog.resume.max_tilt_rad = o.resume_max_tilt_rad;
  r.halfsit_ns = static_cast<std::int64_t>(std::llround(o.halfsit_s * 1e9));
  r.receiver.limits.max_age_ns = msToNs(o.max_policy_age_ms);
  r.publisher.state_every = o.state_every;
  r.publisher.log_path = o.log_path;
  c.link.lockstep_lag_ns = msToNs(o.lockstep_lag_ms);
  return c;
}

}  // namespace hrp2::rt
