// offboard/launch/run_once.h — one run of a scenario: start, time the faults, stop, judge.
//
// Owns the life of one run: a DDS domain of its own (domain_lease.h), the
// processes of its plan started in order into one process group, the
// solver's faults fired at the solver's task times (solver_clock.h), the
// wait for hrp2-rt (the run ends when the robot's runtime does, or on
// SIGINT/SIGTERM, which it forwards), the orderly stop of the others, the
// children's ends reported, the machine-readable summaries read
// (rt/core/summary_line.h) and the verdict (offboard/judge) printed with its RESULT
// lines. A run that fails its criteria is a result; a run that could not
// run (a process that did not start or exited with an error) is an Error.
#pragma once

#include <atomic>
#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "offboard/judge/verdict.h"
#include "offboard/launch/run_plan.h"
#include "rt/core/summary_line.h"

namespace hrp2::launch {

struct RunOutcome {
  judge::Verdict verdict;
  rt::SummaryLine rt_summary;                     // hrp2-rt's RTSUMMARY
  std::string ends;                               // every child's end ("hrp2-rt: exit 0, ...")
  bool interrupted = false;                       // SIGINT/SIGTERM ended it early
  std::vector<std::string> fault_log;             // what the fault timer did, when
};

// Set by the launcher's SIGINT/SIGTERM handler: the run in progress stops.
std::atomic<bool>& interruptFlag();

// Optional hooks (the main job's): told the run's domain and plan before
// anything starts (to print how to reach it), and observers to start beside
// the robot (the live view), each in a process group of its own: one that
// ends early ends only itself.
struct RunHooks {
  std::function<void(unsigned domain, const Plan& plan)> on_plan;
  std::function<std::vector<SpawnSpec>(unsigned domain)> observers;  // started with hrp2-rt, stopped first
  // Called once, `check_after_s` after the observers started, with them (still running or not).
  double check_after_s = 2;
  std::function<void(const std::vector<const ChildProcess*>& observers)> on_observers_checked;
};

// Judges the logs a run of `plan` left in `out` (its RTSUMMARY, gt.csv,
// mpc.csv, rt.csv) and prints the report and the RESULT lines; `ends`
// (the children's ends) is printed when not empty.
Expected<RunOutcome> judgeRunDir(const Plan& plan, const std::string& out, bool report_only, std::FILE* log,
                                 const std::string& ends = "");

Expected<RunOutcome> runOnce(const RunRequest& request, const Binaries& bin, std::FILE* log,
                             const RunHooks& hooks = {});

}  // namespace hrp2::launch
