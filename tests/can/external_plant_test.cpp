// The virtual drives on a simulated robot (hrp2-vdrives --plant=shm):
// encoders in from the plant, targets out to it, and every drive in Fault
// when the plant goes. The plant is a fake hrp2-sim region in this process.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <optional>
#include <string>

#include "drivers/can/bus_layout.h"
#include "drivers/can/can_transport.h"
#include "drivers/can/canopen.h"
#include "drivers/can/vdrives/external_plant.h"
#include "drivers/simlink/shared_region.h"
#include "hal/robot_description.h"

namespace hrp2::can::vdrive {
namespace {

class ExternalPlantTest : public ::testing::Test {
 protected:
  ExternalPlantTest() {
    auto r = simlink::SharedRegion::create(name_);
    EXPECT_TRUE(r.ok());
    server_.emplace(std::move(r.value()));
    for (int j = 0; j < hal::kNumJoints; ++j) {
      out_.frame.joints.counts[static_cast<std::size_t>(j)] = 1000 + j;
      out_.frame.joints.qd[static_cast<std::size_t>(j)] = 0.01;
    }
    publish();
    server_->layout().ready.store(1);
    auto layout = layoutFromDescription();
    EXPECT_TRUE(layout.ok());
    for (int b = 0; b < layout->num_buses; ++b) {
      auto p = SeqpacketTransport::pair("ep" + std::to_string(b));
      EXPECT_TRUE(p.ok());
      masters_.push_back(std::move(p->first));
      buses_.push_back(std::make_unique<VirtualBus>(b, std::move(p->second), layout.value(), VirtualBusOptions{}));
      raw_.push_back(buses_.back().get());
    }
  }
  void publish() {
    out_.frame.stamp_ns = clock_.nowNs();
    server_->layout().exchange.publishOutput(out_);
  }

  std::string name_ = "/hrp2-test-vdrives-" + std::to_string(::getpid());
  rt::WallClock clock_;
  std::optional<simlink::SharedRegion> server_;
  simlink::PlantOutput out_;
  std::vector<std::unique_ptr<FrameTransport>> masters_;
  std::vector<std::unique_ptr<VirtualBus>> buses_;
  std::vector<VirtualBus*> raw_;
};

TEST_F(ExternalPlantTest, OnlyShmIsAPlant) {
  auto p = ExternalPlant::fromSpec("sim:scene=flat", clock_);
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.error().message.find("shm"), std::string::npos);
}

TEST_F(ExternalPlantTest, EncodersComeFromThePlantAndTargetsGoToIt) {
  auto p = ExternalPlant::fromSpec("shm:name=" + name_ + ",wait_s=1", clock_);
  ASSERT_TRUE(p.ok()) << p.error().message;
  ExternalPlant& plant = *p.value();
  plant.attach(raw_);
  plant.sense();
  for (VirtualBus* b : raw_) {
    for (const VirtualDrive& d : b->drives()) {
      EXPECT_TRUE(d.externalJoint());
      EXPECT_EQ(d.positionCounts(), 1000 + d.joint());
      const double cpr = hal::joints()[static_cast<std::size_t>(d.joint())].counts_per_rad;
      EXPECT_EQ(d.velocityCounts(), static_cast<std::int32_t>(std::lround(0.01 * cpr)));
    }
  }
  // Not enabled yet: each drive holds its power-on position (half-sitting).
  plant.command();
  const simlink::StampedCommand* c = server_->layout().exchange.takeCommand();
  ASSERT_NE(c, nullptr);
  const auto pose = hal::halfSittingJoints();
  for (int j = 0; j < hal::kNumJoints; ++j) {
    EXPECT_NEAR(c->cmd.q[static_cast<std::size_t>(j)], pose[static_cast<std::size_t>(j)], 1e-4) << j;
  }
  EXPECT_EQ(plant.frames(), 1u);
  EXPECT_FALSE(plant.faulted());
}

// A plant standing on its servos reports their targets: each drive starts
// holding its joint there (0x607A and the command to the plant), so the
// master that reads 0x607A enables it without moving the robot.
TEST_F(ExternalPlantTest, DrivesStartOnTheTargetsThePlantHolds) {
  for (int j = 0; j < hal::kNumJoints; ++j) out_.frame.joints.target[static_cast<std::size_t>(j)] = 0.01 * (j + 1);
  out_.frame.joints.has_target = true;
  publish();
  auto p = ExternalPlant::fromSpec("shm:name=" + name_ + ",wait_s=1", clock_);
  ASSERT_TRUE(p.ok()) << p.error().message;
  ExternalPlant& plant = *p.value();
  plant.attach(raw_);
  plant.command();
  const simlink::StampedCommand* c = server_->layout().exchange.takeCommand();
  ASSERT_NE(c, nullptr);
  for (int j = 0; j < hal::kNumJoints; ++j) {
    const double counts_rad = 1.0 / hal::joints()[static_cast<std::size_t>(j)].counts_per_rad;
    EXPECT_NEAR(c->cmd.q[static_cast<std::size_t>(j)], 0.01 * (j + 1), counts_rad) << j;
  }
  for (VirtualBus* b : raw_) {
    for (const VirtualDrive& d : b->drives()) {
      std::uint32_t v = 0;
      ASSERT_TRUE(d.readObject(0x607A, 0, v));
      EXPECT_EQ(static_cast<std::int32_t>(v), hal::radToCounts(d.joint(), 0.01 * (d.joint() + 1)));
    }
  }
}

TEST_F(ExternalPlantTest, AFallenPlantPutsEveryDriveInFaultWithASensorEmcy) {
  auto p = ExternalPlant::fromSpec("shm:name=" + name_ + ",wait_s=1", clock_);
  ASSERT_TRUE(p.ok()) << p.error().message;
  ExternalPlant& plant = *p.value();
  plant.attach(raw_);
  out_.health = 1;
  simlink::setFailure(out_, "base below 0.35 m");
  publish();
  plant.sense();
  EXPECT_TRUE(plant.faulted());
  // The drives go to Fault when their bus next steps, each with EMCY 0x7300.
  for (VirtualBus* b : raw_) b->step(clock_.nowNs());
  int emcy = 0;
  for (auto& m : masters_) {
    can_frame f{};
    std::int64_t stamp = 0;
    while (m->receive(f, stamp) == IoResult::kOk) {
      if ((f.can_id & 0x780) == 0x080 && co::getU16(f.data) == 0x7300) ++emcy;
    }
  }
  EXPECT_EQ(emcy, hal::kNumJoints);
  for (VirtualBus* b : raw_) {
    for (const VirtualDrive& d : b->drives()) EXPECT_EQ(d.state(), cia402::DriveState::kFault) << d.joint();
  }
}

}  // namespace
}  // namespace hrp2::can::vdrive
