// offboard/sysid/judge.h — an identified model against the simulated plant's truth.
//
// Owns the judge's side of the identification flow: the plant built from
// its --hal=sim keys knows its true gains and mass (Plant::trueGains(),
// trueMassScale()), which only the judge reads; the identification never
// does. The figures are the worst and the mean relative gain error over the
// 30 joints' K1 and K2, and the mass scale's error.
#pragma once

#include <string>

#include "offboard/model/servo_gains.h"
#include "rt/core/error.h"

namespace hrp2::sysid {

struct Judgement {
  double gains_max_error_pct = 0, gains_mean_error_pct = 0, mass_error_pct = 0;
  int worst_joint = 0;  // HAL index of the worst gain
  double mass_scale = 1, true_mass_scale = 1;
};

// sim_keys: the plant's --hal=sim keys (plant=realistic,seed=3,...).
Expected<Judgement> judgeModel(const std::string& sim_keys, const model::IdentifiedModel& model);

// "identified vs the plant's truth: ..." (one line, with its newline).
std::string judgementLine(const Judgement& j);
// "RESULT identify [plant=LABEL ]gains_max_error_pct=.. ..." (with its newline); no label: none.
std::string judgementResult(const Judgement& j, const std::string& label = "");

}  // namespace hrp2::sysid
