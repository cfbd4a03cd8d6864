// offboard/launch/main_job.h — make run: the main job, and what it shows its user.
//
// Owns `hrp2-launch main`: the scenario `run` (offboard/task/scenarios/
// run.yaml: the realistic robot in hrp2-sim, hrp2-rt over shared memory,
// hrp2-mpc over DDS, whole-body reaching for a target that holds, circles
// and holds again) with the user's choices (seconds, plant, model, a solver
// pause), the live view when there is a display (hrp2-view at a lower
// priority than the robot and the solver: it never takes their time), and
// at the end what a user wants to see: the simulated robot's, the solver's
// and the runtime's summaries, the judge's figures, whether the solver kept
// up (from the machine-readable summaries), figures and a short video
// (tests/pictures: gnuplot, hrp2-render and ffmpeg), and the RESULT run line.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "offboard/launch/run_plan.h"

namespace hrp2::launch {

struct MainJobArgs {
  double seconds = 20;
  std::string plant = "realistic";
  std::string model;        // empty: the scenario's (the shipped identified model); identify | nominal | FILE
  std::string pause;        // T:MS: stop the solver T s (task time) in for MS ms
  int view = 1;             // 0: no live view
  double view_max_fps = 15; // the live view's frame cap
  int view_nice = 10;       // the live view's niceness (the robot and the solver go first)
  std::string out = "out/run";
  std::string scenario = "run";
};

void addMainJobOptions(CLI::App& cmd, MainJobArgs& args);
int runMainJob(const MainJobArgs& args, const Binaries& bin);

}  // namespace hrp2::launch
