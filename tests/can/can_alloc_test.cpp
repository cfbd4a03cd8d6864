// The RT path allocates nothing: read() and write() of the master, after
// warm-up, in the active state and in the error state (hold cycles), with
// the allocation counting linked in (the interposer, or a sanitizer's hooks).
#include <gtest/gtest.h>

#include "can_rig.h"
#include "rt/core/alloc_guard.h"

namespace hrp2::can {
namespace {
namespace ag = rt::alloc_guard;

TEST(CanRtPath, NoAllocationInReadOrWriteAfterWarmUp) {
  ASSERT_TRUE(ag::interposed()) << "the allocation counting is not linked: nothing would be measured";
  test::Rig rig;
  rig.bringUp();
  hal::JointCommand cmd;
  cmd.q = hal::halfSittingJoints();
  hal::SensorFrame frame;
  auto rtTick = [&](int i) {
    cmd.q[static_cast<std::size_t>(i % hal::kNumJoints)] += 1e-4;
    rig.clock().sleepUntil(rig.clock().nowNs() + rig.options().period_ns);
    {
      ag::RtSection rt;
      (void)rig.master().read(frame);
      (void)rig.master().write(cmd);
    }
    rig.stepDrives();  // the drives are not the RT path
  };
  for (int i = 0; i < 50; ++i) rtTick(i);
  const ag::Counts before = ag::counts();
  for (int i = 0; i < 1000; ++i) rtTick(i);
  const ag::Counts active = ag::counts();
  EXPECT_EQ(active.allocations, before.allocations);
  EXPECT_EQ(active.frees, before.frees);
  EXPECT_EQ(rig.master().state(), hal::Lifecycle::kActive) << rig.master().fault().detail;

  // A fault raised and the hold cycles after it: still nothing.
  rig.busOf(0).inject(0, vdrive::InjectedFault::kEmergency, 0x4310);
  rig.stepDrives();
  for (int i = 0; i < 100; ++i) rtTick(i);
  EXPECT_EQ(rig.master().state(), hal::Lifecycle::kError);
  EXPECT_EQ(rig.master().fault().cause, hal::FaultCause::kEmergency);
  const ag::Counts after = ag::counts();
  EXPECT_EQ(after.allocations, before.allocations);
  EXPECT_EQ(after.frees, before.frees);
}

}  // namespace
}  // namespace hrp2::can
