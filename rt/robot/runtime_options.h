// rt/robot/runtime_options.h — the robot's settings, as an operator gives them.
//
// Owns RuntimeOptions (everything the robot side is told: the loop's rate
// and scheduling, the tracking mode, the watchdog's T1/T2, the fallback and
// its half-sitting ramp, the automatic resume's bounds, auto re-arm, the
// oldest policy accepted, the lockstep lag, scripted link outages, link
// impairment (rt/robot/link_impairment.h), how often states go out, the
// log), their one binding to a
// command line (bindRuntimeOptions, CLI11) and their one validation and
// conversion (robotConfig: one error line, "--flag ...: why", code
// kInvalid). hrp2-rt binds every flag; hrp2-mpc --link=inprocess binds the
// robot flags that mean the same there and maps its own in-process flags
// onto the same fields (README "Binaries and their flags"), so both robots
// are configured by the same code. Non-RT.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rt/core/error.h"
#include "rt/robot/link_gates.h"
#include "rt/runtime/runtime.h"

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace hrp2::rt {

struct RuntimeOptions {
  // The loop.
  double rate_hz = 200.0;
  std::string clock = "wall";     // wall | lockstep (simulated time, as fast as possible)
  double duration_s = 0.0;        // clock seconds to run; 0: until stopped
  int priority = 80;              // SCHED_FIFO priority of the RT thread
  int cpu = -1;                   // pin the RT thread (-1: no pinning)
  bool no_mlock = false, no_rt = false;
  // What the tick does.
  std::string tracking = "feedback";  // feedback | feedforward | reference
  // The watchdog and the fallback.
  double hold_after_ms = 400.0;       // T1
  double fallback_after_ms = 2000.0;  // T2
  std::string fallback = "hold";      // hold | half-sitting | damping
  double halfsit_s = 3.0;
  bool no_auto_resume = false;
  double resume_max_joint_rad = 0.10, resume_max_tilt_rad = 0.05;
  bool auto_rearm = false;
  // The receiver.
  double max_policy_age_ms = 1000.0;
  // The link's time gates (rt/robot/link_gates.h).
  double lockstep_lag_ms = 100.0;            // τ with a solver in lockstep
  std::vector<std::string> link_outages;     // START_S:DURATION_MS|inf, each
  std::string link_impairment;               // loss_pct=P,delay_ms=D,jitter_ms=J[,seed=S]; empty: none
  // The publisher.
  int state_every = 1;
  std::string log_path;                      // CSV of every tick
};

// Which flags a binary binds.
enum class RobotFlags : std::uint8_t {
  kAll,        // hrp2-rt: every flag
  kInProcess,  // hrp2-mpc --link=inprocess: the robot's settings that mean the same in a lockstep
               // simulation in the solver's process (not the clock, RT scheduling, --state-every,
               // and not --mode, --lockstep-lag-ms, --duration, --log: hrp2-mpc has its own names)
};

// Adds the flags to `app`, bound to `o` (defaults shown in --help). Returns the options added.
std::vector<CLI::Option*> bindRuntimeOptions(CLI::App& app, RuntimeOptions& o, RobotFlags which);

// What a robot is built from (rt/robot/robot.h).
struct RobotConfig {
  RuntimeConfig runtime;
  LinkGateConfig link;
  bool lockstep = false;  // the clock is simulated
};

// The one validation and conversion: every check the flags' own ranges do
// not make (T1 below T2, the names of the tracking mode and the fallback,
// the outage and impairment texts), one error line.
Expected<RobotConfig> robotConfig(const RuntimeOptions& o);

}  // namespace hrp2::rt
