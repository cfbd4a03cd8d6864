// drivers/can/vdrives/virtual_drive.h — one simulated CiA 402 servo drive.
//
// Owns what a position-mode servo drive shows on its CAN bus: the NMT state
// machine (boot-up, pre-operational, operational, stopped, resets), an
// object dictionary served by expedited SDO (device type 402, heartbeat
// producer, modes, interpolation period, software limits, four RPDOs and
// four TPDOs with CiA 301 mapping rules and abort codes), PDOs built from
// the mapping the master wrote (RPDOs applied at SYNC, TPDOs sent after
// it), the CiA 402 power state machine driven by the controlword, EMCY on
// faults and on fault reset, and a first-order joint behind it (position
// follows the target with time constant tau, limited to the joint's velocity
// from the HAL description) in cyclic synchronous position mode, or an
// external joint (a plant that another object steps: setMeasured() feeds
// the encoder, commandedCounts() is what the plant's servo should hold). Faults can
// be injected (see InjectedFault). No threads, no I/O: replies go to an
// Outbox that the bus sends. Not RT code, but allocation-free per frame.
#pragma once

#include <linux/can.h>

#include <array>
#include <cstdint>
#include <string_view>

#include "drivers/can/canopen.h"
#include "drivers/can/cia402.h"
#include "rt/core/index.h"

namespace hrp2::can::vdrive {

enum class InjectedFault : std::uint8_t {
  kNone,
  kNoAnswer,         // the drive goes silent: reads nothing, sends nothing (until cleared)
  kHeartbeatLoss,    // only the heartbeat stops (until cleared)
  kEmergency,        // EMCY with the given code, then Fault (cleared by fault reset)
  kStatuswordFault,  // Fault without an EMCY (cleared by fault reset)
  kMalformedTpdo,    // TPDO1 goes out 3 bytes long (until cleared)
  kReboot,           // power cycle: boot-up, pre-operational, defaults
  kBusOff,           // bus level (VirtualBus): an error frame, then the bus drops everything
};
std::string_view toString(InjectedFault f) noexcept;
bool parseInjectedFault(std::string_view s, InjectedFault& out) noexcept;

// Fixed-capacity list of frames a drive wants to send.
class Outbox {
 public:
  static constexpr int kCapacity = 64;
  void push(const can_frame& f) noexcept {
    if (n_ < kCapacity) rt::at(frames_, n_++) = f;
    else ++dropped_;
  }
  int size() const noexcept { return n_; }
  const can_frame& operator[](int i) const noexcept { return rt::at(frames_, i); }
  void clear() noexcept { n_ = 0; }
  int dropped() const noexcept { return dropped_; }

 private:
  std::array<can_frame, kCapacity> frames_{};
  int n_ = 0;
  int dropped_ = 0;
};

struct VirtualDriveConfig {
  int joint = 0;            // HAL joint index (scaling, velocity limit)
  std::uint8_t node = 1;
  double tau_s = 0.01;      // first-order position lag in CSP
  double start_rad = 0.0;   // where the joint is at power-on
};

class VirtualDrive {
 public:
  explicit VirtualDrive(const VirtualDriveConfig& cfg);

  void powerOn(std::int64_t now_ns, Outbox& out) noexcept;  // boot-up message, pre-operational
  // A frame seen on the bus (the drive picks what is addressed to it).
  void handle(const can_frame& f, Outbox& out) noexcept;
  // Time passes (heartbeat producer).
  void tick(std::int64_t now_ns, Outbox& out) noexcept;
  void inject(InjectedFault f, std::uint16_t code, Outbox& out) noexcept;
  void clearInjected() noexcept;  // the persistent ones (silence, heartbeat loss, malformed)

  // The joint is outside the drive (e.g. the MuJoCo plant of hrp2-sim):
  // the drive stops integrating its own model and reports what
  // setMeasured() gave it; commandedCounts() is the CSP target while the
  // drive is enabled in CSP, and the last such target otherwise (the brake
  // holds), starting from the power-on position.
  void setExternalJoint(bool on) noexcept { external_ = on; }
  bool externalJoint() const noexcept { return external_; }
  void setMeasured(std::int32_t position_counts, std::int32_t velocity_counts) noexcept {
    position_ = static_cast<double>(position_counts);
    velocity_ = velocity_counts;
  }
  std::int32_t commandedCounts() const noexcept { return commanded_; }
  // An external joint already held by its servo when the drive comes up
  // (the plant standing on the targets it reports): the drive's target
  // position (0x607A) and its commanded target start there, and a reset
  // keeps them (the brake holds), so a master that reads 0x607A takes the
  // robot over without moving it.
  void holdAt(std::int32_t target_counts) noexcept { target_ = commanded_ = target_counts; }

  // What a test may look at.
  std::uint8_t node() const noexcept { return cfg_.node; }
  int joint() const noexcept { return cfg_.joint; }
  co::NmtState nmt() const noexcept { return nmt_; }
  cia402::DriveState state() const noexcept { return state_; }
  std::uint16_t statusword() const noexcept;
  std::uint16_t controlword() const noexcept { return cw_; }
  std::int8_t mode() const noexcept { return mode_; }
  std::int32_t positionCounts() const noexcept;
  std::int32_t velocityCounts() const noexcept { return velocity_; }
  std::int32_t targetCounts() const noexcept { return target_; }
  std::uint64_t syncs() const noexcept { return syncs_; }
  std::uint64_t rpdosApplied() const noexcept { return rpdos_applied_; }
  std::uint64_t faultResets() const noexcept { return fault_resets_; }
  // An object as the SDO server would read it; false when it does not exist.
  bool readObject(std::uint16_t index, std::uint8_t sub, std::uint32_t& value) const noexcept;

 private:
  struct Pdo {
    std::uint32_t cob = co::kPdoInvalid;
    std::uint8_t type = 255;
    std::uint8_t count = 0;
    std::array<std::uint32_t, 8> map{};
    std::uint32_t last_sent_hash = 0;  // for event-driven (254/255) TPDOs
    std::uint8_t sync_counter = 0;
  };
  void resetApplication() noexcept;
  void resetCommunication() noexcept;
  void bootUp(Outbox& out) noexcept;
  void onNmt(const can_frame& f, Outbox& out) noexcept;
  void onSync(Outbox& out) noexcept;
  void onRpdo(int n, const can_frame& f, Outbox& out) noexcept;
  void onSdo(const can_frame& f, Outbox& out) noexcept;
  std::uint32_t sdoRead(std::uint16_t index, std::uint8_t sub, std::uint32_t& value, int& size) const noexcept;
  std::uint32_t sdoWrite(std::uint16_t index, std::uint8_t sub, std::uint32_t value, int size, Outbox& out) noexcept;
  std::uint32_t writePdoComm(Pdo& p, std::uint8_t sub, std::uint32_t value) noexcept;
  std::uint32_t writePdoMap(Pdo& p, bool rx, std::uint8_t sub, std::uint32_t value) noexcept;
  void applyControlword(std::uint16_t cw, Outbox& out) noexcept;
  void enterFault(std::uint16_t emcy_code, bool send_emcy, Outbox& out) noexcept;
  void stepJoint() noexcept;
  void sendTpdos(bool at_sync, Outbox& out) noexcept;
  bool mappedValue(std::uint32_t entry, std::uint32_t& value, int& bits) const noexcept;

  VirtualDriveConfig cfg_;
  double counts_per_rad_;
  double vmax_counts_s_;

  co::NmtState nmt_ = co::NmtState::kBootUp;
  cia402::DriveState state_ = cia402::DriveState::kNotReadyToSwitchOn;
  std::uint16_t cw_ = 0;
  std::int8_t mode_ = 1;
  double position_ = 0;  // counts (continuous)
  std::int32_t velocity_ = 0;
  std::int32_t target_ = 0;
  bool external_ = false;
  std::int32_t commanded_ = 0;  // external joint: what the plant should hold
  bool following_error_ = false;
  std::uint8_t error_register_ = 0;
  std::int32_t limit_min_ = INT32_MIN, limit_max_ = INT32_MAX;
  std::uint32_t following_window_ = 0;
  std::uint8_t ip_value_ = 1;
  std::int8_t ip_exponent_ = -3;
  std::uint32_t cycle_period_us_ = 0;
  std::uint16_t heartbeat_ms_ = 0;
  std::int64_t now_ns_ = 0, next_heartbeat_ns_ = 0;
  std::array<Pdo, 4> rpdo_{}, tpdo_{};
  // RPDO data waiting for SYNC (synchronous transmission types).
  bool rx_pending_ = false;
  std::uint16_t rx_cw_ = 0;
  bool rx_has_cw_ = false;
  std::int32_t rx_target_ = 0;
  bool rx_has_target_ = false;
  bool length_error_reported_ = false;

  bool silent_ = false, no_heartbeat_ = false, malformed_tpdo_ = false;
  std::uint64_t syncs_ = 0, rpdos_applied_ = 0, fault_resets_ = 0;
};

}  // namespace hrp2::can::vdrive
