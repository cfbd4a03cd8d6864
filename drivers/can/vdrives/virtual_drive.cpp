// drivers/can/vdrives/virtual_drive.cpp — NMT, SDO server, PDOs, CiA 402
// state machine and the joint model of one simulated drive.
#include "drivers/can/vdrives/virtual_drive.h"

#include <algorithm>
#include <cmath>

#include "hal/robot_description.h"
#include "rt/core/index.h"

namespace hrp2::can::vdrive {

using cia402::DriveState;
namespace od = cia402;

std::string_view toString(InjectedFault f) noexcept {
  switch (f) {
    case InjectedFault::kNone: return "none";
    case InjectedFault::kNoAnswer: return "no-answer";
    case InjectedFault::kHeartbeatLoss: return "heartbeat-loss";
    case InjectedFault::kEmergency: return "emcy";
    case InjectedFault::kStatuswordFault: return "statusword-fault";
    case InjectedFault::kMalformedTpdo: return "malformed-tpdo";
    case InjectedFault::kReboot: return "reboot";
    case InjectedFault::kBusOff: return "bus-off";
  }
  return "?";
}

bool parseInjectedFault(std::string_view s, InjectedFault& out) noexcept {
  for (auto f : {InjectedFault::kNoAnswer, InjectedFault::kHeartbeatLoss, InjectedFault::kEmergency,
                 InjectedFault::kStatuswordFault, InjectedFault::kMalformedTpdo, InjectedFault::kReboot,
                 InjectedFault::kBusOff}) {
    if (toString(f) == s) {
      out = f;
      return true;
    }
  }
  return false;
}

VirtualDrive::VirtualDrive(const VirtualDriveConfig& cfg) : cfg_(cfg) {
  const hal::JointInfo& j = hal::joint(cfg.joint);
  counts_per_rad_ = j.counts_per_rad;
  vmax_counts_s_ = j.max_velocity_rad_s * j.counts_per_rad;
  position_ = cfg.start_rad * counts_per_rad_;
  commanded_ = positionCounts();
  resetApplication();
  resetCommunication();
}

// --- NMT ---------------------------------------------------------------------

void VirtualDrive::resetApplication() noexcept {
  state_ = DriveState::kSwitchOnDisabled;  // not-ready-to-switch-on passes by itself
  cw_ = 0;
  mode_ = 1;  // profile position until the master asks for CSP
  target_ = external_ ? commanded_ : positionCounts();  // an external joint: what its servo holds
  velocity_ = 0;
  following_error_ = false;
  error_register_ = 0;
  limit_min_ = INT32_MIN;
  limit_max_ = INT32_MAX;
  following_window_ = static_cast<std::uint32_t>(0.2 * counts_per_rad_);
  ip_value_ = 1;
  ip_exponent_ = -3;
  rx_pending_ = rx_has_cw_ = rx_has_target_ = false;
  length_error_reported_ = false;
}

void VirtualDrive::resetCommunication() noexcept {
  const canid_t n = cfg_.node;
  heartbeat_ms_ = 0;
  cycle_period_us_ = 0;
  // Defaults unlike the master's set, so a configuration that skips a step shows.
  rpdo_[0] = Pdo{co::kRpdo1 + n, 255, 1, {co::mapEntry(od::kControlword, 0, 16)}, 0, 0};
  rpdo_[1] = Pdo{co::kRpdo2 + n, 255, 2, {co::mapEntry(od::kControlword, 0, 16), co::mapEntry(od::kTargetPosition, 0, 32)}, 0, 0};
  rpdo_[2] = Pdo{co::kPdoInvalid | (co::kRpdo3 + n), 255, 0, {}, 0, 0};
  rpdo_[3] = Pdo{co::kPdoInvalid | (co::kRpdo4 + n), 255, 0, {}, 0, 0};
  tpdo_[0] = Pdo{co::kTpdo1 + n, 255, 1, {co::mapEntry(od::kStatusword, 0, 16)}, 0, 0};
  tpdo_[1] = Pdo{co::kTpdo2 + n, 255, 2, {co::mapEntry(od::kStatusword, 0, 16), co::mapEntry(od::kPositionActual, 0, 32)}, 0, 0};
  tpdo_[2] = Pdo{co::kPdoInvalid | (co::kTpdo3 + n), 255, 1, {co::mapEntry(od::kVelocityActual, 0, 32)}, 0, 0};
  tpdo_[3] = Pdo{co::kPdoInvalid | (co::kTpdo4 + n), 255, 0, {}, 0, 0};
}

void VirtualDrive::bootUp(Outbox& out) noexcept {
  out.push(co::heartbeat(cfg_.node, co::NmtState::kBootUp));
  nmt_ = co::NmtState::kPreOperational;
  next_heartbeat_ns_ = now_ns_ + static_cast<std::int64_t>(heartbeat_ms_) * 1'000'000;
}

void VirtualDrive::powerOn(std::int64_t now_ns, Outbox& out) noexcept {
  now_ns_ = now_ns;
  resetApplication();
  resetCommunication();
  bootUp(out);
}

void VirtualDrive::onNmt(const can_frame& f, Outbox& out) noexcept {
  if (f.len != 2 || (f.data[1] != 0 && f.data[1] != cfg_.node)) return;
  switch (static_cast<co::NmtCommand>(f.data[0])) {
    case co::NmtCommand::kStart: nmt_ = co::NmtState::kOperational; break;
    case co::NmtCommand::kStop: nmt_ = co::NmtState::kStopped; break;
    case co::NmtCommand::kEnterPreOperational: nmt_ = co::NmtState::kPreOperational; break;
    case co::NmtCommand::kResetNode:
      resetApplication();
      resetCommunication();
      bootUp(out);
      break;
    case co::NmtCommand::kResetCommunication:
      resetCommunication();
      bootUp(out);
      break;
  }
}

// --- frames in -----------------------------------------------------------------

void VirtualDrive::handle(const can_frame& f, Outbox& out) noexcept {
  if (silent_ || !co::isStandardData(f)) return;
  const canid_t id = f.can_id;
  if (id == co::kNmt) return onNmt(f, out);
  if (nmt_ == co::NmtState::kStopped) return;  // only NMT reaches a stopped node
  if (id == co::kSync) {
    if (f.len <= 1) onSync(out);
    return;
  }
  if (id == co::kSdoRx + cfg_.node) return onSdo(f, out);
  if (nmt_ != co::NmtState::kOperational) return;
  for (int n = 0; n < 4; ++n) {
    const Pdo& p = rt::at(rpdo_, n);
    if ((p.cob & co::kPdoInvalid) == 0 && (p.cob & CAN_SFF_MASK) == id) onRpdo(n, f, out);
  }
}

void VirtualDrive::onRpdo(int n, const can_frame& f, Outbox& out) noexcept {
  const Pdo& p = rt::at(rpdo_, n);
  int bytes = 0;
  for (int e = 0; e < p.count; ++e) bytes += (rt::at(p.map, e) & 0xFF) / 8;
  if (f.len < bytes) {  // CiA 301: PDO not processed due to length error
    if (!length_error_reported_) out.push(co::emcy(cfg_.node, 0x8210, error_register_ | 0x10));
    length_error_reported_ = true;
    return;
  }
  int off = 0;
  for (int e = 0; e < p.count; ++e) {
    const std::uint32_t entry = rt::at(p.map, e);
    const int nb = static_cast<int>(entry & 0xFF) / 8;
    std::uint32_t v = 0;
    for (int i = 0; i < nb; ++i) v |= static_cast<std::uint32_t>(f.data[off + i]) << (8 * i);
    off += nb;
    switch (entry >> 16) {
      case od::kControlword: rx_cw_ = static_cast<std::uint16_t>(v); rx_has_cw_ = true; break;
      case od::kTargetPosition: rx_target_ = static_cast<std::int32_t>(v); rx_has_target_ = true; break;
      case od::kModesOfOperation: mode_ = static_cast<std::int8_t>(v); break;
      default: break;
    }
  }
  if (p.type <= 240) {  // synchronous: applied at the next SYNC
    rx_pending_ = true;
    return;
  }
  if (rx_has_target_) target_ = rx_target_;
  if (rx_has_cw_) applyControlword(rx_cw_, out);
  rx_has_cw_ = rx_has_target_ = false;
  ++rpdos_applied_;
  sendTpdos(false, out);
}

void VirtualDrive::onSync(Outbox& out) noexcept {
  if (nmt_ != co::NmtState::kOperational) return;
  ++syncs_;
  if (rx_pending_) {
    if (rx_has_target_) target_ = rx_target_;
    if (rx_has_cw_) applyControlword(rx_cw_, out);
    rx_pending_ = rx_has_cw_ = rx_has_target_ = false;
    ++rpdos_applied_;
  }
  stepJoint();
  if (state_ == DriveState::kOperationEnabled && mode_ == od::kModeCsp && following_window_ != 0xFFFFFFFFu &&
      std::abs(static_cast<double>(target_) - position_) > following_window_) {
    following_error_ = true;
    enterFault(0x8611, true, out);
  }
  sendTpdos(true, out);
}

// --- CiA 402 -------------------------------------------------------------------

void VirtualDrive::applyControlword(std::uint16_t cw, Outbox& out) noexcept {
  const std::uint16_t prev = cw_;
  cw_ = cw;
  const DriveState next = cia402::nextState(state_, cw, prev);
  if (state_ == DriveState::kFault && next != DriveState::kFault) {  // fault reset
    following_error_ = false;
    error_register_ = 0;
    ++fault_resets_;
    out.push(co::emcy(cfg_.node, 0x0000, 0));
  }
  state_ = next;
}

void VirtualDrive::enterFault(std::uint16_t code, bool send_emcy, Outbox& out) noexcept {
  state_ = DriveState::kFault;  // fault reaction (power stage off) is immediate here
  velocity_ = 0;
  error_register_ |= 0x01;
  switch (code >> 12) {
    case 0x2: error_register_ |= 0x02; break;
    case 0x3: error_register_ |= 0x04; break;
    case 0x4: error_register_ |= 0x08; break;
    case 0x8: error_register_ |= 0x10; break;
    default: error_register_ |= 0x80; break;
  }
  if (send_emcy) out.push(co::emcy(cfg_.node, code, error_register_));
}

std::uint16_t VirtualDrive::statusword() const noexcept {
  std::uint16_t sw = cia402::statusBits(state_) | od::kSwRemote;
  if (state_ == DriveState::kReadyToSwitchOn || state_ == DriveState::kSwitchedOn ||
      state_ == DriveState::kOperationEnabled || state_ == DriveState::kQuickStopActive) {
    sw |= od::kSwVoltageEnabled;
  }
  if (state_ == DriveState::kOperationEnabled && mode_ == od::kModeCsp) sw |= od::kSwFollowingTarget;
  if (following_error_) sw |= od::kSwFollowingError;
  if (std::abs(static_cast<double>(target_) - position_) <= 10.0) sw |= od::kSwTargetReached;
  return sw;
}

std::int32_t VirtualDrive::positionCounts() const noexcept {
  const double c = std::nearbyint(position_);
  return static_cast<std::int32_t>(std::clamp(c, -2147483648.0, 2147483647.0));
}

void VirtualDrive::stepJoint() noexcept {
  double T = static_cast<double>(cia402::decodeInterpolationPeriodNs(ip_value_, ip_exponent_)) * 1e-9;
  if (T <= 0) T = 1e-3;
  const bool csp = state_ == DriveState::kOperationEnabled && mode_ == od::kModeCsp;
  const double tgt = std::clamp(static_cast<double>(target_), static_cast<double>(limit_min_), static_cast<double>(limit_max_));
  if (external_) {  // the plant moves the joint; the drive passes the target on (or holds the last)
    if (csp) commanded_ = static_cast<std::int32_t>(tgt);
    return;
  }
  if (!csp) {
    velocity_ = 0;  // brakes / other modes not simulated: the joint stays
    return;
  }
  const double a = 1.0 - std::exp(-T / cfg_.tau_s);
  const double vmax = vmax_counts_s_ * T;
  const double step = std::clamp(a * (tgt - position_), -vmax, vmax);
  position_ += step;
  velocity_ = static_cast<std::int32_t>(std::lround(step / T));
}

// --- frames out ----------------------------------------------------------------

bool VirtualDrive::mappedValue(std::uint32_t entry, std::uint32_t& value, int& bits) const noexcept {
  bits = static_cast<int>(entry & 0xFF);
  switch (entry >> 16) {
    case od::kStatusword: value = statusword(); return true;
    case od::kPositionActual: value = static_cast<std::uint32_t>(positionCounts()); return true;
    case od::kVelocityActual: value = static_cast<std::uint32_t>(velocity_); return true;
    case od::kModesDisplay: value = static_cast<std::uint8_t>(mode_); return true;
    default: return false;
  }
}

void VirtualDrive::sendTpdos(bool at_sync, Outbox& out) noexcept {
  if (nmt_ != co::NmtState::kOperational) return;
  for (int n = 0; n < 4; ++n) {
    Pdo& p = rt::at(tpdo_, n);
    if ((p.cob & co::kPdoInvalid) != 0 || p.count == 0) continue;
    can_frame f = co::frame(p.cob & CAN_SFF_MASK, 0);
    std::uint32_t hash = 2166136261u;
    for (int e = 0; e < p.count; ++e) {
      std::uint32_t v = 0;
      int bits = 0;
      if (!mappedValue(rt::at(p.map, e), v, bits)) continue;
      for (int i = 0; i < bits / 8 && f.len < 8; ++i) {
        f.data[f.len++] = static_cast<std::uint8_t>(v >> (8 * i));
        hash = (hash ^ f.data[f.len - 1]) * 16777619u;
      }
    }
    bool due = false;
    if (p.type >= 1 && p.type <= 240) {
      if (at_sync && ++p.sync_counter >= p.type) {
        p.sync_counter = 0;
        due = true;
      }
    } else if (p.type == 0 ? at_sync : true) {  // acyclic / event-driven: on change
      due = hash != p.last_sent_hash;
    }
    if (!due) continue;
    p.last_sent_hash = hash;
    if (n == 0 && malformed_tpdo_) f.len = 3;
    out.push(f);
  }
}

void VirtualDrive::tick(std::int64_t now_ns, Outbox& out) noexcept {
  now_ns_ = now_ns;
  if (silent_ || no_heartbeat_ || heartbeat_ms_ == 0) return;
  if (now_ns >= next_heartbeat_ns_) {
    out.push(co::heartbeat(cfg_.node, nmt_));
    const std::int64_t period = static_cast<std::int64_t>(heartbeat_ms_) * 1'000'000;
    next_heartbeat_ns_ += period;
    if (next_heartbeat_ns_ <= now_ns) next_heartbeat_ns_ = now_ns + period;
  }
}

void VirtualDrive::inject(InjectedFault f, std::uint16_t code, Outbox& out) noexcept {
  switch (f) {
    case InjectedFault::kNoAnswer: silent_ = true; break;
    case InjectedFault::kHeartbeatLoss: no_heartbeat_ = true; break;
    case InjectedFault::kEmergency: enterFault(code != 0 ? code : 0x2310, true, out); break;
    case InjectedFault::kStatuswordFault: enterFault(0x1000, false, out); break;
    case InjectedFault::kMalformedTpdo: malformed_tpdo_ = true; break;
    case InjectedFault::kReboot: powerOn(now_ns_, out); break;
    case InjectedFault::kNone:
    case InjectedFault::kBusOff: break;
  }
}

void VirtualDrive::clearInjected() noexcept { silent_ = no_heartbeat_ = malformed_tpdo_ = false; }

// --- SDO server ----------------------------------------------------------------

void VirtualDrive::onSdo(const can_frame& f, Outbox& out) noexcept {
  const co::Sdo s = co::parseSdo(f, /*from_server=*/false);
  const canid_t reply = co::kSdoTx + cfg_.node;
  switch (s.kind) {
    case co::SdoKind::kDownloadRequest: {
      const std::uint32_t abort = sdoWrite(s.index, s.sub, s.value, s.size, out);
      out.push(abort != 0 ? co::sdoAbort(reply, s.index, s.sub, abort) : co::sdoDownloadOk(cfg_.node, s.index, s.sub));
      return;
    }
    case co::SdoKind::kUploadRequest: {
      std::uint32_t v = 0;
      int size = 0;
      const std::uint32_t abort = sdoRead(s.index, s.sub, v, size);
      out.push(abort != 0 ? co::sdoAbort(reply, s.index, s.sub, abort) : co::sdoUploadOk(cfg_.node, s.index, s.sub, v, size));
      return;
    }
    case co::SdoKind::kAbort: return;  // the client gave up
    default: out.push(co::sdoAbort(reply, s.index, s.sub, co::kAbortCommand)); return;
  }
}

namespace {
bool mappable(std::uint32_t entry, bool rx) noexcept {
  const std::uint16_t index = static_cast<std::uint16_t>(entry >> 16);
  const std::uint8_t sub = static_cast<std::uint8_t>(entry >> 8), bits = static_cast<std::uint8_t>(entry);
  if (sub != 0) return false;
  if (rx) {
    return (index == od::kControlword && bits == 16) || (index == od::kTargetPosition && bits == 32) ||
           (index == od::kModesOfOperation && bits == 8);
  }
  return (index == od::kStatusword && bits == 16) || (index == od::kPositionActual && bits == 32) ||
         (index == od::kVelocityActual && bits == 32) || (index == od::kModesDisplay && bits == 8);
}
}  // namespace

std::uint32_t VirtualDrive::sdoRead(std::uint16_t index, std::uint8_t sub, std::uint32_t& v, int& size) const noexcept {
  auto one = [&](std::uint32_t value, int n) {
    if (sub != 0) return co::kAbortNoSub;
    v = value;
    size = n;
    return 0u;
  };
  if (index >= od::kRpdoComm && index < od::kRpdoComm + 4) {
    const Pdo& p = rpdo_[index - od::kRpdoComm];
    if (sub == 0) { v = 2; size = 1; return 0; }
    if (sub == 1) { v = p.cob; size = 4; return 0; }
    if (sub == 2) { v = p.type; size = 1; return 0; }
    return co::kAbortNoSub;
  }
  if (index >= od::kTpdoComm && index < od::kTpdoComm + 4) {
    const Pdo& p = tpdo_[index - od::kTpdoComm];
    if (sub == 0) { v = 2; size = 1; return 0; }
    if (sub == 1) { v = p.cob; size = 4; return 0; }
    if (sub == 2) { v = p.type; size = 1; return 0; }
    return co::kAbortNoSub;
  }
  const bool rmap = index >= od::kRpdoMap && index < od::kRpdoMap + 4;
  const bool tmap = index >= od::kTpdoMap && index < od::kTpdoMap + 4;
  if (rmap || tmap) {
    const Pdo& p = rmap ? rpdo_[index - od::kRpdoMap] : tpdo_[index - od::kTpdoMap];
    if (sub == 0) { v = p.count; size = 1; return 0; }
    if (sub <= 8) { v = p.map[sub - 1u]; size = 4; return 0; }
    return co::kAbortNoSub;
  }
  switch (index) {
    case od::kDeviceType: return one(0x00020000u | od::kProfile402, 4);  // servo drive, CiA 402
    case od::kErrorRegister: return one(error_register_, 1);
    case od::kCyclePeriod: return one(cycle_period_us_, 4);
    case od::kHeartbeatTime: return one(heartbeat_ms_, 2);
    case od::kControlword: return one(cw_, 2);
    case od::kStatusword: return one(statusword(), 2);
    case od::kModesOfOperation: return one(static_cast<std::uint8_t>(mode_), 1);
    case od::kModesDisplay: return one(static_cast<std::uint8_t>(mode_), 1);
    case od::kPositionActual: return one(static_cast<std::uint32_t>(positionCounts()), 4);
    case od::kFollowingErrorWindow: return one(following_window_, 4);
    case od::kVelocityActual: return one(static_cast<std::uint32_t>(velocity_), 4);
    case od::kTargetPosition: return one(static_cast<std::uint32_t>(target_), 4);
    case od::kSoftwareLimits:
      if (sub == 0) { v = 2; size = 1; return 0; }
      if (sub == 1) { v = static_cast<std::uint32_t>(limit_min_); size = 4; return 0; }
      if (sub == 2) { v = static_cast<std::uint32_t>(limit_max_); size = 4; return 0; }
      return co::kAbortNoSub;
    case od::kInterpolationPeriod:
      if (sub == 0) { v = 2; size = 1; return 0; }
      if (sub == 1) { v = ip_value_; size = 1; return 0; }
      if (sub == 2) { v = static_cast<std::uint8_t>(ip_exponent_); size = 1; return 0; }
      return co::kAbortNoSub;
    default: return co::kAbortNoObject;
  }
}

bool VirtualDrive::readObject(std::uint16_t index, std::uint8_t sub, std::uint32_t& value) const noexcept {
  int size = 0;
  return sdoRead(index, sub, value, size) == 0;
}

std::uint32_t VirtualDrive::writePdoComm(Pdo& p, std::uint8_t sub, std::uint32_t value) noexcept {
  if (sub == 1) {
    const bool was_valid = (p.cob & co::kPdoInvalid) == 0, valid = (value & co::kPdoInvalid) == 0;
    if ((value & 0x20000000u) != 0) return co::kAbortRange;  // bit 29: 29-bit COB-IDs, not supported
    if (was_valid && valid && (value & CAN_SFF_MASK) != (p.cob & CAN_SFF_MASK)) return co::kAbortRange;
    p.cob = value;
    p.sync_counter = 0;
    p.last_sent_hash = 0;
    return 0;
  }
  if (sub == 2) {
    if (value > 255 || (value > 240 && value < 254)) return co::kAbortRange;
    p.type = static_cast<std::uint8_t>(value);
    p.sync_counter = 0;
    return 0;
  }
  return sub == 0 ? co::kAbortReadOnly : co::kAbortNoSub;
}

std::uint32_t VirtualDrive::writePdoMap(Pdo& p, bool rx, std::uint8_t sub, std::uint32_t value) noexcept {
  if ((p.cob & co::kPdoInvalid) == 0) return co::kAbortState;  // CiA 301: disable the PDO first
  if (sub == 0) {
    if (value > 8) return co::kAbortRange;
    int bits = 0;
    for (std::uint32_t e = 0; e < value; ++e) {
      if (!mappable(p.map[e], rx)) return co::kAbortNotMappable;
      bits += static_cast<int>(p.map[e] & 0xFF);
    }
    if (bits > 64) return co::kAbortPdoLength;
    p.count = static_cast<std::uint8_t>(value);
    return 0;
  }
  if (sub > 8) return co::kAbortNoSub;
  if (p.count != 0) return co::kAbortState;  // sub 0 must be 0 while entries change
  if (!mappable(value, rx)) return co::kAbortNotMappable;
  p.map[sub - 1u] = value;
  return 0;
}

std::uint32_t VirtualDrive::sdoWrite(std::uint16_t index, std::uint8_t sub, std::uint32_t value, int size,
                                     Outbox& out) noexcept {
  // Size check against the object's type (when the request gives one).
  std::uint32_t cur = 0;
  int want = 0;
  if (const std::uint32_t a = sdoRead(index, sub, cur, want); a != 0) return a;
  if (size != 0 && size != want) return co::kAbortLength;
  if (index >= od::kRpdoComm && index < od::kRpdoComm + 4) return writePdoComm(rpdo_[index - od::kRpdoComm], sub, value);
  if (index >= od::kTpdoComm && index < od::kTpdoComm + 4) return writePdoComm(tpdo_[index - od::kTpdoComm], sub, value);
  if (index >= od::kRpdoMap && index < od::kRpdoMap + 4) return writePdoMap(rpdo_[index - od::kRpdoMap], true, sub, value);
  if (index >= od::kTpdoMap && index < od::kTpdoMap + 4) return writePdoMap(tpdo_[index - od::kTpdoMap], false, sub, value);
  switch (index) {
    case od::kCyclePeriod: cycle_period_us_ = value; return 0;
    case od::kHeartbeatTime:
      heartbeat_ms_ = static_cast<std::uint16_t>(value);
      next_heartbeat_ns_ = now_ns_ + static_cast<std::int64_t>(heartbeat_ms_) * 1'000'000;
      return 0;
    case od::kControlword: applyControlword(static_cast<std::uint16_t>(value), out); return 0;
    case od::kModesOfOperation: {
      const auto m = static_cast<std::int8_t>(value);
      if (m != 1 && m != od::kModeCsp) return co::kAbortRange;  // profile position and CSP only
      mode_ = m;
      return 0;
    }
    case od::kFollowingErrorWindow: following_window_ = value; return 0;
    case od::kTargetPosition: target_ = static_cast<std::int32_t>(value); return 0;
    case od::kSoftwareLimits:
      if (sub == 1) { limit_min_ = static_cast<std::int32_t>(value); return 0; }
      if (sub == 2) { limit_max_ = static_cast<std::int32_t>(value); return 0; }
      return co::kAbortReadOnly;
    case od::kInterpolationPeriod:
      if (sub == 1) { ip_value_ = static_cast<std::uint8_t>(value); return 0; }
      if (sub == 2) {
        const auto e = static_cast<std::int8_t>(value);
        if (e > 0 || e < -9) return co::kAbortRange;
        ip_exponent_ = e;
        return 0;
      }
      return co::kAbortReadOnly;
    default: return co::kAbortReadOnly;  // device type, error register, statusword, actual values
  }
}

}  // namespace hrp2::can::vdrive
