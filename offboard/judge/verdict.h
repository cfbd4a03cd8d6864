// offboard/judge/verdict.h — the verdict on one run: criteria, report, RESULT lines.
//
// Owns what turns a run's figures (hil_metrics.h, outage_metrics.h,
// switch_jumps.h, estimator_metrics.h) into a decision: the criteria a
// scenario sets (hand error at holds, tracking RMS, feet, falls,
// self-penetration, overruns, contact forces, what an outage must end in),
// the human report of a run and its machine-readable summary lines:
//   RESULT switch_jumps joints=.. switches=.. switch_mean_mrad=.. ...      (with switch_jumps)
//   RESULT scenario name=.. mode=.. [TAGS] hand_error_cm=.. ... pass=0|1    (or RESULT run ...)
//   RESULT recovery pause_ms=.. resumed=0|1 ...  |  RESULT fallback scenario=.. ...   (outage runs)
//   RESULT estimator scenario=.. mode=.. [TAGS] pos_drift_cm=.. ...        (with the runtime's log)
// in that order. The launcher (offboard/launch) judges every run with it,
// in-process; nothing here starts a process or reads a summary's prose.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "offboard/judge/estimator_metrics.h"
#include "offboard/judge/hil_metrics.h"
#include "offboard/judge/outage_metrics.h"
#include "offboard/judge/switch_jumps.h"

namespace hrp2::judge {

// What an outage (a pause, a stall, a lost solver) must end in.
enum class OutageExpect {
  kResume,    // a pause shorter than T2: hold, then resume by itself (RESULT recovery)
  kFallback,  // a pause past T2: the fallback takes over and stays (RESULT recovery)
  kStand,     // the solver is lost: the fallback keeps the robot standing (RESULT fallback)
};

struct OutageCriteria {
  OutageExpect expect = OutageExpect::kResume;
  double after_task_s = 0;    // judge the first trip at or after this task time
  double pause_ms = -1;       // the pause's length (reported; kResume, kFallback)
  std::string scenario;       // kStand: the name in RESULT fallback
  double push_n = 0;          // kStand: the push during the fallback (reported)
  double min_standing_s = 30; // kStand: seconds standing after the trip
};

struct Criteria {
  double max_hand_error_cm = 3.0;    // worst judged static hold
  double max_tracking_rms_cm = 5.0;  // moving targets
  double max_foot_slip_cm = 1.0;     // the feet stay where they are
  double max_penetration_mm = 2.0;   // robot-robot contacts
  double min_base_z = 0.45;          // below: fallen
  bool zero_overruns = false;        // lockstep: the RT loop never overran
  std::map<std::string, double> contact_min_n;  // hand -> mean normal force over the last second
  std::optional<OutageCriteria> outage;
};

struct JudgeOptions {
  std::string name = "run";            // scenario name in the RESULT lines
  std::string mode = "lockstep";       // lockstep | wallclock
  std::vector<std::pair<std::string, std::string>> tags;  // after mode=, in order
  bool run_line = false;               // RESULT run (make run) instead of RESULT scenario
  bool report_only = false;            // figures only: pass is still computed, never enforced
  EvalOptions eval;                    // holds, moving segments, unreachable holds
  Criteria criteria;
  std::optional<JointRange> switch_jumps;
  double switch_jumps_skip_s = 1.0;
};

struct Verdict {
  Metrics metrics;
  std::optional<SwitchJumps> jumps;
  std::optional<OutageFigures> outage;
  std::optional<EstimatorErrors> estimator;
  bool fell = false;
  std::vector<std::string> failures;   // one line per failed criterion
  bool pass = false;                   // every criterion held
  std::string report;                  // the human report (lines, '\n'-terminated)
  std::vector<std::string> results;    // the RESULT lines, in order, without '\n'
};

// `overruns`: the runtime's RT overruns (its RTSUMMARY); `logs.rt` may be
// null (no policy lag, outage or estimator figures then). An Error only for
// unusable input (missing columns, an outage criterion without the rt log).
Expected<Verdict> judgeRun(const RunLogs& logs, long overruns, const JudgeOptions& options);

// "k=v" tags as " k=v k=v" (the RESULT lines' form).
std::string tagText(const std::vector<std::pair<std::string, std::string>>& tags);

}  // namespace hrp2::judge
