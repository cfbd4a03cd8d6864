// drivers/can/master_cyclic.cpp — the master's per-tick work (RT path):
// drain and decode, supervise, fill the sensor frame, send RPDOs and SYNC.
// Allocation-free, lock-free, non-blocking, print-free.
#include <linux/can/error.h>

#include <algorithm>
#include <cmath>

#include "drivers/can/cia402_master.h"
#include "drivers/can/fixed_text.h"
#include "drivers/can/pdo_mapping.h"
#include "hal/robot_description.h"
#include "rt/core/index.h"

namespace hrp2::can {
namespace {
constexpr int kDrainLimit = 512;  // frames per bus per read(); the rest wait a tick
using Text = FixedText<sizeof(hal::Fault::detail)>;

const char* functionName(canid_t fn) noexcept {
  switch (fn) {
    case co::kTpdo1: return "TPDO1";
    case co::kTpdo2: return "TPDO2";
    case co::kEmcy: return "EMCY";
    case co::kHeartbeat: return "heartbeat";
    case co::kSdoTx: return "SDO reply";
    default: return "frame";
  }
}
}  // namespace

bool Cia402Master::enterIo() noexcept {
  rt_in_io_.store(true, std::memory_order_seq_cst);
  if (lifecycle_busy_.load(std::memory_order_seq_cst)) {
    rt_in_io_.store(false, std::memory_order_release);
    skips_.bump();
    return false;
  }
  return true;
}

void Cia402Master::leaveIo() noexcept { rt_in_io_.store(false, std::memory_order_release); }

void Cia402Master::report(hal::FaultCause cause, int joint, std::uint32_t code, const char* detail) noexcept {
  if (pending_) return;  // the first problem is the one that names the cause
  pending_ = true;
  pending_fault_.cause = cause;
  pending_fault_.joint = joint;
  pending_fault_.code = code;
  std::size_t i = 0;
  for (; detail[i] != '\0' && i + 1 < sizeof pending_fault_.detail; ++i) pending_fault_.detail[i] = detail[i];
  pending_fault_.detail[i] = '\0';
}

void Cia402Master::raisePending() noexcept {
  if (!pending_) return;
  pending_ = false;
  raiseFault(pending_fault_.cause, pending_fault_.joint, pending_fault_.code, pending_fault_.detail);
}

void Cia402Master::drainAll(std::int64_t now, Phase phase) noexcept {
  for (int b = 0; b < layout_.num_buses; ++b) {
    FrameTransport& t = *rt::at(buses_, b);
    BusCounterAtoms& bc = rt::at(bus_counters_, b);
    std::uint32_t n = 0;
    for (int k = 0; k < kDrainLimit; ++k) {
      can_frame f;
      std::int64_t stamp = 0;
      const IoResult r = t.receive(f, stamp);
      if (r == IoResult::kWouldBlock) break;
      if (r == IoResult::kOk) {
        ++n;
        if (phase != Phase::kDiscard) dispatch(b, f, now, phase);
        continue;
      }
      if (r == IoResult::kMalformed) {
        malformed_.bump();
        continue;
      }
      Text t2;
      if (r == IoResult::kClosed) {
        t2 << t.name() << ": the other end closed the transport";
      } else {
        t2 << t.name() << ": receive failed: " << errnoName(t.lastErrno());
      }
      report(hal::FaultCause::kTransport, -1, static_cast<std::uint32_t>(b), t2.c_str());
      break;
    }
    if (n == kDrainLimit) drain_hits_.bump();
    bc.frames_rx.bump(n);
    bc.last_rx.store(n, std::memory_order_relaxed);
  }
}

void Cia402Master::dispatch(int bus, const can_frame& f, std::int64_t now, Phase phase) noexcept {
  if ((f.can_id & CAN_ERR_FLAG) != 0) {
    onErrorFrame(bus, f);
    return;
  }
  if (!co::isStandardData(f)) {
    unexpected_.bump();
    return;
  }
  const canid_t fn = co::functionOf(f.can_id);
  const int j = layout_.jointAt(bus, co::nodeOf(f.can_id));
  if (j < 0) {  // a node we do not drive, NMT or SYNC from another master
    unexpected_.bump();
    return;
  }
  DriveIo& d = rt::at(drive_, j);
  const BusIo& b = rt::at(bus_, bus);
  switch (fn) {
    case co::kTpdo1:
      if (f.len != pdo::kTpdo1Len) return noteMalformed(j, fn, f.len);
      d.statusword = co::getU16(f.data);
      d.position = co::getI32(f.data + 2);
      d.tpdo1_seq = b.sync_seq;
      d.seen_tpdo = true;
      return;
    case co::kTpdo2:
      if (f.len != pdo::kTpdo2Len) return noteMalformed(j, fn, f.len);
      d.velocity = co::getI32(f.data);
      d.tpdo2_seq = b.sync_seq;
      return;
    case co::kEmcy:
      return onEmergency(j, f, phase);
    case co::kHeartbeat:
      return onHeartbeat(j, f, now, phase);
    case co::kSdoTx: {
      if (!d.sdo_waiting) {
        unexpected_.bump();
        return;
      }
      const co::Sdo s = co::parseSdo(f, /*from_server=*/true);
      if (s.index != d.sdo_index || s.sub != d.sdo_sub) {  // a late reply to an older request
        unexpected_.bump();
        return;
      }
      d.sdo_reply = s;
      d.sdo_done = true;
      d.sdo_waiting = false;
      return;
    }
    default:
      unexpected_.bump();
      return;
  }
}

void Cia402Master::noteMalformed(int joint, canid_t fn, std::uint8_t len) noexcept {
  malformed_.bump();
  DriveIo& d = rt::at(drive_, joint);
  d.malformed_fn = static_cast<std::uint8_t>(fn >> 7);
  d.malformed_len = len;
}

void Cia402Master::onErrorFrame(int bus, const can_frame& f) noexcept {
  BusCounterAtoms& bc = rt::at(bus_counters_, bus);
  bc.error_frames.bump();
  if ((f.can_id & CAN_ERR_CRTL) != 0) bc.controller_errors.bump();
  if ((f.can_id & CAN_ERR_BUSOFF) != 0) {
    Text t;
    t << rt::at(buses_, bus)->name() << " (bus " << bus << "): bus-off";
    report(hal::FaultCause::kBusOff, -1, static_cast<std::uint32_t>(bus), t.c_str());
  }
}

void Cia402Master::onEmergency(int joint, const can_frame& f, Phase phase) noexcept {
  if (phase != Phase::kCyclic) {
    // During start-up and recovery a drive may report its latched fault; the
    // state machine walk resets it or names it.
    rt::at(drive_, joint).last_emcy = f.len >= 2 ? co::getU16(f.data) : 0;
    return;
  }
  if (f.len < 2) {  // an EMCY without its code: still an emergency
    noteMalformed(joint, co::kEmcy, f.len);
    Text t;
    t << hal::joint(joint).name << ": EMCY without error code (dlc " << int{f.len} << ")";
    report(hal::FaultCause::kEmergency, joint, 0, t.c_str());
    return;
  }
  const std::uint16_t code = co::getU16(f.data);
  if (code == 0x0000) {  // error reset / no error: a drive leaving its fault
    emcy_resets_.bump();
    return;
  }
  const DriveAddress& a = layout_.address(joint);
  Text t;
  t << hal::joint(joint).name << " (" << rt::at(buses_, a.bus)->name() << " node " << int{a.node} << "): EMCY ";
  t.hex(code, 4) << " " << co::emcyClass(code);
  if (f.len >= 3) {
    t << ", register ";
    t.hex(f.data[2], 2);
  }
  report(hal::FaultCause::kEmergency, joint, code, t.c_str());
}

void Cia402Master::onHeartbeat(int joint, const can_frame& f, std::int64_t now, Phase phase) noexcept {
  if (f.len != 1) return noteMalformed(joint, co::kHeartbeat, f.len);
  DriveIo& d = rt::at(drive_, joint);
  const auto s = static_cast<co::NmtState>(f.data[0]);
  d.nmt = s;
  d.heartbeat_ns = now;
  if (s == co::NmtState::kBootUp) d.booted = true;
  if (phase == Phase::kCyclic && supervising_ && s != co::NmtState::kOperational) {
    Text t;
    t << hal::joint(joint).name << ": NMT state " << co::toString(s);
    if (s == co::NmtState::kBootUp) t << " (the drive restarted)";
    report(hal::FaultCause::kDriveFault, joint, f.data[0], t.c_str());
  }
}

void Cia402Master::supervise(std::int64_t now) noexcept {
  if (!supervising_) return;
  cycles_.bump();
  const bool active = state() == hal::Lifecycle::kActive;
  const std::int64_t hb_timeout = static_cast<std::int64_t>(opt_.heartbeat_timeout_ms) * rt::kNsPerMs;
  for (int b = 0; b < layout_.num_buses; ++b) {
    BusIo& bus = rt::at(bus_, b);
    const bool new_sync = bus.sync_seq > bus.checked_seq;
    bus.checked_seq = bus.sync_seq;
    for (const int j : layout_.jointsOn(b)) {
      DriveIo& d = rt::at(drive_, j);
      const std::string_view jname = hal::joint(j).name;
      if (new_sync) {
        if (d.tpdo1_seq >= bus.sync_seq && d.tpdo2_seq >= bus.sync_seq) {
          d.misses = 0;
        } else {
          late_.bump();
          if (++d.misses >= opt_.deadline_cycles) {
            Text t;
            t << jname << " (" << rt::at(buses_, b)->name() << " node " << int{layout_.address(j).node} << "): no "
              << (d.tpdo1_seq < bus.sync_seq ? "TPDO1" : "TPDO2") << " for " << d.misses << " SYNC";
            if (d.malformed_len != 0 || d.malformed_fn != 0) {
              t << "; malformed " << functionName(static_cast<canid_t>(d.malformed_fn) << 7) << " dlc "
                << int{d.malformed_len};
            }
            report(hal::FaultCause::kNoResponse, j, static_cast<std::uint32_t>(d.misses), t.c_str());
          }
        }
      }
      if (opt_.heartbeat_ms > 0 && now - d.heartbeat_ns > hb_timeout) {
        Text t;
        t << jname << ": no heartbeat for " << static_cast<long long>((now - d.heartbeat_ns) / rt::kNsPerMs)
          << " ms (timeout " << opt_.heartbeat_timeout_ms << " ms)";
        report(hal::FaultCause::kHeartbeatLost, j, 0, t.c_str());
      }
      if (!d.seen_tpdo || state() == hal::Lifecycle::kError) continue;
      const cia402::DriveState s = cia402::decodeStatusword(d.statusword);
      const cia402::DriveState want = active ? cia402::DriveState::kOperationEnabled : cia402::DriveState::kSwitchedOn;
      if (s != want) {
        Text t;
        t << jname << ": statusword ";
        t.hex(d.statusword, 4) << " (" << cia402::toString(s) << ", expected " << cia402::toString(want) << ")";
        report(hal::FaultCause::kDriveFault, j, d.statusword, t.c_str());
      }
    }
  }
}

void Cia402Master::sendCycle() noexcept {
  for (int b = 0; b < layout_.num_buses; ++b) {
    FrameTransport& t = *rt::at(buses_, b);
    BusCounterAtoms& bc = rt::at(bus_counters_, b);
    BusIo& bus = rt::at(bus_, b);
    std::uint32_t sent = 0;
    bool blocked = false, failed = false;
    auto push = [&](const can_frame& f) noexcept {
      if (failed) return false;
      const IoResult r = t.send(f);
      if (r == IoResult::kOk) {
        ++sent;
        return true;
      }
      if (r == IoResult::kWouldBlock) {
        bc.tx_would_block.bump();
        blocked = true;
      } else {
        failed = true;
        Text m;
        m << t.name() << ": send failed: "
          << (r == IoResult::kClosed ? "the other end closed the transport" : errnoName(t.lastErrno()));
        report(hal::FaultCause::kTransport, -1, static_cast<std::uint32_t>(b), m.c_str());
      }
      return false;
    };
    for (const int j : layout_.jointsOn(b)) {
      const DriveIo& d = rt::at(drive_, j);
      can_frame f = co::frame(co::kRpdo1 + layout_.address(j).node, pdo::kRpdo1Len);
      co::putU16(f.data, d.controlword);
      co::putU32(f.data + 2, static_cast<std::uint32_t>(d.target));
      push(f);
    }
    if (push(co::sync())) {
      ++bus.sync_seq;
      bc.syncs.bump();
      bus.tx_fail_cycles = 0;
    } else if (blocked && ++bus.tx_fail_cycles >= opt_.deadline_cycles) {
      Text m;
      m << t.name() << ": tx queue full for " << bus.tx_fail_cycles << " cycles (" << errnoName(t.lastErrno()) << ")";
      report(hal::FaultCause::kTransport, -1, static_cast<std::uint32_t>(b), m.c_str());
    }
    bc.frames_tx.bump(sent);
    bc.last_tx.store(sent, std::memory_order_relaxed);
  }
}

hal::IoStatus Cia402Master::doRead(hal::SensorFrame& out) noexcept {
  if (!enterIo()) return hal::IoStatus::kNotActive;
  const std::int64_t now = clock_.nowNs();
  drainAll(now, Phase::kCyclic);
  supervise(now);
  raisePending();
  out.stamp_ns = now;
  for (int j = 0; j < hal::kNumJoints; ++j) {
    const auto k = static_cast<std::size_t>(j);
    const DriveIo& d = drive_[k];
    out.joints.counts[k] = d.position;
    out.joints.q[k] = hal::countsToRad(j, d.position);
    out.joints.qd[k] = hal::countsToRad(j, d.velocity);  // counts/s -> rad/s
    out.joints.target[k] = hal::countsToRad(j, d.target);  // what the drive was last told to hold
  }
  out.joints.has_target = true;
  out.imu = hal::ImuSample{};  // no IMU and no F/T on these buses (--sensors brings them)
  out.ft = {};
  const hal::Lifecycle s = state();
  if (s != hal::Lifecycle::kActive) {
    // write() will be refused: keep the drives on SYNC holding their targets.
    if (s == hal::Lifecycle::kInactive) {
      for (DriveIo& d : drive_) d.target = d.position;  // switched on: no torque, follow
    }
    sendCycle();
    raisePending();
  }
  leaveIo();
  return hal::IoStatus::kOk;
}

hal::IoStatus Cia402Master::doWrite(const hal::JointCommand& cmd) noexcept {
  if (!enterIo()) return hal::IoStatus::kNotActive;
  const auto& J = hal::joints();
  const int bad = hal::firstNonFiniteTarget(cmd);
  if (bad >= 0) {
    // Keep every previous target: the drives hold them; the runtime sees the fault.
    Text t;
    t << hal::joint(bad).name << ": non-finite position target";
    report(hal::FaultCause::kLimit, bad, 0, t.c_str());
  } else {
    for (int j = 0; j < hal::kNumJoints; ++j) {
      const auto k = static_cast<std::size_t>(j);
      double q = cmd.q[k];
      if (q < J[k].lower_rad || q > J[k].upper_rad) {
        clamped_.bump();
        q = std::clamp(q, J[k].lower_rad, J[k].upper_rad);
      }
      drive_[k].target = hal::radToCounts(j, q);
      drive_[k].controlword = cia402::kCwEnableOperation;
    }
  }
  sendCycle();
  raisePending();
  leaveIo();
  return bad >= 0 ? hal::IoStatus::kFault : hal::IoStatus::kOk;
}

}  // namespace hrp2::can
