// offboard/mpc/inprocess_robot.h — the real robot-side runtime, in hrp2-mpc's process.
//
// Owns the robot's half of `hrp2-mpc --link=inprocess`: rt::Robot — the
// same assembly, settings, tick, receiver (validation, resampling),
// publisher, watchdog and link gates (lockstep cadence, scripted outages) as
// hrp2-rt — driving the MuJoCo plant of drivers/sim in lockstep on a
// SimClock, linked to the solver through policy::InProcessLink.
// It is `hrp2-rt --clock=lockstep --hal=sim:... --policy=dds --state=dds`
// without the processes and the DDS hop: states go out at the measurement
// instants t_i, simulated time is held at t_i + τ until the policy from t_i
// is in, so a run repeats bit for bit on a loaded machine. The run ends
// after duration_s of simulated time, on a HAL fault (a fall) or on close().
#pragma once

#include <memory>

#include "drivers/sim/sim_backend.h"
#include "offboard/mpc/solver_end.h"
#include "rt/core/clock.h"
#include "rt/robot/robot.h"

namespace hrp2::mpc {

class InProcessRobot final : public SolverEnd {
 public:
  static Expected<std::unique_ptr<InProcessRobot>> create(const InProcessSettings& settings);
  ~InProcessRobot() override;

  policy::StateSource& states() override { return link_; }
  policy::PolicySink& policies() override { return link_; }
  policy::TargetSource* targets() override { return nullptr; }
  std::string describe() const override { return "in-process robot (rt::Runtime on the lockstep MuJoCo plant)"; }
  Status start() override;
  bool finished() const noexcept override { return started_ && !robot_->running(); }
  void close() override;
  Status finish(std::FILE* out) override;
  void summarize(rt::SummaryFields& f) const override;

  // Tests and tools (between or after ticks).
  const rt::Robot& robot() const noexcept { return *robot_; }
  sim::SimBackend& plant() noexcept { return *plant_; }

 private:
  InProcessRobot() = default;

  rt::SimClock clock_{0};
  policy::InProcessLink link_;
  std::unique_ptr<sim::SimBackend> plant_;
  std::unique_ptr<rt::Robot> robot_;
  double rate_hz_ = 200.0;
  bool started_ = false;
};

}  // namespace hrp2::mpc
