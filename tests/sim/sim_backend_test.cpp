// tests/sim: the MuJoCo HAL backend driven through the HAL interface, as the
// runtime drives it: 200 Hz, hold commands, lockstep and wall clock; the
// encoders, latency, mismatch, faults, bad arguments and RT safety.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <thread>

#include "drivers/sim/sim_backend.h"
#include "hal/registry.h"
#include "rt/core/alloc_guard.h"
#include "rt/core/clock.h"

namespace hal = hrp2::hal;
namespace rt = hrp2::rt;
namespace sim = hrp2::sim;
using hrp2::Status;

namespace {

constexpr std::int64_t kPeriodNs = 5 * rt::kNsPerMs;  // the HRP-2's 200 Hz

hal::JointCommand holdHalfSitting() {
  hal::JointCommand c;
  c.q = hal::halfSittingJoints();
  return c;
}

std::filesystem::path tempPath(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("hrp2_sim_test_" + std::to_string(::getpid()) + "_" + name);
}

struct Lockstep {
  rt::SimClock clock;
  hal::BackendContext ctx{&clock, kPeriodNs};
  std::unique_ptr<sim::SimBackend> be;
  std::int64_t tick = 0;

  explicit Lockstep(const std::string& args = "") {
    auto b = sim::makeSimBackendTyped(args, ctx);
    EXPECT_TRUE(b.ok()) << (b.ok() ? "" : b.error().message);
    if (!b.ok()) std::abort();
    be = std::move(b.value());
    Status st = be->configure();
    EXPECT_TRUE(st.ok()) << (st.ok() ? "" : st.error().message);
    if (!st.ok()) std::abort();
    EXPECT_TRUE(be->activate().ok());
  }
  // One runtime tick: sleep to the next deadline (advances the sim clock),
  // read, write.
  hal::IoStatus step(hal::SensorFrame& f, const hal::JointCommand& cmd) {
    clock.sleepUntil(++tick * kPeriodNs);
    const hal::IoStatus r = be->read(f);
    if (r != hal::IoStatus::kOk) return r;
    return be->write(cmd);
  }
};

void expectStoodUp(const sim::GroundTruthSummary& s, double seconds) {
  EXPECT_FALSE(s.fell);
  EXPECT_NEAR(s.last_t - s.first_t, seconds, 0.05);
  EXPECT_GT(s.min_base_z, 0.62);              // half-sitting waist is 0.6487 m
  EXPECT_LT(s.max_base_z, 0.66);
  EXPECT_LT(s.max_base_xy_drift, 0.01);       // < 1 cm
  EXPECT_LT(s.max_tilt_rad, 2.0 * std::numbers::pi / 180.0);
  EXPECT_LT(s.max_foot_slip, 0.002);          // soles stay put (2 mm)
  EXPECT_GT(s.min_total_normal_force, 0.5 * 58.0 * 9.81);  // both feet loaded throughout
}

TEST(SimBackend, RegisteredAndCreatedByName) {
  hal::Registry reg;
  sim::registerSimBackend(reg);
  rt::SimClock clock;
  auto b = reg.create("sim", {&clock, kPeriodNs});
  ASSERT_TRUE(b.ok()) << b.error().message;
  EXPECT_EQ(b.value()->name(), "sim");
  auto* s = dynamic_cast<sim::SimBackend*>(b.value().get());
  ASSERT_NE(s, nullptr);
  EXPECT_TRUE(s->lockstep());  // simulated clock -> lockstep by default
  EXPECT_NE(reg.help().find("sim:"), std::string::npos);
}

TEST(SimBackend, LockstepHoldsHalfSittingFor60s) {
  const auto csv = tempPath("gt.csv");
  Lockstep ls("log=" + csv.string());
  const auto hold = holdHalfSitting();
  hal::SensorFrame f;
  const int ticks = 60 * 200;
  // The accelerometer over the last second (one sample's white noise alone
  // is 0.06 m/s^2 at 1 sigma by default).
  double accel_z = 0.0;
  for (int k = 0; k < ticks; ++k) {
    ASSERT_EQ(ls.step(f, hold), hal::IoStatus::kOk) << "tick " << k;
    if (k >= ticks - 200) accel_z += f.imu.accel[2] / 200.0;
  }
  EXPECT_EQ(f.stamp_ns, ticks * kPeriodNs);
  EXPECT_EQ(ls.be->plant()->steps(), 60'000u);  // 1 kHz
  // What a robot measures standing still: the chest IMU level and at rest,
  // the ankles carrying the weight (less the feet below the sensors).
  EXPECT_TRUE(f.imu.valid);
  EXPECT_NEAR(f.imu.quat[0], 1.0, 1e-3);
  for (double w : f.imu.gyro) EXPECT_LT(std::abs(w), 0.02);
  EXPECT_NEAR(accel_z, 9.81, 0.1);  // bias 2 mg at 1 sigma
  double fz = 0.0;
  for (int i = 0; i < 2; ++i) {
    ASSERT_TRUE(f.ft[static_cast<std::size_t>(i)].valid);
    fz += f.ft[static_cast<std::size_t>(i)].force[2];
  }
  EXPECT_NEAR(fz, (hal::kTotalMassKg - 2 * 1.5) * 9.81, 5.0);
  EXPECT_NEAR(ls.be->latestGroundTruth().base_pos[2], 0.647, 0.005);
  for (int i = 0; i < hal::kNumJoints; ++i) {
    EXPECT_NEAR(f.joints.q[static_cast<std::size_t>(i)], hal::halfSittingJoints()[static_cast<std::size_t>(i)], 0.03)
        << hal::joints()[static_cast<std::size_t>(i)].name;
  }
  const auto s = ls.be->groundTruthSummary();
  expectStoodUp(s, 60.0);
  EXPECT_EQ(s.samples, static_cast<std::uint64_t>(ticks + 1));  // one per control period + the initial one
  EXPECT_EQ(s.dropped, 0u);
  // The soles carry the robot's weight.
  const auto& g = s.last;
  EXPECT_NEAR(g.right_sole_force[2] + g.left_sole_force[2], 58.0 * 9.81, 0.02 * 58.0 * 9.81);
  EXPECT_NEAR(g.right_sole_force[2], g.left_sole_force[2], 0.1 * 58.0 * 9.81);
  EXPECT_LT(std::abs(g.right_hand_pos[1] + 0.349), 0.02);
  // The CSV has a header and one row per sample.
  ls.be.reset();
  std::ifstream in(csv);
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("t,stamp_ns,base_x", 0), 0u);
  std::size_t rows = 0;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, s.samples);
  std::filesystem::remove(csv);
}

// The robot starts as one the runtime takes over: standing still in its
// servos' deflection under its weight, the servos' targets the keyframe's,
// and each frame reports those targets (what the runtime holds from its
// first tick, rt/runtime/start_hold.h). settle_s=0: the keyframe itself.
TEST(SimBackend, StartsStillInTheServosDeflectionAndReportsTheTargets) {
  for (const char* plant : {"nominal", "realistic"}) {
    SCOPED_TRACE(plant);
    Lockstep settled(std::string("plant=") + plant);
    Lockstep keyframe(std::string("plant=") + plant + ",settle_s=0");
    hal::SensorFrame f, k;
    ASSERT_EQ(settled.be->read(f), hal::IoStatus::kOk);
    ASSERT_EQ(keyframe.be->read(k), hal::IoStatus::kOk);
    ASSERT_TRUE(f.joints.has_target);
    EXPECT_EQ(f.stamp_ns, 0);  // the settling is before time 0
    double sag = 0.0, sag0 = 0.0;
    for (std::size_t i = 0; i < f.joints.q.size(); ++i) {
      EXPECT_NEAR(f.joints.target[i], hal::halfSittingJoints()[i], 1e-9) << hal::joints()[i].name;
      sag = std::max(sag, std::abs(f.joints.target[i] - f.joints.q[i]));
      sag0 = std::max(sag0, std::abs(k.joints.target[i] - k.joints.q[i]));
      EXPECT_LT(std::abs(f.joints.qd[i]), 1e-3) << hal::joints()[i].name;  // still
    }
    EXPECT_GT(sag, 3e-3);   // the legs carry the robot: the knees sit below their targets
    EXPECT_LT(sag, 0.05);
    EXPECT_LT(sag0, 5e-4);  // the keyframe: on the targets, not yet loaded (to the encoders' noise)
    // Holding the reported targets, it stays where it started.
    hal::JointCommand hold;
    hold.q = f.joints.target;
    hal::SensorFrame g;
    for (int t = 0; t < 200; ++t) ASSERT_EQ(settled.step(g, hold), hal::IoStatus::kOk);
    for (std::size_t i = 0; i < g.joints.q.size(); ++i)
      EXPECT_NEAR(g.joints.q[i], f.joints.q[i], 5e-4) << hal::joints()[i].name;
  }
}

TEST(SimBackend, WallClockHoldsHalfSitting) {
  // ctest runs 20 s of real time (HRP2_SIM_WALL_SECONDS overrides; 60 for
  // the full figure). Nothing here asserts a duration: only that
  // the plant kept up with a 200 Hz runtime loop and the robot stayed up.
  double seconds = 20.0;
  if (const char* e = std::getenv("HRP2_SIM_WALL_SECONDS")) seconds = std::atof(e);
  rt::WallClock clock;
  hal::BackendContext ctx{&clock, kPeriodNs};
  auto b = sim::makeSimBackendTyped("", ctx);
  ASSERT_TRUE(b.ok()) << b.error().message;
  auto& be = *b.value();
  EXPECT_FALSE(be.lockstep());
  ASSERT_TRUE(be.configure().ok());
  ASSERT_TRUE(be.activate().ok());
  const auto hold = holdHalfSitting();
  hal::SensorFrame f;
  std::int64_t next = clock.nowNs();
  const std::int64_t end = next + static_cast<std::int64_t>(seconds * 1e9);
  std::int64_t last_stamp = 0;
  std::uint64_t ticks = 0, stale = 0;
  while (next < end) {
    next += kPeriodNs;
    clock.sleepUntil(next);
    ASSERT_EQ(be.read(f), hal::IoStatus::kOk);
    ASSERT_GE(f.stamp_ns, last_stamp);
    if (f.stamp_ns == last_stamp) ++stale;
    last_stamp = f.stamp_ns;
    ASSERT_EQ(be.write(hold), hal::IoStatus::kOk);
    ++ticks;
  }
  const auto s = be.groundTruthSummary();
  std::printf("wall mode: %.1f s, %llu ticks, %llu physics steps, %llu physics overruns, %llu stale frames\n", seconds,
              static_cast<unsigned long long>(ticks), static_cast<unsigned long long>(be.physicsSteps()),
              static_cast<unsigned long long>(be.physicsOverruns()), static_cast<unsigned long long>(stale));
  expectStoodUp(s, s.last_t - s.first_t);
  EXPECT_GT(s.last_t, 0.5 * seconds);        // the plant ran (loosely: a loaded machine may lag)
  EXPECT_LT(stale, ticks / 2);               // most reads saw a fresh frame
}

TEST(SimBackend, EncodersAreQuantizedToTheDescriptionsCounts) {
  Lockstep ls;
  hal::SensorFrame f;
  ASSERT_EQ(ls.step(f, holdHalfSitting()), hal::IoStatus::kOk);
  const mjData* d = ls.be->plant()->data();
  const auto& ids = ls.be->plant()->ids();
  for (int i = 0; i < hal::kNumJoints; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double cpr = hal::joints()[k].counts_per_rad;
    EXPECT_DOUBLE_EQ(f.joints.q[k], static_cast<double>(f.joints.counts[k]) / cpr);
    EXPECT_LE(std::abs(f.joints.q[k] - d->qpos[ids.qpos_adr[k]]), 0.5 / cpr + 1e-15);
  }
  // With noise: counts scatter with the configured standard deviation.
  Lockstep noisy("noise_counts=20,seed=7");
  double sum2 = 0;
  int n = 0;
  for (int t = 0; t < 200; ++t) {
    ASSERT_EQ(noisy.step(f, holdHalfSitting()), hal::IoStatus::kOk);
    const mjData* dn = noisy.be->plant()->data();
    for (int i = 0; i < hal::kNumJoints; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const double err = f.joints.counts[k] - hal::joints()[k].counts_per_rad * dn->qpos[noisy.be->plant()->ids().qpos_adr[k]];
      sum2 += err * err;
      ++n;
    }
  }
  EXPECT_NEAR(std::sqrt(sum2 / n), 20.0, 2.0);
}

TEST(SimBackend, RunsAreDeterministicInLockstep) {
  auto run = [] {
    Lockstep ls("noise_counts=3,seed=42");
    hal::SensorFrame f;
    auto cmd = holdHalfSitting();
    for (int k = 0; k < 400; ++k) {
      cmd.q[19] = hal::halfSittingJoints()[19] + 0.2 * std::sin(k * 0.05);
      EXPECT_EQ(ls.step(f, cmd), hal::IoStatus::kOk);
    }
    return f;
  };
  const auto a = run(), b = run();
  EXPECT_EQ(a.joints.counts, b.joints.counts);
  EXPECT_EQ(a.imu.gyro, b.imu.gyro);
  EXPECT_EQ(a.imu.accel, b.imu.accel);
  EXPECT_EQ(a.imu.quat, b.imu.quat);
  for (std::size_t i = 0; i < a.ft.size(); ++i) EXPECT_EQ(a.ft[i].force, b.ft[i].force);
}

// Time until the right elbow has moved 0.01 rad after a step command.
double elbowResponseDelay(const std::string& args) {
  Lockstep ls(args);
  hal::SensorFrame f;
  auto cmd = holdHalfSitting();
  for (int k = 0; k < 100; ++k) EXPECT_EQ(ls.step(f, cmd), hal::IoStatus::kOk);  // settle 0.5 s
  const double q0 = f.joints.q[19];
  const std::int64_t t0 = f.stamp_ns;
  cmd.q[19] = q0 - 0.3;
  for (int k = 0; k < 100; ++k) {
    EXPECT_EQ(ls.step(f, cmd), hal::IoStatus::kOk);
    if (std::abs(f.joints.q[19] - q0) > 0.01) return static_cast<double>(f.stamp_ns - t0) * 1e-9;
  }
  return 1e9;
}

TEST(SimBackend, CommandLatencyDelaysTheResponse) {
  const double d0 = elbowResponseDelay("");
  const double d30 = elbowResponseDelay("latency_ms=30");
  EXPECT_LE(d0, 0.02);
  EXPECT_NEAR(d30 - d0, 0.030, 0.0051);  // within one control period
}

TEST(SimBackend, ModelMismatchIsApplied) {
  const auto gains = tempPath("gains.yaml");
  {
    std::ofstream g(gains);
    g << "joints:\n  RARM_JOINT3: {k1: 400, k2: 4}\n";
  }
  Lockstep nominal;
  Lockstep ls("mass_scale=1.1,gain_error=0.2,friction_nm=1.5,gains=" + gains.string());
  const mjModel* m = ls.be->plant()->model();
  const auto& ids = ls.be->plant()->ids();
  double mass = 0;
  for (int b = 1; b < m->nbody; ++b) {
    if (m->body_rootid[b] == ids.base_body) mass += m->body_mass[b];
  }
  EXPECT_NEAR(mass, 58.0 * 1.1, 1e-9);
  const int a19 = ids.actuator[19], a0 = ids.actuator[0];
  EXPECT_DOUBLE_EQ(m->actuator_gainprm[a19 * mjNGAIN], 400.0 * 1.2);     // from the file, then the error
  EXPECT_DOUBLE_EQ(m->actuator_biasprm[a19 * mjNBIAS + 2], -4.0 * 1.2);
  EXPECT_DOUBLE_EQ(m->actuator_gainprm[a0 * mjNGAIN], hal::joints()[0].servo_kp * 1.2);
  EXPECT_DOUBLE_EQ(m->dof_frictionloss[ids.dof_adr[5]], 1.5);
  EXPECT_DOUBLE_EQ(ls.be->plant()->trueGains().joint[19].k1, 480.0);
  // The mismatch changes what the robot does: a heavier robot on softer
  // elbow servos sags further under gravity; and it still stands.
  hal::SensorFrame fn, fm;
  for (int k = 0; k < 400; ++k) {
    ASSERT_EQ(nominal.step(fn, holdHalfSitting()), hal::IoStatus::kOk);
    ASSERT_EQ(ls.step(fm, holdHalfSitting()), hal::IoStatus::kOk);
  }
  const double target = hal::halfSittingJoints()[19];
  EXPECT_GT(std::abs(fm.joints.q[19] - target), 1.3 * std::abs(fn.joints.q[19] - target));
  EXPECT_FALSE(ls.be->groundTruthSummary().fell);
  std::filesystem::remove(gains);
}

// plant=realistic: the documented preset, every key overridable; the
// per-joint gain spread is deterministic in the seed, averages the error
// and stays within the spread.
TEST(SimBackend, RealisticPlantPresetSpreadsTheGainsPerJoint) {
  auto cfg = sim::parseSimConfig("plant=realistic");
  ASSERT_TRUE(cfg.ok()) << cfg.error().message;
  EXPECT_EQ(cfg->plant, "realistic");
  EXPECT_DOUBLE_EQ(cfg->gain_error, -0.2);
  EXPECT_DOUBLE_EQ(cfg->gain_spread, 0.1);
  EXPECT_DOUBLE_EQ(cfg->mass_scale, 1.1);
  EXPECT_DOUBLE_EQ(cfg->friction_nm, 1.0);
  EXPECT_DOUBLE_EQ(cfg->noise_counts, 20.0);
  EXPECT_DOUBLE_EQ(cfg->latency_ms, 2.0);
  // A key beside the preset wins, wherever it stands on the line.
  auto over = sim::parseSimConfig("latency_ms=5,plant=realistic,gain_spread=0");
  ASSERT_TRUE(over.ok()) << over.error().message;
  EXPECT_DOUBLE_EQ(over->latency_ms, 5.0);
  EXPECT_DOUBLE_EQ(over->gain_spread, 0.0);
  EXPECT_DOUBLE_EQ(over->mass_scale, 1.1);
  EXPECT_FALSE(sim::parseSimConfig("plant=perfect").ok());
  EXPECT_FALSE(sim::parseSimConfig("gain_error=-0.5,gain_spread=0.5").ok());  // a gain at zero

  Lockstep ls("plant=realistic,seed=7");
  const auto& truth = ls.be->plant()->trueGains();
  double mean = 0, lo = 1, hi = -1;
  for (int i = 0; i < hal::kNumJoints; ++i) {
    const auto k = static_cast<std::size_t>(i);
    for (int which = 0; which < 2; ++which) {
      const double nominal = which == 0 ? hal::joints()[k].servo_kp : hal::joints()[k].servo_kd;
      const double e = (which == 0 ? truth.joint[k].k1 : truth.joint[k].k2) / nominal - 1.0;
      EXPECT_NEAR(e, sim::gainError(*sim::parseSimConfig("plant=realistic,seed=7"), i, which), 1e-12);
      EXPECT_GE(e, -0.3 - 1e-12);
      EXPECT_LE(e, -0.1 + 1e-12);
      mean += e / (2 * hal::kNumJoints);
      lo = std::min(lo, e);
      hi = std::max(hi, e);
    }
  }
  EXPECT_NEAR(mean, -0.2, 0.03);
  EXPECT_GT(hi - lo, 0.1);  // a spread, not one error for all
  const mjModel* m = ls.be->plant()->model();
  EXPECT_DOUBLE_EQ(m->actuator_gainprm[ls.be->plant()->ids().actuator[3] * mjNGAIN], truth.joint[3].k1);
  EXPECT_DOUBLE_EQ(ls.be->plant()->trueMassScale(), 1.1);
  // The same seed is the same robot; another seed another one.
  Lockstep again("plant=realistic,seed=7"), other("plant=realistic,seed=8");
  EXPECT_EQ(again.be->plant()->trueGains().joint[20].k1, truth.joint[20].k1);
  EXPECT_NE(other.be->plant()->trueGains().joint[20].k1, truth.joint[20].k1);
}

TEST(SimBackend, ConfigFileAndArgumentsCombine) {
  const auto yaml = tempPath("sim.yaml");
  {
    std::ofstream y(yaml);
    y << "latency_ms: 12\nnoise_counts: 4\nscene: table\n";
  }
  auto cfg = sim::parseSimConfig("config=" + yaml.string() + ",noise_counts=2");
  ASSERT_TRUE(cfg.ok()) << cfg.error().message;
  EXPECT_DOUBLE_EQ(cfg->latency_ms, 12.0);
  EXPECT_DOUBLE_EQ(cfg->noise_counts, 2.0);  // the argument wins
  EXPECT_EQ(cfg->scene, hrp2::model::Scene::kTable);
  {
    std::ofstream y(yaml);
    y << "latency_ms: soon\n";
  }
  auto bad = sim::parseSimConfig("config=" + yaml.string());
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("latency_ms"), std::string::npos) << bad.error().message;
  EXPECT_NE(bad.error().message.find(yaml.string()), std::string::npos) << bad.error().message;
  std::filesystem::remove(yaml);
}

TEST(SimBackend, BadArgumentsGiveOneClearLine) {
  rt::SimClock sclock;
  rt::WallClock wclock;
  struct Case {
    const char* args;
    bool wall_clock;
    const char* expect;
  } cases[] = {
      {"speed=2", false, "unknown argument 'speed'"},
      {"latency_ms=abc", false, "latency_ms = 'abc' is not a finite number"},
      {"latency_ms=5000", false, "latency_ms = 5000"},
      {"rate_hz=500", false, "rate_hz = 500"},
      {"mass_scale=nan", false, "mass_scale = 'nan' is not a finite number"},
      {"mode=fast", false, "mode = 'fast' must be lockstep or wall"},
      {"scene=moon", false, "scene = 'moon'"},
      {"mode=wall", false, "mode=wall needs the wall clock"},
      {"lockstep", false, "unexpected argument 'lockstep'"},
      {"config=/nonexistent/sim.yaml", false, "cannot be read"},
      {"noise_counts=", false, "noise_counts = '' is not a finite number"},
      {"seed=1.5", false, "seed must be a non-negative integer"},
      {"push=1:100:0:0", false, "push = '1:100:0:0' must be T:FX:FY:FZ:DURATION"},
      {"push=1:x:0:0:0.2", false, "push = 'x' is not a finite number"},
      {"push=1:100:0:0:0.2:7", false, "push = '0.2:7' is not a finite number"},
      {"push=1:9000:0:0:0.2", false, "push = 9000"},
      // Issue 12: 3e22 was cast to uint64 (undefined); inf and repeated keys were taken.
      {"seed=3e22", false, "seed must be a non-negative integer up to 2^53"},
      {"latency_ms=inf", false, "latency_ms = 'inf' is not a finite number"},
      {"seed=1,seed=2", false, "seed= is given twice"},
  };
  for (const auto& c : cases) {
    hal::BackendContext ctx{c.wall_clock ? static_cast<rt::Clock*>(&wclock) : &sclock, kPeriodNs};
    auto b = sim::makeSimBackend(c.args, ctx);
    ASSERT_FALSE(b.ok()) << c.args;
    EXPECT_NE(b.error().message.find(c.expect), std::string::npos) << c.args << " -> " << b.error().message;
    EXPECT_EQ(b.error().message.find('\n'), std::string::npos) << "one line";
  }
  // Errors found at configure time (files) are lifecycle errors, not crashes.
  hal::BackendContext ctx{&sclock, kPeriodNs};
  auto b = sim::makeSimBackend("gains=/nonexistent/gains.yaml", ctx);
  ASSERT_TRUE(b.ok());
  Status st = b.value()->configure();
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("cannot be read"), std::string::npos) << st.error().message;
  auto m = sim::makeSimBackend("model_dir=/nonexistent", ctx);
  ASSERT_TRUE(m.ok());
  Status st2 = m.value()->configure();
  ASSERT_FALSE(st2.ok());
  EXPECT_NE(st2.error().message.find("not found"), std::string::npos) << st2.error().message;
}

TEST(SimBackend, AFallRaisesAPlantFaultAndRecoverStandsItBackUp) {
  Lockstep ls;
  hal::SensorFrame f;
  auto cmd = holdHalfSitting();
  // Fold both legs fully (deep squat far past the support polygon): it falls.
  for (int leg : {0, 6}) {
    cmd.q[static_cast<std::size_t>(leg + 2)] = -2.0;
    cmd.q[static_cast<std::size_t>(leg + 3)] = 2.6;
  }
  hal::IoStatus st = hal::IoStatus::kOk;
  for (int k = 0; k < 2000 && st == hal::IoStatus::kOk; ++k) st = ls.step(f, cmd);
  ASSERT_EQ(st, hal::IoStatus::kFault);
  EXPECT_EQ(ls.be->state(), hal::Lifecycle::kError);
  EXPECT_EQ(ls.be->fault().cause, hal::FaultCause::kPlant);
  EXPECT_NE(std::string(ls.be->fault().detail).find("fell"), std::string::npos) << ls.be->fault().detail;
  EXPECT_TRUE(ls.be->latestGroundTruth().fell);
  EXPECT_TRUE(ls.be->groundTruthSummary().fell);
  EXPECT_EQ(ls.be->write(holdHalfSitting()), hal::IoStatus::kFault);
  // Recover: the robot is put back in half-sitting; re-armed, it stands.
  ASSERT_TRUE(ls.be->recover().ok());
  ASSERT_TRUE(ls.be->activate().ok());
  for (int k = 0; k < 400; ++k) ASSERT_EQ(ls.step(f, holdHalfSitting()), hal::IoStatus::kOk);
  EXPECT_NEAR(ls.be->latestGroundTruth().base_pos[2], 0.647, 0.005);
}

// The scripted push at the waist (push=T:FX:FY:FZ:DURATION): on for exactly
// its window, the same in every run, and strong enough to topple a robot
// holding half-sitting when it is large.
TEST(SimBackend, AScriptedPushMovesTheWaistAndABigOneTopplesTheRobot) {
  auto run = [](const std::string& args, double seconds, std::vector<double>* base_x) {
    Lockstep ls(args);
    hal::SensorFrame f;
    int pushing = 0;
    hal::IoStatus st = hal::IoStatus::kOk;
    for (int k = 0; k < static_cast<int>(seconds * 200) && st == hal::IoStatus::kOk; ++k) {
      st = ls.step(f, holdHalfSitting());
      pushing += ls.be->plant()->pushing() ? 1 : 0;
      if (base_x != nullptr) base_x->push_back(ls.be->latestGroundTruth().base_pos[0]);
    }
    return std::make_pair(pushing, ls.be->groundTruthSummary());
  };
  std::vector<double> quiet, pushed, again;
  (void)run("", 3.0, &quiet);
  const auto [ticks_on, s] = run("push=1:100:0:0:0.2", 3.0, &pushed);
  (void)run("push=1:100:0:0:0.2", 3.0, &again);
  EXPECT_EQ(ticks_on, 40);  // 0.2 s = 40 ticks of 5 ms (pushing(): the last physics step of the tick)
  EXPECT_FALSE(s.fell);
  EXPECT_EQ(pushed, again);  // deterministic
  double dx = 0;
  for (std::size_t i = 0; i < pushed.size(); ++i) dx = std::max(dx, pushed[i] - quiet[i]);
  EXPECT_GT(dx, 0.002);  // the waist went forward (m)
  EXPECT_EQ(quiet[150], pushed[150]);  // nothing before the push (0.75 s)
  const auto big = run("push=1:600:0:0:0.3", 4.0, nullptr);
  EXPECT_TRUE(big.second.fell);
}

TEST(SimBackend, NonFiniteCommandFaultsNamingTheJoint) {
  Lockstep ls;
  hal::SensorFrame f;
  auto cmd = holdHalfSitting();
  cmd.q[21] = std::nan("");
  EXPECT_EQ(ls.step(f, cmd), hal::IoStatus::kFault);
  EXPECT_EQ(ls.be->fault().cause, hal::FaultCause::kLimit);
  EXPECT_EQ(ls.be->fault().joint, 21);
}

TEST(SimBackend, TargetsOutsideTheRangeAreClampedByTheServo) {
  Lockstep ls;
  hal::SensorFrame f;
  auto cmd = holdHalfSitting();
  cmd.q[15] = 5.0;  // head pitch far beyond +45 deg
  for (int k = 0; k < 200; ++k) ASSERT_EQ(ls.step(f, cmd), hal::IoStatus::kOk);
  EXPECT_NEAR(f.joints.q[15], hal::joints()[15].upper_rad, 0.02);
}

TEST(SimBackend, HangingSceneHoldsTheRobotInTheAir) {
  Lockstep ls("scene=hanging");
  hal::SensorFrame f;
  for (int k = 0; k < 200; ++k) ASSERT_EQ(ls.step(f, holdHalfSitting()), hal::IoStatus::kOk);
  const auto g = ls.be->latestGroundTruth();
  EXPECT_NEAR(g.base_pos[2], 1.0, 0.005);
  EXPECT_GT(g.right_foot_pos[2], 0.3);
  EXPECT_DOUBLE_EQ(g.right_sole_force[2], 0.0);
}

TEST(SimBackend, ReadAndWriteDoNotAllocate) {
  ASSERT_TRUE(rt::alloc_guard::interposed()) << "the test binary must link the allocation interposer";
  for (const char* args : {"noise_counts=3,latency_ms=10", "mode=lockstep"}) {
    Lockstep ls(args);
    hal::SensorFrame f;
    auto cmd = holdHalfSitting();
    for (int k = 0; k < 20; ++k) ASSERT_EQ(ls.step(f, cmd), hal::IoStatus::kOk);  // warm up
    const auto before = rt::alloc_guard::counts();
    for (int k = 0; k < 400; ++k) {
      ls.clock.sleepUntil(++ls.tick * kPeriodNs);
      rt::alloc_guard::RtSection rt_section;
      cmd.q[19] = hal::halfSittingJoints()[19] + 0.1 * std::sin(k * 0.1);
      ASSERT_EQ(ls.be->read(f), hal::IoStatus::kOk);
      ASSERT_EQ(ls.be->write(cmd), hal::IoStatus::kOk);
    }
    const auto after = rt::alloc_guard::counts();
    EXPECT_EQ(after.allocations, before.allocations) << args;
    EXPECT_EQ(after.frees, before.frees) << args;
  }
  // Wall mode: the RT side only touches triple buffers.
  rt::WallClock clock;
  auto b = sim::makeSimBackendTyped("", {&clock, kPeriodNs});
  ASSERT_TRUE(b.ok());
  ASSERT_TRUE(b.value()->configure().ok());
  ASSERT_TRUE(b.value()->activate().ok());
  hal::SensorFrame f;
  const auto cmd = holdHalfSitting();
  const auto before = rt::alloc_guard::counts();
  for (int k = 0; k < 100; ++k) {
    {
      rt::alloc_guard::RtSection rt_section;
      ASSERT_EQ(b.value()->read(f), hal::IoStatus::kOk);
      ASSERT_EQ(b.value()->write(cmd), hal::IoStatus::kOk);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  EXPECT_EQ(rt::alloc_guard::counts().allocations, before.allocations);
}

}  // namespace
