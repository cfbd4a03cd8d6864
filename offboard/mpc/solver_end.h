// offboard/mpc/solver_end.h — what hrp2-mpc is linked to, chosen by --link=NAME[:ARGS].
//
// Owns the solver's end of a link as the binary holds it: the three seams
// the MPC loop uses (policy/link.h: states in, policies out, the operator's
// targets), start and close, whether the robot at the other end has ended
// its run (an in-process robot runs for a set time), and the lines it adds
// to the closing summary. The kinds, each an entry of SolverLinkRegistry
// (rt/core/registry.h):
//   inprocess  the robot-side runtime itself (rt::Runtime, its watchdog,
//              validation and lockstep cadence) on the MuJoCo plant in this
//              process (inprocess_robot.h)
//   dds        hrp2-rt in another process or on the robot, over Cyclone DDS
//              (dds_solver_end.h; in builds with the DDS link)
#pragma once

#include <cstdio>
#include <memory>
#include <string>

#include "policy/evaluate.h"
#include "policy/link.h"
#include "rt/core/error.h"
#include "rt/core/registry.h"
#include "rt/core/summary_line.h"
#include "rt/robot/runtime_options.h"

namespace hrp2::mpc {

class CycleObserver;  // mpc_loop.h

class SolverEnd {
 public:
  virtual ~SolverEnd() = default;
  virtual policy::StateSource& states() = 0;
  virtual policy::PolicySink& policies() = 0;
  virtual policy::TargetSource* targets() = 0;  // null: no operator topic
  virtual std::string describe() const = 0;
  // Starts what runs at the other end (an in-process robot); returns at once.
  virtual Status start() = 0;
  // True once the robot's run is over: the MPC loop should stop.
  virtual bool finished() const noexcept = 0;
  // Wakes blocked calls; the loop's run() then returns. Safe to call twice.
  virtual void close() = 0;
  // After the loop: stops what start() started, writes its summary lines to
  // `out`, and returns an error when the robot's run failed (a fall, a fault).
  virtual Status finish(std::FILE* out) = 0;
  // After finish(): the link's numbers for hrp2-mpc's MPCSUMMARY line
  // (inprocess: the robot's RTSUMMARY fields and ground truth, prefixed robot_).
  virtual void summarize(rt::SummaryFields& f) const { (void)f; }
  // What the link also reports of each cycle, if anything (dds: the solver's
  // status for observers such as hrp2-view, offboard/mpc/status_publisher.h).
  virtual CycleObserver* observer() { return nullptr; }
};

// What an in-process robot is told: the plant (hrp2-mpc's --sim, the task's
// scene) and the robot's settings, hrp2-rt's (rt/robot/runtime_options.h:
// the flags hrp2-mpc binds with RobotFlags::kInProcess, and its own
// --duration, --tracking, --plant-lag and --robot-log mapped onto duration_s,
// tracking, lockstep_lag_ms and log_path). It always runs in lockstep,
// without RT scheduling or locked memory.
struct InProcessSettings {
  std::string sim_args;          // --sim: drivers/sim keys (noise, mismatch, latency, log=CSV)
  std::string scene = "flat";    // the task's scene: flat | table
  rt::RuntimeOptions robot = defaultRobot();

  // hrp2-mpc's defaults: 5 simulated seconds at τ = 40 ms.
  static rt::RuntimeOptions defaultRobot() {
    rt::RuntimeOptions o;
    o.duration_s = 5.0;
    o.lockstep_lag_ms = 40.0;
    return o;
  }
};

struct SolverLinkContext {
  InProcessSettings inprocess;
};

class SolverLinkRegistry : public rt::Registry<SolverEnd, SolverLinkContext> {
 public:
  SolverLinkRegistry() : rt::Registry<SolverEnd, SolverLinkContext>("link") {}
};

// Adds inprocess, and dds in builds with the DDS link.
void registerSolverLinks(SolverLinkRegistry& registry);

}  // namespace hrp2::mpc
