// rt/robot/robot.cpp — the gates, then the runtime on what they give.
#include "rt/robot/robot.h"

namespace hrp2::rt {
namespace {

RuntimeConfig withGates(RuntimeConfig cfg, const LinkGates& gates) {
  if (gates.status().lockstep) cfg.publisher.state_every = 1;  // the cadence picks the states
  return cfg;
}

}  // namespace

Robot::Robot(Clock& clock, hal::Backend& hal, policy::PolicySource* source, policy::StateSink* sink,
             bool answers_states, const RobotConfig& cfg)
    : clock_(clock),
      gates_(clock, cfg.runtime.loop.period_ns, source, sink, answers_states, cfg.link),
      runtime_(std::make_unique<Runtime>(clock, hal, gates_.source(), gates_.sink(), withGates(cfg.runtime, gates_))) {}

Robot::~Robot() = default;

Status Robot::check() const { return gates_.check(); }

Status Robot::start() {
  if (Status st = check(); !st) return st;
  gates_.start(clock_.nowNs());
  return runtime_->start();
}

void Robot::requestStop() noexcept { runtime_->requestStop(); }
void Robot::stop() { runtime_->stop(); }
bool Robot::running() const noexcept { return runtime_->running(); }
void Robot::requestRearm() noexcept { runtime_->requestRearm(); }
RobotStatus Robot::status() const { return {runtime_->status(), gates_.status()}; }
const policy::RejectCounters* Robot::rejects() const noexcept { return runtime_->rejects(); }
Runtime& Robot::runtime() noexcept { return *runtime_; }
const Runtime& Robot::runtime() const noexcept { return *runtime_; }

}  // namespace hrp2::rt
