// drivers/sim/sim_config.h — what `--hal=sim[:ARGS]` may be told.
//
// Owns the simulated robot's settings and their three sources: a preset
// (plant=nominal|realistic), an optional YAML file (config=FILE, same keys
// at the top level) and the backend argument string (k=v,k=v); later ones
// override earlier ones, so any key of a preset can be set by hand. Every
// key is checked: an unknown key, a non-number or an out-of-range value is
// one error line naming the key. No MuJoCo, no threads here.
//
// plant=realistic is the HRP-2 as the solver does NOT know it (the solver's
// model is the HAL's estimates, nominal gains and masses); what it sets, and
// why (the numbers are this project's estimates, no HRP-2 data sheet gives
// them):
//   gain_error  -0.2   servos 20 % weaker than the HAL's estimates on average
//                      (the README's mismatch table: the nominal solver's
//                      balancing tasks fall at -20 %)
//   gain_spread  0.1   each joint's K1 and K2 a further U(-10 %, +10 %) apart,
//                      drawn from `seed`: motor constants, gear efficiency and
//                      current loops differ from drive to drive
//   mass_scale   1.1   10 % heavier than the model: cables, covers, boards
//                      and batteries that a CAD-based model leaves out
//   friction_nm  1.0   dry friction at every joint's output, the order of a
//                      harmonic drive's starting torque seen at the output
//                      (the mismatch study showed 2 Nm alone is tolerated)
//   noise_counts 20    encoder noise, std dev in counts: the motor-side
//                      encoders resolve 2-4 urad a count, 20 counts (5e-5 rad
//                      on the legs) stands for transmission flex and jitter
//   latency_ms   2     a target reaches the servo 2 ms after it is written:
//                      the CAN SYNC cycle and the drive's own loop
// The IMU and F/T imperfections join it with the simulated sensors.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "offboard/model/hrp2_model.h"
#include "rt/core/error.h"

namespace hrp2::sim {

enum class Mode {
  kAuto,      // lockstep on a simulated clock, wall on a wall clock
  kLockstep,  // physics advances inside read() up to the runtime clock's now
  kWall,      // a physics thread paced to real time (clock_nanosleep)
};

// --- The IMU's and the F/T sensors' imperfections (keys in sim_config.cpp,
// defaults and their sources in drivers/sim/README.md, "Sensors") ---
// Per axis of one quantity: white noise (IMU: a density, per sqrt(Hz), so
// the per-sample std dev is density * sqrt(physics rate); F/T: the
// per-sample std dev), a constant bias (each axis drawn once per run from
// N(0, bias^2) with the seed), a bias random walk (per sqrt(s)) and the
// output's resolution (0: none).
struct ChannelErrors {
  double noise = 0.0;
  double bias = 0.0;
  double bias_walk = 0.0;
  double lsb = 0.0;
};
struct ImuErrors {
  ChannelErrors gyro;   // rad/s
  ChannelErrors accel;  // m/s^2
  double latency_ms = 0.0;
  double ahrs_gain = 0.5;  // 1/s: the orientation filter's pull of roll and pitch towards gravity
};
struct FtErrors {
  ChannelErrors force;   // N
  ChannelErrors torque;  // Nm
  double latency_ms = 0.0;
};
// Samples a SampleDelay keeps: latency x physics rate must stay below.
inline constexpr std::size_t kSampleDelaySlots = 1024;

// Realistic defaults (an industrial MEMS IMU, strain-gauge F/T sensors).
ImuErrors realisticImu();
FtErrors realisticFt();

struct SimConfig {
  Mode mode = Mode::kAuto;
  double rate_hz = 1000.0;          // physics rate (>= 1000)
  model::Scene scene = model::Scene::kFlat;
  std::string model_dir;            // empty: the model library's default
  // Encoders.
  double noise_counts = 0.0;        // encoder noise, std dev in counts (Gaussian)
  // The IMU and the F/T sensors: realistic unless told otherwise
  // (sensors=ideal: every error zero; then each key sets one).
  ImuErrors imu = realisticImu();
  FtErrors ft = realisticFt();
  // Command path.
  double latency_ms = 0.0;          // command takes effect this much later (<= 1000)
  // The start: the robot stands this long on the keyframe's servo targets
  // before time 0 (plant.cpp: settle), so it starts still, in its servos'
  // deflection; 0: it starts on the keyframe posture itself.
  double settle_s = 1.5;
  // Model mismatch against the solver's model (the HAL's estimates).
  std::string plant = "nominal";    // the preset the other keys started from
  double mass_scale = 1.0;          // every link's mass and inertia x this
  double gain_error = 0.0;          // plant K1, K2 = (1 + gain_error + gain_spread U(-1, 1)) x nominal
  double gain_spread = 0.0;         // per joint and gain, U drawn from `seed` (deterministic)
  double friction_nm = 0.0;         // dry friction on every joint (frictionloss), Nm
  std::string gains_file;           // the plant's nominal K1, K2 (else the HAL's)
  // Ground truth and safety.
  std::string log_path;             // CSV of ground truth; empty: none
  double fall_height_m = 0.35;      // base below this: fell
  double fall_tilt_deg = 45.0;      // base tilted more than this: fell
  std::uint64_t seed = 1;           // noise generator seed
  // A scripted push at the waist (push=T:FX:FY:FZ:DURATION): a world-frame
  // force on the base body from plant time T for DURATION s, as a hand or a
  // collision would give; deterministic, for the fallback tests.
  struct Push {
    double t_s = 0.0, duration_s = 0.0;
    double force_n[3] = {0.0, 0.0, 0.0};
    bool active() const { return duration_s > 0.0; }
  } push;
};

// The keys, for help text: "mode=lockstep|wall,rate_hz=..,..."
std::string_view simArgsHelp();

// Parses "k=v,..." (the preset named by plant=, then the YAML file named by
// config=, then the other keys).
Expected<SimConfig> parseSimConfig(std::string_view args);

// The relative error of joint `joint`'s K1 (which = 0) or K2 (which = 1) on
// a plant configured with `cfg`: gain_error + gain_spread U(-1, 1), U a
// deterministic function of (seed, joint, which).
double gainError(const SimConfig& cfg, int joint, int which) noexcept;

}  // namespace hrp2::sim
