// tests/solver/step_plan_test.cpp — the HRP-2 plans a step from its schedule.
//
// The shipped step_to_reach task runs closed loop on its own planning
// model (closed_loop_states.h: each 25 ms cycle starts from the plan's own
// next state, one iteration, as hrp2-mpc) through its first step: the
// right sole lifts towards the swing height while the schedule has it
// swing, lands within 2 cm of the foothold the schedule planned at start,
// and the left sole, in contact throughout, stays within 1 cm. Cost: about
// 90 cycles of 32 knots, 10-20 s on two cores.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "closed_loop_states.h"
#include "offboard/solver/state_space.h"

namespace hrp2::task {
namespace {

TEST(StepPlan, TheRightFootSwingsOntoItsFootholdAndTheLeftStays) {
  bench::ClosedLoopRun run;
  run.task = "step_to_reach";
  run.seconds = 2.4;  // through the first step (1.3-2.1 s) and 0.3 s of both feet down
  run.sample_every = 0.025;
  double lift = 0, left_moved = 0, landing_error = -1;
  bool first = true;
  cost::Placement planned, left0;
  Status st = bench::runClosedLoop(run, 2, [&](TaskInstance& ti, solver::Ilqr& ilqr, double t) {
    const mjModel* m = ti.planning.model.get();
    mjData* d = ilqr.scratchData();
    solver::setState(m, d, ilqr.nominal().xAt(0));
    mj_fwdPosition(m, d);
    const ContactSchedule& s = ti.task->contactSchedule();
    const int rsole = mj_name2id(m, mjOBJ_SITE, "right_foot"), lsole = mj_name2id(m, mjOBJ_SITE, "left_foot");
    if (first) {  // the plan as it stood before the robot moved
      planned = s.phases[2].limbs[0].to;
      left0 = s.phases[0].limbs[1].from;
      first = false;
    }
    const double* r = d->site_xpos + 3 * rsole;
    const double* l = d->site_xpos + 3 * lsole;
    const int phase = ti.task->phaseAt(t);
    if (phase == 2) lift = std::max(lift, r[2] - planned.p[2]);
    left_moved = std::max(left_moved, std::hypot(l[0] - left0.p[0], l[1] - left0.p[1]));

    if (phase == 3) landing_error = std::hypot(r[0] - planned.p[0], r[1] - planned.p[1]);
  });
  ASSERT_TRUE(st) << st.error().message;
  EXPECT_GT(lift, 0.025) << "the swing (0.05 m) should lift the sole";
  ASSERT_GE(landing_error, 0) << "the run should reach the phase after the step";
  EXPECT_LT(landing_error, 0.02);
  EXPECT_LT(left_moved, 0.01);
}

}  // namespace
}  // namespace hrp2::task
