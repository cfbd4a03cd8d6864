// offboard/launch/run_plan.cpp — command lines, files and the judge's options of one run.
#include "offboard/launch/run_plan.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>

#include "offboard/scenario/scenario_flags.h"
#include "offboard/task/task_spec.h"

namespace hrp2::launch {

using scenario::Clock;
using scenario::Fault;
using scenario::formatNumber;
using scenario::RobotPath;

Binaries builtBinaries() {
  Binaries b;
  b.rt = HRP2_BIN_RT;
  b.mpc = HRP2_BIN_MPC;
  b.sim = HRP2_BIN_SIM;
  b.vdrives = HRP2_BIN_VDRIVES;
  b.view = HRP2_BIN_VIEW;
  b.sysid = HRP2_BIN_SYSID;
  b.render = HRP2_BIN_RENDER;
  b.target = HRP2_BIN_TARGET;
  b.source_dir = HRP2_SOURCE_DIR;
  return b;
}

std::string commandText(const std::vector<std::string>& argv) {
  std::string out;
  for (const auto& a : argv) {
    const bool plain = !a.empty() && a.find_first_of(" \t\"'$<>&|;()*?") == std::string::npos;
    out += (out.empty() ? "" : " ") + (plain ? a : "'" + a + "'");
  }
  return out;
}

Status resolveOutage(const scenario::ScenarioSpec& spec, judge::Criteria& c) {
  if (!c.outage) return {};
  const Fault* first = nullptr;
  double push_n = 0;
  for (const Fault& f : spec.faults) {
    if (f.kind == Fault::Kind::kPush) {
      push_n = std::hypot(f.force_n[0], f.force_n[1], f.force_n[2]);
      continue;
    }
    if (f.kind == Fault::Kind::kLinkImpairment) continue;
    if (first == nullptr || f.at_s < first->at_s) first = &f;
  }
  if (first == nullptr) {
    return spec.where.error("criteria.outage", "judges an outage, but the scenario has no kill_solver, pause_solver or link_outage fault");
  }
  judge::OutageCriteria& o = *c.outage;
  o.after_task_s = first->at_s - 0.1;
  o.pause_ms = first->kind == Fault::Kind::kKillSolver ? -1 : first->ms;
  o.scenario = spec.name;
  o.push_n = push_n;
  return {};
}

Expected<Plan> planRun(const RunRequest& req, unsigned domain, const Binaries& bin) {
  const scenario::ScenarioSpec& s = req.spec;
  const std::string& out = req.out_dir;
  const bool lockstep = s.clock == Clock::kLockstep;
  if (lockstep && s.robot.path != RobotPath::kSim) {
    return makeError(s.name + ": robot.path " + std::string(toString(s.robot.path)) + " runs on the wall clock only");
  }
  if (s.robot.path == RobotPath::kCan && bin.vdrives.empty()) return makeError(s.name + ": this build has no hrp2-vdrives (CAN)");
  auto task = task::parseTaskFile(s.task);
  if (!task) return task.error();
  Plan p;
  auto targets = scenario::targetSchedule(s);
  if (!targets) return targets.error();
  p.targets = *targets;

  // The plant's keys: the scene, the log, the preset, the scenario's keys, the pushes.
  std::string plant_keys;
  if (s.robot.plant != "nominal") plant_keys += ",plant=" + s.robot.plant;
  for (const auto& [k, v] : s.robot.sim) plant_keys += "," + k + "=" + v;
  for (const Fault& f : s.faults) {
    if (f.kind != Fault::Kind::kPush) continue;
    plant_keys += ",push=" + formatNumber(f.at_s) + ":" + formatNumber(f.force_n[0]) + ":" + formatNumber(f.force_n[1]) +
                  ":" + formatNumber(f.force_n[2]) + ":" + formatNumber(f.duration_s);
  }
  const std::string scene = std::string(model::toString(task->model.scene));
  const std::string link =
      "dds:domain=" + std::to_string(domain) + ",config=loopback" + (req.link_opts.empty() ? "" : "," + req.link_opts);

  // The solver.
  const double tau_ms = s.tau_ms.value_or(s.lag_ms);
  char tau[32];
  std::snprintf(tau, sizeof tau, "%.4f", tau_ms / 1000);
  SpawnSpec mpc = spawnSpec(p.mpc_name, {bin.mpc, "--link=" + link, "--task", s.task, "--lag", tau}, out + "/mpc.txt", "=stdout");
  if (!lockstep && scenario::findKey(s.solver, "estimate_lag") == nullptr) mpc.argv.push_back("--estimate-lag");
  for (const std::string& a : {std::string("--csv"), out + "/mpc.csv", std::string("--status"), req.mpc_status,
                               std::string("--state-timeout"), formatNumber(req.state_timeout_s)})
    mpc.argv.push_back(a);
  if (s.send_targets) {
    for (const auto& t : p.targets) {
      mpc.argv.push_back("--target");
      mpc.argv.push_back(formatNumber(t.t) + ":" + t.name + "=" + formatNumber(t.p[0]) + "," + formatNumber(t.p[1]) + "," +
                         formatNumber(t.p[2]));
    }
  }
  if (!req.gains_file.empty()) {
    mpc.argv.push_back("--gains");
    mpc.argv.push_back(req.gains_file);
  }
  for (const auto& a : scenario::flagArgs(scenario::solverFlags(), s.solver)) mpc.argv.push_back(a);
  p.before_robot.push_back(mpc);

  // The robot's side: the plant where robot.path puts it, and the HAL that reaches it.
  std::string hal = "sim:mode=" + std::string(lockstep ? "lockstep" : "wall") + ",scene=" + scene + ",log=" + out + "/gt.csv" + plant_keys;
  std::string sensors = "none";
  if (s.robot.path != RobotPath::kSim) {
    const std::string shm = "/hrp2-sim-" + std::to_string(domain) + "-" + std::to_string(::getpid());
    p.before_robot.push_back(spawnSpec("hrp2-sim", {bin.sim, "--shm", shm, "--sim", "scene=" + scene + ",log=" + out + "/gt.csv" + plant_keys},
                                       out + "/sim.txt", out + "/sim.err"));
    hal = "shm:name=" + shm + ",wait_s=30";
    if (s.robot.path == RobotPath::kCan) {
      SpawnSpec vd = spawnSpec("hrp2-vdrives", {bin.vdrives, "--plant", "shm:name=" + shm + ",wait_s=30"}, out + "/vdrives.txt",
                                 out + "/vdrives.err");
      std::string buses;
      for (int b = 0; b < 5; ++b) {
        const std::string bus = "unix:" + out + "/can" + std::to_string(b) + ".sock";
        vd.argv.push_back(bus);
        buses += (b == 0 ? "" : ",") + bus;
      }
      p.before_robot.push_back(vd);
      p.wait_for_path = out + "/can4.sock";
      // SYNC deadline of 40 periods (200 ms): these are shared VMs, not a robot's bus.
      hal = "can:" + buses + ",deadline=40";
      sensors = "shm:name=" + shm + ",wait_s=30";
    }
  }
  p.robot = spawnSpec("hrp2-rt",
                      {bin.rt, std::string("--clock=") + (lockstep ? "lockstep" : "wall"), "--hal=" + hal, "--sensors=" + sensors,
                       "--policy=" + link, "--state=dds", "--duration=" + formatNumber(s.duration_s),
                       "--lockstep-lag-ms=" + formatNumber(s.lag_ms), "--mode=" + s.tracking, "--log=" + out + "/rt.csv",
                       "--status-every", formatNumber(req.status_every_s)},
                      out + "/rt.txt", out + "/rt.err");
  for (const auto& a : scenario::flagArgs(scenario::runtimeFlags(), s.runtime)) p.robot.argv.push_back(a);
  for (const Fault& f : s.faults) {
    if (f.kind == Fault::Kind::kLinkOutage) {
      p.robot.argv.push_back("--link-outage=" + formatNumber(f.at_s) + ":" + formatNumber(f.ms));
    } else if (f.kind == Fault::Kind::kLinkImpairment) {
      if (p.impairment) return f.where.error("link_impairment", "given twice (one impairment per run)");
      p.impairment = f;
      p.robot.argv.push_back("--link-impairment=loss_pct=" + formatNumber(f.loss_pct) + ",delay_ms=" + formatNumber(f.delay_ms) +
                             ",jitter_ms=" + formatNumber(f.jitter_ms));
    } else if (f.kind == Fault::Kind::kKillSolver || f.kind == Fault::Kind::kPauseSolver) {
      if (f.kind == Fault::Kind::kPauseSolver && lockstep) {
        return f.where.error("pause_solver", "stops the solver for real time: on the wall clock only (in lockstep, where time waits "
                                             "for the solver, a link_outage is the pause)");
      }
      p.solver_faults.push_back(f);
    }
  }

  // The judge.
  judge::JudgeOptions& j = p.judge;
  j.name = s.name;
  j.mode = std::string(toString(s.clock));
  j.tags = {{"plant", s.robot.plant}, {"model", req.identified || !req.gains_file.empty() ? "identified" : "nominal"},
            {"estimator", "1"}, {"robot", std::string(toString(s.robot.path))}};
  for (const auto& t : req.extra_tags) j.tags.push_back(t);
  j.report_only = req.report_only;
  j.run_line = req.run_line;
  j.eval = s.eval;
  j.criteria = s.criteria;
  j.criteria.zero_overruns = s.criteria.zero_overruns || lockstep;
  if (Status st = resolveOutage(s, j.criteria); !st) return st.error();
  j.switch_jumps = s.switch_jumps;
  return p;
}

}  // namespace hrp2::launch
