// hal/hal.h — the hardware-abstraction interface of the HRP-2.
//
// Owns what the runtime may ask of a robot: read the 30 joints (positions
// from the encoders, velocities, raw counts), the chest IMU and the four
// six-axis force/torque sensors (the SensorFrame), write
// joint position targets, and a lifecycle
//     unconfigured --configure--> inactive --activate--> active
//     active --deactivate--> inactive;  any --fault--> error
// Writes are refused unless the backend is active (counted). read() and
// write() are called from the RT thread: implementations must not allocate,
// lock, block or print there. A backend that detects a fault (a drive that
// does not answer, an EMCY, bus-off, a dead plant) calls raiseFault(), which
// is RT-safe, names the joint and the cause, and moves it to the error state.
// Backends do not know about policies; the runtime does not know about buses.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <string_view>

#include "hal/robot_description.h"
#include "rt/core/error.h"

namespace hrp2::hal {

struct JointState {
  std::array<double, kNumJoints> q{};        // rad, quantized by the encoders
  std::array<double, kNumJoints> qd{};       // rad/s (drive-reported or differentiated)
  std::array<std::int32_t, kNumJoints> counts{};  // raw encoder counts
  // The position target each drive holds now, as the drive reports it
  // (CiA 402: target position 0x607A). The runtime starts by holding these,
  // so taking over a robot that stands on its servos never moves it: the
  // measured posture sits below the targets by the servos' deflection under
  // load. has_target false: the backend does not know them (the runtime
  // then holds the measured posture).
  std::array<double, kNumJoints> target{};
  bool has_target = false;
};
// A target farther than this from its joint is no servo's deflection under
// load (far more than any HRP-2 joint's, far less than a jump): whoever
// takes a robot over from reported targets refuses such a one.
inline constexpr double kMaxServoDeflectionRad = 0.1;

// The chest IMU (on CHEST_LINK1, not on the waist): what the unit itself
// reports, in its own frame (the IMU site's axes, hal::Site::kImu), each
// sample with the runtime-clock time it was measured and a validity flag
// (false: this backend or source has no IMU, or the unit reports itself
// unusable). The orientation is the IMU's own filter's (an AHRS: roll and
// pitch corrected by gravity, yaw integrating the gyro, so it drifts).
struct ImuSample {
  std::int64_t stamp_ns = 0;
  bool valid = false;
  std::array<double, 3> gyro{};                  // angular velocity, rad/s, IMU frame
  std::array<double, 3> accel{};                 // specific force a - g, m/s^2, IMU frame (at rest: +9.81 up)
  std::array<double, 4> quat{1.0, 0.0, 0.0, 0.0};  // IMU frame in the world, w x y z (the unit's filter)
};

// One six-axis force/torque sensor (hal::ForceSensor: the ankles and the
// wrists), in its own frame (hal::sensorSite()), at its origin. The wrench
// is what the distal side (sole and ground, hand and what it touches) exerts
// on the limb: standing still, each ankle's force z is + the weight it
// carries (less the foot below the sensor). Raw: no taring, no gravity
// compensation of the hand.
struct WrenchSample {
  std::int64_t stamp_ns = 0;
  bool valid = false;
  std::array<double, 3> force{};   // N
  std::array<double, 3> torque{};  // Nm
};

// What the robot measures at one instant. Nothing here is ground truth: a
// backend reports only what a real HRP-2 has (encoders, IMU, F/T sensors);
// the base pose and velocity are the onboard estimator's job (rt/estimator).
struct SensorFrame {
  std::int64_t stamp_ns = 0;  // the runtime clock's time of the joint measurement
  JointState joints;
  ImuSample imu;
  std::array<WrenchSample, kNumForceSensors> ft{};  // indexed by hal::ForceSensor
};

struct JointCommand {
  std::array<double, kNumJoints> q{};   // position targets, rad
  std::array<double, kNumJoints> qd{};  // velocity feed-forward, rad/s (drives may ignore)
};

enum class Lifecycle : std::uint8_t { kUnconfigured, kInactive, kActive, kError };
std::string_view toString(Lifecycle s) noexcept;

enum class FaultCause : std::uint8_t {
  kNone,
  kNoResponse,      // a drive missed its deadline
  kEmergency,       // EMCY from a drive
  kHeartbeatLost,
  kBusOff,
  kDriveFault,      // statusword fault bit
  kTransport,       // send/receive failed
  kPlant,           // the simulated plant failed (NaN, diverged)
  kLimit,           // a joint outside its hard limits
};
std::string_view toString(FaultCause c) noexcept;

struct Fault {
  FaultCause cause = FaultCause::kNone;
  int joint = -1;             // -1: not joint-specific
  std::uint32_t code = 0;     // e.g. the EMCY error code
  char detail[80] = {};       // short text, NUL-terminated
};

enum class IoStatus : std::uint8_t { kOk, kNotActive, kFault, kNotConfigured };

class Backend {
 public:
  virtual ~Backend() = default;
  Backend(const Backend&) = delete;
  Backend& operator=(const Backend&) = delete;

  virtual std::string_view name() const noexcept = 0;

  // Lifecycle (non-RT). Each moves one step or returns why it cannot.
  Status configure();
  Status activate();
  Status deactivate();
  // Leaves the error state back to inactive when the backend can recover
  // (e.g. CiA 402 fault reset); the runtime must re-arm explicitly after.
  Status recover();

  Lifecycle state() const noexcept { return state_.load(std::memory_order_acquire); }
  // Valid when state() == kError (written once, before the state changes).
  const Fault& fault() const noexcept { return fault_; }

  // RT path.
  IoStatus read(SensorFrame& out) noexcept;
  IoStatus write(const JointCommand& cmd) noexcept;
  std::uint64_t refusedWrites() const noexcept { return refused_.load(std::memory_order_relaxed); }

 protected:
  Backend() = default;
  virtual Status onConfigure() = 0;
  virtual Status onActivate() = 0;
  virtual Status onDeactivate() = 0;
  virtual Status onRecover() { return makeError(std::string(name()) + ": cannot recover from a fault"); }
  virtual IoStatus doRead(SensorFrame& out) noexcept = 0;
  virtual IoStatus doWrite(const JointCommand& cmd) noexcept = 0;

  // RT-safe: record the first fault and enter the error state.
  void raiseFault(FaultCause cause, int joint, std::uint32_t code, const char* detail) noexcept;

 private:
  std::atomic<Lifecycle> state_{Lifecycle::kUnconfigured};
  std::atomic<bool> faulted_{false};
  Fault fault_;
  std::atomic<std::uint64_t> refused_{0};
};

// The first joint whose position target is NaN or infinite, or -1: every
// backend refuses such a command whole (kLimit, naming the joint).
int firstNonFiniteTarget(const JointCommand& cmd) noexcept;

// Encoder helpers shared by backends: counts <-> radians per joint.
std::int32_t radToCounts(int joint, double rad) noexcept;
double countsToRad(int joint, std::int32_t counts) noexcept;

}  // namespace hrp2::hal
