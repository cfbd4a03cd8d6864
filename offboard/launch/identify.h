// offboard/launch/identify.h — the solver's model identified on a plant first, the paper's way.
//
// Owns the launcher's step before a run that plans on an identified model:
// hrp2-sysid flow on the plant's keys (standing still for the mass, then the
// hanging excitation: K1, K2, friction, latency), into a folder per plant
// that a later call with the same keys reuses (hrp2-sysid's own rule). Its
// lines (and its RESULT identify line, the model against the plant's truth,
// which only the judge reads) go to the log.
#pragma once

#include <cstdio>
#include <string>

#include "offboard/launch/run_plan.h"

namespace hrp2::launch {

// The identified model's path (DIR/gains.yaml); an Error when the
// identification failed or refused (its reason in the message).
Expected<std::string> identifyPlant(const std::string& plant_keys, const std::string& dir, const Binaries& bin,
                                    std::FILE* log);

// The plant keys a scenario's robot stands for (the preset and its keys,
// never the scene, the log or a push): what identification is told.
std::string plantKeys(const scenario::RobotSpec& robot);

}  // namespace hrp2::launch
