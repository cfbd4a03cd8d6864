// tests/hil/eval/hil_eval_main.cpp — hrp2-hil-eval, the verdict on a run.
//
// Reads a run's logs (simulator ground truth, solver cycles, runtime ticks,
// the runtime's RTSUMMARY line and the target schedule), prints what the
// paper's experiments are judged by, checks the pass criteria it is given
// and ends with the summary line
//   RESULT scenario name=.. mode=.. [TAGS] hand_error_cm=.. tracking_rms_cm=.. fell=0|1 overruns=.. ...
// (or `RESULT run ...` for make run); with --switch-jumps, before it, the
// control discontinuity at policy switches (the studies' Fig. 3 and 4)
//   RESULT switch_jumps joints=.. switches=.. switch_mean_mrad=.. ...
// and for a run through a solver outage (--outage-after) `RESULT recovery
// ...` (--pause-ms) or `RESULT fallback ...` (--fallback-scenario).
// and, with the runtime's log, after it, how far its onboard base estimate
// was from the truth (tests/hil/eval/estimator_metrics.h):
//   RESULT estimator scenario=.. mode=.. pos_drift_cm=.. vel_rms_cm_s=.. tilt_rms_deg=.. yaw_drift_deg=..
// Exit 0 when every criterion holds,
// 1 when one fails, 2 on unusable input.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <fstream>
#include <optional>
#include <iterator>
#include <string>

#include "rt/core/summary_line.h"
#include "tests/hil/eval/estimator_metrics.h"
#include "tests/hil/eval/hil_metrics.h"
#include "tests/hil/eval/outage_metrics.h"
#include "tests/hil/eval/switch_jumps.h"

namespace {

long readOverruns(const std::string& path, std::string* err) {
  std::ifstream in(path);
  if (!in) {
    *err = path + ": cannot open";
    return -1;
  }
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto line = hrp2::rt::SummaryLine::find(text, "RTSUMMARY");
  if (!line) {
    *err = path + ": " + line.error().message + " (did hrp2-rt finish?)";
    return -1;
  }
  auto overruns = line->integer("overruns");
  if (!overruns) {
    *err = path + ": " + overruns.error().message;
    return -1;
  }
  return static_cast<long>(*overruns);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace hrp2::hil;
  CLI::App app{"hrp2-hil-eval: judge a hardware-in-the-loop run from its logs"};
  std::string gt_path, mpc_path, rt_path, summary_path, targets_path, name = "run", mode = "lockstep", kind = "scenario";
  std::string jumps_joints;
  double jumps_skip_s = 1.0;
  double max_hand = 3.0, max_track = 5.0, max_slip = 1.0, max_pen = 2.0, min_base_z = 0.45;
  bool zero_overruns = false, report_only = false;
  std::vector<std::string> contacts;
  EvalOptions opt;
  double outage_after = -1, outage_after_task = -1, pause_ms = -1, push_n = 0, min_standing = 30.0;
  bool expect_fallback = false;
  std::string fallback_scenario;
  app.add_option("--gt", gt_path, "simulator ground-truth CSV")->required();
  app.add_option("--mpc", mpc_path, "hrp2-mpc cycle CSV")->required();
  app.add_option("--rt", rt_path, "hrp2-rt tick CSV (policy switches, lag)");
  app.add_option("--rt-summary", summary_path, "hrp2-rt's stdout (its RTSUMMARY line: overruns)");
  app.add_option("--targets", targets_path, "target schedule CSV t,name,x,y,z (task time)");
  app.add_option("--name", name, "scenario name");
  app.add_option("--mode", mode, "lockstep | wallclock")->check(CLI::IsMember({"lockstep", "wallclock"}));
  app.add_option("--result", kind, "scenario | run")->check(CLI::IsMember({"scenario", "run"}));
  app.add_option("--max-hand-error-cm", max_hand, "static holds")->capture_default_str();
  app.add_option("--max-tracking-rms-cm", max_track, "moving targets")->capture_default_str();
  app.add_option("--max-foot-slip-cm", max_slip, "feet fixed")->capture_default_str();
  app.add_option("--max-penetration-mm", max_pen, "robot-robot contacts")->capture_default_str();
  app.add_option("--min-base-z", min_base_z, "no fall: base height, m")->capture_default_str();
  app.add_flag("--zero-overruns", zero_overruns, "require zero RT overruns (lockstep)");
  app.add_option("--contact", contacts, "NAME=N: mean normal force over the last second at least N");
  app.add_option("--unreachable", opt.unreachable, "NAME@T: do not judge the hold starting at T");
  app.add_option("--min-hold", opt.min_hold_s, "judge holds at least this long, s")->capture_default_str();
  app.add_option("--settle", opt.settle_s, "tracking ignores this start of a moving segment, s")->capture_default_str();
  app.add_flag("--report-only", report_only, "print figures, never fail on criteria");
  app.add_option("--outage-after", outage_after, "outage run: the watchdog trip to judge is the first this many s after the start");
  app.add_option("--outage-after-task", outage_after_task, "outage run: ... the first at or after this task time, s");
  app.add_option("--pause-ms", pause_ms, "outage run, a pause of this length: RESULT recovery; must resume (and pass)");
  app.add_flag("--expect-fallback", expect_fallback, "outage run: the pause outlasts T2: must fall back, not resume, and stay");
  app.add_option("--fallback-scenario", fallback_scenario,
                 "outage run, the solver lost: RESULT fallback; must stand --min-standing-s after the trip "
                 "(hand criteria are not judged)");
  app.add_option("--push-n", push_n, "outage run: the push during the fallback, N (reported)");
  app.add_option("--min-standing-s", min_standing, "outage run, solver lost: seconds standing required")->capture_default_str();
  app.add_option("--switch-jumps", jumps_joints, "FIRST-LAST: control discontinuity at policy switches over these joints (needs --rt)");
  app.add_option("--switch-jumps-skip", jumps_skip_s, "the discontinuity ignores this start of the rt log, s")->capture_default_str();
  std::vector<std::string> tags;
  app.add_option("--tag", tags, "KEY=VALUE added to the RESULT line after mode= (e.g. plant=realistic); repeatable");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "hrp2-hil-eval: %s\n", e.what());
    return 2;
  }
  std::string tag_text;  // " k=v k=v"
  for (const auto& t : tags) {
    const auto eq = t.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == t.size() || t.find(' ') != std::string::npos) {
      std::fprintf(stderr, "hrp2-hil-eval: --tag wants KEY=VALUE without spaces, not '%s'\n", t.c_str());
      return 2;
    }
    tag_text += " " + t;
  }
  for (const auto& c : contacts) {
    const auto eq = c.find('=');
    if (eq == std::string::npos) {
      std::fprintf(stderr, "hrp2-hil-eval: --contact wants NAME=N, not '%s'\n", c.c_str());
      return 2;
    }
    opt.contact_min_n[c.substr(0, eq)] = std::stod(c.substr(eq + 1));
  }
  auto fail_input = [](const hrp2::Error& e) {
    std::fprintf(stderr, "hrp2-hil-eval: %s\n", e.message.c_str());
    return 2;
  };
  auto gt = CsvTable::read(gt_path);
  if (!gt) return fail_input(gt.error());
  auto mpc = CsvTable::read(mpc_path);
  if (!mpc) return fail_input(mpc.error());
  RunLogs logs;
  logs.ground_truth = &gt.value();
  logs.mpc = &mpc.value();
  hrp2::Expected<CsvTable> rt = hrp2::makeError("");
  if (!rt_path.empty()) {
    rt = CsvTable::read(rt_path);
    if (!rt) return fail_input(rt.error());
    logs.rt = &rt.value();
  }
  if (!targets_path.empty()) {
    auto t = readTargets(targets_path);
    if (!t) return fail_input(t.error());
    logs.targets = std::move(t.value());
  }
  long overruns = 0;
  if (!summary_path.empty()) {
    std::string err;
    overruns = readOverruns(summary_path, &err);
    if (overruns < 0) return fail_input(hrp2::makeError(err));
  }
  auto m = evaluate(logs, opt);
  if (!m) return fail_input(m.error());
  std::optional<SwitchJumps> jumps;
  if (!jumps_joints.empty()) {
    auto range = parseJointRange(jumps_joints);
    if (!range) return fail_input(range.error());
    if (logs.rt == nullptr) return fail_input(hrp2::makeError("--switch-jumps needs --rt"));
    auto j = switchJumps(*logs.rt, *range, jumps_skip_s);
    if (!j) return fail_input(j.error());
    jumps = *j;
  }

  std::printf("%s (%s), %.1f s of task time\n", name.c_str(), mode.c_str(), m->run_s);
  for (const auto& h : m->holds) {
    std::printf("  hold %-10s %5.2f..%5.2f s: hand error %.2f cm%s\n", h.name.c_str(), h.t_begin, h.t_end, h.error_cm,
                h.judged ? "" : " (unreachable by design: not judged)");
  }
  if (m->tracked_moving) std::printf("  moving target: tracking error RMS %.2f cm\n", m->tracking_rms_cm);
  std::printf("  base min height %.3f m, feet slip %.2f cm, self-penetration %.2f mm, capture-point margin %.1f cm\n",
              m->min_base_z, m->foot_slip_cm, m->penetration_mm, m->balance_margin_cm);
  for (const auto& [hand, f] : m->contact_n) std::printf("  %s contact force (last 1 s) %.1f N\n", hand.c_str(), f);
  std::printf("  policy switches %d, lag p50 %.1f ms p99 %.1f ms max %.1f ms, RT overruns %ld\n", m->policy_switches,
              m->lag_p50_ms, m->lag_p99_ms, m->lag_max_ms, overruns);

  if (jumps) {
    std::printf("  joints %s at policy switches: %d switches, mean |du| %.3f mrad (max %.3f), other ticks %.3f (p99 %.3f)\n",
                jumps_joints.c_str(), jumps->switches, jumps->switch_mean_mrad, jumps->switch_max_mrad,
                jumps->other_mean_mrad, jumps->other_p99_mrad);
  }

  int failed = 0;
  auto check = [&](bool ok, const std::string& what) {
    if (!ok) {
      std::printf("  FAIL: %s\n", what.c_str());
      ++failed;
    }
  };
  const bool fell = m->fell || m->min_base_z < min_base_z;
  const bool solver_lost = !fallback_scenario.empty();
  // Once the fallback has the robot, the task is over: only falls and the like are judged.
  const bool judge_task = !solver_lost && !expect_fallback;
  check(!fell, "the robot fell (base below " + std::to_string(min_base_z) + " m or the plant's fall flag)");
  check(!judge_task || m->hand_error_cm <= max_hand,
        "hand error " + std::to_string(m->hand_error_cm) + " cm > " + std::to_string(max_hand));
  check(!judge_task || !m->tracked_moving || m->tracking_rms_cm <= max_track,
        "tracking RMS " + std::to_string(m->tracking_rms_cm) + " cm > " + std::to_string(max_track));
  check(m->foot_slip_cm <= max_slip, "feet moved " + std::to_string(m->foot_slip_cm) + " cm > " + std::to_string(max_slip));
  check(m->penetration_mm <= max_pen, "self-penetration " + std::to_string(m->penetration_mm) + " mm > " + std::to_string(max_pen));
  check(!zero_overruns || overruns == 0, std::to_string(overruns) + " RT overruns in lockstep");
  for (const auto& [hand, need] : opt.contact_min_n) {
    check(m->contact_n[hand] >= need, hand + " contact " + std::to_string(m->contact_n[hand]) + " N < " + std::to_string(need));
  }
  std::string outage_line;
  if (outage_after >= 0 || outage_after_task >= 0) {
    if (logs.rt == nullptr) return fail_input(hrp2::makeError("--outage-after needs --rt"));
    double after = 0;
    if (outage_after_task >= 0) {  // task time on the runtime clock: the solver's last origin
      auto c_meas = mpc->column("t_measured_s"), c_task = mpc->column("task_time_s");
      if (!c_meas || !c_task || mpc->rows() == 0) return fail_input(hrp2::makeError("--outage-after-task: no task time in --mpc"));
      const std::size_t last = mpc->rows() - 1;
      after = mpc->at(last, *c_meas) - mpc->at(last, *c_task) + outage_after_task;
    } else {
      auto c_t = logs.rt->column("t_s");
      if (!c_t || logs.rt->rows() == 0) return fail_input(hrp2::makeError("--outage-after: no ticks in --rt"));
      after = logs.rt->at(0, *c_t) + outage_after;
    }
    auto o = outageFigures(*logs.rt, gt.value(), after, min_base_z);
    if (!o) return fail_input(o.error());
    std::printf("  outage: %s", o->tripped ? "" : "no trip\n");
    if (o->tripped) {
      std::printf("hold at %.3f s", o->t_trip);
      if (o->resumed) {
        std::printf(", resumed at %.3f s (%.0f ms in hold; largest command step %.4f rad, rate limit %.4f)", o->t_resume,
                    o->resume_after_ms, o->resume_step_rad, o->resume_step_limit);
      }
      if (o->fallback) std::printf(", fallback at %.3f s", o->t_fallback);
      std::printf(", last mode %s, %.1f s standing%s\n", o->last_mode.c_str(), o->seconds_standing,
                  o->fell ? " (then fell)" : "");
    }
    check(o->tripped, "the outage did not trip the watchdog");
    if (pause_ms >= 0 && !expect_fallback) {
      check(o->resumed, "tracking did not resume after the pause");
      check(!o->resumed || o->resume_step_rad <= o->resume_step_limit * (1 + 1e-6),
            "the resume stepped a command beyond the rate limit");
    }
    if (expect_fallback) {
      check(o->fallback && !o->resumed, "expected the fallback, not a resume");
      check(o->last_mode == "fallback" || o->last_mode == "damping", "the fallback did not stay (last mode " + o->last_mode + ")");
    }
    char buf[512];
    if (solver_lost) {
      check(o->fallback, "the fallback never took over");
      check(!o->fell && o->seconds_standing >= min_standing,
            "stood " + std::to_string(o->seconds_standing) + " s after the trip, need " + std::to_string(min_standing));
      std::snprintf(buf, sizeof buf, "RESULT fallback scenario=%s seconds_standing=%.1f push_n=%.0f fell=%d mode=%s\n",
                    fallback_scenario.c_str(), o->seconds_standing, push_n, o->fell ? 1 : 0, o->last_mode.c_str());
    } else {
      std::snprintf(buf, sizeof buf,
                    "RESULT recovery pause_ms=%.0f resumed=%d resume_after_ms=%.0f hand_error_cm=%.2f "
                    "tracking_rms_cm=%.2f fallback=%d fell=%d\n",
                    pause_ms, o->resumed ? 1 : 0, o->resumed ? o->resume_after_ms : -1.0, m->hand_error_cm,
                    m->tracking_rms_cm, o->fallback ? 1 : 0, fell ? 1 : 0);
    }
    outage_line = buf;
  }
  if (jumps) {
    std::printf("RESULT switch_jumps joints=%s switches=%d switch_mean_mrad=%.3f switch_max_mrad=%.3f "
                "other_mean_mrad=%.3f other_p99_mrad=%.3f\n",
                jumps_joints.c_str(), jumps->switches, jumps->switch_mean_mrad, jumps->switch_max_mrad,
                jumps->other_mean_mrad, jumps->other_p99_mrad);
  }
  if (kind == "run") {
    std::printf("RESULT run%s hand_error_cm=%.2f lag_p50_ms=%.1f overruns=%ld fell=%d tracking_rms_cm=%.2f "
                "balance_margin_cm=%.1f lag_p99_ms=%.1f\n",
                tag_text.c_str(), m->hand_error_cm, m->lag_p50_ms, overruns, fell ? 1 : 0, m->tracking_rms_cm,
                m->balance_margin_cm, m->lag_p99_ms);
  } else {
    std::printf("RESULT scenario name=%s mode=%s%s hand_error_cm=%.2f tracking_rms_cm=%.2f fell=%d overruns=%ld "
                "foot_slip_cm=%.2f penetration_mm=%.2f balance_margin_cm=%.1f lag_p50_ms=%.1f pass=%d\n",
                name.c_str(), mode.c_str(), tag_text.c_str(), m->hand_error_cm, m->tracking_rms_cm, fell ? 1 : 0, overruns, m->foot_slip_cm,
                m->penetration_mm, m->balance_margin_cm, m->lag_p50_ms, failed == 0 ? 1 : 0);
  }
  std::fputs(outage_line.c_str(), stdout);
  if (logs.rt != nullptr) {
    // Reported, not judged: the scenario's criteria above are the verdict.
    auto est = estimatorErrors(*logs.ground_truth, *logs.rt);
    if (est) {
      std::printf("  base estimate vs truth: drift %.2f cm (final %.2f cm), velocity RMS %.2f cm/s, tilt RMS %.3f deg, "
                  "yaw drift %.3f deg over %zu ticks%s\n",
                  est->pos_drift_cm, est->pos_final_cm, est->vel_rms_cm_s, est->tilt_rms_deg, est->yaw_drift_deg,
                  est->samples, est->non_finite != 0 ? " (and ticks with a non-finite estimate: see below)" : "");
      if (est->non_finite != 0) std::printf("  WARNING: %zu ticks with a non-finite base estimate\n", est->non_finite);
      std::printf("RESULT estimator scenario=%s mode=%s%s pos_drift_cm=%.2f vel_rms_cm_s=%.2f tilt_rms_deg=%.3f "
                  "yaw_drift_deg=%.3f\n",
                  name.c_str(), mode.c_str(), tag_text.c_str(), est->pos_drift_cm, est->vel_rms_cm_s, est->tilt_rms_deg,
                  est->yaw_drift_deg);
    } else {
      std::printf("  base estimate not compared: %s\n", est.error().message.c_str());
    }
  }
  return report_only || failed == 0 ? 0 : 1;
}
