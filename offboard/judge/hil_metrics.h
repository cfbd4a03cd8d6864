// offboard/judge/hil_metrics.h — judging a hardware-in-the-loop run.
//
// Owns the figures the paper's experiments are judged by, computed from a
// run's logs: the hand error at the end of every static target hold, the
// tracking error while a target moves, falls, foot slip, self-penetration,
// the capture point's margin inside the support polygon, contact forces,
// the policy lag at switches and the RT loop's overruns. Inputs are the
// simulator's ground truth (runtime clock stamps), the solver's cycle log
// (for the task-time origin), the runtime's log (policy switches and their
// lag) and the target schedule the scenario gave the solver.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "offboard/csv/csv_table.h"
#include "rt/core/error.h"

namespace hrp2::judge {

using csv::CsvTable;

struct TargetPoint {
  double t = 0;             // task time, s
  std::string name;         // right_hand | left_hand
  std::array<double, 3> p{};
};
Expected<std::vector<TargetPoint>> readTargets(const std::string& path);

struct EvalOptions {
  double hold_tail_s = 0.3;       // static error: mean over the last part of a hold
  double min_hold_s = 1.5;        // shorter holds are not judged (the hand needs time to arrive)
  double move_gap_s = 0.3;        // points closer than this form a moving segment
  double settle_s = 1.0;          // tracking error ignores the start of each moving segment
  std::vector<std::string> unreachable;  // "NAME@T": the hold starting at T is not judged
  std::map<std::string, double> contact_min_n;  // hand -> required mean normal force over the last second
};

struct HoldError {
  std::string name;
  double t_begin = 0, t_end = 0;
  double error_cm = 0;
  bool judged = true;
};

struct Metrics {
  std::vector<HoldError> holds;
  double hand_error_cm = 0;       // worst judged static hold
  double tracking_rms_cm = 0;     // RMS over moving segments (after settling)
  bool tracked_moving = false;
  bool fell = false;
  double min_base_z = 0;
  double foot_slip_cm = 0;        // largest sole displacement from the start
  double penetration_mm = 0;      // deepest robot-robot contact
  double balance_margin_cm = 0;   // min over the run: capture point inside (+) the feet's polygon
  std::map<std::string, double> contact_n;  // mean over the last second
  double lag_p50_ms = 0, lag_p99_ms = 0, lag_max_ms = 0;
  int policy_switches = 0;
  double run_s = 0;
};

struct RunLogs {
  const CsvTable* ground_truth = nullptr;  // required
  const CsvTable* mpc = nullptr;           // required: task-time origin
  const CsvTable* rt = nullptr;            // optional: lag at switches
  std::vector<TargetPoint> targets;
};

Expected<Metrics> evaluate(const RunLogs& logs, const EvalOptions& options);

}  // namespace hrp2::judge
