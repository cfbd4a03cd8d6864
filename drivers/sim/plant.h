// drivers/sim/plant.h — the simulated HRP-2: MuJoCo physics behind encoders.
//
// Owns one mjModel (the position-driven HRP-2 with the configured mismatch
// applied: mass scale, servo gain error, joint dry friction, the plant's own
// gains file) and its mjData, the command delay line (latency), the encoder
// quantization and noise, the IMU and F/T sensors with their imperfections
// (drivers/sim/sensor_models.h, fed from the model's <sensor>s after every
// physics step), and the ground-truth extraction. It knows
// nothing about threads or clocks: its owner calls advanceTo() from one
// thread at a time. After create(), every member function is
// allocation-free and lock-free (MuJoCo's step uses the preallocated mjData
// stack; errors in it are caught by model::guarded()).
#pragma once

#include <array>
#include <cstdint>
#include <memory>

#include "drivers/sim/gaussian_rng.h"
#include "drivers/sim/ground_truth.h"
#include "drivers/sim/sensor_models.h"
#include "drivers/sim/sim_config.h"
#include "hal/hal.h"
#include "offboard/model/hrp2_model.h"

namespace hrp2::sim {

enum class PlantHealth : std::uint8_t { kOk, kFell, kDiverged, kMuJoCoError };

class Plant {
 public:
  static Expected<std::unique_ptr<Plant>> create(const SimConfig& cfg);

  // Back to half-sitting at t = 0, servo targets = half-sitting, delay line empty.
  void reset() noexcept;

  double time() const noexcept { return d_->time; }
  double timestep() const noexcept { return m_->opt.timestep; }
  std::uint64_t steps() const noexcept { return steps_; }

  // Queue position targets that take effect at plant time t_now + latency.
  // Targets are clamped to the joint ranges (the servo's ctrlrange).
  void command(const hal::JointCommand& cmd, double t_now) noexcept;

  // Steps until time() >= t - timestep/2; stops early if the plant fails.
  PlantHealth advanceTo(double t) noexcept;
  PlantHealth step() noexcept;
  PlantHealth health() const noexcept { return health_; }
  const char* failure() const noexcept { return failure_; }

  // What the robot measures: encoders (quantized to the description's
  // counts, plus noise), joint velocities, the chest IMU and the four F/T
  // sensors from the model's <sensor>s. Plant time t is stamped as
  // t0_ns + t (ns) on the samples; the frame's own stamp_ns is left to the
  // caller. No ground truth: that is groundTruth()'s, for the judge only.
  void sense(hal::SensorFrame& out, std::int64_t t0_ns) noexcept;
  void groundTruth(GroundTruth& out) const noexcept;

  const mjModel* model() const noexcept { return m_; }
  const mjData* data() const noexcept { return d_; }
  const model::Hrp2Ids& ids() const noexcept { return hm_.ids; }
  const model::ServoGains& trueGains() const noexcept { return true_gains_; }
  double trueMassScale() const noexcept { return hm_.mass_scale; }  // against the model file's masses
  const SimConfig& config() const noexcept { return cfg_; }
  // The sensor models (tests: the biases they drew).
  const ImuModel& imuModel() const noexcept { return imu_; }
  const FtModel& ftModel(hal::ForceSensor s) const noexcept { return ft_[static_cast<std::size_t>(s)]; }
  // The scripted push acts on the waist in the current step.
  bool pushing() const noexcept { return push_on_; }

 private:
  Plant(const SimConfig& cfg, model::Hrp2Model hm, model::DataPtr d);
  void applyDueCommands() noexcept;
  void applyPush() noexcept;  // the scripted push at the waist (SimConfig::push)
  void checkHealth() noexcept;
  void resetSensors() noexcept;
  void settle() noexcept;
  void sampleSensors() noexcept;

  SimConfig cfg_;
  model::Hrp2Model hm_;
  model::DataPtr data_;
  mjModel* m_;
  mjData* d_;
  model::ServoGains true_gains_;
  std::uint64_t steps_ = 0;
  double sensed_t_ = 0.0;  // the plant time d->sensordata was computed at (before the last step)
  PlantHealth health_ = PlantHealth::kOk;
  char failure_[160] = {};
  int bad_qacc_warnings0_ = 0;
  bool push_on_ = false;

  // Delay line: targets with the plant time they take effect.
  struct Pending {
    double t_apply;
    std::array<double, hal::kNumJoints> q;
  };
  static constexpr std::size_t kDelaySlots = 1024;  // 1 s of latency at 1 kHz commands
  std::unique_ptr<Pending[]> pending_;
  std::size_t pending_head_ = 0, pending_tail_ = 0;

  GaussianRng encoder_rng_;
  GaussianRng sensor_rng_;
  ImuModel imu_;
  std::array<FtModel, hal::kNumForceSensors> ft_;
};

}  // namespace hrp2::sim
