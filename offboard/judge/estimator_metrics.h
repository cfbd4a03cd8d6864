// offboard/judge/estimator_metrics.h — how far the robot's own base
// estimate is from the truth.
//
// Owns the judge's comparison of the runtime's base estimate (hrp2-rt's log:
// base_x..base_qz, base_vx..vz, from rt/estimator) with the simulator's
// ground truth (gt.csv), tick by tick on the shared runtime-clock stamps
// (the truth interpolated between its two samples around the tick):
// the largest position error (the drift: both start in the same world, the
// feet's), the RMS linear-velocity error, the RMS tilt error (the angle
// between the estimated and the true base z axes) and the largest heading
// (yaw) error. Only the judge reads ground truth; nothing here feeds back.
#pragma once

#include "rt/core/error.h"
#include "offboard/csv/csv_table.h"

namespace hrp2::judge {

using csv::CsvTable;

struct EstimatorErrors {
  double pos_drift_cm = 0;    // max |p_est - p_true| over the run
  double pos_final_cm = 0;    // at the last matched tick
  double vel_rms_cm_s = 0;    // RMS |v_est - v_true|
  double tilt_rms_deg = 0;    // RMS angle between the base z axes
  double yaw_drift_deg = 0;   // max |heading error|
  std::size_t samples = 0;    // ticks compared with the truth
  std::size_t non_finite = 0; // ticks whose estimate (or truth) was not finite: not compared
};

// An error when either log lacks the columns (a log from before the
// estimator) or no tick meets a ground-truth sample.
Expected<EstimatorErrors> estimatorErrors(const CsvTable& ground_truth, const CsvTable& rt);

}  // namespace hrp2::judge
