// offboard/judge/verdict.cpp — criteria against figures, and the lines that say so.
#include "offboard/judge/verdict.h"

#include <cstdarg>
#include <cstdio>

namespace hrp2::judge {
namespace {

// printf into a std::string (the report's and the RESULT lines' formats).
void appendf(std::string& out, const char* fmt, ...) __attribute__((format(printf, 2, 3)));
void appendf(std::string& out, const char* fmt, ...) {
  char buf[1024];
  va_list ap;
  va_start(ap, fmt);
  const int n = std::vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  if (n > 0) out.append(buf, static_cast<std::size_t>(std::min<int>(n, static_cast<int>(sizeof buf) - 1)));
}

std::string line(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
std::string line(const char* fmt, ...) {
  char buf[1024];
  va_list ap;
  va_start(ap, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  return buf;
}

// The task-time origin on the runtime clock: the solver's last one (it
// restarts its task clock after a superseded warm-up).
Expected<double> taskOrigin(const CsvTable& mpc) {
  auto c_meas = mpc.column("t_measured_s"), c_task = mpc.column("task_time_s");
  if (!c_meas || !c_task || mpc.rows() == 0) return makeError("no task time in the solver's cycle log");
  const std::size_t last = mpc.rows() - 1;
  return mpc.at(last, *c_meas) - mpc.at(last, *c_task);
}

}  // namespace

std::string tagText(const std::vector<std::pair<std::string, std::string>>& tags) {
  std::string out;
  for (const auto& [k, v] : tags) out += " " + k + "=" + v;
  return out;
}

Expected<Verdict> judgeRun(const RunLogs& logs, long overruns, const JudgeOptions& o) {
  Verdict v;
  EvalOptions eval = o.eval;
  eval.contact_min_n = o.criteria.contact_min_n;  // the hands whose contact force is judged
  auto m = evaluate(logs, eval);
  if (!m) return m.error();
  v.metrics = *m;
  if (o.switch_jumps) {
    if (logs.rt == nullptr) return makeError("the switch discontinuity needs the runtime's log");
    auto j = switchJumps(*logs.rt, *o.switch_jumps, o.switch_jumps_skip_s);
    if (!j) return j.error();
    v.jumps = *j;
  }
  const Criteria& c = o.criteria;
  const std::string tags = tagText(o.tags);
  std::string& r = v.report;

  appendf(r, "%s (%s), %.1f s of task time\n", o.name.c_str(), o.mode.c_str(), m->run_s);
  for (const auto& h : m->holds) {
    appendf(r, "  hold %-10s %5.2f..%5.2f s: hand error %.2f cm%s\n", h.name.c_str(), h.t_begin, h.t_end, h.error_cm,
            h.judged ? "" : " (unreachable by design: not judged)");
  }
  if (m->tracked_moving) appendf(r, "  moving target: tracking error RMS %.2f cm\n", m->tracking_rms_cm);
  appendf(r, "  base min height %.3f m, feet slip %.2f cm, self-penetration %.2f mm, capture-point margin %.1f cm\n",
          m->min_base_z, m->foot_slip_cm, m->penetration_mm, m->balance_margin_cm);
  for (const auto& [hand, f] : m->contact_n) appendf(r, "  %s contact force (last 1 s) %.1f N\n", hand.c_str(), f);
  appendf(r, "  policy switches %d, lag p50 %.1f ms p99 %.1f ms max %.1f ms, RT overruns %ld\n", m->policy_switches,
          m->lag_p50_ms, m->lag_p99_ms, m->lag_max_ms, overruns);
  if (v.jumps) {
    const JointRange& jr = *o.switch_jumps;
    appendf(r, "  joints %d-%d at policy switches: %d switches, mean |du| %.3f mrad (max %.3f), other ticks %.3f (p99 %.3f)\n",
            jr.first, jr.last, v.jumps->switches, v.jumps->switch_mean_mrad, v.jumps->switch_max_mrad,
            v.jumps->other_mean_mrad, v.jumps->other_p99_mrad);
  }

  auto check = [&](bool ok, const std::string& what) {
    if (ok) return;
    appendf(r, "  FAIL: %s\n", what.c_str());
    v.failures.push_back(what);
  };
  v.fell = m->fell || m->min_base_z < c.min_base_z;
  const bool solver_lost = c.outage && c.outage->expect == OutageExpect::kStand;
  const bool expect_fallback = c.outage && c.outage->expect == OutageExpect::kFallback;
  // Once the fallback has the robot, the task is over: only falls and the like are judged.
  const bool judge_task = !solver_lost && !expect_fallback;
  check(!v.fell, "the robot fell (base below " + std::to_string(c.min_base_z) + " m or the plant's fall flag)");
  check(!judge_task || m->hand_error_cm <= c.max_hand_error_cm,
        "hand error " + std::to_string(m->hand_error_cm) + " cm > " + std::to_string(c.max_hand_error_cm));
  check(!judge_task || !m->tracked_moving || m->tracking_rms_cm <= c.max_tracking_rms_cm,
        "tracking RMS " + std::to_string(m->tracking_rms_cm) + " cm > " + std::to_string(c.max_tracking_rms_cm));
  check(m->foot_slip_cm <= c.max_foot_slip_cm,
        "feet moved " + std::to_string(m->foot_slip_cm) + " cm > " + std::to_string(c.max_foot_slip_cm));
  check(m->penetration_mm <= c.max_penetration_mm,
        "self-penetration " + std::to_string(m->penetration_mm) + " mm > " + std::to_string(c.max_penetration_mm));
  check(!c.zero_overruns || overruns == 0, std::to_string(overruns) + " RT overruns in lockstep");
  for (const auto& [hand, need] : c.contact_min_n) {
    const auto it = m->contact_n.find(hand);
    const double got = it != m->contact_n.end() ? it->second : 0.0;
    check(got >= need, hand + " contact " + std::to_string(got) + " N < " + std::to_string(need));
  }

  std::string outage_line;
  if (c.outage) {
    const OutageCriteria& oc = *c.outage;
    if (logs.rt == nullptr) return makeError("an outage criterion needs the runtime's log");
    auto origin = taskOrigin(*logs.mpc);
    if (!origin) return origin.error();
    auto f = outageFigures(*logs.rt, *logs.ground_truth, *origin + oc.after_task_s, c.min_base_z);
    if (!f) return f.error();
    v.outage = *f;
    appendf(r, "  outage: %s", f->tripped ? "" : "no trip\n");
    if (f->tripped) {
      appendf(r, "hold at %.3f s", f->t_trip);
      if (f->resumed) {
        appendf(r, ", resumed at %.3f s (%.0f ms in hold; largest command step %.4f rad, rate limit %.4f)", f->t_resume,
                f->resume_after_ms, f->resume_step_rad, f->resume_step_limit);
      }
      if (f->fallback) appendf(r, ", fallback at %.3f s", f->t_fallback);
      appendf(r, ", last mode %s, %.1f s standing%s\n", f->last_mode.c_str(), f->seconds_standing,
              f->fell ? " (then fell)" : "");
    }
    check(f->tripped, "the outage did not trip the watchdog");
    if (oc.expect == OutageExpect::kResume) {
      check(f->resumed, "tracking did not resume after the pause");
      check(!f->resumed || f->resume_step_rad <= f->resume_step_limit * (1 + 1e-6),
            "the resume stepped a command beyond the rate limit");
    }
    if (expect_fallback) {
      check(f->fallback && !f->resumed, "expected the fallback, not a resume");
      check(f->last_mode == "fallback" || f->last_mode == "damping",
            "the fallback did not stay (last mode " + f->last_mode + ")");
    }
    if (solver_lost) {
      check(f->fallback, "the fallback never took over");
      check(!f->fell && f->seconds_standing >= oc.min_standing_s,
            "stood " + std::to_string(f->seconds_standing) + " s after the trip, need " + std::to_string(oc.min_standing_s));
      outage_line = line("RESULT fallback scenario=%s seconds_standing=%.1f push_n=%.0f fell=%d mode=%s", oc.scenario.c_str(),
                         f->seconds_standing, oc.push_n, f->fell ? 1 : 0, f->last_mode.c_str());
    } else {
      outage_line = line("RESULT recovery pause_ms=%.0f resumed=%d resume_after_ms=%.0f hand_error_cm=%.2f "
                         "tracking_rms_cm=%.2f fallback=%d fell=%d",
                         oc.pause_ms, f->resumed ? 1 : 0, f->resumed ? f->resume_after_ms : -1.0, m->hand_error_cm,
                         m->tracking_rms_cm, f->fallback ? 1 : 0, v.fell ? 1 : 0);
    }
  }
  v.pass = v.failures.empty();
  if (v.jumps) {
    const JointRange& jr = *o.switch_jumps;
    const std::string joints = jr.first == jr.last ? std::to_string(jr.first)
                                                   : std::to_string(jr.first) + "-" + std::to_string(jr.last);
    v.results.push_back(line("RESULT switch_jumps joints=%s switches=%d switch_mean_mrad=%.3f switch_max_mrad=%.3f "
                             "other_mean_mrad=%.3f other_p99_mrad=%.3f",
                             joints.c_str(), v.jumps->switches, v.jumps->switch_mean_mrad, v.jumps->switch_max_mrad,
                             v.jumps->other_mean_mrad, v.jumps->other_p99_mrad));
  }
  if (o.run_line) {
    v.results.push_back(line("RESULT run%s hand_error_cm=%.2f lag_p50_ms=%.1f overruns=%ld fell=%d tracking_rms_cm=%.2f "
                             "balance_margin_cm=%.1f lag_p99_ms=%.1f",
                             tags.c_str(), m->hand_error_cm, m->lag_p50_ms, overruns, v.fell ? 1 : 0, m->tracking_rms_cm,
                             m->balance_margin_cm, m->lag_p99_ms));
  } else {
    v.results.push_back(line("RESULT scenario name=%s mode=%s%s hand_error_cm=%.2f tracking_rms_cm=%.2f fell=%d overruns=%ld "
                             "foot_slip_cm=%.2f penetration_mm=%.2f balance_margin_cm=%.1f lag_p50_ms=%.1f pass=%d",
                             o.name.c_str(), o.mode.c_str(), tags.c_str(), m->hand_error_cm, m->tracking_rms_cm,
                             v.fell ? 1 : 0, overruns, m->foot_slip_cm, m->penetration_mm, m->balance_margin_cm,
                             m->lag_p50_ms, v.pass ? 1 : 0));
  }
  if (!outage_line.empty()) v.results.push_back(outage_line);
  if (logs.rt != nullptr) {
    // Reported, not judged: the scenario's criteria above are the verdict.
    auto est = estimatorErrors(*logs.ground_truth, *logs.rt);
    if (est) {
      v.estimator = *est;
      appendf(r, "  base estimate vs truth: drift %.2f cm (final %.2f cm), velocity RMS %.2f cm/s, tilt RMS %.3f deg, "
              "yaw drift %.3f deg over %zu ticks%s\n",
              est->pos_drift_cm, est->pos_final_cm, est->vel_rms_cm_s, est->tilt_rms_deg, est->yaw_drift_deg, est->samples,
              est->non_finite != 0 ? " (and ticks with a non-finite estimate: see below)" : "");
      if (est->non_finite != 0) appendf(r, "  WARNING: %zu ticks with a non-finite base estimate\n", est->non_finite);
      v.results.push_back(line("RESULT estimator scenario=%s mode=%s%s pos_drift_cm=%.2f vel_rms_cm_s=%.2f "
                               "tilt_rms_deg=%.3f yaw_drift_deg=%.3f",
                               o.name.c_str(), o.mode.c_str(), tags.c_str(), est->pos_drift_cm, est->vel_rms_cm_s,
                               est->tilt_rms_deg, est->yaw_drift_deg));
    } else {
      appendf(r, "  base estimate not compared: %s\n", est.error().message.c_str());
    }
  }
  return v;
}

}  // namespace hrp2::judge
