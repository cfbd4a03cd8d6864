// offboard/launch/main.cpp — hrp2-launch: the project's experiments as one program.
//
// Subcommands:
//   run SCENARIO... [axes]   run scenarios (files, or names in offboard/task/scenarios/),
//                            over the product of the axes given (--clock, --robot, --plant,
//                            --model, --lag-ms, --seed, --repeat), judge each run and print
//                            its RESULT lines, then the pass rates; exit 1 when a run failed
//   plan SCENARIO... [axes]  print the command lines each run would start, start nothing
//   judge SCENARIO DIR [axes] judge the logs a run left in DIR again (the axes say which run it was)
//   list                     the shipped scenarios
// (main_job.h: `main`, make run's main job; studies.h: `studies`, the paper's studies;
// view_impact.h: `view-impact`, what the live view costs.)
// Exit codes: 0 every run passed, 1 a run failed or could not run, 2 bad arguments or
// scenario files, 130 interrupted.
#include <CLI/CLI.hpp>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <set>

#include "offboard/launch/main_job.h"
#include "offboard/launch/run_matrix.h"
#include "offboard/launch/studies.h"
#include "offboard/launch/view_impact.h"
#include "offboard/scenario/scenario_flags.h"

namespace {

using namespace hrp2;
using namespace hrp2::launch;

void onSignal(int) { interruptFlag().store(true); }

int fail(const std::string& msg, int code) {
  std::fprintf(stderr, "hrp2-launch: %s\n", msg.c_str());
  return code;
}

// "k=v,k=v" or repeated k=v into key/values.
Status addKeyValues(const std::vector<std::string>& items, const std::string& flag, scenario::KeyValues& out,
                    const std::vector<scenario::FlagDef>* defs) {
  for (const auto& item : items) {
    for (const auto& part : csv::splitLine(item)) {
      const std::string kv(part);
      const auto eq = kv.find('=');
      if (eq == std::string::npos || eq == 0) return makeError(flag + " '" + kv + "': expected KEY=VALUE");
      const std::string key = kv.substr(0, eq);
      if (defs != nullptr && scenario::findFlag(*defs, key) == nullptr) {
        std::string known;
        for (const auto& d : *defs) known += (known.empty() ? "" : ", ") + d.key;
        return makeError(flag + " '" + key + "': not a setting (" + known + ")");
      }
      scenario::setKey(out, key, kv.substr(eq + 1));
    }
  }
  return {};
}

struct RunArgs {
  Axes axes;
  MatrixOptions opt;
  std::string clocks, robots, plants, models, lags, seeds;
  double tau_ms = -1, duration = -1;
  int domain = -1;
  std::string tracking;
  std::vector<std::string> sim, solver, runtime, faults;
};

void addRunOptions(CLI::App& cmd, RunArgs& a) {
  cmd.add_option("scenarios", a.axes.scenarios, "scenario names (offboard/task/scenarios) or files")->required();
  cmd.add_option("--out", a.opt.out_root, "the runs' folder (one run: its own)")->capture_default_str();
  cmd.add_option("--clock", a.clocks, "lockstep,wallclock (an axis; default: the scenario's)");
  cmd.add_option("--robot", a.robots, "sim,shm,can: where the plant is (an axis)");
  cmd.add_option("--plant", a.plants, "nominal,realistic (an axis)");
  cmd.add_option("--model", a.models,
                 "the solver's model, an axis: scenario | nominal | identify | auto (the shipped identified model on "
                 "the shipped realistic plant, nominal on the nominal one, identified now on any other) | FILE");
  cmd.add_option("--lag-ms", a.lags, "the lockstep policy lag, an axis: 40 | 15,30 | 10:60:5");
  cmd.add_option("--tau-ms", a.tau_ms, "the solver's expected lag (default: the lag)");
  cmd.add_option("--seed", a.seeds, "the plant's seed, an axis: 3 | 1,2 | 1:10:1");
  cmd.add_option("--repeat", a.axes.repeat, "run each combination N times (pass rates)")->check(CLI::Range(1, 1000));
  cmd.add_option("--busy", a.opt.busy, "N busy loops competing for the cores during every run (tag busy=N)")
      ->check(CLI::Range(0, 64));
  cmd.add_option("--duration", a.duration, "seconds (default: the scenario's)");
  cmd.add_option("--tracking", a.tracking, "feedback | feedforward | reference")->check(CLI::IsMember({"feedback", "feedforward", "reference"}));
  cmd.add_option("--sim", a.sim, "more plant keys k=v,... (drivers/sim)");
  cmd.add_option("--solver", a.solver, "more solver settings k=v,... (a scenario's solver: keys)");
  cmd.add_option("--runtime", a.runtime, "more runtime settings k=v,... (a scenario's runtime: keys)");
  cmd.add_option("--fault", a.faults, "more faults, as a scenario's faults: entries in YAML flow form, e.g. "
                                      "'{push: {at: 3, force: [160, 0, 0], duration: 0.2}}'");
  cmd.add_flag("--report-only", a.opt.report_only, "figures only: never fail on the criteria");
  cmd.add_flag("--figures", a.opt.figures, "each run's figures (Fig. 3-5) into its folder");
  cmd.add_option("--domain", a.domain, "this DDS domain for the runs (default: the first free one of the launcher's range)")
      ->check(CLI::Range(0, 232));
  cmd.add_option("--link", a.axes.link_opts, "more dds: options for both ends, k=v,... (e.g. deadline_ms=5000)");
}

Status finishRunArgs(RunArgs& a) {
  auto words = [](const std::string& text) {
    std::vector<std::string> out;
    for (const auto& p : csv::splitLine(text)) out.emplace_back(p);
    return out;
  };
  if (!a.clocks.empty()) a.axes.clocks = words(a.clocks);
  if (!a.robots.empty()) a.axes.robots = words(a.robots);
  if (!a.plants.empty()) a.axes.plants = words(a.plants);
  if (!a.models.empty()) a.axes.models = words(a.models);
  if (!a.lags.empty()) {
    auto v = parseNumberList(a.lags);
    if (!v) return makeError("--lag-ms " + v.error().message);
    a.axes.lags_ms = *v;
  }
  if (!a.seeds.empty()) {
    auto v = parseNumberList(a.seeds);
    if (!v) return makeError("--seed " + v.error().message);
    for (double s : *v) a.axes.seeds.push_back(static_cast<long>(s));
  }
  if (a.tau_ms >= 0) a.axes.tau_ms = a.tau_ms;
  if (a.domain >= 0) a.axes.domain = static_cast<unsigned>(a.domain);
  if (a.duration > 0) a.axes.duration_s = a.duration;
  if (!a.tracking.empty()) a.axes.tracking = a.tracking;
  if (Status s = addKeyValues(a.sim, "--sim", a.axes.sim, nullptr); !s) return s;
  if (Status s = addKeyValues(a.solver, "--solver", a.axes.solver, &scenario::solverFlags()); !s) return s;
  if (Status s = addKeyValues(a.runtime, "--runtime", a.axes.runtime, &scenario::runtimeFlags()); !s) return s;
  for (const auto& f : a.faults) {
    auto parsed = scenario::parseFaultText(f, "--fault");
    if (!parsed) return parsed.error();
    a.axes.faults.push_back(*parsed);
  }
  return {};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hrp2-launch: the HRP-2 MPC's experiments as one program (scenario files in, RESULT lines out)"};
  app.require_subcommand(1);
  RunArgs run_args, plan_args;
  CLI::App* run = app.add_subcommand("run", "run scenarios over the axes given, judge every run");
  addRunOptions(*run, run_args);
  CLI::App* plan = app.add_subcommand("plan", "print the command lines of every run, start nothing");
  addRunOptions(*plan, plan_args);
  RunArgs judge_args;
  std::string judge_dir;
  CLI::App* judge_cmd = app.add_subcommand("judge", "judge a run's logs again: SCENARIO DIR [the axes of that run]");
  addRunOptions(*judge_cmd, judge_args);
  judge_cmd->add_option("--dir", judge_dir, "the run's folder")->required();
  CLI::App* list = app.add_subcommand("list", "the shipped scenarios");
  MainJobArgs main_args;
  CLI::App* main_cmd = app.add_subcommand("main", "make run's main job: the simulated robot, the runtime and the solver");
  addMainJobOptions(*main_cmd, main_args);
  StudiesArgs studies_args;
  CLI::App* studies = app.add_subcommand("studies", "the paper's studies (lockstep): OUT/studies.md");
  addStudiesOptions(*studies, studies_args);
  ViewImpactArgs view_args;
  CLI::App* view_cmd = app.add_subcommand("view-impact", "the live view's cost: runs without and with it (needs a display)");
  addViewImpactOptions(*view_cmd, view_args);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return fail(std::string(e.what()) + " (see --help)", 2);
  }
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  const Binaries bin = builtBinaries();
  std::setvbuf(stdout, nullptr, _IOLBF, 0);

  if (list->parsed()) {
    std::set<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(HRP2_SCENARIO_DIR))
      if (e.path().extension() == ".yaml") names.insert(e.path().stem().string());
    for (const auto& n : names) {
      auto s = scenario::parseScenarioFile(n);
      std::printf("%-34s %s\n", n.c_str(), s ? s->description.c_str() : s.error().message.c_str());
    }
    return 0;
  }
  if (main_cmd->parsed()) return runMainJob(main_args, bin);
  if (studies->parsed()) return runStudies(studies_args, bin);
  if (view_cmd->parsed()) return runViewImpact(view_args, bin);
  if (judge_cmd->parsed()) {
    if (Status s = finishRunArgs(judge_args); !s) return fail(s.error().message, 2);
    judge_args.opt.dry_run = true;  // resolve the run, identify nothing
    auto runs = expandAxes(judge_args.axes, judge_args.opt, bin, stdout);
    if (!runs) return fail(runs.error().message, 2);
    if (runs->size() != 1) return fail("judge: the axes give " + std::to_string(runs->size()) + " runs, not one", 2);
    auto judged_plan = planRun((*runs)[0].request, 0, bin);
    if (!judged_plan) return fail(judged_plan.error().message, 2);
    auto o = judgeRunDir(*judged_plan, judge_dir, judge_args.opt.report_only, stdout);
    if (!o) return fail(o.error().message, 2);
    return o->verdict.pass || judge_args.opt.report_only ? 0 : 1;
  }
  RunArgs& a = run->parsed() ? run_args : plan_args;
  a.opt.dry_run = plan->parsed();
  if (Status s = finishRunArgs(a); !s) return fail(s.error().message, 2);
  auto runs = expandAxes(a.axes, a.opt, bin, stdout);
  if (!runs) return fail(runs.error().message, interruptFlag().load() ? 130 : 2);
  const int failed = runMatrix(*runs, a.opt, bin, stdout);
  if (interruptFlag().load()) return 130;
  return failed == 0 ? 0 : 1;
}
