// offboard/mpc/main.cpp — hrp2-mpc: the whole-body MPC solver process.
//
// Loads a task file, builds the planning model and the solver, and runs the
// MPC loop (mpc_loop.h) over the link --link names (solver_end.h):
// inprocess (default) runs the robot-side runtime itself in this process on
// the lockstep MuJoCo plant, for --duration simulated seconds; dds[:k=v,...]
// talks to hrp2-rt over drivers/dds (targets also from the DDS target topic,
// e.g. hrp2-target) until SIGINT. Whatever the link, one run path: targets
// from --target scripts, a live status line and, with --csv, a per-cycle
// log, signal handling, and at the end a summary. Exit codes: 0 done, 1 the
// run failed (a fall, an engine error), 2 bad flags or input files, 3 a
// link that could not start (one line saying which). The last line on
// stdout is the machine-readable MPCSUMMARY (README "Binaries and their flags").
#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <thread>
#include <unistd.h>
#include <vector>

#include "offboard/mpc/cycle_log.h"
#include "offboard/mpc/mpc_loop.h"
#include "offboard/mpc/scripted_targets.h"
#include "offboard/mpc/solver_end.h"
#include "offboard/task/task_instance.h"
#include "rt/core/spec_args.h"
#include "rt/core/summary_line.h"
#include "rt/robot/runtime_options.h"

namespace {

std::atomic<bool> g_stop{false};
void onSignal(int) { g_stop.store(true); }

int fail(const std::string& msg, int code) {
  std::fprintf(stderr, "hrp2-mpc: %s\n", msg.c_str());
  return code;
}

// Collects cycle statistics for the closing summary, forwards to the others.
class Fanout final : public hrp2::mpc::CycleObserver {
 public:
  std::vector<hrp2::mpc::CycleObserver*> to;
  std::vector<double> solve_ms, deriv_ms, back_ms, ls_ms, lag_ms;
  std::uint64_t errors = 0;
  void onCycle(const hrp2::mpc::CycleReport& r, const hrp2::mpc::MpcLoop& loop) override {
    for (auto* o : to) o->onCycle(r, loop);
    if (!r.error.empty()) ++errors;
    if (r.cycle == 1) return;  // the warm-up cycle runs more iterations
    solve_ms.push_back(r.solve_ms);
    deriv_ms.push_back(r.derivatives_ms);
    back_ms.push_back(r.backward_ms);
    ls_ms.push_back(r.linesearch_ms);
    if (r.lag_sample_s >= 0) lag_ms.push_back(r.lag_sample_s * 1e3);
  }
};

// Targets from two sources (the link's topic and --target scripts).
class BothTargets final : public hrp2::policy::TargetSource {
 public:
  BothTargets(hrp2::policy::TargetSource* a, hrp2::policy::TargetSource* b) : a_(a), b_(b) {}
  bool poll(hrp2::policy::TargetMsg& out) override {
    if (a_ != nullptr && a_->poll(out)) return true;
    return b_ != nullptr && b_->poll(out);
  }

 private:
  hrp2::policy::TargetSource* a_;
  hrp2::policy::TargetSource* b_;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  using namespace hrp2;
  mpc::SolverLinkRegistry links;
  mpc::registerSolverLinks(links);
  CLI::App app{"hrp2-mpc: whole-body MPC of the HRP-2 (iLQR on MuJoCo), streaming policies to the robot"};
  std::string task_arg = "whole_body_reaching";
  std::string actuation, link = "inprocess", tracking = "feedback", sim_args, csv_path, status = "auto", robot_log;
  std::vector<std::string> targets;
  double lag = 0.04, plant_lag = -1, duration = 5.0;
  bool estimate_lag = false, no_state_update = false, no_knot_grid = false;
  double state_update_tau = mpc::MpcConfig{}.state_update_tau_s;
  int iterations = 1, first_iterations = 10, threads = 0, skip = 1, knots = 0;
  double reg_floor = 0.01;
  app.add_option("--task", task_arg, "task file, or the name of a shipped task (" HRP2_TASK_DIR ")")->capture_default_str();
  app.add_option("--actuation", actuation, "override the task's model: position | torque")
      ->check(CLI::IsMember({"position", "torque"}));
  std::string gains_file;
  app.add_option("--gains", gains_file,
                 "identified model (hrp2-sysid's file: servo gains, mass scale) for every planning copy and the "
                 "servo-target conversion; overrides the task's model.gains");
  app.add_option("--link", link, "the robot, NAME[:ARGS]; this build has:\n" + links.help())->capture_default_str();
  double state_timeout = 10.0;
  app.add_option("--state-timeout", state_timeout, "give up after this many seconds without a robot state")
      ->capture_default_str()->check(CLI::Range(0.1, 3600.0));
  app.add_option("--lag", lag, "expected policy lag tau in s (state prediction horizon)")->capture_default_str()->check(CLI::Range(0.0, 1.0));
  app.add_flag("--estimate-lag", estimate_lag, "estimate tau online from the lags the robot reports");
  app.add_flag("--no-state-update", no_state_update,
               "start each cycle from the previous plan's state, not the measurement (paper Fig. 3b)");
  app.add_option("--state-update-tau", state_update_tau,
                 "time constant in s of the state update: the measurement enters the plan at this rate "
                 "(0: the paper's update, the plan restarts from the measurement every cycle)")
      ->capture_default_str()->check(CLI::Range(0.0, 10.0));
  app.add_flag("--no-knot-grid", no_knot_grid,
               "apply each policy at t_i + tau exactly instead of on the first policy's knot grid");
  app.add_option("--iterations", iterations, "solver iterations per measurement")->capture_default_str()->check(CLI::Range(1, 100));
  app.add_option("--first-iterations", first_iterations, "iterations on the first measurement")
      ->capture_default_str()->check(CLI::Range(1, 1000));
  app.add_option("--threads", threads, "solver threads (0: one per hardware thread)")->capture_default_str()->check(CLI::Range(0, 256));
  app.add_option("--derivative-skip", skip, "finite differences every s-th knot")->capture_default_str()->check(CLI::Range(1, 10));
  app.add_option("--reg-floor", reg_floor, "lower bound of the Quu regularisation (well-conditioned gains)")
      ->capture_default_str()->check(CLI::Range(0.0, 1e6));
  app.add_option("--knots", knots, "horizon knots (0: the task's)")->capture_default_str()->check(CLI::Range(0, 63));
  app.add_option("--target", targets, "move a target: NAME=x,y,z or T:NAME=x,y,z (from task time T s); repeatable");
  app.add_option("--csv", csv_path, "write one row per cycle to this CSV file");
  app.add_option("--status", status, "status line: auto | live | lines | off")->check(CLI::IsMember({"auto", "live", "lines", "off"}))->capture_default_str();
  app.add_option("--duration", duration, "inprocess: simulated seconds to run")->capture_default_str()->check(CLI::Range(0.01, 3600.0));
  app.add_option("--plant-lag", plant_lag, "inprocess: simulated policy lag in s (default: --lag)")->check(CLI::Range(0.005, 1.0));
  app.add_option("--tracking", tracking, "inprocess: the runtime's tracking mode, feedback | feedforward | reference")
      ->check(CLI::IsMember({"feedback", "feedforward", "reference"}))->capture_default_str();
  app.add_option("--sim", sim_args, "inprocess: plant settings k=v,... (drivers/sim: noise, mismatch, latency, log=CSV)");
  app.add_option("--robot-log", robot_log, "inprocess: the runtime's per-tick CSV (as hrp2-rt --log)");
  // The in-process robot's other settings: hrp2-rt's own flags, the same code
  // (rt/robot/runtime_options.h); --duration, --tracking, --plant-lag and
  // --robot-log above are hrp2-rt's --duration, --mode, --lockstep-lag-ms
  // (in s) and --log.
  mpc::SolverLinkContext lctx;
  CLI::App* robot_flags = app.add_option_group(
      "in-process robot", "inprocess: the robot's settings, as hrp2-rt's flags of the same names");
  const std::vector<CLI::Option*> robot_options =
      rt::bindRuntimeOptions(*robot_flags, lctx.inprocess.robot, rt::RobotFlags::kInProcess);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return fail(std::string(e.what()) + " (see --help)", 2);
  }
  // The in-process robot's settings: its own flags mapped, then checked as hrp2-rt checks them.
  rt::RuntimeOptions& robot_opts = lctx.inprocess.robot;
  robot_opts.lockstep_lag_ms = (plant_lag >= 0 ? plant_lag : std::max(lag, 0.005)) * 1e3;
  robot_opts.duration_s = duration;
  robot_opts.log_path = robot_log;
  robot_opts.tracking = tracking;
  if (rt::splitSpec(link).first == "inprocess") {
    if (auto checked = rt::robotConfig(robot_opts); !checked) return fail(checked.error().message, 2);
  } else {
    for (const CLI::Option* o : robot_options) {
      if (o->count() > 0) return fail(o->get_name() + " is the in-process robot's (--link=inprocess); give it to hrp2-rt", 2);
    }
  }

  // Task, model, solver.
  const std::string task_path = task_arg.find('/') != std::string::npos || task_arg.ends_with(".yaml")
                                    ? task_arg
                                    : task::shippedTaskPath(task_arg);
  auto spec = task::parseTaskFile(task_path);
  if (!spec) return fail(spec.error().message, 2);
  if (!actuation.empty()) spec->model.actuation = model::parseActuation(actuation).value();  // CLI checked the name
  if (!gains_file.empty()) spec->model.gains_file = gains_file;
  auto ti = task::makeTaskInstance(std::move(spec.value()));
  if (!ti) return fail(ti.error().message, 2);
  if (!ti->spec.model.gains_file.empty())
    std::fprintf(stderr, "hrp2-mpc: identified model %s (servo gains, mass x %.4f)\n", ti->spec.model.gains_file.c_str(),
                 ti->planning.mass_scale);
  mpc::MpcConfig cfg;
  cfg.lag_s = lag;
  cfg.estimate_lag = estimate_lag;
  cfg.state_update = !no_state_update;
  cfg.state_update_tau_s = state_update_tau;
  cfg.knot_grid = !no_knot_grid;
  cfg.iterations = iterations;
  cfg.first_iterations = first_iterations;
  cfg.solver.threads = threads;
  cfg.solver.derivative_skip = skip;
  cfg.solver.regularization_floor = reg_floor;
  cfg.solver.knots = knots > 0 ? knots : ti->spec.knots;
  cfg.state_timeout_ns = static_cast<std::int64_t>(state_timeout * 1e9);
  auto loop = mpc::MpcLoop::create(*ti, cfg);
  if (!loop) return fail(loop.error().message, 2);

  mpc::ScriptedTargets scripted;
  for (const auto& t : targets)
    if (Status st = scripted.add(t); !st) return fail(st.error().message, 2);

  // The link (for inprocess: the robot, told by the inprocess flags).
  lctx.inprocess.sim_args = sim_args;
  lctx.inprocess.scene = model::toString(ti->spec.model.scene);
  auto end = links.create(link, lctx);
  if (!end) return fail("--link: " + end.error().message, end.error().code == ErrorCode::kInvalid ? 2 : 3);
  mpc::SolverEnd& robot = **end;

  std::unique_ptr<mpc::CsvCycleLog> csv;
  if (!csv_path.empty()) {
    auto c = mpc::CsvCycleLog::open(csv_path, **loop);
    if (!c) return fail(c.error().message, 2);
    csv = std::move(c.value());
  }
  const bool tty = isatty(fileno(stderr)) != 0;
  const bool live = status == "live" || (status == "auto" && tty);
  mpc::StatusPrinter printer(status == "off" ? nullptr : stderr, live, live ? 10.0 : 2.0, csv.get());
  Fanout fan;
  fan.to = {&scripted, &printer};
  if (mpc::CycleObserver* o = robot.observer()) fan.to.push_back(o);  // dds: the status for observers
  BothTargets both(robot.targets(), &scripted);

  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  std::fprintf(stderr, "hrp2-mpc: task %s (%s-driven, %d controls, %d knots of %.0f ms), %d solver threads, tau %.0f ms%s; %s\n",
               ti->spec.name.c_str(), model::toString(ti->spec.model.actuation).data(), ti->controls.nu(), cfg.solver.knots,
               ti->spec.dt * 1e3, (*loop)->solver().threads(), lag * 1e3, estimate_lag ? " (estimated)" : "",
               robot.describe().c_str());
  if (Status st = robot.start(); !st) return fail(st.error().message, 3);

  // Stop on a signal or when the robot's run is over; close() wakes the loop.
  std::atomic<bool> stop{false};
  std::thread watcher([&] {
    while (!stop.load()) {
      if (g_stop.load() || robot.finished()) {
        stop.store(true);
        robot.close();
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });
  Status run = (*loop)->run(robot.states(), robot.policies(), &both, stop, &fan);
  stop.store(true);
  watcher.join();
  printer.finish();

  // The numbers of the run, once: the human line and MPCSUMMARY (README
  // "Binaries and their flags") are written from the same fields.
  rt::SummaryFields f;
  f.add("task", ti->spec.name);
  f.add("link", std::string(rt::splitSpec(link).first));
  f.add("cycles", (*loop)->cycles());
  f.add("errors", fan.errors);
  f.add("refusable", (*loop)->refusable());
  f.add("threads", (*loop)->solver().threads());
  f.add("knots", cfg.solver.knots);
  f.add("iterations", iterations);
  f.add("tau_ms", lag * 1e3, 1);
  f.add("estimate_lag", estimate_lag);
  f.add("solve_ms_p50", median(fan.solve_ms), 1);
  f.add("derivatives_ms_p50", median(fan.deriv_ms), 1);
  f.add("backward_ms_p50", median(fan.back_ms), 1);
  f.add("linesearch_ms_p50", median(fan.ls_ms), 1);
  f.add("lag_ms_p50", median(fan.lag_ms), 1);
  std::fprintf(stderr, "%s",
               f.expand("hrp2-mpc: {cycles} cycles; median per cycle (after the first): solve {solve_ms_p50} ms = "
                        "derivatives {derivatives_ms_p50} + backward {backward_ms_p50} + line search "
                        "{linesearch_ms_p50} ms; measured lag median {lag_ms_p50} ms\n")
                   .c_str());
  const Status robot_end = robot.finish(stderr);
  f.add("run_ok", run.ok());
  f.add("robot_ok", robot_end.ok());
  robot.summarize(f);
  std::printf("%s\n", f.line("MPCSUMMARY").c_str());
  std::fflush(stdout);
  if (!run) return fail(run.error().message, 1);
  if (!robot_end) return fail(robot_end.error().message, 1);
  return fan.errors > 0 ? 1 : 0;
}
