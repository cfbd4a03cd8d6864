// offboard/sysid/judge.cpp — the plant's true gains and mass against the model's.
#include "offboard/sysid/judge.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "drivers/sim/plant.h"

namespace hrp2::sysid {

Expected<Judgement> judgeModel(const std::string& sim_keys, const model::IdentifiedModel& ident) {
  auto cfg = sim::parseSimConfig(sim_keys);
  if (!cfg) return cfg.error();
  auto plant = sim::Plant::create(*cfg);
  if (!plant) return plant.error();
  const model::ServoGains& truth = (*plant)->trueGains();
  Judgement j;
  double sum = 0;
  for (std::size_t k = 0; k < truth.joint.size(); ++k) {
    const double e1 = 100 * std::abs(ident.gains.joint[k].k1 / truth.joint[k].k1 - 1.0);
    const double e2 = 100 * std::abs(ident.gains.joint[k].k2 / truth.joint[k].k2 - 1.0);
    sum += e1 + e2;
    if (std::max(e1, e2) > j.gains_max_error_pct) {
      j.gains_max_error_pct = std::max(e1, e2);
      j.worst_joint = static_cast<int>(k);
    }
  }
  j.gains_mean_error_pct = sum / (2.0 * hal::kNumJoints);
  j.mass_scale = ident.mass_scale;
  j.true_mass_scale = (*plant)->trueMassScale();
  j.mass_error_pct = 100 * std::abs(ident.mass_scale / j.true_mass_scale - 1.0);
  return j;
}

std::string judgementLine(const Judgement& j) {
  char line[256];
  std::snprintf(line, sizeof line,
                "identified vs the plant's truth: gains worst %.2f %% (%s), mean %.2f %%; mass scale %.4f vs %.4f\n",
                j.gains_max_error_pct, std::string(hal::joints()[static_cast<std::size_t>(j.worst_joint)].name).c_str(),
                j.gains_mean_error_pct, j.mass_scale, j.true_mass_scale);
  return line;
}

std::string judgementResult(const Judgement& j, const std::string& label) {
  char line[256];
  std::snprintf(line, sizeof line, "RESULT identify %s%sgains_max_error_pct=%.2f gains_mean_error_pct=%.2f mass_error_pct=%.2f\n",
                label.empty() ? "" : "plant=", label.empty() ? "" : (label + " ").c_str(), j.gains_max_error_pct,
                j.gains_mean_error_pct, j.mass_error_pct);
  return line;
}

}  // namespace hrp2::sysid
