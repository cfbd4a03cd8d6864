// offboard/mpc/inprocess_robot.cpp — build the robot (rt::Robot) on the lockstep plant, run it, summarise.
#include "offboard/mpc/inprocess_robot.h"

#include <cmath>
#include <numbers>

#include "rt/robot/robot_summary.h"

namespace hrp2::mpc {

Expected<std::unique_ptr<InProcessRobot>> InProcessRobot::create(const InProcessSettings& s) {
  // hrp2-rt's settings, in lockstep, without RT scheduling or locked memory.
  rt::RuntimeOptions o = s.robot;
  o.clock = "lockstep";
  o.no_rt = true;
  o.no_mlock = true;
  if (!(o.lockstep_lag_ms > 0) || !(o.duration_s > 0)) {
    return makeError(ErrorCode::kInvalid, "in-process robot: the lag and the duration must be positive");
  }
  auto cfg = rt::robotConfig(o);
  if (!cfg) return cfg.error();
  std::unique_ptr<InProcessRobot> r(new InProcessRobot());
  r->rate_hz_ = o.rate_hz;
  // The task's scene first, so --sim may still name another one.
  const std::string args = "mode=lockstep,scene=" + s.scene + (s.sim_args.empty() ? "" : "," + s.sim_args);
  const hal::BackendContext ctx{&r->clock_, cfg->runtime.loop.period_ns};
  auto plant = sim::makeSimBackendTyped(args, ctx);
  if (!plant) return makeError(ErrorCode::kInvalid, "--sim: " + plant.error().message);
  r->plant_ = std::move(plant.value());
  r->robot_ = std::make_unique<rt::Robot>(r->clock_, *r->plant_, &r->link_, &r->link_, /*answers_states=*/true, *cfg);
  return r;
}

InProcessRobot::~InProcessRobot() {
  close();
  if (robot_) robot_->stop();
}

Status InProcessRobot::start() {
  if (Status st = robot_->start(); !st) return makeError(ErrorCode::kUnavailable, "in-process robot: " + st.error().message);
  started_ = true;
  return Status::Ok();
}

void InProcessRobot::close() {
  link_.close();
  if (robot_) robot_->requestStop();
}

Status InProcessRobot::finish(std::FILE* out) {
  close();
  robot_->stop();
  const rt::RuntimeStatus st = robot_->status().runtime;
  const sim::GroundTruthSummary gt = plant_->groundTruthSummary();
  const sim::GroundTruth& last = gt.last;
  const std::uint64_t refused = robot_->rejects() != nullptr ? robot_->rejects()->total() : 0;
  std::fprintf(out,
               "hrp2-mpc: robot: %.2f s simulated, %llu policies accepted, %llu refused, mode %s; base height min %.3f m, "
               "max tilt %.1f deg%s\n",
               last.t, static_cast<unsigned long long>(st.receiver.accepted), static_cast<unsigned long long>(refused),
               std::string(policy::toString(st.mode)).c_str(), gt.min_base_z, gt.max_tilt_rad * 180.0 / std::numbers::pi,
               gt.fell ? ", FELL" : "");
  std::fprintf(out,
               "hrp2-mpc: robot: right hand at (%.3f, %.3f, %.3f), left hand at (%.3f, %.3f, %.3f) m; hand contact %.0f / %.0f N\n",
               last.right_hand_pos[0], last.right_hand_pos[1], last.right_hand_pos[2], last.left_hand_pos[0],
               last.left_hand_pos[1], last.left_hand_pos[2], last.right_hand_contact_n, last.left_hand_contact_n);
  if (gt.fell) return makeError("the robot fell");
  if (st.mode == policy::RuntimeMode::kFault) {
    return makeError("the robot ended in a HAL fault: " + std::string(st.hal_fault.detail));
  }
  return Status::Ok();
}

void InProcessRobot::summarize(rt::SummaryFields& f) const {
  const rt::RobotStatus st = robot_->status();
  const sim::GroundTruthSummary gt = plant_->groundTruthSummary();
  const rt::SummaryFields robot =
      rt::robotSummary(st, robot_->rejects(), rate_hz_, static_cast<double>(st.runtime.loop.ticks) / rate_hz_);
  for (const auto& [k, v] : robot.items()) f.add("robot_" + k, v);
  f.add("robot_fell", gt.fell);
  f.add("robot_sim_seconds", gt.last.t, 3);
  f.add("robot_min_base_z_m", gt.samples > 0 ? gt.min_base_z : 0.0, 3);
  f.add("robot_max_tilt_deg", gt.max_tilt_rad * 180.0 / std::numbers::pi, 2);
  f.add("robot_max_foot_slip_cm", gt.max_foot_slip * 100.0, 2);
  const char* axis[] = {"x", "y", "z"};
  for (std::size_t k = 0; k < 3; ++k) f.add(std::string("robot_right_hand_") + axis[k] + "_m", gt.last.right_hand_pos[k], 4);
  for (std::size_t k = 0; k < 3; ++k) f.add(std::string("robot_left_hand_") + axis[k] + "_m", gt.last.left_hand_pos[k], 4);
  f.add("robot_right_hand_contact_n", gt.last.right_hand_contact_n, 1);
  f.add("robot_left_hand_contact_n", gt.last.left_hand_contact_n, 1);
}

}  // namespace hrp2::mpc
