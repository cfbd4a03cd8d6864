// drivers/can/master_lifecycle.cpp — the master's non-RT lifecycle calls:
// NMT start-up, SDO configuration rounds, walks of the CiA 402 state
// machine, fault reset. Each takes the buses from the RT path for its
// duration (LifecycleHold) and waits with poll(), never by busy-looping.
#include <poll.h>
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cerrno>
#include <thread>

#include "drivers/can/cia402_master.h"
#include "drivers/can/fixed_text.h"
#include "drivers/can/pdo_mapping.h"
#include "hal/robot_description.h"
#include "rt/core/index.h"

namespace hrp2::can {

using cia402::DriveState;

namespace {
// "A, B, C and 4 more": describe(j) of the first `shown` joints for which
// pick(j) holds, in joint order, then how many more there are.
template <class Pick, class Describe>
std::string jointList(int shown, Pick pick, Describe describe) {
  std::string out;
  int n = 0;
  for (int j = 0; j < hal::kNumJoints; ++j) {
    if (!pick(j)) continue;
    if (n++ < shown) out += (out.empty() ? "" : ", ") + describe(j);
  }
  if (n > shown) out += " and " + std::to_string(n - shown) + " more";
  return out;
}

// The target a drive is enabled on: the one it held at configure (0x607A)
// when that is a servo's deflection from its joint, else where the joint is.
std::int32_t enableTarget(int j, bool held_valid, std::int32_t held, std::int32_t position) {
  if (!held_valid) return position;
  const double gap = std::abs(hal::countsToRad(j, held) - hal::countsToRad(j, position));
  return gap <= hal::kMaxServoDeflectionRad ? held : position;
}
}  // namespace

// Gives the buses to a lifecycle call: sets the busy flag, then waits for the
// RT thread to leave read()/write() if it is inside. The RT side sets its
// flag before it checks ours (both sequentially consistent), so at most one
// side touches the buses at a time and the RT side never waits.
class Cia402Master::LifecycleHold {
 public:
  explicit LifecycleHold(Cia402Master& m) : m_(m) {
    m_.lifecycle_busy_.store(true, std::memory_order_seq_cst);
    while (m_.rt_in_io_.load(std::memory_order_seq_cst)) std::this_thread::sleep_for(std::chrono::microseconds(20));
    m_.supervising_ = false;
  }
  ~LifecycleHold() { m_.lifecycle_busy_.store(false, std::memory_order_seq_cst); }
  LifecycleHold(const LifecycleHold&) = delete;
  LifecycleHold& operator=(const LifecycleHold&) = delete;

 private:
  Cia402Master& m_;
};

std::string Cia402Master::who(int joint) const {
  const DriveAddress& a = rt::at(layout_.drive, joint);
  return std::string(hal::joint(joint).name) + " (" +
         rt::at(buses_, a.bus)->name() + " node " + std::to_string(a.node) + ")";
}

Status Cia402Master::takePending(const char* during) {
  if (!pending_) return Status::Ok();
  pending_ = false;
  return makeError(std::string("can: ") + during + ": " + pending_fault_.detail);
}

void Cia402Master::pumpFor(std::int64_t ns) {
  const std::int64_t end = rt::monotonicNowNs() + ns;
  std::array<pollfd, kMaxBuses> fds{};
  for (int b = 0; b < layout_.num_buses; ++b) rt::at(fds, b) = {rt::at(buses_, b)->fd(), POLLIN, 0};
  for (;;) {
    const std::int64_t left = end - rt::monotonicNowNs();
    if (left <= 0) break;
    timespec ts{static_cast<time_t>(left / rt::kNsPerSec), static_cast<long>(left % rt::kNsPerSec)};
    const int r = ::ppoll(fds.data(), static_cast<nfds_t>(layout_.num_buses), &ts, nullptr);
    if (r < 0 && errno != EINTR) break;
    if (r > 0) drainAll(clock_.nowNs(), Phase::kStartup);
  }
  drainAll(clock_.nowNs(), Phase::kStartup);
}

bool Cia402Master::pumpUntil(const std::function<bool()>& done, std::int64_t timeout_ns) {
  const std::int64_t end = rt::monotonicNowNs() + timeout_ns;
  drainAll(clock_.nowNs(), Phase::kStartup);
  while (!done()) {
    if (pending_ || rt::monotonicNowNs() >= end) return done();
    pumpFor(std::min<std::int64_t>(rt::kNsPerMs, end - rt::monotonicNowNs()));
  }
  return true;
}

void Cia402Master::sendNmt(co::NmtCommand cmd) {
  for (int b = 0; b < layout_.num_buses; ++b) {
    FrameTransport& t = *rt::at(buses_, b);
    const IoResult r = t.send(co::nmt(cmd, 0));
    if (r != IoResult::kOk) {
      FixedText<80> m;
      m << t.name() << ": NMT send failed: " << errnoName(t.lastErrno());
      report(hal::FaultCause::kTransport, -1, static_cast<std::uint32_t>(b), m.c_str());
    }
  }
}

Status Cia402Master::bootAll() {
  for (DriveIo& d : drive_) d.booted = false;
  sendNmt(co::NmtCommand::kResetCommunication);
  if (Status st = takePending("NMT reset communication"); !st) return st;
  const bool ok = pumpUntil(
      [&] { return std::all_of(drive_.begin(), drive_.end(), [](const DriveIo& d) { return d.booted; }); },
      static_cast<std::int64_t>(opt_.boot_timeout_ms) * rt::kNsPerMs);
  if (Status st = takePending("waiting for boot-up"); !st) return st;
  if (ok) return Status::Ok();
  const std::string missing =
      jointList(8, [&](int j) { return !rt::at(drive_, j).booted; }, [&](int j) { return who(j); });
  return makeError("can: no boot-up within " + std::to_string(opt_.boot_timeout_ms) +
                   " ms of NMT reset communication from " + missing);
}

Status Cia402Master::sdoRound(const char* what, const std::array<SdoRequest, hal::kNumJoints>& req,
                              std::array<std::uint32_t, hal::kNumJoints>* uploaded) {
  for (int j = 0; j < hal::kNumJoints; ++j) {
    const auto k = static_cast<std::size_t>(j);
    DriveIo& d = drive_[k];
    const SdoRequest& r = req[k];
    d.sdo_waiting = true;
    d.sdo_done = false;
    d.sdo_index = r.index;
    d.sdo_sub = r.sub;
    const std::uint8_t node = layout_.drive[k].node;
    const can_frame f = r.upload ? co::sdoUpload(node, r.index, r.sub) : co::sdoDownload(node, r.index, r.sub, r.value, r.size);
    FrameTransport& t = *rt::at(buses_, layout_.drive[k].bus);
    if (t.send(f) != IoResult::kOk) {
      for (DriveIo& x : drive_) x.sdo_waiting = false;
      return makeError("can: " + t.name() + ": sending SDO request for " + who(j) + " failed: " + errnoName(t.lastErrno()));
    }
  }
  pumpUntil([&] { return std::all_of(drive_.begin(), drive_.end(), [](const DriveIo& d) { return d.sdo_done; }); },
            static_cast<std::int64_t>(opt_.sdo_timeout_ms) * rt::kNsPerMs);
  for (DriveIo& x : drive_) x.sdo_waiting = false;
  if (Status st = takePending(what); !st) return st;

  char obj[24];
  std::snprintf(obj, sizeof obj, "0x%04X:%02X", req[0].index, req[0].sub);
  for (int j = 0; j < hal::kNumJoints; ++j) {
    const auto k = static_cast<std::size_t>(j);
    const DriveIo& d = drive_[k];
    if (!d.sdo_done) continue;  // named below, after any refusal
    const co::SdoKind want = req[k].upload ? co::SdoKind::kUploadOk : co::SdoKind::kDownloadOk;
    if (d.sdo_reply.kind == co::SdoKind::kAbort) {
      char code[16];
      std::snprintf(code, sizeof code, "0x%08X", d.sdo_reply.value);
      return makeError("can: " + who(j) + ": SDO abort " + code + " (" + std::string(co::sdoAbortText(d.sdo_reply.value)) +
                       ") " + (req[k].upload ? "reading " : "writing ") + obj + " (" + what + ")");
    }
    if (d.sdo_reply.kind != want) {
      return makeError("can: " + who(j) + ": unexpected SDO reply to " + obj + " (" + what + ")");
    }
    if (uploaded != nullptr) (*uploaded)[k] = d.sdo_reply.value;
  }
  const std::string silent =
      jointList(8, [&](int j) { return !rt::at(drive_, j).sdo_done; }, [&](int j) { return who(j); });
  if (!silent.empty()) {
    return makeError("can: no SDO reply within " + std::to_string(opt_.sdo_timeout_ms) + " ms to " + obj + " (" + what +
                     ") from " + silent);
  }
  return Status::Ok();
}

Status Cia402Master::configureDrives() {
  using namespace cia402;
  std::array<SdoRequest, hal::kNumJoints> req{};
  std::array<std::uint32_t, hal::kNumJoints> got{};
  auto uploadAll = [&](std::uint16_t index, std::uint8_t sub) {
    for (auto& r : req) r = SdoRequest{index, sub, true, 0, 0};
  };

  uploadAll(kDeviceType, 0);
  if (Status st = sdoRound("device type", req, &got); !st) return st;
  for (int j = 0; j < hal::kNumJoints; ++j) {
    const std::uint32_t v = rt::at(got, j);
    if ((v & 0xFFFF) != kProfile402) {
      char t[16];
      std::snprintf(t, sizeof t, "0x%08X", v);
      return makeError("can: " + who(j) + " is not a CiA 402 drive (device type " + t + ")");
    }
  }

  // The writes, in the order CiA 301 requires for PDOs: disable the PDO
  // (COB-ID bit 31), clear its map, write the entries, set the count, enable.
  struct Item {
    const char* what;
    std::uint16_t index;
    std::uint8_t sub;
    int size;
    std::function<std::uint32_t(int joint, std::uint8_t node)> value;
  };
  const auto k = [](std::uint32_t v) { return [v](int, std::uint8_t) { return v; }; };
  const auto cob = [](canid_t base, bool valid) {
    return [base, valid](int, std::uint8_t node) {
      return static_cast<std::uint32_t>(base + node) | (valid ? 0u : co::kPdoInvalid);
    };
  };
  std::vector<Item> items = {
      {"heartbeat producer time", kHeartbeatTime, 0, 2, k(static_cast<std::uint32_t>(opt_.heartbeat_ms))},
      {"mode of operation = cyclic synchronous position", kModesOfOperation, 0, 1, k(static_cast<std::uint8_t>(kModeCsp))},
      {"interpolation period value", kInterpolationPeriod, 1, 1, k(interp_.value)},
      {"interpolation period exponent", kInterpolationPeriod, 2, 1, k(static_cast<std::uint8_t>(interp_.exponent))},
      {"communication cycle period", kCyclePeriod, 0, 4, k(static_cast<std::uint32_t>(opt_.period_ns / 1000))},
      {"software position limit (min)", kSoftwareLimits, 1, 4,
       [](int j, std::uint8_t) {
         return static_cast<std::uint32_t>(hal::radToCounts(j, hal::joint(j).lower_rad));
       }},
      {"software position limit (max)", kSoftwareLimits, 2, 4,
       [](int j, std::uint8_t) {
         return static_cast<std::uint32_t>(hal::radToCounts(j, hal::joint(j).upper_rad));
       }},
  };
  if (opt_.following_window_rad > 0) {
    const double w = opt_.following_window_rad;
    items.push_back({"following error window", kFollowingErrorWindow, 0, 4, [w](int j, std::uint8_t) {
                       return static_cast<std::uint32_t>(hal::radToCounts(j, w));
                     }});
  }
  auto addPdo = [&](bool rx, int num, canid_t base, const std::uint32_t* map, std::size_t n) {
    const std::uint16_t comm = static_cast<std::uint16_t>((rx ? kRpdoComm : kTpdoComm) + num - 1);
    const std::uint16_t mapi = static_cast<std::uint16_t>((rx ? kRpdoMap : kTpdoMap) + num - 1);
    const char* name = rx ? "RPDO" : "TPDO";
    items.push_back({name, comm, 1, 4, cob(base, false)});
    if (map == nullptr) return;  // left disabled
    items.push_back({name, comm, 2, 1, k(pdo::kSynchronousEverySync)});
    items.push_back({name, mapi, 0, 1, k(0)});
    for (std::size_t e = 0; e < n; ++e) items.push_back({name, mapi, static_cast<std::uint8_t>(e + 1), 4, k(map[e])});
    items.push_back({name, mapi, 0, 1, k(static_cast<std::uint32_t>(n))});
    items.push_back({name, comm, 1, 4, cob(base, true)});
  };
  addPdo(true, 1, co::kRpdo1, pdo::kRpdo1.data(), pdo::kRpdo1.size());
  addPdo(true, 2, co::kRpdo2, nullptr, 0);
  addPdo(true, 3, co::kRpdo3, nullptr, 0);
  addPdo(true, 4, co::kRpdo4, nullptr, 0);
  addPdo(false, 1, co::kTpdo1, pdo::kTpdo1.data(), pdo::kTpdo1.size());
  addPdo(false, 2, co::kTpdo2, pdo::kTpdo2.data(), pdo::kTpdo2.size());
  addPdo(false, 3, co::kTpdo3, nullptr, 0);
  addPdo(false, 4, co::kTpdo4, nullptr, 0);

  for (const Item& it : items) {
    for (int j = 0; j < hal::kNumJoints; ++j) {
      rt::at(req, j) =
          SdoRequest{it.index, it.sub, false, it.value(j, rt::at(layout_.drive, j).node), it.size};
    }
    if (Status st = sdoRound(it.what, req, nullptr); !st) return st;
  }

  // Where each drive holds its joint now: enabling keeps that target when
  // it is a servo's deflection from the joint (a robot standing on its
  // drives sits below their targets), else the target is the position.
  uploadAll(kTargetPosition, 0);
  if (Status st = sdoRound("target position", req, &got); !st) return st;
  for (int j = 0; j < hal::kNumJoints; ++j) {
    rt::at(drive_, j).held = static_cast<std::int32_t>(rt::at(got, j));
    rt::at(drive_, j).held_valid = true;
  }

  uploadAll(kModesDisplay, 0);
  if (Status st = sdoRound("modes of operation display", req, &got); !st) return st;
  for (int j = 0; j < hal::kNumJoints; ++j) {
    const auto mode = static_cast<std::int8_t>(rt::at(got, j) & 0xFF);
    if (mode != kModeCsp) {
      return makeError("can: " + who(j) + " reports mode " + std::to_string(mode) + " after being set to " +
                       std::to_string(kModeCsp) + " (cyclic synchronous position)");
    }
  }
  return Status::Ok();
}

Status Cia402Master::walkTo(DriveState goal) {
  std::array<std::uint64_t, kMaxBuses> start{};
  for (int b = 0; b < layout_.num_buses; ++b) rt::at(start, b) = rt::at(bus_, b).sync_seq;
  std::array<int, hal::kNumJoints> resets{};
  const std::int64_t end = rt::monotonicNowNs() + static_cast<std::int64_t>(opt_.state_timeout_ms) * rt::kNsPerMs;
  for (;;) {
    sendCycle();
    pumpFor(opt_.period_ns);
    if (Status st = takePending(cia402::toString(goal).data()); !st) return st;
    const auto answered = [&](int j) { return rt::at(drive_, j).tpdo1_seq > rt::at(start, layout_.address(j).bus); };
    bool all = true;
    for (int j = 0; j < hal::kNumJoints; ++j) {
      DriveIo& d = rt::at(drive_, j);
      if (!answered(j)) {  // no answer to our SYNC yet
        all = false;
        continue;
      }
      d.target = enableTarget(j, d.held_valid, d.held, d.position);  // enabling never jumps
      const DriveState s = cia402::decodeStatusword(d.statusword);
      if (s != goal) all = false;
      if (s == DriveState::kFault) {
        if ((d.controlword & cia402::kCwFaultReset) != 0) {
          d.controlword = cia402::kCwDisableVoltage;  // bit 7 low first: the reset is an edge
        } else if (++rt::at(resets, j) > 3) {
          std::string m = "can: " + who(j) + " stays in fault after 3 fault resets";
          if (d.last_emcy != 0) {
            char c[8];
            std::snprintf(c, sizeof c, "%04X", d.last_emcy);
            m += std::string(" (last EMCY 0x") + c + " " + std::string(co::emcyClass(d.last_emcy)) + ")";
          }
          return makeError(m);
        } else {
          d.controlword = cia402::kCwFaultReset;
        }
      } else {
        d.controlword = cia402::controlwordToward(s, goal);  // holds it there once s == goal
      }
    }
    if (all) return Status::Ok();
    if (rt::monotonicNowNs() >= end) {
      const auto state = [&](int j) { return cia402::decodeStatusword(rt::at(drive_, j).statusword); };
      const std::string stuck = jointList(
          6, [&](int j) { return !answered(j) || state(j) != goal; },
          [&](int j) {
            return who(j) + ": " + (answered(j) ? std::string(cia402::toString(state(j))) : "no TPDO1 after SYNC");
          });
      return makeError("can: drives not " + std::string(cia402::toString(goal)) + " within " +
                       std::to_string(opt_.state_timeout_ms) + " ms: " + stuck);
    }
  }
}

Status Cia402Master::faultResetAll() {
  std::array<SdoRequest, hal::kNumJoints> req{};
  for (auto& r : req) r = SdoRequest{cia402::kControlword, 0, false, cia402::kCwDisableVoltage, 2};
  if (Status st = sdoRound("fault reset (controlword 0x0000)", req, nullptr); !st) return st;
  for (auto& r : req) r.value = cia402::kCwFaultReset;
  if (Status st = sdoRound("fault reset (controlword 0x0080)", req, nullptr); !st) return st;
  for (DriveIo& d : drive_) d.controlword = cia402::kCwFaultReset;
  return Status::Ok();
}

void Cia402Master::armSupervision() {
  const std::int64_t now = clock_.nowNs();
  for (DriveIo& d : drive_) {
    d.misses = 0;
    d.heartbeat_ns = now;  // the consumer timer starts now
    d.malformed_fn = d.malformed_len = 0;
  }
  for (int b = 0; b < layout_.num_buses; ++b) {
    BusIo& bus = rt::at(bus_, b);
    bus.checked_seq = bus.sync_seq;
    bus.tx_fail_cycles = 0;
  }
  pending_ = false;
  supervising_ = true;
}

Status Cia402Master::startUp() {
  drainAll(clock_.nowNs(), Phase::kDiscard);  // whatever was queued before
  pending_ = false;
  for (DriveIo& d : drive_) {
    d.seen_tpdo = false;
    d.last_emcy = 0;
  }
  if (Status st = bootAll(); !st) return st;
  if (Status st = configureDrives(); !st) return st;
  sendNmt(co::NmtCommand::kStart);
  if (Status st = takePending("NMT start"); !st) return st;
  for (DriveIo& d : drive_) d.controlword = cia402::kCwDisableVoltage;
  if (Status st = walkTo(DriveState::kSwitchedOn); !st) return st;
  armSupervision();
  return Status::Ok();
}

Status Cia402Master::onConfigure() {
  LifecycleHold hold(*this);
  return startUp();
}

Status Cia402Master::onActivate() {
  LifecycleHold hold(*this);
  Status st = walkTo(DriveState::kOperationEnabled);
  if (!st) {
    (void)walkTo(DriveState::kSwitchedOn);  // leave none of them enabled
    armSupervision();
    return st;
  }
  // Enabled on what they held: a later enable without a new configure (after
  // a deactivate) starts on the joints' positions, never on that stale value.
  for (DriveIo& d : drive_) d.held_valid = false;
  armSupervision();
  return Status::Ok();
}

Status Cia402Master::onDeactivate() {
  LifecycleHold hold(*this);
  Status st = walkTo(DriveState::kSwitchedOn);
  armSupervision();
  return st;
}

Status Cia402Master::onRecover() {
  LifecycleHold hold(*this);
  pending_ = false;
  if (Status st = faultResetAll(); !st) return makeError(st.error().message + " (recover: fault reset)");
  if (Status st = startUp(); !st) return makeError(st.error().message + " (recover: start-up)");
  return Status::Ok();
}

}  // namespace hrp2::can
