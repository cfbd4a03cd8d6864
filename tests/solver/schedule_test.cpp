// tests/solver/schedule_test.cpp — contact schedules in task files: the
// parser's errors (file, line, field), the defaults it fills in, the
// footholds resolved by their rules, the task handing each phase's plan
// to its terms, re-anchoring a landed foot (the HRP-2 planning a step:
// step_plan_test.cpp). Cost: < 1 s.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "offboard/cost/capture_point_term.h"
#include "offboard/cost/foothold_term.h"
#include "offboard/task/contact_schedule.h"
#include "offboard/task/task_builder.h"
#include "task_text.h"

namespace hrp2::task {
namespace {

// The toy biped steps its right foot 0.2 m forward and turns it 10
// degrees, then its left foot beside it.
constexpr const char* kStepTask = R"(task: toy_step
model: {actuation: torque}
horizon: {knots: 20, dt: 0.02}
contacts:
  right: {site: rsole}
  left: {site: lsole}
terms:
  - {name: right, type: foothold, orientation_scale: 0.3, weight: 300}
  - {name: left_foot, type: foothold, contact: left, weight: 300}
  - {name: balance, type: capture_point, support: schedule, weight: 30}
  - {name: torso, type: upright, body: torso, weight: 10}
  - {name: velocity, type: joint_velocity, weight: 0.1}
  - {name: torque, type: control, reference: holding, weight: 0.0001}
phases:
  - {name: shift, duration: 0.2, support: [left]}
  - name: step_right
    duration: 0.3
    swing: {right: {offset: [0.2, 0], height: 0.05, yaw_deg: 10}}
    support: [left]
    weights: {right: 1000}
  - {name: both, duration: 0.2}
  - name: step_left
    duration: 0.3
    swing: {left: {offset: [0, 0.18], from: right}}
  - {name: stand}
)";

using testing::loadToy;
using testing::replaced;
using testing::Toy;

void expectError(const std::string& yaml, const std::string& line, const std::string& what) {
  testing::expectError(yaml, "tasks/step.yaml", line, what);
}

TEST(ContactSchedule, ParsesAndFillsInEachPhasesContactsAndSupport) {
  auto t = parseTaskText(kStepTask, "step.yaml");
  ASSERT_TRUE(t) << t.error().message;
  ASSERT_EQ(t->contacts.size(), 2u);
  EXPECT_EQ(t->contacts[0].site, "rsole");
  EXPECT_TRUE(t->phase_lookahead);  // a schedule is planned ahead
  EXPECT_TRUE(t->terms[2].support_from_schedule);
  using V = std::vector<std::string>;
  EXPECT_EQ(*t->phases[0].contacts, (V{"right", "left"}));
  EXPECT_EQ(*t->phases[0].support, V{"left"});
  EXPECT_EQ(*t->phases[1].contacts, V{"left"});              // the swinging foot is not in contact
  EXPECT_EQ(*t->phases[2].contacts, (V{"right", "left"}));   // it landed
  EXPECT_EQ(*t->phases[2].support, (V{"right", "left"}));    // support: the contacts
  EXPECT_EQ(*t->phases[3].contacts, V{"right"});
  const SwingSpec& sw = t->phases[1].swings.at("right");
  EXPECT_EQ(sw.to.kind, FootholdRule::Kind::kOffset);
  EXPECT_FALSE(sw.to.has_z);
  EXPECT_DOUBLE_EQ(sw.yaw_deg, 10);
  EXPECT_EQ(t->phases[3].swings.at("left").to.from, "right");
  EXPECT_DOUBLE_EQ(t->phases[3].swings.at("left").height, 0.05);  // the default
}

TEST(ContactSchedule, BadScheduleNamesFileLineAndField) {
  expectError(replaced(kStepTask, "support: [left]}", "support: [lefty]}"), "15",
              "phase 'shift', field 'support': no contact named 'lefty' (contacts: right, left)");
  expectError(replaced(kStepTask, "swing: {right:", "swing: {rite:"), "18", "field 'swing.rite': no contact named 'rite'");
  expectError(replaced(kStepTask, "from: right}", "from: head}"), "", "field 'swing.left.from': no contact named 'head'");
  expectError(replaced(kStepTask, "    support: [left]\n    weights: {right: 1000}", "    contacts: [left, right]"), "",
              "'right' swings in this phase: it is not in contact");
  expectError(replaced(kStepTask, "{name: both, duration: 0.2}", "{name: both, duration: 0.2, contacts: [left], support: [right]}"),
              "21", "phase 'both', field 'support': 'right' is not in contact in this phase");
  expectError(replaced(kStepTask, "{name: both, duration: 0.2}", "{name: both, duration: 0.2, support: []}"), "21",
              "empty: the capture point follows the schedule");
  expectError(replaced(kStepTask, "    duration: 0.3\n    swing: {right", "    swing: {right"), "17",
              "a swing lands at its phase's end: the phase needs a duration");
  expectError(replaced(kStepTask, "    weights: {right: 1000}", "    until: {term: torso, below: 0.1}"), "20",
              "a phase with a swing ends at its duration, not on a condition");
  expectError(replaced(kStepTask, "offset: [0.2, 0]", "offset: [0.2, 0], at: [0.2, 0]"), "18",
              "needs one of 'at' (a world point) or 'offset' (from a foothold)");
  expectError(replaced(kStepTask, "offset: [0.2, 0], height: 0.05", "height: 0.05"), "18", "needs one of 'at'");
  expectError(replaced(kStepTask, "offset: [0, 0.18], from: right", "at: [0.2, 0.1], from: right"), "",
              "phase 'step_left', field 'swing.left.from': goes with 'offset', not 'at'");
  expectError(replaced(kStepTask, "offset: [0.2, 0]", "offset: [0.2]"), "18", "field 'swing.right.offset': expected [x, y] or [x, y, z] (2 or 3 numbers), got 1");
  expectError(replaced(kStepTask, "yaw_deg: 10", "yaw_deg: 120"), "18", "field 'swing.right.yaw_deg': must be within [-90, 90] degrees");
  expectError(replaced(kStepTask, "height: 0.05", "hieght: 0.05"), "18", "phase 'step_right', field 'swing.right.hieght': unknown field (expected one of: at, from, height, offset, yaw_deg)");
  expectError(replaced(kStepTask, "  left: {site: lsole}", "  left: {sight: lsole}"), "6", "field 'contacts.left.sight': unknown field");
  expectError(replaced(kStepTask, "  left: {site: lsole}", "  left: {}"), "6", "field 'contacts.left.site': missing");
  expectError(replaced(kStepTask, "model: {actuation: torque}", "model: {actuation: torque}\nphase_lookahead: false"), "3",
              "a task with contacts plans each knot in the phase of its time: must be true");
  // Without a contacts section the schedule's fields have nothing to name.
  std::string no_contacts = replaced(kStepTask, "contacts:\n  right: {site: rsole}\n  left: {site: lsole}\n", "");
  expectError(no_contacts, "", "needs the task's contacts section");
  expectError(replaced(no_contacts, "support: schedule", "support: [rsole]"), "", "field 'support': needs the task's contacts section");
  std::string cp_only = "task: t\nterms:\n  - {name: cp, type: capture_point, support: schedule, weight: 1}\n";
  expectError(cp_only, "3", "term 'cp', field 'support': 'schedule' needs the task's contacts section");
}

TEST(ContactSchedule, BuildingNamesTheLimbAndSiteItCannotFind) {
  Toy toy = loadToy();
  auto bad_limb = parseTaskText(replaced(kStepTask, "contact: left,", "contact: lft,"), "tasks/step.yaml");
  ASSERT_TRUE(bad_limb) << bad_limb.error().message;
  auto t = buildTask(*bad_limb, toy.model.get(), toy.model->nu);
  ASSERT_FALSE(t);
  EXPECT_NE(t.error().message.find("tasks/step.yaml:9: term 'left_foot', field 'contact': no contact named 'lft' in the task's contacts (right, left)"),
            std::string::npos)
      << t.error().message;
  auto bad_site = parseTaskText(replaced(kStepTask, "{site: lsole}", "{site: left_sole}"), "tasks/step.yaml");
  ASSERT_TRUE(bad_site);
  auto u = buildTask(*bad_site, toy.model.get(), toy.model->nu);
  ASSERT_FALSE(u);
  EXPECT_NE(u.error().message.find("tasks/step.yaml:"), std::string::npos) << u.error().message;
  EXPECT_NE(u.error().message.find("no site named 'left_sole'"), std::string::npos) << u.error().message;
}

cost::Placement at(double x, double y, double z, double yaw) {
  cost::Placement p;
  p.p = {x, y, z};
  const double c = std::cos(yaw), s = std::sin(yaw);
  p.R = {c, -s, 0, s, c, 0, 0, 0, 1};
  return p;
}

TEST(ContactSchedule, FootholdsFollowTheirRulesAndTheSupportCentresFollowTheFootholds) {
  auto t = parseTaskText(kStepTask, "step.yaml");
  ASSERT_TRUE(t);
  // The right foot starts turned 90 degrees: its offset is in its heading frame.
  const double q = M_PI / 2;
  ContactSchedule s = resolveContactSchedule(*t, {at(0, -0.1, 0.01, q), at(0, 0.1, 0.01, 0)});
  ASSERT_EQ(s.phases.size(), 5u);
  const auto& swing = s.phases[1].limbs[0];
  EXPECT_EQ(swing.mode, cost::ContactMode::kSwing);
  EXPECT_NEAR(swing.to.p[0], 0.0, 1e-12);
  EXPECT_NEAR(swing.to.p[1], 0.1, 1e-12);   // 0.2 forward along its heading (+y)
  EXPECT_NEAR(swing.to.p[2], 0.01, 1e-12);  // on the floor it left
  EXPECT_NEAR(heading(swing.to), q + 10 * M_PI / 180, 1e-12);
  EXPECT_DOUBLE_EQ(swing.height, 0.05);
  EXPECT_EQ(s.phases[1].limbs[1].mode, cost::ContactMode::kStance);
  EXPECT_EQ(s.phases[2].limbs[0].mode, cost::ContactMode::kStance);
  EXPECT_EQ(s.phases[2].limbs[0].from.p, swing.to.p);  // it stands where it landed
  // Support centres: the left sole alone, then both.
  EXPECT_DOUBLE_EQ(s.phases[0].support_centre[1], 0.1);
  EXPECT_NEAR(s.phases[2].support_centre[1], 0.1, 1e-12);
  EXPECT_NEAR(s.phases[2].support_centre[0], 0.0, 1e-12);
  // The left foot lands 0.18 to the left of the right one in the right
  // one's heading frame (q + 10 degrees).
  const auto& left = s.phases[3].limbs[1];
  const double h = q + 10 * M_PI / 180;
  EXPECT_NEAR(left.to.p[0], swing.to.p[0] - std::sin(h) * 0.18, 1e-12);
  EXPECT_NEAR(left.to.p[1], swing.to.p[1] + std::cos(h) * 0.18, 1e-12);
  EXPECT_NEAR(left.to.p[2], 0.01, 1e-12);
  EXPECT_NEAR(heading(left.to), 0.0, 1e-12);  // its own heading (yaw_deg 0)
  EXPECT_EQ(s.phases[4].limbs[1].mode, cost::ContactMode::kStance);
  // The planned placement through the swing: lift-off, straight up first,
  // the swing height midway, the foothold at the end.
  const PlannedLimb p0 = plannedAt(s, 1, 0, 1.0, 2.0, 1.0), p1 = plannedAt(s, 1, 0, 1.0, 2.0, 2.0);
  const PlannedLimb up = plannedAt(s, 1, 0, 1.0, 2.0, 1.0 + cost::FootholdTerm::kVertical);
  const PlannedLimb mid = plannedAt(s, 1, 0, 1.0, 2.0, 1.5);
  EXPECT_EQ(p0.at.p, s.phases[1].limbs[0].from.p);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(p1.at.p[static_cast<std::size_t>(i)], swing.to.p[static_cast<std::size_t>(i)], 1e-12);
  EXPECT_NEAR(heading(p1.at), h, 1e-12);
  EXPECT_NEAR(up.at.p[0], 0.0, 1e-12);
  EXPECT_NEAR(up.at.p[1], -0.1, 1e-12);
  EXPECT_GT(up.at.p[2], 0.01);
  EXPECT_NEAR(mid.at.p[2], 0.01 + 0.05, 1e-12);
  EXPECT_NEAR(heading(mid.at), q + 5 * M_PI / 180, 1e-12);
  // A foot that lands elsewhere is held there, and the step after it is planned from there.
  const cost::Placement landed = landedAt(swing.to, at(0.03, 0.12, 0.05, q + 0.2));
  EXPECT_NEAR(landed.p[2], 0.01, 1e-12);  // the planned floor, not the height it was measured at
  EXPECT_NEAR(heading(landed), q + 0.2, 1e-12);
  reanchor(s, *t, 2, 0, landed);
  EXPECT_EQ(s.phases[2].limbs[0].from.p, landed.p);
  EXPECT_NEAR(s.phases[3].limbs[1].to.p[0], 0.03 - std::sin(q + 0.2) * 0.18, 1e-12);
  EXPECT_NEAR(s.phases[2].support_centre[0], 0.015, 1e-12);
  EXPECT_EQ(s.phases[1].limbs[0].to.p, swing.to.p);  // the phase that ended keeps its plan
}

struct ToyStep {
  Toy toy;
  TaskSpec spec;
  solver::ControlMap controls;
  std::unique_ptr<Task> task;
};

ToyStep startToyStep() {
  ToyStep ts;
  ts.toy = loadToy();
  const mjModel* m = ts.toy.model.get();
  mjData* d = ts.toy.data.get();
  mj_resetData(m, d);
  for (int i = 0; i < 25; ++i) mj_step(m, d);  // settle onto the floor
  d->time = 0;
  std::fill(d->qvel, d->qvel + m->nv, 0.0);
  mj_forward(m, d);
  auto spec = parseTaskText(kStepTask, "step.yaml");
  EXPECT_TRUE(spec) << spec.error().message;
  ts.spec = *spec;
  auto c = buildControls(ts.spec, m);
  EXPECT_TRUE(c);
  ts.controls = *c;
  auto t = buildTask(ts.spec, m, ts.controls.nu());
  EXPECT_TRUE(t) << t.error().message;
  ts.task = std::move(t.value());
  return ts;
}

TEST(ContactSchedule, TheTaskGivesEachPhasesPlanToItsTermsAndAnchorsALandedFoot) {
  ToyStep ts = startToyStep();
  const mjModel* m = ts.toy.model.get();
  mjData* d = ts.toy.data.get();
  std::vector<double> u(static_cast<std::size_t>(ts.controls.nu()), 0.0);
  Task& task = *ts.task;
  task.start(m, d, 0.0, u.data());
  const int right = task.costFunction().indexOf("right");
  const int balance = task.costFunction().indexOf("balance");
  const int rsole = mj_name2id(m, mjOBJ_SITE, "rsole"), lsole = mj_name2id(m, mjOBJ_SITE, "lsole");
  const auto& sched = task.contactSchedule();
  ASSERT_EQ(sched.limbs.size(), 2u);
  EXPECT_DOUBLE_EQ(sched.phases[0].limbs[0].from.p[0], d->site_xpos[3 * rsole]);  // from where the foot is
  // Phase spans (a swing's progress) and each phase's plan in its parameters.
  const cost::TermParams& sp = task.phaseDef(1).term(right);
  EXPECT_DOUBLE_EQ(sp.phase_t0, 0.2);
  EXPECT_DOUBLE_EQ(sp.phase_t1, 0.5);
  EXPECT_EQ(sp.ref[0], static_cast<double>(cost::ContactMode::kSwing));
  EXPECT_DOUBLE_EQ(sp.ref[13], d->site_xpos[3 * rsole] + 0.2 * std::cos(heading(sched.phases[0].limbs[0].from)));
  EXPECT_DOUBLE_EQ(task.phaseDef(0).term(balance).target[1], d->site_xpos[3 * lsole + 1]);  // over the left sole
  EXPECT_EQ(task.phaseAt(0.3), 1);  // a schedule looks ahead
  const PlannedLimb mid = task.plannedContact(0, 0.35);
  EXPECT_NEAR(mid.at.p[2], d->site_xpos[3 * rsole + 2] + 0.05, 1e-9);
  // The step ends with the foot 3 cm short of its foothold and still 2 cm
  // up: its planned foothold stands until it is measured down (1 cm); then it is
  // held there, and the left foot's step is planned beside it.
  EXPECT_FALSE(task.update(m, d, 0.1));
  EXPECT_TRUE(task.update(m, d, 0.25));
  EXPECT_EQ(task.phase(), 1);
  const double planned_x = sched.phases[1].limbs[0].to.p[0];
  const double left_x = sched.phases[2].limbs[1].from.p[0];
  const double z0 = d->qpos[2];
  d->qpos[0] += planned_x - d->site_xpos[3 * rsole] - 0.03;  // the whole robot moved: the right sole 3 cm short
  d->qpos[2] += 0.02;
  mj_fwdPosition(m, d);
  EXPECT_TRUE(task.update(m, d, 0.51));
  EXPECT_EQ(task.phase(), 2);
  EXPECT_DOUBLE_EQ(sched.phases[2].limbs[0].from.p[0], planned_x);
  d->qpos[2] = z0;
  mj_fwdPosition(m, d);
  EXPECT_FALSE(task.update(m, d, 0.55));
  EXPECT_NEAR(sched.phases[2].limbs[0].from.p[0], planned_x - 0.03, 1e-9);
  EXPECT_NEAR(task.phaseDef(2).term(right).ref[13], planned_x - 0.03, 1e-9);
  EXPECT_NEAR(sched.phases[3].limbs[1].to.p[0], planned_x - 0.03 - 0.18 * std::sin(heading(sched.phases[2].limbs[0].from)),
              1e-9);
  EXPECT_NEAR(task.phaseDef(2).term(balance).target[0], 0.5 * (planned_x - 0.03 + left_x), 1e-9);  // the left's planned foothold
}

}  // namespace
}  // namespace hrp2::task
