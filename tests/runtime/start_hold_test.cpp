// tests/runtime: what the robot holds from its first tick (start_hold.h).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "rt/runtime/start_hold.h"

namespace hal = hrp2::hal;
namespace rt = hrp2::rt;

namespace {

hal::JointState standing() {
  hal::JointState j;
  j.q = hal::halfSittingJoints();
  j.target = j.q;
  for (std::size_t k = 0; k < j.q.size(); ++k) j.q[k] -= 0.004;  // the servos' deflection under load
  j.has_target = true;
  return j;
}

TEST(StartHold, HoldsTheDrivesTargetsWhereTheBackendReportsThem) {
  const hal::JointState j = standing();
  std::array<double, hal::kNumJoints> hold{};
  EXPECT_TRUE(rt::startHold(j, hold));
  EXPECT_EQ(hold, j.target);
}

TEST(StartHold, HoldsTheMeasuredPostureWithoutPlausibleTargets) {
  std::array<double, hal::kNumJoints> hold{};
  hal::JointState none = standing();
  none.has_target = false;
  EXPECT_FALSE(rt::startHold(none, hold));
  EXPECT_EQ(hold, none.q);
  hal::JointState nan = standing();
  nan.target[7] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(rt::startHold(nan, hold));
  EXPECT_EQ(hold, nan.q);
  hal::JointState far = standing();  // a corrupt report: a jump, never a deflection
  far.target[3] = far.q[3] + hal::kMaxServoDeflectionRad + 1e-6;
  EXPECT_FALSE(rt::startHold(far, hold));
  EXPECT_EQ(hold, far.q);
}

}  // namespace
