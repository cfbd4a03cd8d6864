// offboard/judge/switch_jumps.h — control discontinuities at policy
// switches (paper Fig. 3 and 4), from hrp2-rt's tick log.
//
// Owns the studies' discontinuity metric: for each tracking tick whose
// previous tick was tracking too, after the first `skip_s` seconds of the
// log, the largest change of the commanded position over a range of
// joints, split into ticks where the policy switched (plan_seq changed)
// and all other ticks. A run that ends with the robot fallen counts only
// until the runtime leaves tracking.
#pragma once

#include <string_view>

#include "offboard/csv/csv_table.h"
#include "rt/core/error.h"

namespace hrp2::judge {

struct JointRange {
  int first = 0, last = 0;  // inclusive
};
// "0-11" or "5"; joints of the HAL (0..29).
Expected<JointRange> parseJointRange(std::string_view text);

struct SwitchJumps {
  int switches = 0;             // switch ticks counted
  double switch_mean_mrad = 0;  // mean |Δu| (largest over the joints) at a switch
  double switch_max_mrad = 0;
  double other_mean_mrad = 0;   // the same on every other counted tick
  double other_p99_mrad = 0;
};

Expected<SwitchJumps> switchJumps(const csv::CsvTable& rt, JointRange joints, double skip_s);

}  // namespace hrp2::judge
