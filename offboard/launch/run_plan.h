// offboard/launch/run_plan.h — from a scenario to the processes of one run.
//
// Owns the translation of one resolved scenario (its choices all made: the
// clock, the plant, the path to it, the solver's model, the lag) into what
// the launcher starts and how it judges: the command line of every process
// (hrp2-mpc, hrp2-sim, hrp2-vdrives, hrp2-rt), the files they write in the
// run's folder (mpc.csv, rt.csv, gt.csv, their stdout and stderr), the
// target schedule and the judge's options. Planning starts nothing, so a
// plan can be printed (--dry-run) and tested as it is.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "offboard/judge/verdict.h"
#include "offboard/launch/child_process.h"
#include "offboard/scenario/scenario_spec.h"

namespace hrp2::launch {

// Where the project's programs are (this build's, fixed when it was built).
struct Binaries {
  std::string rt, mpc, sim, vdrives, view, sysid, render, target;
  std::string source_dir;  // the tree (tests/pictures: figures, video)
};
Binaries builtBinaries();

struct RunRequest {
  scenario::ScenarioSpec spec;  // with the command line's overrides applied
  std::string out_dir;
  std::string gains_file;       // the solver's model ("": nominal)
  bool identified = false;      // gains_file came from identification (model=identified)
  std::vector<std::pair<std::string, std::string>> extra_tags;  // after the standard ones (lag_ms, seed, run)
  bool report_only = false;     // figures, never a failed verdict
  bool run_line = false;        // RESULT run (make run's) instead of RESULT scenario
  std::string mpc_status = "lines";  // hrp2-mpc --status
  double status_every_s = 2;         // hrp2-rt --status-every
  double state_timeout_s = 20;       // hrp2-mpc --state-timeout
  std::optional<unsigned> domain;    // this DDS domain (leased all the same), not the first free one
  std::string link_opts;             // more dds: options for both ends ("deadline_ms=5000")
};

struct Plan {
  std::vector<SpawnSpec> before_robot;  // started first, in order (hrp2-mpc, hrp2-sim, hrp2-vdrives)
  std::string wait_for_path;            // hrp2-rt starts once this exists (the CAN buses' last socket)
  SpawnSpec robot;                      // hrp2-rt: the run ends when it does
  std::vector<scenario::TargetPoint> targets;
  judge::JudgeOptions judge;
  std::vector<scenario::Fault> solver_faults;  // kills and pauses, timed on the solver's task time
  std::optional<scenario::Fault> impairment;   // the link's loss, delay and jitter (RESULT link-impairment)
  std::string mpc_name = "hrp2-mpc";
};

Expected<Plan> planRun(const RunRequest& request, unsigned domain, const Binaries& bin);

// The judge's outage criteria for `spec`'s faults (the window opens 0.1 s
// before the first kill, pause or outage), or an Error when the criteria
// ask for an outage the faults do not make.
Status resolveOutage(const scenario::ScenarioSpec& spec, judge::Criteria& c);

// One command line as a shell would show it (quoted where needed).
std::string commandText(const std::vector<std::string>& argv);

}  // namespace hrp2::launch
