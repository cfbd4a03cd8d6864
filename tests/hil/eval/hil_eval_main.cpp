// offboard/judge/hil_eval_main.cpp — hrp2-hil-eval, the verdict on a run.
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
// was from the truth (offboard/judge/estimator_metrics.h):
//   RESULT estimator scenario=.. mode=.. pos_drift_cm=.. vel_rms_cm_s=.. tilt_rms_deg=.. yaw_drift_deg=..
// Exit 0 when every criterion holds,
// 1 when one fails, 2 on unusable input.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <fstream>
#include <regex>
#include <string>

#include "offboard/judge/verdict.h"

namespace {

long readOverruns(const std::string& path, std::string* err) {
  std::ifstream in(path);
  if (!in) {
    *err = path + ": cannot open";
    return -1;
  }
  std::string line;
  const std::regex re(R"(RTSUMMARY .*overruns=([0-9]+))");
  std::smatch m;
  while (std::getline(in, line)) {
    if (std::regex_search(line, m, re)) return std::stol(m[1].str());
  }
  *err = path + ": no RTSUMMARY line (did hrp2-rt finish?)";
  return -1;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace hrp2::judge;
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
  JudgeOptions jo;
  jo.name = name;
  jo.mode = mode;
  for (const auto& t : tags) {
    const auto eq = t.find('=');
    jo.tags.emplace_back(t.substr(0, eq), t.substr(eq + 1));
  }
  jo.run_line = kind == "run";
  jo.report_only = report_only;
  jo.eval = opt;
  Criteria& c = jo.criteria;
  c.max_hand_error_cm = max_hand;
  c.max_tracking_rms_cm = max_track;
  c.max_foot_slip_cm = max_slip;
  c.max_penetration_mm = max_pen;
  c.min_base_z = min_base_z;
  c.zero_overruns = zero_overruns;
  c.contact_min_n = opt.contact_min_n;
  if (!jumps_joints.empty()) {
    auto range = parseJointRange(jumps_joints);
    if (!range) return fail_input(range.error());
    jo.switch_jumps = *range;
    jo.switch_jumps_skip_s = jumps_skip_s;
  }
  if (outage_after >= 0 || outage_after_task >= 0) {
    OutageCriteria oc;
    oc.expect = !fallback_scenario.empty() ? OutageExpect::kStand
                : expect_fallback          ? OutageExpect::kFallback
                                           : OutageExpect::kResume;
    if (outage_after_task >= 0) {
      oc.after_task_s = outage_after_task;
    } else {  // seconds after the runtime log's first tick, as task time
      if (logs.rt == nullptr) return fail_input(hrp2::makeError("--outage-after needs --rt"));
      auto c_t = logs.rt->column("t_s"), c_meas = mpc->column("t_measured_s"), c_task = mpc->column("task_time_s");
      if (!c_t || logs.rt->rows() == 0 || !c_meas || !c_task || mpc->rows() == 0)
        return fail_input(hrp2::makeError("--outage-after: no ticks in --rt or no task time in --mpc"));
      const std::size_t last = mpc->rows() - 1;
      oc.after_task_s = logs.rt->at(0, *c_t) + outage_after - (mpc->at(last, *c_meas) - mpc->at(last, *c_task));
    }
    oc.pause_ms = pause_ms;
    oc.scenario = fallback_scenario;
    oc.push_n = push_n;
    oc.min_standing_s = min_standing;
    c.outage = oc;
  }
  auto v = judgeRun(logs, overruns, jo);
  if (!v) return fail_input(v.error());
  std::fputs(v->report.c_str(), stdout);
  for (const auto& r : v->results) std::printf("%s\n", r.c_str());
  return report_only || v->pass ? 0 : 1;
}
