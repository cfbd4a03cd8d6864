// offboard/scenario/scenario_flags.h — a scenario's solver: and runtime: keys and the flags they become.
//
// Owns the one table from the settings a scenario may give hrp2-mpc
// (solver:) and hrp2-rt (runtime:) to their command-line flags: the key,
// its type and range (checked when the file is read, so a typo or a bad
// value names the file and line instead of failing a run later), and the
// flag it is passed as. Adding a setting is one row here.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "offboard/scenario/scenario_spec.h"

namespace hrp2::scenario {

enum class FlagType { kNumber, kBool, kWord };

struct FlagDef {
  std::string key;         // the scenario's key
  FlagType type = FlagType::kNumber;
  std::string flag;        // number/word: --flag=VALUE; bool: the flag given when true (empty: none)
  std::string flag_false;  // bool: the flag given when false (empty: none)
  double min = -std::numeric_limits<double>::infinity(), max = std::numeric_limits<double>::infinity();
  std::vector<std::string> words;  // kWord: the values allowed
};

const std::vector<FlagDef>& solverFlags();   // hrp2-mpc
const std::vector<FlagDef>& runtimeFlags();  // hrp2-rt
const FlagDef* findFlag(const std::vector<FlagDef>& defs, const std::string& key);

// Sets `key` to `value` (replacing an earlier value, keeping its place).
void setKey(KeyValues& kv, const std::string& key, const std::string& value);
const std::string* findKey(const KeyValues& kv, const std::string& key);
// The command-line arguments `kv` stands for under `defs` (keys checked at parse time).
std::vector<std::string> flagArgs(const std::vector<FlagDef>& defs, const KeyValues& kv);
// A number as the shortest text that reads back as the same double.
std::string formatNumber(double v);

}  // namespace hrp2::scenario
