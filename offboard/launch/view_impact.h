// offboard/launch/view_impact.h — what watching costs the robot and the solver.
//
// Owns `hrp2-launch view-impact`: whole-body reaching on the wall clock as
// make run runs it (hrp2-sim in its own process, hrp2-rt --hal=shm, hrp2-mpc
// over DDS), N times without and N times with hrp2-view watching (alternated,
// the same conditions), started the way the main job starts it (its frame
// cap and niceness), and the robot's wakeup latency (RTSUMMARY) and the
// policy lag (the judge) of each; medians over the runs:
//   RESULT view fps=.. max_fps=.. nice=.. gl=.. pairs=N
//   RESULT view-impact wake_p50_us=A/B wake_p99_us=A/B lag_p50_ms=A/B lag_p99_ms=A/B
//          ratio_wake_p99=B/A ratio_lag_p50=B/A ratio_lag_p99=B/A pairs=N seconds=S   (A without, B with)
// The viewer needs a display: tests/view/view_impact.sh gives it a private
// Xvfb. Wall-clock figures on a shared machine are noisy: run it on a quiet one.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "offboard/launch/run_plan.h"

namespace hrp2::launch {

struct ViewImpactArgs {
  int pairs = 3;
  double seconds = 8;
  double max_fps = 15;
  int nice = 10;
  int width = 960, height = 640;
  std::string out = "out/view-impact";
};

void addViewImpactOptions(CLI::App& cmd, ViewImpactArgs& args);
int runViewImpact(const ViewImpactArgs& args, const Binaries& bin);

}  // namespace hrp2::launch
