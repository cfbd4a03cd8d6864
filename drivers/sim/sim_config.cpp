// drivers/sim/sim_config.cpp — argument and YAML parsing for --hal=sim.
#include "drivers/sim/sim_config.h"

#include <cmath>
#include <map>
#include <set>

#include <yaml-cpp/yaml.h>

#include "hal/registry.h"
#include "rt/core/input_file.h"

namespace hrp2::sim {
namespace {

constexpr std::string_view kHelp =
    "plant=nominal|realistic,mode=lockstep|wall,rate_hz=1000,scene=flat|table|hanging,noise_counts=0,"
    "latency_ms=0,settle_s=1.5,mass_scale=1,gain_error=0,gain_spread=0,friction_nm=0,gains=FILE,log=FILE.csv,fall_height_m=0.35,"
    "fall_tilt_deg=45,seed=1,push=T:FX:FY:FZ:DURATION,model_dir=DIR,config=FILE.yaml,"
    "sensors=realistic|ideal,imu_latency_ms,gyro_noise,gyro_bias,gyro_bias_walk,gyro_lsb,accel_noise,accel_bias,"
    "accel_bias_walk,accel_lsb,ahrs_gain,ft_latency_ms,ft_force_noise,ft_force_bias,ft_force_bias_walk,"
    "ft_force_lsb,ft_torque_noise,ft_torque_bias,ft_torque_bias_walk,ft_torque_lsb";

Error bad(std::string_view key, const std::string& why) {
  return makeError(ErrorCode::kInvalid, "sim: " + std::string(key) + " " + why + " (keys: " + std::string(kHelp) + ")");
}

Expected<double> number(std::string_view key, const std::string& text) {
  auto v = rt::parseFiniteNumber(text);
  if (!v) return bad(key, "= '" + text + "' is not a finite number");
  return *v;
}

Status range(std::string_view key, double v, double lo, double hi) {
  if (v < lo || v > hi) {
    return bad(key, "= " + std::to_string(v) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return Status::Ok();
}

struct Num {
  double* field;
  double lo, hi;
};

// --- The IMU's and the F/T sensors' keys (one block; README "Sensors") ---
void addSensorKeys(SimConfig& cfg, std::map<std::string, Num, std::less<>>& nums) {
  ImuErrors& i = cfg.imu;
  FtErrors& f = cfg.ft;
  nums.insert({
      {"imu_latency_ms", {&i.latency_ms, 0.0, 100.0}},
      {"gyro_noise", {&i.gyro.noise, 0.0, 0.1}},          // rad/s/sqrt(Hz)
      {"gyro_bias", {&i.gyro.bias, 0.0, 1.0}},            // rad/s
      {"gyro_bias_walk", {&i.gyro.bias_walk, 0.0, 0.1}},  // rad/s/sqrt(s)
      {"gyro_lsb", {&i.gyro.lsb, 0.0, 0.1}},              // rad/s
      {"accel_noise", {&i.accel.noise, 0.0, 1.0}},        // m/s^2/sqrt(Hz)
      {"accel_bias", {&i.accel.bias, 0.0, 5.0}},          // m/s^2
      {"accel_bias_walk", {&i.accel.bias_walk, 0.0, 1.0}},
      {"accel_lsb", {&i.accel.lsb, 0.0, 1.0}},
      {"ahrs_gain", {&i.ahrs_gain, 0.0, 100.0}},          // 1/s
      {"ft_latency_ms", {&f.latency_ms, 0.0, 100.0}},
      {"ft_force_noise", {&f.force.noise, 0.0, 100.0}},   // N per sample
      {"ft_force_bias", {&f.force.bias, 0.0, 100.0}},     // N
      {"ft_force_bias_walk", {&f.force.bias_walk, 0.0, 10.0}},
      {"ft_force_lsb", {&f.force.lsb, 0.0, 10.0}},
      {"ft_torque_noise", {&f.torque.noise, 0.0, 10.0}},  // Nm per sample
      {"ft_torque_bias", {&f.torque.bias, 0.0, 10.0}},
      {"ft_torque_bias_walk", {&f.torque.bias_walk, 0.0, 1.0}},
      {"ft_torque_lsb", {&f.torque.lsb, 0.0, 1.0}},
  });
}

// `sensors=ideal|realistic`: sets every sensor key at once (keys given
// beside it, in any order, still override it: see parseSimConfig).
Status applySensorPreset(SimConfig& cfg, std::string_view value) {
  if (value == "realistic") {
    cfg.imu = realisticImu();
    cfg.ft = realisticFt();
  } else if (value == "ideal") {
    cfg.imu = ImuErrors{};
    cfg.imu.ahrs_gain = 0.0;  // a perfect gyro integrated is the true orientation: no pull towards gravity
    cfg.ft = FtErrors{};
  } else {
    return bad("sensors", "= '" + std::string(value) + "' must be realistic or ideal");
  }
  return Status::Ok();
}

// One key/value into cfg.
Status apply(SimConfig& cfg, const std::string& key, const std::string& value) {
  std::map<std::string, Num, std::less<>> nums = {
      {"rate_hz", {&cfg.rate_hz, 1000.0, 20000.0}},
      {"noise_counts", {&cfg.noise_counts, 0.0, 1e6}},
      {"latency_ms", {&cfg.latency_ms, 0.0, 1000.0}},
      {"settle_s", {&cfg.settle_s, 0.0, 10.0}},
      {"mass_scale", {&cfg.mass_scale, 0.5, 2.0}},
      {"gain_error", {&cfg.gain_error, -0.9, 10.0}},
      {"gain_spread", {&cfg.gain_spread, 0.0, 0.5}},
      {"friction_nm", {&cfg.friction_nm, 0.0, 100.0}},
      {"fall_height_m", {&cfg.fall_height_m, 0.0, 2.0}},
      {"fall_tilt_deg", {&cfg.fall_tilt_deg, 1.0, 180.0}},
  };
  addSensorKeys(cfg, nums);
  if (auto it = nums.find(key); it != nums.end()) {
    auto v = number(key, value);
    if (!v) return v.error();
    if (Status st = range(key, *v, it->second.lo, it->second.hi); !st) return st;
    *it->second.field = *v;
    return Status::Ok();
  }
  if (key == "plant") {
    if (value == "nominal") {
      const SimConfig d;
      cfg.gain_error = d.gain_error;
      cfg.gain_spread = d.gain_spread;
      cfg.mass_scale = d.mass_scale;
      cfg.friction_nm = d.friction_nm;
      cfg.noise_counts = d.noise_counts;
      cfg.latency_ms = d.latency_ms;
    } else if (value == "realistic") {  // sim_config.h says why each
      cfg.gain_error = -0.2;
      cfg.gain_spread = 0.1;
      cfg.mass_scale = 1.1;
      cfg.friction_nm = 1.0;
      cfg.noise_counts = 20.0;
      cfg.latency_ms = 2.0;
    } else {
      return bad(key, "= '" + value + "' must be nominal or realistic");
    }
    cfg.plant = value;
    return Status::Ok();
  }
  if (key == "sensors") return applySensorPreset(cfg, value);
  if (key == "mode") {
    if (value == "lockstep") cfg.mode = Mode::kLockstep;
    else if (value == "wall") cfg.mode = Mode::kWall;
    else return bad(key, "= '" + value + "' must be lockstep or wall");
    return Status::Ok();
  }
  if (key == "scene") {
    auto s = model::parseScene(value);
    if (!s) return bad(key, "= '" + value + "' must be flat, table or hanging");
    cfg.scene = *s;
    return Status::Ok();
  }
  if (key == "seed") {
    auto v = number(key, value);
    if (!v) return v.error();
    if (*v < 0 || *v != std::floor(*v) || *v > static_cast<double>(rt::kMaxSpecInteger)) {
      return bad(key, "must be a non-negative integer up to 2^53");
    }
    cfg.seed = static_cast<std::uint64_t>(*v);
    return Status::Ok();
  }
  if (key == "push") {  // T:FX:FY:FZ:DURATION (s, N, s)
    double v[5];
    std::size_t from = 0;
    for (int i = 0; i < 5; ++i) {
      const std::size_t to = i < 4 ? value.find(':', from) : value.size();
      if (to == std::string::npos) return bad(key, "= '" + value + "' must be T:FX:FY:FZ:DURATION");
      auto n = number(key, value.substr(from, to - from));
      if (!n) return n.error();
      v[i] = *n;
      from = to + 1;
    }
    if (Status st = range(key, v[0], 0.0, 1e6); !st) return st;
    for (int i = 1; i < 4; ++i)
      if (Status st = range(key, v[i], -5000.0, 5000.0); !st) return st;
    if (Status st = range(key, v[4], 0.0, 60.0); !st) return st;
    cfg.push.t_s = v[0];
    cfg.push.force_n[0] = v[1];
    cfg.push.force_n[1] = v[2];
    cfg.push.force_n[2] = v[3];
    cfg.push.duration_s = v[4];
    return Status::Ok();
  }
  if (key == "gains") {
    cfg.gains_file = value;
    return Status::Ok();
  }
  if (key == "log") {
    cfg.log_path = value;
    return Status::Ok();
  }
  if (key == "model_dir") {
    cfg.model_dir = value;
    return Status::Ok();
  }
  return makeError(ErrorCode::kInvalid, "sim: unknown argument '" + key + "' (keys: " + std::string(kHelp) + ")");
}

Status applyYaml(SimConfig& cfg, const std::string& path) {
  // A regular file of config size: not a FIFO or a device that never ends.
  if (Status st = rt::checkInputFile(path, 1 << 20); !st) return makeError(ErrorCode::kInvalid, "sim: config file " + st.error().message);
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    return makeError(ErrorCode::kInvalid, "sim: config file " + path + " cannot be read");
  } catch (const YAML::Exception& e) {
    return makeError(ErrorCode::kInvalid, "sim: config file " + path + " is not YAML (" + e.msg + ", line " + std::to_string(e.mark.line + 1) + ")");
  }
  if (!root.IsMap()) return makeError(ErrorCode::kInvalid, "sim: config file " + path + " must be a map of key: value");
  std::set<std::string> seen;
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>("");
    if (!seen.insert(key).second) return makeError(ErrorCode::kInvalid, "sim: config file " + path + ": " + key + " is given twice");
    if (!kv.second.IsScalar()) return makeError(ErrorCode::kInvalid, "sim: config file " + path + ": " + key + " must be a single value");
    if (key == "config") return makeError(ErrorCode::kInvalid, "sim: config file " + path + " may not name another config file");
    if (key == "plant") {
      return makeError(ErrorCode::kInvalid, "sim: config file " + path + ": plant= is a preset for the argument line, not the file");
    }
    if (Status st = apply(cfg, key, kv.second.as<std::string>()); !st) {
      return makeError(ErrorCode::kInvalid, st.error().message + " [in " + path + "]");
    }
  }
  return Status::Ok();
}

Status checkSensorLatency(const SimConfig& cfg) {
  for (double ms : {cfg.imu.latency_ms, cfg.ft.latency_ms}) {
    if (ms * 1e-3 * cfg.rate_hz > static_cast<double>(kSampleDelaySlots) - 2.0) {
      return makeError("sim: a sensor latency of " + std::to_string(ms) + " ms at rate_hz=" + std::to_string(cfg.rate_hz) +
                       " needs more than the " + std::to_string(kSampleDelaySlots) + " samples a sensor keeps");
    }
  }
  return Status::Ok();
}

}  // namespace

// ADIS16470-class MEMS IMU (Analog Devices ADIS16470 data sheet: gyro rate
// noise density 0.008 deg/s/sqrt(Hz), in-run bias stability 8 deg/h;
// accelerometer in-run bias stability 13 ug; 16-bit outputs of 0.1 deg/s
// and 1.25 mg per LSB). ESTIMATES of the same class where a data sheet
// gives no single number: the residual turn-on biases after factory
// calibration (gyro 0.1 deg/s, accelerometer 2 mg, 1 sigma per axis), the
// bias random walks, the accelerometer noise density (0.2 mg/sqrt(Hz)), the
// 2 ms latency (the unit's filter delay and the bus) and the AHRS gain
// (roll and pitch follow gravity with a 2 s time constant).
ImuErrors realisticImu() {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  constexpr double kG = 9.80665;
  ImuErrors e;
  e.gyro = {0.008 * kDeg, 0.1 * kDeg, 1e-5, 0.1 * kDeg};
  e.accel = {0.2e-3 * kG, 2e-3 * kG, 1e-4, 1.25e-3 * kG};
  e.latency_ms = 2.0;
  e.ahrs_gain = 0.5;
  return e;
}

// Six-axis strain-gauge F/T sensors of the ATI Mini85 / Omega85 class at the
// ankles and wrists. ESTIMATES of that class (not one data sheet's
// figures): 0.2 N and 0.005 Nm of noise per sample, an untared offset of
// 2 N and 0.1 Nm (1 sigma per axis) that drifts by 0.02 N and 0.001 Nm per
// sqrt(s) (temperature), a resolution of 0.1 N and 0.002 Nm, 1 ms latency.
FtErrors realisticFt() {
  FtErrors e;
  e.force = {0.2, 2.0, 0.02, 0.1};
  e.torque = {0.005, 0.1, 0.001, 0.002};
  e.latency_ms = 1.0;
  return e;
}

std::string_view simArgsHelp() { return kHelp; }

Expected<SimConfig> parseSimConfig(std::string_view args) {
  auto parsed = hal::parseArgs(args, "sim");
  if (!parsed) return parsed.error();
  if (!parsed->positional.empty()) {
    return makeError(ErrorCode::kInvalid, "sim: unexpected argument '" + parsed->positional.front() + "' (keys: " + std::string(kHelp) + ")");
  }
  SimConfig cfg;
  if (auto it = parsed->named.find("plant"); it != parsed->named.end()) {
    if (Status st = apply(cfg, "plant", it->second); !st) return st.error();
  }
  if (auto it = parsed->named.find("config"); it != parsed->named.end()) {
    if (Status st = applyYaml(cfg, it->second); !st) return st.error();
  }
  // The sensor preset first, so the keys beside it refine it.
  if (auto it = parsed->named.find("sensors"); it != parsed->named.end()) {
    if (Status st = applySensorPreset(cfg, it->second); !st) return st.error();
  }
  for (const auto& [key, value] : parsed->named) {
    if (key == "config" || key == "plant" || key == "sensors") continue;
    if (Status st = apply(cfg, key, value); !st) return st.error();
  }
  if (cfg.gain_error - cfg.gain_spread <= -0.95) {
    return bad("gain_spread", "with gain_error leaves a gain at or below 5 % of nominal (gain_error - gain_spread > -0.95)");
  }
  if (Status st = checkSensorLatency(cfg); !st) return st.error();
  return cfg;
}

double gainError(const SimConfig& cfg, int joint, int which) noexcept {
  // splitmix64 of (seed, joint, which): one independent uniform per gain,
  // the same for a seed whatever else the plant draws.
  std::uint64_t z = cfg.seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(2 * joint + which + 1) * 0xD1B54A32D192ED03ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  const double u = 2.0 * (static_cast<double>(z >> 11) * (1.0 / 9007199254740992.0)) - 1.0;  // [-1, 1)
  return cfg.gain_error + cfg.gain_spread * u;
}

}  // namespace hrp2::sim
