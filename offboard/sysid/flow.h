// offboard/sysid/flow.h — the paper's identification flow on a simulated plant, in one call.
//
// Owns `hrp2-sysid flow`: on the plant its --hal=sim keys name, the robot
// stands still in half-sitting on the floor while its ankle force/torque
// sensors weigh it (the mass scale, mass.h), then, hung from a crane, plays
// the sinusoidal excitation joint by joint, which is replayed on the
// mass-scaled model (K1, K2, each joint's dry friction and the command
// latency: identify.h). It writes OUT/gains.yaml, the model hrp2-mpc
// --gains takes, and judges it against the plant's truth (judge.h; the
// identification never reads it). Every step's input and output stays in
// OUT as a file (stand.csv, mass.yaml, hanging.csv, gains.yaml and the
// reports record.txt, mass.txt, identify.txt, judge.txt), and each step
// reads its input back from its file, as it would from a robot's log.
// The plant's keys are kept in OUT/plant_args: a later call with the same
// keys reuses OUT/gains.yaml while it is newer than `program` (the
// hrp2-sysid binary; --force identifies again).
// Errors: bad keys or options are ErrorCode::kInvalid, an identification
// that refuses (with its reason) kFailed.
#pragma once

#include <cstdio>
#include <string>

#include "offboard/sysid/judge.h"
#include "rt/core/error.h"

namespace hrp2::sysid {

struct FlowOptions {
  std::string plant_keys;  // the --hal=sim keys: plant=realistic,seed=3,... (not scene, log or mode)
  std::string out_dir;
  std::string program;     // a gains.yaml older than this file is identified again
  std::string model_dir;   // HRP-2 model folder (empty: the default)
  int threads = 2;
  bool force = false;      // identify again even when OUT/gains.yaml could be reused
};

struct FlowResult {
  bool reused = false;
  std::string label;       // the preset plant= names, else nominal
  std::string gains_path;  // OUT/gains.yaml
  Judgement judged;
};

// Whether OUT/gains.yaml stands as it is: made on these keys (OUT/plant_args
// holds them), newer than `program`, and no `force`.
bool canReuse(const FlowOptions& options);

// Runs the flow, writing its progress lines ("identify: ...") and the final
// "RESULT identify plant=LABEL ..." to `out`.
Expected<FlowResult> runFlow(const FlowOptions& options, std::FILE* out);

}  // namespace hrp2::sysid
