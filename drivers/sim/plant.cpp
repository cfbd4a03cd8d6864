// drivers/sim/plant.cpp — physics, delay line, encoders, ground truth.
#include "drivers/sim/plant.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

#include "offboard/model/mujoco_errors.h"

namespace hrp2::sim {

namespace {
void stepCall(void* p) {
  auto* pair = static_cast<std::pair<const mjModel*, mjData*>*>(p);
  mj_step(pair->first, pair->second);
}

double tiltOf(const double* quat) {
  const double r22 = 1.0 - 2.0 * (quat[1] * quat[1] + quat[2] * quat[2]);
  return std::acos(std::clamp(r22, -1.0, 1.0));
}

void copyText(char* dst, std::size_t n, const char* a, const char* b = "") {
  std::size_t k = 0;
  for (const char* s : {a, b}) {
    while (*s != '\0' && k + 1 < n) dst[k++] = *s++;
  }
  dst[k] = '\0';
}
}  // namespace

Expected<std::unique_ptr<Plant>> Plant::create(const SimConfig& cfg) {
  model::ModelOptions o;
  o.scene = cfg.scene;
  o.actuation = model::Actuation::kPosition;
  o.timestep = 1.0 / cfg.rate_hz;
  o.gains_file = cfg.gains_file;
  o.mass_scale = cfg.mass_scale;
  o.model_dir = cfg.model_dir;
  auto hm = model::loadHrp2(o);
  if (!hm) return makeError("sim: " + hm.error().message);
  auto d = model::makeData(hm->model.get());
  if (!d) return makeError("sim: " + d.error().message);
  return std::unique_ptr<Plant>(new Plant(cfg, std::move(hm.value()), std::move(d.value())));
}

Plant::Plant(const SimConfig& cfg, model::Hrp2Model hm, model::DataPtr d)
    : cfg_(cfg),
      hm_(std::move(hm)),
      data_(std::move(d)),
      m_(hm_.model.get()),
      d_(data_.get()),
      pending_(std::make_unique<Pending[]>(kDelaySlots)),
      encoder_rng_(cfg.seed),
      sensor_rng_(cfg.seed, 1) {
  // Model mismatch: what the robot is, against what the solver believes
  // (the mass scale was applied by the loader).
  true_gains_ = hm_.gains;
  for (int i = 0; i < hal::kNumJoints; ++i) {
    auto& g = true_gains_.joint[static_cast<std::size_t>(i)];
    g.k1 *= 1.0 + gainError(cfg, i, 0);
    g.k2 *= 1.0 + gainError(cfg, i, 1);
  }
  (void)model::setGains(m_, hm_.ids, true_gains_);  // positive by construction
  for (int i = 0; i < hal::kNumJoints; ++i) {
    m_->dof_frictionloss[hm_.ids.dof_adr[static_cast<std::size_t>(i)]] = cfg.friction_nm;
  }
  reset();
}

void Plant::reset() noexcept {
  model::resetHalfSitting(hm_, d_);
  if (cfg_.scene == model::Scene::kHanging) {
    // Hung from the crane 1 m up (the weld's anchor): start there.
    d_->qpos[2] = 1.0;
    mj_forward(m_, d_);
  }
  settle();
  steps_ = 0;
  sensed_t_ = d_->time;
  health_ = PlantHealth::kOk;
  failure_[0] = '\0';
  pending_head_ = pending_tail_ = 0;
  bad_qacc_warnings0_ = d_->warning[mjWARN_BADQACC].number;
  resetSensors();
}

// The keyframe is the posture the servos hold, not the one they hold it in:
// under its own weight the robot sits below its targets by the servos'
// deflection. A real robot the stack takes over stands still in that
// deflection, so the plant starts there: settle_s of physics, unobserved,
// on the keyframe's targets, then the clock back to 0. (Started on the
// keyframe itself, the robot sagged through the solver's first cycles,
// which were planned for a robot standing still: issue 20's start kick.)
// The joints are damped hard while it settles, and only then: the static
// equilibrium does not depend on damping, and without it the nominal
// plant's sway on its ankles (no friction) still rang at 4 mm/s after 1 s.
void Plant::settle() noexcept {
  if (cfg_.settle_s <= 0.0) return;
  constexpr double kSettleDampingNms = 200.0;  // per joint, N m s/rad: the sway dies within 0.2 s
  std::array<double, hal::kNumJoints> damping{};
  for (std::size_t k = 0; k < damping.size(); ++k) {
    damping[k] = m_->dof_damping[hm_.ids.dof_adr[k]];
    m_->dof_damping[hm_.ids.dof_adr[k]] = damping[k] + kSettleDampingNms;
  }
  const auto n = static_cast<std::uint64_t>(std::llround(cfg_.settle_s / m_->opt.timestep));
  std::pair<const mjModel*, mjData*> args{m_, d_};
  char err[128];
  for (std::uint64_t i = 0; i < n; ++i) {
    if (!model::guarded(stepCall, &args, err, sizeof err)) break;  // the first step() reports it again
  }
  for (std::size_t k = 0; k < damping.size(); ++k) m_->dof_damping[hm_.ids.dof_adr[k]] = damping[k];
  d_->time = 0.0;
  mj_forward(m_, d_);
}

namespace {
// The model's <sensor>s as the sensor models take them. MuJoCo's force and
// torque sensors give the parent link's pull on the child; the HAL's
// convention (hal/hal.h) is the distal side's push on the limb: negated.
Vec3 sensor3(const mjtNum* sd, int adr, double sign = 1.0) { return {sign * sd[adr], sign * sd[adr + 1], sign * sd[adr + 2]}; }
}  // namespace

void Plant::resetSensors() noexcept {
  const model::Hrp2Ids& ids = hm_.ids;
  const mjtNum* sd = d_->sensordata;
  const Quat q{sd[ids.imu_quat_adr], sd[ids.imu_quat_adr + 1], sd[ids.imu_quat_adr + 2], sd[ids.imu_quat_adr + 3]};
  imu_.reset(cfg_.imu, cfg_.rate_hz, sensor_rng_, sensed_t_, q, sensor3(sd, ids.imu_gyro_adr), sensor3(sd, ids.imu_accel_adr));
  for (std::size_t i = 0; i < ft_.size(); ++i) {
    ft_[i].reset(cfg_.ft, cfg_.rate_hz, sensor_rng_, sensed_t_, sensor3(sd, ids.ft_force_adr[i], -1.0),
                 sensor3(sd, ids.ft_torque_adr[i], -1.0));
  }
}

void Plant::sampleSensors() noexcept {
  const model::Hrp2Ids& ids = hm_.ids;
  const mjtNum* sd = d_->sensordata;
  imu_.sample(sensed_t_, m_->opt.timestep, sensor3(sd, ids.imu_gyro_adr), sensor3(sd, ids.imu_accel_adr), sensor_rng_);
  for (std::size_t i = 0; i < ft_.size(); ++i) {
    ft_[i].sample(sensed_t_, sensor3(sd, ids.ft_force_adr[i], -1.0), sensor3(sd, ids.ft_torque_adr[i], -1.0), sensor_rng_);
  }
}

void Plant::command(const hal::JointCommand& cmd, double t_now) noexcept {
  if (pending_head_ - pending_tail_ == kDelaySlots) ++pending_tail_;  // full: the oldest is superseded
  Pending& p = pending_[pending_head_ % kDelaySlots];
  p.t_apply = t_now + cfg_.latency_ms * 1e-3;
  for (int i = 0; i < hal::kNumJoints; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const auto& j = hal::joints()[k];
    p.q[k] = std::clamp(cmd.q[k], j.lower_rad, j.upper_rad);
  }
  ++pending_head_;
  if (cfg_.latency_ms == 0.0) applyDueCommands();
}

void Plant::applyDueCommands() noexcept {
  // Half a step of slack so a target stamped "now" applies on this step.
  const double now = d_->time + 0.5 * m_->opt.timestep;
  while (pending_tail_ != pending_head_) {
    const Pending& p = pending_[pending_tail_ % kDelaySlots];
    if (p.t_apply > now) break;
    for (int i = 0; i < hal::kNumJoints; ++i) {
      const auto k = static_cast<std::size_t>(i);
      d_->ctrl[hm_.ids.actuator[k]] = p.q[k];
    }
    ++pending_tail_;
  }
}

PlantHealth Plant::step() noexcept {
  if (health_ != PlantHealth::kOk) return health_;
  applyDueCommands();
  sensed_t_ = d_->time;  // mj_step evaluates the sensors before it integrates
  applyPush();
  std::pair<const mjModel*, mjData*> args{m_, d_};
  char err[128];
  if (!model::guarded(stepCall, &args, err, sizeof err)) {
    health_ = PlantHealth::kMuJoCoError;
    copyText(failure_, sizeof failure_, "MuJoCo error: ", err);
    return health_;
  }
  ++steps_;
  sampleSensors();
  checkHealth();
  return health_;
}

void Plant::applyPush() noexcept {
  const SimConfig::Push& p = cfg_.push;
  if (!p.active()) return;
  // On during [t, t + duration) of plant time, judged at the start of the step.
  const bool on = d_->time >= p.t_s - 0.5 * m_->opt.timestep && d_->time < p.t_s + p.duration_s - 0.5 * m_->opt.timestep;
  mjtNum* f = d_->xfrc_applied + 6 * hm_.ids.base_body;
  for (int k = 0; k < 3; ++k) f[k] = on ? p.force_n[k] : 0.0;
  push_on_ = on;
}

PlantHealth Plant::advanceTo(double t) noexcept {
  const double h = m_->opt.timestep;
  while (health_ == PlantHealth::kOk && d_->time < t - 0.5 * h) step();
  return health_;
}

void Plant::checkHealth() noexcept {
  if (d_->warning[mjWARN_BADQACC].number != bad_qacc_warnings0_) {
    health_ = PlantHealth::kDiverged;
    copyText(failure_, sizeof failure_, "plant diverged (bad acceleration; MuJoCo reset the state)");
    return;
  }
  for (int k = 0; k < m_->nq; ++k) {
    if (!std::isfinite(d_->qpos[k])) {
      health_ = PlantHealth::kDiverged;
      copyText(failure_, sizeof failure_, "plant diverged (NaN in the state)");
      return;
    }
  }
  for (int k = 0; k < m_->nv; ++k) {
    if (!std::isfinite(d_->qvel[k])) {
      health_ = PlantHealth::kDiverged;
      copyText(failure_, sizeof failure_, "plant diverged (NaN in the velocities)");
      return;
    }
  }
  if (cfg_.scene == model::Scene::kHanging) return;
  if (d_->qpos[2] < cfg_.fall_height_m) {
    health_ = PlantHealth::kFell;
    copyText(failure_, sizeof failure_, "robot fell (base below fall_height_m)");
  } else if (tiltOf(d_->qpos + 3) > cfg_.fall_tilt_deg * std::numbers::pi / 180.0) {
    health_ = PlantHealth::kFell;
    copyText(failure_, sizeof failure_, "robot fell (base tilted beyond fall_tilt_deg)");
  }
}

void Plant::sense(hal::SensorFrame& out, std::int64_t t0_ns) noexcept {
  for (int i = 0; i < hal::kNumJoints; ++i) {
    const auto k = static_cast<std::size_t>(i);
    std::int32_t c = hal::radToCounts(i, d_->qpos[hm_.ids.qpos_adr[k]]);
    if (cfg_.noise_counts > 0.0) c += static_cast<std::int32_t>(std::lround(encoder_rng_.next() * cfg_.noise_counts));
    out.joints.counts[k] = c;
    out.joints.q[k] = hal::countsToRad(i, c);
    out.joints.qd[k] = d_->qvel[hm_.ids.dof_adr[k]];
    out.joints.target[k] = d_->ctrl[hm_.ids.actuator[k]];  // what the servo holds now
  }
  out.joints.has_target = true;
  // The IMU and F/T samples as they come out of their latency, each
  // stamped with the instant it measured.
  auto stamp = [t0_ns](double t) { return t0_ns + static_cast<std::int64_t>(std::llround(t * 1e9)); };
  double t_meas = 0.0;
  const ImuReading& r = imu_.out(d_->time, &t_meas);
  out.imu.stamp_ns = stamp(t_meas);
  out.imu.valid = true;
  out.imu.gyro = r.gyro;
  out.imu.accel = r.accel;
  out.imu.quat = r.quat;
  for (std::size_t i = 0; i < ft_.size(); ++i) {
    const FtReading& w = ft_[i].out(d_->time, &t_meas);
    out.ft[i].stamp_ns = stamp(t_meas);
    out.ft[i].valid = true;
    out.ft[i].force = w.force;
    out.ft[i].torque = w.torque;
  }
}

void Plant::groundTruth(GroundTruth& g) const noexcept {
  const model::Hrp2Ids& ids = hm_.ids;
  g.t = d_->time;
  for (int k = 0; k < 3; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    g.base_pos[kk] = d_->qpos[k];
    g.base_linvel[kk] = d_->qvel[k];
    g.right_hand_pos[kk] = d_->site_xpos[3 * ids.right_hand_site + k];
    g.left_hand_pos[kk] = d_->site_xpos[3 * ids.left_hand_site + k];
    g.right_foot_pos[kk] = d_->site_xpos[3 * ids.right_foot_site + k];
    g.left_foot_pos[kk] = d_->site_xpos[3 * ids.left_foot_site + k];
    g.com[kk] = d_->subtree_com[3 * ids.base_body + k];
  }
  for (int k = 0; k < 4; ++k) g.base_quat[static_cast<std::size_t>(k)] = d_->qpos[3 + k];
  g.tilt_rad = tiltOf(d_->qpos + 3);
  g.right_sole_force = {};
  g.left_sole_force = {};
  g.right_hand_contact_n = 0.0;
  g.left_hand_contact_n = 0.0;
  g.self_penetration_m = 0.0;
  const int robot_root = m_->body_rootid[ids.base_body];
  auto onRobot = [&](int geom) { return m_->body_rootid[m_->geom_bodyid[geom]] == robot_root; };
  auto handOf = [&](int geom) {
    const int b = m_->geom_bodyid[geom];
    const int parent = m_->body_parentid[b];
    if (b == ids.right_hand_body || parent == ids.right_hand_body) return 1;
    if (b == ids.left_hand_body || parent == ids.left_hand_body) return 2;
    return 0;
  };
  for (int c = 0; c < d_->ncon; ++c) {
    const mjContact& con = d_->contact[c];
    if (onRobot(con.geom1) && onRobot(con.geom2)) g.self_penetration_m = std::max(g.self_penetration_m, -con.dist);
    if (con.efc_address < 0) continue;
    mjtNum f[6];
    mj_contactForce(m_, d_, c, f);
    // f is in the contact frame, acting on geom2 (the normal points from geom1 to geom2).
    double world[3];
    for (int k = 0; k < 3; ++k) world[k] = f[0] * con.frame[k] + f[1] * con.frame[3 + k] + f[2] * con.frame[6 + k];
    for (int side = 0; side < 2; ++side) {
      const int sole = side == 0 ? ids.right_sole_geom : ids.left_sole_geom;
      auto& acc = side == 0 ? g.right_sole_force : g.left_sole_force;
      const double sign = con.geom2 == sole ? 1.0 : (con.geom1 == sole ? -1.0 : 0.0);
      for (int k = 0; k < 3; ++k) acc[static_cast<std::size_t>(k)] += sign * world[k];
    }
    const int h = std::max(handOf(con.geom1), handOf(con.geom2));
    if (h == 1) g.right_hand_contact_n += std::abs(f[0]);
    if (h == 2) g.left_hand_contact_n += std::abs(f[0]);
  }
  g.fell = health_ == PlantHealth::kFell;
}

}  // namespace hrp2::sim
