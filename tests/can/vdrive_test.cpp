// The virtual drive: NMT, SDO server rules, PDO mapping, the state machine
// and the joint behind it, as a master would see them on the bus.
#include <gtest/gtest.h>

#include <cmath>

#include "drivers/can/pdo_mapping.h"
#include "drivers/can/vdrives/virtual_drive.h"
#include "hal/hal.h"

namespace hrp2::can::vdrive {
namespace {
using cia402::DriveState;

class DriveBench : public ::testing::Test {
 protected:
  static constexpr int kJoint = 3;  // RLEG_JOINT3, node 4
  DriveBench() : d_(VirtualDriveConfig{kJoint, 4, 0.01, 0.5}) { d_.powerOn(0, out_); }

  // Sends a frame, returns what the drive answered.
  Outbox& send(const can_frame& f) {
    out_.clear();
    d_.handle(f, out_);
    return out_;
  }
  std::uint32_t sdoWrite(std::uint16_t index, std::uint8_t sub, std::uint32_t v, int size) {
    Outbox& o = send(co::sdoDownload(4, index, sub, v, size));
    EXPECT_EQ(o.size(), 1);
    const co::Sdo s = co::parseSdo(o[0], true);
    return s.kind == co::SdoKind::kAbort ? s.value : 0;
  }
  void csp() {  // what the master configures, by hand
    using namespace cia402;
    ASSERT_EQ(sdoWrite(kModesOfOperation, 0, kModeCsp, 1), 0u);
    ASSERT_EQ(sdoWrite(kRpdoComm, 1, co::kPdoInvalid | 0x204, 4), 0u);
    ASSERT_EQ(sdoWrite(kRpdoComm, 2, 1, 1), 0u);
    ASSERT_EQ(sdoWrite(kRpdoMap, 0, 0, 1), 0u);
    ASSERT_EQ(sdoWrite(kRpdoMap, 1, pdo::kRpdo1[0], 4), 0u);
    ASSERT_EQ(sdoWrite(kRpdoMap, 2, pdo::kRpdo1[1], 4), 0u);
    ASSERT_EQ(sdoWrite(kRpdoMap, 0, 2, 1), 0u);
    ASSERT_EQ(sdoWrite(kRpdoComm, 1, 0x204, 4), 0u);
    ASSERT_EQ(sdoWrite(kTpdoComm, 1, co::kPdoInvalid | 0x184, 4), 0u);
    ASSERT_EQ(sdoWrite(kTpdoComm, 2, 1, 1), 0u);
    ASSERT_EQ(sdoWrite(kTpdoMap, 0, 0, 1), 0u);
    ASSERT_EQ(sdoWrite(kTpdoMap, 1, pdo::kTpdo1[0], 4), 0u);
    ASSERT_EQ(sdoWrite(kTpdoMap, 2, pdo::kTpdo1[1], 4), 0u);
    ASSERT_EQ(sdoWrite(kTpdoMap, 0, 2, 1), 0u);
    ASSERT_EQ(sdoWrite(kTpdoComm, 1, 0x184, 4), 0u);
    ASSERT_EQ(sdoWrite(kTpdoComm + 1, 1, co::kPdoInvalid | 0x284, 4), 0u);  // TPDO2 off
    send(co::nmt(co::NmtCommand::kStart, 0));
    ASSERT_EQ(d_.nmt(), co::NmtState::kOperational);
  }
  Outbox& rpdo(std::uint16_t cw, std::int32_t target) {
    can_frame f = co::frame(0x204, 6);
    co::putU16(f.data, cw);
    co::putU32(f.data + 2, static_cast<std::uint32_t>(target));
    send(f);
    return send(co::sync());
  }

  VirtualDrive d_;
  Outbox out_;
};

TEST_F(DriveBench, BootsIntoPreOperationalWithABootUpMessage) {
  Outbox o;
  VirtualDrive d(VirtualDriveConfig{kJoint, 4, 0.01, 0.0});
  d.powerOn(0, o);
  ASSERT_EQ(o.size(), 1);
  EXPECT_EQ(o[0].can_id, 0x704u);
  EXPECT_EQ(o[0].data[0], 0x00);
  EXPECT_EQ(d.nmt(), co::NmtState::kPreOperational);
  EXPECT_EQ(d.state(), DriveState::kSwitchOnDisabled);
  // NMT to another node is not for it; to all nodes (0) is.
  Outbox& r = send(co::nmt(co::NmtCommand::kStart, 5));
  EXPECT_EQ(r.size(), 0);
  EXPECT_EQ(d_.nmt(), co::NmtState::kPreOperational);
  send(co::nmt(co::NmtCommand::kStart, 0));
  EXPECT_EQ(d_.nmt(), co::NmtState::kOperational);
  send(co::nmt(co::NmtCommand::kStop, 4));
  EXPECT_EQ(d_.nmt(), co::NmtState::kStopped);
  EXPECT_EQ(send(co::sdoUpload(4, 0x1000, 0)).size(), 0);  // a stopped node serves no SDO
  Outbox& boot = send(co::nmt(co::NmtCommand::kResetCommunication, 0));
  ASSERT_EQ(boot.size(), 1);
  EXPECT_EQ(boot[0].can_id, 0x704u);
}

TEST_F(DriveBench, SdoServerKeepsTheCia301Rules) {
  using namespace cia402;
  std::uint32_t v = 0;
  ASSERT_TRUE(d_.readObject(kDeviceType, 0, v));
  EXPECT_EQ(v & 0xFFFF, 402u);
  EXPECT_EQ(sdoWrite(kStatusword, 0, 0, 2), co::kAbortReadOnly);
  EXPECT_EQ(sdoWrite(0x2345, 0, 0, 4), co::kAbortNoObject);
  EXPECT_EQ(sdoWrite(kHeartbeatTime, 1, 0, 2), co::kAbortNoSub);
  EXPECT_EQ(sdoWrite(kHeartbeatTime, 0, 100, 4), co::kAbortLength);  // u16 written as 4 bytes
  EXPECT_EQ(sdoWrite(kModesOfOperation, 0, 3, 1), co::kAbortRange);  // profile velocity: not offered
  // Mapping may change only with the PDO disabled and sub 0 cleared.
  EXPECT_EQ(sdoWrite(kRpdoMap, 1, pdo::kRpdo1[0], 4), co::kAbortState);
  EXPECT_EQ(sdoWrite(kRpdoComm, 1, co::kPdoInvalid | 0x204, 4), 0u);
  EXPECT_EQ(sdoWrite(kRpdoMap, 1, pdo::kRpdo1[0], 4), co::kAbortState);  // sub 0 still 1
  EXPECT_EQ(sdoWrite(kRpdoMap, 0, 0, 1), 0u);
  EXPECT_EQ(sdoWrite(kRpdoMap, 1, co::mapEntry(kStatusword, 0, 16), 4), co::kAbortNotMappable);  // tx object
  EXPECT_EQ(sdoWrite(kRpdoMap, 1, co::mapEntry(kTargetPosition, 0, 32), 4), 0u);
  EXPECT_EQ(sdoWrite(kRpdoMap, 2, co::mapEntry(kTargetPosition, 0, 32), 4), 0u);
  EXPECT_EQ(sdoWrite(kRpdoMap, 3, co::mapEntry(kTargetPosition, 0, 32), 4), 0u);
  EXPECT_EQ(sdoWrite(kRpdoMap, 0, 3, 1), co::kAbortPdoLength);  // 96 bits > 64
  // A valid PDO's COB-ID cannot move.
  EXPECT_EQ(sdoWrite(kTpdoComm, 1, 0x199, 4), co::kAbortRange);
  EXPECT_EQ(sdoWrite(kTpdoComm, 2, 245, 1), co::kAbortRange);  // reserved transmission type
  // Segmented transfers are not offered: the command is refused, not ignored.
  can_frame seg = co::sdoUpload(4, 0x1008, 0);
  seg.data[0] = 0x21;
  Outbox& r = send(seg);
  ASSERT_EQ(r.size(), 1);
  EXPECT_EQ(co::parseSdo(r[0], true).value, co::kAbortCommand);
}

TEST_F(DriveBench, CspFollowsTheTargetThroughTheStateMachine) {
  csp();
  const std::int32_t p0 = d_.positionCounts();
  EXPECT_EQ(p0, hal::radToCounts(kJoint, 0.5));
  Outbox* o = &rpdo(cia402::kCwShutdown, p0);
  ASSERT_EQ(o->size(), 1);  // TPDO1 only: TPDO2 disabled
  EXPECT_EQ(cia402::decodeStatusword(co::getU16((*o)[0].data)), DriveState::kReadyToSwitchOn);
  o = &rpdo(cia402::kCwSwitchOn, p0);
  EXPECT_EQ(cia402::decodeStatusword(co::getU16((*o)[0].data)), DriveState::kSwitchedOn);
  o = &rpdo(cia402::kCwEnableOperation, p0);
  EXPECT_EQ(cia402::decodeStatusword(co::getU16((*o)[0].data)), DriveState::kOperationEnabled);
  EXPECT_NE(co::getU16((*o)[0].data) & cia402::kSwFollowingTarget, 0);
  const std::int32_t goal = p0 + hal::radToCounts(kJoint, 0.05);
  std::int32_t last = p0;
  for (int i = 0; i < 400; ++i) {
    o = &rpdo(cia402::kCwEnableOperation, goal);
    const std::int32_t pos = co::getI32((*o)[0].data + 2);
    EXPECT_GE(pos, last);  // a first-order approach: never past, never back
    EXPECT_LE(pos, goal);
    last = pos;
  }
  EXPECT_NEAR(last, goal, 2);
}

// Behind an external plant the drive reports the plant's encoder, does not
// move the joint itself, and passes the CSP target on only while enabled.
TEST_F(DriveBench, AnExternalJointReportsThePlantAndPassesTheTargetOn) {
  d_.setExternalJoint(true);
  csp();
  const std::int32_t p0 = d_.positionCounts();
  EXPECT_EQ(d_.commandedCounts(), p0);  // before enable: hold the power-on position
  const std::int32_t goal = p0 + hal::radToCounts(kJoint, 0.05);
  rpdo(cia402::kCwShutdown, goal);
  rpdo(cia402::kCwSwitchOn, goal);
  EXPECT_EQ(d_.commandedCounts(), p0);  // not enabled: the target does not pass
  d_.setMeasured(p0 + 7, 123);
  Outbox* o = &rpdo(cia402::kCwEnableOperation, goal);
  EXPECT_EQ(d_.commandedCounts(), goal);
  EXPECT_EQ(co::getI32((*o)[0].data + 2), p0 + 7);  // TPDO1: the plant's encoder, unmoved by the drive
  EXPECT_EQ(d_.velocityCounts(), 123);
  for (int i = 0; i < 10; ++i) o = &rpdo(cia402::kCwEnableOperation, goal);
  EXPECT_EQ(co::getI32((*o)[0].data + 2), p0 + 7);
  // Disabled again: the last target stays commanded (the brake holds).
  rpdo(cia402::kCwSwitchOn, goal + 50);
  EXPECT_EQ(d_.commandedCounts(), goal);
}

TEST_F(DriveBench, AJumpingTargetIsAFollowingErrorWithEmcy) {
  csp();
  const std::int32_t p0 = d_.positionCounts();
  rpdo(cia402::kCwShutdown, p0);
  rpdo(cia402::kCwSwitchOn, p0);
  rpdo(cia402::kCwEnableOperation, p0);
  Outbox& o = rpdo(cia402::kCwEnableOperation, p0 + hal::radToCounts(kJoint, 1.0));
  ASSERT_GE(o.size(), 2);
  EXPECT_EQ(o[0].can_id, 0x84u);  // EMCY first, then the TPDO showing the fault
  EXPECT_EQ(co::getU16(o[0].data), 0x8611);
  EXPECT_EQ(d_.state(), DriveState::kFault);
  // Fault reset: edge of bit 7, EMCY 0x0000 announces it.
  rpdo(cia402::kCwFaultReset, p0);
  EXPECT_EQ(d_.state(), DriveState::kSwitchOnDisabled);
  EXPECT_EQ(d_.faultResets(), 1u);
}

TEST_F(DriveBench, ShortRpdoIsALengthErrorNotApplied) {
  csp();
  can_frame f = co::frame(0x204, 2);
  co::putU16(f.data, cia402::kCwShutdown);
  Outbox& o = send(f);
  ASSERT_EQ(o.size(), 1);
  EXPECT_EQ(co::getU16(o[0].data), 0x8210);  // PDO not processed due to length error
  send(co::sync());
  EXPECT_EQ(d_.state(), DriveState::kSwitchOnDisabled);
}

TEST_F(DriveBench, HeartbeatProducerFollows0x1017) {
  Outbox o;
  d_.tick(50'000'000, o);
  EXPECT_EQ(o.size(), 0);  // off by default
  ASSERT_EQ(sdoWrite(cia402::kHeartbeatTime, 0, 20, 2), 0u);
  int beats = 0;
  for (std::int64_t t = 50'000'000; t <= 150'000'000; t += 1'000'000) {
    o.clear();
    d_.tick(t, o);
    beats += o.size();
  }
  EXPECT_EQ(beats, 5);  // every 20 ms over 100 ms
  d_.inject(InjectedFault::kHeartbeatLoss, 0, o);
  o.clear();
  for (std::int64_t t = 150'000'000; t <= 250'000'000; t += 1'000'000) d_.tick(t, o);
  EXPECT_EQ(o.size(), 0);
}

}  // namespace
}  // namespace hrp2::can::vdrive
