// rt/robot/robot.h — the robot assembled: its link's gates and its runtime.
//
// Owns the one assembly both robots use (hrp2-rt, and hrp2-mpc's in-process
// robot on the lockstep MuJoCo plant): from a clock, a HAL backend, the
// link's policy source and state sink and a RobotConfig
// (rt/robot/runtime_options.h), the link's time gates around the link
// (link_gates.h: the lockstep cadence with a solver, scripted outages, link
// impairment) and
// the Runtime on what they give. With the cadence on, every tick's state is
// offered to it (it picks the measurement instants; state_every does not
// apply). status() adds the gates' counters to the runtime's. The Runtime
// is held through a pointer and every method is out of line: its size and
// alignment follow Eigen's (the estimator's fixed-size members), which
// depend on the instruction set of the code that includes this header
// (offboard/mpc compiles with -march=x86-64-v3), so no other object may lay
// one out.
#pragma once

#include <memory>

#include "hal/hal.h"
#include "policy/link.h"
#include "rt/core/clock.h"
#include "rt/robot/link_gates.h"
#include "rt/robot/runtime_options.h"
#include "rt/runtime/runtime.h"

namespace hrp2::rt {

struct RobotStatus {
  RuntimeStatus runtime;
  LinkGateStatus link;
};

class Robot {
 public:
  // `source`, `sink` may be null (no policies: the robot holds; no states out).
  // `answers_states`: the link's policies answer the states it carries (a solver).
  Robot(Clock& clock, hal::Backend& hal, policy::PolicySource* source, policy::StateSink* sink, bool answers_states,
        const RobotConfig& cfg);
  Robot(const Robot&) = delete;
  Robot& operator=(const Robot&) = delete;

  ~Robot();

  // What the gates cannot do on this clock and link (LinkGates::check): a bad setting, kInvalid.
  Status check() const;
  // check(), then anchors the gates at the clock's now and starts the runtime (Runtime::start).
  Status start();
  void requestStop() noexcept;
  void stop();
  bool running() const noexcept;
  void requestRearm() noexcept;

  RobotStatus status() const;
  const policy::RejectCounters* rejects() const noexcept;
  Runtime& runtime() noexcept;
  const Runtime& runtime() const noexcept;

 private:
  Clock& clock_;
  LinkGates gates_;  // before the runtime: its cadence is the clock's first gate
  std::unique_ptr<Runtime> runtime_;
};

}  // namespace hrp2::rt
