// offboard/scenario/scenario_flags.cpp — the settings table.
#include "offboard/scenario/scenario_flags.h"

#include <charconv>

namespace hrp2::scenario {

const std::vector<FlagDef>& solverFlags() {
  static const std::vector<FlagDef> defs = {
      {"reg_floor", FlagType::kNumber, "--reg-floor", "", 0, 1e6, {}},
      {"iterations", FlagType::kNumber, "--iterations", "", 1, 100, {}},
      {"first_iterations", FlagType::kNumber, "--first-iterations", "", 1, 1000, {}},
      {"derivative_skip", FlagType::kNumber, "--derivative-skip", "", 1, 10, {}},
      {"knots", FlagType::kNumber, "--knots", "", 0, 63, {}},
      {"threads", FlagType::kNumber, "--threads", "", 0, 256, {}},
      {"state_update", FlagType::kBool, "", "--no-state-update", 0, 0, {}},
      {"estimate_lag", FlagType::kBool, "--estimate-lag", "", 0, 0, {}},
      {"state_update_tau", FlagType::kNumber, "--state-update-tau", "", 0, 10, {}},
      {"knot_grid", FlagType::kBool, "", "--no-knot-grid", 0, 0, {}},
  };
  return defs;
}

const std::vector<FlagDef>& runtimeFlags() {
  static const std::vector<FlagDef> defs = {
      {"rate", FlagType::kNumber, "--rate", "", 1, 1000, {}},
      {"hold_after_ms", FlagType::kNumber, "--hold-after-ms", "", 1, 1e6, {}},
      {"fallback_after_ms", FlagType::kNumber, "--fallback-after-ms", "", 1, 1e6, {}},
      {"fallback", FlagType::kWord, "--fallback", "", 0, 0, {"hold", "half-sitting", "damping"}},
      {"halfsit_s", FlagType::kNumber, "--halfsit-s", "", 0.1, 60, {}},
      {"auto_resume", FlagType::kBool, "", "--no-auto-resume", 0, 0, {}},
      {"resume_max_joint_rad", FlagType::kNumber, "--resume-max-joint-rad", "", 0, 3.2, {}},
      {"resume_max_tilt_rad", FlagType::kNumber, "--resume-max-tilt-rad", "", 0, 3.2, {}},
      {"auto_rearm", FlagType::kBool, "--auto-rearm", "", 0, 0, {}},
      {"max_policy_age_ms", FlagType::kNumber, "--max-policy-age-ms", "", 1, 1e6, {}},
  };
  return defs;
}

const FlagDef* findFlag(const std::vector<FlagDef>& defs, const std::string& key) {
  for (const auto& d : defs)
    if (d.key == key) return &d;
  return nullptr;
}

void setKey(KeyValues& kv, const std::string& key, const std::string& value) {
  for (auto& [k, v] : kv) {
    if (k == key) {
      v = value;
      return;
    }
  }
  kv.emplace_back(key, value);
}

const std::string* findKey(const KeyValues& kv, const std::string& key) {
  for (const auto& [k, v] : kv)
    if (k == key) return &v;
  return nullptr;
}

std::vector<std::string> flagArgs(const std::vector<FlagDef>& defs, const KeyValues& kv) {
  std::vector<std::string> out;
  for (const auto& [key, value] : kv) {
    const FlagDef* d = findFlag(defs, key);
    if (d == nullptr) continue;  // checked when the file was read
    if (d->type == FlagType::kBool) {
      const std::string& f = value == "true" ? d->flag : d->flag_false;
      if (!f.empty()) out.push_back(f);
    } else {
      out.push_back(d->flag + "=" + value);
    }
  }
  return out;
}

std::string formatNumber(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // the shortest text that reads back as v
  return std::string(buf, r.ptr);
}

}  // namespace hrp2::scenario
