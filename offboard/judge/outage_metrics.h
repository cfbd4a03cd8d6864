// offboard/judge/outage_metrics.h — judging a run through a solver outage.
//
// Owns the figures of issue 13's outage runs, from the runtime's tick log
// (its mode column) and the simulator's ground truth (falls, hand):
//   recovery  a pause: when the watchdog tripped, whether and when a fresh
//             policy resumed tracking by itself, and the largest command
//             step at the resume tick against the rate limit;
//   fallback  a lost solver: when the hold began, when the fallback took
//             over, how long the robot then stood (until it fell or the run
//             ended) and what the last mode was.
// Times are on the runtime clock (rt.csv t_s, gt.csv stamp_ns), seconds.
#pragma once

#include <string>

#include "rt/core/error.h"
#include "offboard/csv/csv_table.h"

namespace hrp2::judge {

using csv::CsvTable;

struct OutageFigures {
  bool tripped = false;
  double t_trip = 0;             // first hold tick after tracking (at or after `after_s`)
  bool resumed = false;
  double t_resume = 0;           // first tracking tick after that hold
  double resume_after_ms = 0;    // t_resume - t_trip: how long the robot stood in hold
  double resume_step_rad = 0;    // largest |cmd change| of a joint at the resume tick
  double resume_step_limit = 0;  // that joint's rate limit per tick (vmax x period), rad
  bool fallback = false;
  double t_fallback = 0;         // first fallback (or damping) tick
  std::string last_mode;
  bool fell = false;
  double t_fall = 0;             // first ground-truth sample flagged fell (or below min_base_z)
  double t_end = 0;
  double seconds_standing = 0;   // from the trip until the fall or the end of the run
};

// `after_s`: ignore trips before this runtime-clock time (the warm-up);
// `min_base_z`: below it the robot counts as fallen.
Expected<OutageFigures> outageFigures(const CsvTable& rt, const CsvTable& gt, double after_s, double min_base_z);

}  // namespace hrp2::judge
