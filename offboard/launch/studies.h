// offboard/launch/studies.h — the paper's studies, reproduced in lockstep, as tables.
//
// Owns `hrp2-launch studies OUT`: each row of each table is one lockstep
// run of a shipped scenario with the settings the row names (so the tables
// are the same on any machine), judged by offboard/judge; OUT/studies.md
// holds the tables, OUT/ each run's folder and its log, and the comparison
// figures (tests/pictures/figures.sh). The sections:
//   1. state prediction (Fig. 4): whole-body reaching, policy lag 50, 100,
//      120 ms with the expected lag equal to it and 0; the control
//      discontinuity of the 12 leg joints at policy switches;
//   2. state update (Fig. 3): upper-body reaching, lag 100 ms, cycles from
//      the measurement against from the previous plan; the 4 left-arm joints;
//   3. tracking modes (II-F): feedback, feedforward, reference;
//   4. model mismatch: mass, servo gains, friction, the realistic robot,
//      each on the nominal model and on the model identified on that plant;
//   5. the lag sweep: every experiment on both plants at lags 10..60 ms;
//   6. pushes while tracking: the largest push whole-body reaching and
//      multi-contact stand forward, backward and sideways.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "offboard/launch/run_plan.h"

namespace hrp2::launch {

struct StudiesArgs {
  std::string out = "out/studies";
  std::string only = "1234";   // the sections to run (digits); 5 (the lag sweep) and 6 (pushes) on request
  std::string lags = "10:60:5";  // section 5's lags, ms
};

void addStudiesOptions(CLI::App& cmd, StudiesArgs& args);
int runStudies(const StudiesArgs& args, const Binaries& bin);

}  // namespace hrp2::launch
