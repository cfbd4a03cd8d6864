// tests/hal/base_source_test.cpp — WithBaseSource: the joints from one
// backend (here the built-in model), the base slot from a source beside it.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "hal/base_source.h"
#include "hal/model_backend.h"

namespace hrp2::hal {
namespace {

class FakeImu final : public BaseSource {
 public:
  std::string_view name() const noexcept override { return "fake-imu"; }
  Status open() override { return fail_open ? makeError("no device") : Status::Ok(); }
  bool read(BaseState& out, std::int64_t& stamp_ns) noexcept override {
    if (gone) return false;
    out = sample;
    stamp_ns = stamp;
    return true;
  }
  BaseState sample;
  std::int64_t stamp = 0;
  bool gone = false, fail_open = false;
};

struct Rig {
  rt::SimClock clock{1'000'000'000};
  FakeImu* imu = nullptr;
  std::unique_ptr<WithBaseSource> b;
  Rig() {
    auto joints = makeModelBackend("", BackendContext{&clock, 5'000'000});
    EXPECT_TRUE(joints.ok());
    auto src = std::make_unique<FakeImu>();
    imu = src.get();
    imu->sample.has_orientation = true;
    imu->sample.quat = {0.9, 0.1, 0.0, 0.0};
    imu->sample.gyro = {0.1, 0.2, 0.3};
    imu->stamp = clock.nowNs();
    b = std::make_unique<WithBaseSource>(std::move(joints.value()), std::move(src), clock, 100.0);
  }
};

TEST(WithBaseSource, FillsTheBaseSlotAndPassesJointsAndCommandsThrough) {
  Rig r;
  EXPECT_EQ(r.b->name(), "model+base:fake-imu");
  ASSERT_TRUE(r.b->configure().ok());
  ASSERT_TRUE(r.b->activate().ok());
  EXPECT_EQ(r.b->joints().state(), Lifecycle::kActive);
  SensorFrame f;
  ASSERT_EQ(r.b->read(f), IoStatus::kOk);
  EXPECT_TRUE(f.base.has_orientation);
  EXPECT_DOUBLE_EQ(f.base.quat[1], 0.1);
  EXPECT_DOUBLE_EQ(f.base.gyro[2], 0.3);
  EXPECT_NEAR(f.joints.q[3], halfSittingJoints()[3], 1e-3);  // the model's joints, untouched
  JointCommand c;
  c.q = halfSittingJoints();
  EXPECT_EQ(r.b->write(c), IoStatus::kOk);
  ASSERT_TRUE(r.b->deactivate().ok());
  EXPECT_EQ(r.b->joints().state(), Lifecycle::kInactive);
  EXPECT_EQ(r.b->write(c), IoStatus::kNotActive);
}

TEST(WithBaseSource, AStaleOrVanishedSourceIsANamedFaultAndRecoverable) {
  Rig r;
  ASSERT_TRUE(r.b->configure().ok());
  ASSERT_TRUE(r.b->activate().ok());
  SensorFrame f;
  r.clock.sleepUntil(r.clock.nowNs() + 150'000'000);  // 150 ms since the last sample
  EXPECT_EQ(r.b->read(f), IoStatus::kFault);
  EXPECT_EQ(r.b->fault().cause, FaultCause::kNoResponse);
  EXPECT_EQ(r.b->fault().code, 150u);
  EXPECT_STREQ(r.b->fault().detail, "base source fake-imu: no sample for 100 ms");
  // Recover: the joints (still fine) go back to inactive with the wrapper.
  r.imu->stamp = r.clock.nowNs();
  ASSERT_TRUE(r.b->recover().ok());
  EXPECT_EQ(r.b->joints().state(), Lifecycle::kInactive);
  ASSERT_TRUE(r.b->activate().ok());
  EXPECT_EQ(r.b->read(f), IoStatus::kOk);
  r.imu->gone = true;
  EXPECT_EQ(r.b->read(f), IoStatus::kFault);
  EXPECT_STREQ(r.b->fault().detail, "base source fake-imu: gone");
}

TEST(WithBaseSource, AJointFaultIsPassedOnAsItIs) {
  Rig r;
  ASSERT_TRUE(r.b->configure().ok());
  ASSERT_TRUE(r.b->activate().ok());
  JointCommand c;
  c.q = halfSittingJoints();
  c.q[7] = std::nan("");
  EXPECT_EQ(r.b->write(c), IoStatus::kFault);
  EXPECT_EQ(r.b->fault().cause, FaultCause::kLimit);
  EXPECT_EQ(r.b->fault().joint, 7);
  EXPECT_EQ(r.b->joints().state(), Lifecycle::kError);
}

TEST(WithBaseSource, ASourceThatCannotOpenFailsConfigureNamingIt) {
  Rig r;
  r.imu->fail_open = true;
  Status st = r.b->configure();
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().message, "base source fake-imu: no device");
}

}  // namespace
}  // namespace hrp2::hal
