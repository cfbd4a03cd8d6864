// drivers/can/cia402_master.h — the CANopen master for the HRP-2's 30 CiA 402
// joint drives, as a HAL backend (`--hal=can:...`).
//
// Owns the drives from NMT start-up to cyclic synchronous position:
//   configure()  NMT reset communication, wait for every boot-up, check the
//                device type (402), SDO-write the heartbeat producer time,
//                mode 8 (CSP), the interpolation period, the software
//                position limits (counts, from the HAL description) and the
//                PDO set, NMT start, then the state machine to Switched On;
//   activate()   targets = actual positions, then to Operation Enabled;
//   deactivate() back to Switched On;
//   recover()    fault reset (controlword 0x80 edge by SDO) on every drive,
//                then the whole configure sequence again.
// Each tick (RT path, called by the runtime's RT thread):
//   read()   drains every bus without blocking, decodes TPDO1 (statusword,
//            position), TPDO2 (velocity), heartbeats, EMCY and error frames,
//            supervises every drive, fills the SensorFrame (counts -> rad);
//   write()  sends RPDO1 (controlword, target counts) to every drive, then
//            SYNC on every bus. Outside the active state read() sends that
//            cycle itself, holding the last targets, so the drives keep SYNC.
// A drive that leaves `deadline` SYNCs unanswered, an EMCY, a heartbeat
// silent past its timeout, a statusword fault or a drive that left its
// state, and bus-off all raise the HAL fault naming the joint (or the bus)
// and the cause; bad frames are counted by kind in stats(). The RT path
// allocates nothing, takes no lock and never blocks. Lifecycle calls may
// run while the RT thread keeps calling read(): an atomic hand-over gives
// the buses to the lifecycle call, and read() returns kNotActive meanwhile.
// This unit knows nothing of policies and does not depend on MuJoCo.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "drivers/can/bus_layout.h"
#include "drivers/can/can_transport.h"
#include "drivers/can/canopen.h"
#include "drivers/can/cia402.h"
#include "hal/hal.h"
#include "rt/core/clock.h"

namespace hrp2::can {

struct MasterOptions {
  std::int64_t period_ns = 5'000'000;  // SYNC period = the control period
  int deadline_cycles = 2;        // consecutive SYNCs a drive may leave unanswered
  int heartbeat_ms = 100;         // producer heartbeat time written to each drive (0: off)
  int heartbeat_timeout_ms = 250; // consumer: a drive silent this long is lost
  int sdo_timeout_ms = 200;       // each SDO round
  int boot_timeout_ms = 3000;     // all boot-ups after NMT reset communication
  int state_timeout_ms = 1000;    // each walk of the drive state machine
  // Following error window (0x6065) written to every drive: a joint this far
  // from its target is a drive fault (EMCY 0x8611). The HRP-2's servos sag
  // under load and lag fast targets, so it is generous; 0 leaves the drive's own.
  double following_window_rad = 0.5;
  // The worst-case bus load is checked against bitrate * max_load when the
  // backend is created; bitrate 0 skips the check (virtual buses).
  double bitrate = 1'000'000;
  double max_load = 1.0;
};

// Counters, a snapshot. Each is a reason something was not used or a cycle
// was not perfect; none of them alone is a fault.
struct BusCounters {
  std::uint64_t frames_rx = 0, frames_tx = 0;
  std::uint32_t last_cycle_rx = 0, last_cycle_tx = 0;  // frames in the latest cycle
  std::uint64_t tx_would_block = 0;    // tx queue full (ENOBUFS/EAGAIN): frame dropped
  std::uint64_t error_frames = 0;      // CAN_ERR_FLAG frames of any kind
  std::uint64_t controller_errors = 0; // CAN_ERR_CRTL (warning/passive/overflow)
  std::uint64_t syncs = 0;
};
struct MasterCounters {
  std::uint64_t cycles = 0;            // read() calls that supervised the drives
  std::uint64_t late_replies = 0;      // a drive's TPDOs missing at the next read
  std::uint64_t malformed = 0;         // wrong DLC for the mapping, or not a CAN frame
  std::uint64_t unexpected = 0;        // unknown node, function code or stray SDO reply
  std::uint64_t emcy_resets = 0;       // EMCY 0x0000 (error reset)
  std::uint64_t clamped_targets = 0;   // targets outside the joint limits, clamped
  std::uint64_t drain_limit_hits = 0;  // more frames pending than one read takes
  std::uint64_t lifecycle_skips = 0;   // read()/write() while a lifecycle call held the buses
  int num_buses = 0;
  BusCounters bus[kMaxBuses];
};

class Cia402Master final : public hal::Backend {
 public:
  // Kept alive by the backend and destroyed before its transports (the
  // in-process virtual drives of `can:virtual`).
  class Attachment {
   public:
    virtual ~Attachment() = default;
  };

  // One transport per bus, in bus-id order (hal::JointInfo::can_bus).
  static Expected<std::unique_ptr<Cia402Master>> create(std::vector<std::unique_ptr<FrameTransport>> buses,
                                                        rt::Clock& clock, const MasterOptions& options);
  ~Cia402Master() override;

  std::string_view name() const noexcept override { return "can"; }
  MasterCounters counters() const noexcept;
  const BusLayout& layout() const noexcept { return layout_; }
  const MasterOptions& options() const noexcept { return opt_; }
  void attach(std::unique_ptr<Attachment> a) { attachment_ = std::move(a); }

 protected:
  Status onConfigure() override;
  Status onActivate() override;
  Status onDeactivate() override;
  Status onRecover() override;
  hal::IoStatus doRead(hal::SensorFrame& out) noexcept override;
  hal::IoStatus doWrite(const hal::JointCommand& cmd) noexcept override;

 private:
  enum class Phase : std::uint8_t { kDiscard, kStartup, kCyclic };

  struct DriveIo {
    std::uint16_t statusword = 0;
    std::int32_t position = 0;
    std::int32_t velocity = 0;
    std::uint64_t tpdo1_seq = 0;  // the bus's SYNC count when the last valid TPDO1 came
    std::uint64_t tpdo2_seq = 0;
    bool seen_tpdo = false;       // a valid TPDO1 since the last lifecycle call
    int misses = 0;
    std::int64_t heartbeat_ns = 0;
    co::NmtState nmt = co::NmtState::kBootUp;
    bool booted = false;
    std::uint16_t controlword = 0;
    std::int32_t target = 0;
    std::int32_t held = 0;          // the drive's own target position (0x607A) at configure
    bool held_valid = false;        // until the first enable after that configure
    std::uint8_t malformed_fn = 0;  // last malformed frame: function code >> 7, its DLC
    std::uint8_t malformed_len = 0;
    std::uint16_t last_emcy = 0;    // the latest EMCY code seen during a lifecycle call
    // The SDO reply slot of the round in progress (lifecycle only).
    bool sdo_waiting = false;
    bool sdo_done = false;
    std::uint16_t sdo_index = 0;
    std::uint8_t sdo_sub = 0;
    co::Sdo sdo_reply{};
  };
  struct BusIo {
    std::uint64_t sync_seq = 0;     // SYNCs sent
    std::uint64_t checked_seq = 0;  // the SYNC whose answers were last checked
    int tx_fail_cycles = 0;
  };
  struct Counter {
    std::atomic<std::uint64_t> v{0};
    void bump(std::uint64_t n = 1) noexcept { v.store(v.load(std::memory_order_relaxed) + n, std::memory_order_relaxed); }
    std::uint64_t get() const noexcept { return v.load(std::memory_order_relaxed); }
  };
  struct BusCounterAtoms {
    Counter frames_rx, frames_tx, tx_would_block, error_frames, controller_errors, syncs;
    std::atomic<std::uint32_t> last_rx{0}, last_tx{0};
  };
  struct SdoRequest {
    std::uint16_t index = 0;
    std::uint8_t sub = 0;
    bool upload = false;
    std::uint32_t value = 0;
    int size = 0;
  };
  class LifecycleHold;

  Cia402Master(std::vector<std::unique_ptr<FrameTransport>> buses, rt::Clock& clock, const MasterOptions& options,
               const BusLayout& layout);

  // RT path (also used by the lifecycle calls while they hold the buses).
  bool enterIo() noexcept;
  void leaveIo() noexcept;
  void drainAll(std::int64_t now, Phase phase) noexcept;
  void dispatch(int bus, const can_frame& f, std::int64_t now, Phase phase) noexcept;
  void onErrorFrame(int bus, const can_frame& f) noexcept;
  void onEmergency(int joint, const can_frame& f, Phase phase) noexcept;
  void onHeartbeat(int joint, const can_frame& f, std::int64_t now, Phase phase) noexcept;
  void noteMalformed(int joint, canid_t fn, std::uint8_t len) noexcept;
  void supervise(std::int64_t now) noexcept;
  void sendCycle() noexcept;
  void report(hal::FaultCause cause, int joint, std::uint32_t code, const char* detail) noexcept;
  void raisePending() noexcept;

  // Lifecycle (non-RT).
  Status startUp();
  Status bootAll();
  Status sdoRound(const char* what, const std::array<SdoRequest, hal::kNumJoints>& req,
                  std::array<std::uint32_t, hal::kNumJoints>* uploaded);
  Status configureDrives();
  Status walkTo(cia402::DriveState goal);
  Status faultResetAll();
  void sendNmt(co::NmtCommand cmd);
  void pumpFor(std::int64_t ns);
  bool pumpUntil(const std::function<bool()>& done, std::int64_t timeout_ns);
  Status takePending(const char* during);
  void armSupervision();
  std::string who(int joint) const;

  std::vector<std::unique_ptr<FrameTransport>> buses_;
  rt::Clock& clock_;
  MasterOptions opt_;
  BusLayout layout_;
  cia402::InterpolationPeriod interp_{};

  std::array<DriveIo, hal::kNumJoints> drive_{};
  std::array<BusIo, kMaxBuses> bus_{};
  bool supervising_ = false;

  // First problem seen since the last raise/take (RT-safe record).
  bool pending_ = false;
  hal::Fault pending_fault_{};

  // Lifecycle / RT hand-over (Dekker-style, sequentially consistent).
  std::atomic<bool> lifecycle_busy_{false};
  std::atomic<bool> rt_in_io_{false};

  Counter cycles_, late_, malformed_, unexpected_, emcy_resets_, clamped_, drain_hits_, skips_;
  std::array<BusCounterAtoms, kMaxBuses> bus_counters_{};

  std::unique_ptr<Attachment> attachment_;
};

// The filters the master's CAN_RAW sockets use: TPDO1, TPDO2, EMCY, SDO
// replies, heartbeats (standard frames only).
std::vector<CanFilter> masterReceiveFilters();

}  // namespace hrp2::can
