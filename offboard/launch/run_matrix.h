// offboard/launch/run_matrix.h — many runs of scenarios: axes, repeats, pass rates.
//
// Owns what the launcher's `run` does with more than one run: the product
// of the axes the command line gives (scenarios x clocks x robot paths x
// plants x models x lags x seeds x repeats), each run's folder and tags, the
// solver's model each run plans on (the scenario's, nominal, the shipped
// identified file, or identified now: identify.h), and, over the runs that
// differ only by seed or repeat, the pass rate with the worst case beside it:
//   RESULT pass-rate scenario=.. mode=.. plant=.. robot=.. runs=N passed=M
//          worst_hand_cm=.. worst_feet_cm=.. worst_drift_cm=..
// A result is a distribution: one passing run on a shared machine proves
// little.
#pragma once

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "offboard/launch/run_once.h"

namespace hrp2::launch {

struct Axes {
  std::vector<std::string> scenarios;  // names or files
  std::vector<std::string> clocks;     // lockstep | wallclock (empty: the scenario's)
  std::vector<std::string> robots;     // sim | shm | can
  std::vector<std::string> plants;     // nominal | realistic
  // scenario (the file's) | nominal | identify | auto (the shipped identified
  // model on the shipped realistic plant, nominal on the nominal plant,
  // identified now on any other) | FILE
  std::vector<std::string> models;
  std::vector<double> lags_ms;
  std::optional<double> tau_ms;
  std::vector<long> seeds;             // the plant's seed= (its draws: gains, noise, biases)
  int repeat = 1;
  std::optional<double> duration_s;
  std::optional<std::string> tracking;
  scenario::KeyValues sim, solver, runtime;  // more keys on top of the scenario's
  std::vector<scenario::Fault> faults;       // more faults on top of the scenario's
  std::optional<unsigned> domain;            // one DDS domain for every run (in turn), not the first free one
  std::string link_opts;                     // more dds: options for both ends
};

struct MatrixOptions {
  std::string out_root = "out/launch";
  bool report_only = false;
  bool dry_run = false;   // print each run's command lines, start nothing
  bool figures = false;   // each run's figures into its folder (tests/pictures/figures.sh: gnuplot)
  std::string identify_root;  // identified models (default: OUT_ROOT/identify)
  int busy = 0;           // busy loops beside every run (busy_load.h), tagged busy=N
};

struct MatrixRun {
  RunRequest request;
  std::optional<RunOutcome> outcome;  // empty: it did not run (error)
  std::string error;
};

// Every run the axes make, resolved (models identified as needed, unless dry_run).
Expected<std::vector<MatrixRun>> expandAxes(const Axes& axes, const MatrixOptions& opt, const Binaries& bin,
                                            std::FILE* log);
// Runs them in order (a wall-clock run must have the machine to itself);
// stops early on an interrupt. Prints each run's report and RESULT lines,
// then the summary: every RESULT line again and the pass-rate lines.
// Returns the number of runs that failed or could not run.
int runMatrix(std::vector<MatrixRun>& runs, const MatrixOptions& opt, const Binaries& bin, std::FILE* log);

// The pass-rate lines over `runs` (groups of two or more runs that differ only in seed or repeat).
std::vector<std::string> passRates(const std::vector<MatrixRun>& runs);

// "10:60:5" -> 10, 15, ..., 60; "15,30" -> 15, 30; "40" -> 40.
Expected<std::vector<double>> parseNumberList(const std::string& text);

}  // namespace hrp2::launch
