// tests/solver/task_test.cpp — task files: bad input gets one clear line
// naming file, line and field; phases switch by time and by condition;
// targets move at run time; a task built on the toy biped is solvable.
// Cost: < 1 s.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "offboard/cost/frame_terms.h"
#include "offboard/task/task_builder.h"
#include "solve_task.h"
#include "task_text.h"
#include "test_models.h"

namespace hrp2::task {
namespace {

constexpr const char* kToyTask = R"(task: toy_reach
description: reach with the toy biped's hand, balancing
model: {actuation: torque}
controls: {exclude: [waist]}
horizon: {knots: 10, dt: 0.02}
terminal_scale: 2
terms:
  - name: hand
    type: site_position
    site: hand
    target: [0.3, -0.2, 1.2]
    weight: 100
    norm: {type: smooth_l2, p: 0.05}
  - {name: right_foot, type: site_placement, site: rsole, orientation_scale: 0.3, weight: 300}
  - {name: balance, type: capture_point, support: [rsole, lsole], weight: 30}
  - {name: torso, type: upright, body: torso, weight: 10}
  - {name: velocity, type: joint_velocity, weight: 0.1}
  - {name: torque, type: control, reference: holding, weight: 0.0001}
phases:
  - {name: first, duration: 0.1, targets: {hand: [0.3, -0.2, 1.0]}}
  - {name: second, until: {term: hand, below: 0.05}, weights: {torso: 0}}
  - {name: last, targets: {hand: [0.1, -0.2, 1.3]}}
phase_lookahead: true
)";

using testing::loadToy;
using testing::replaced;
using testing::Toy;

// The message for a bad file: one line, the file, the line, the field.
void expectError(const std::string& yaml, const std::string& line, const std::string& field_or_reason) {
  testing::expectError(yaml, "tasks/toy.yaml", line, field_or_reason);
}

TEST(TaskFile, ParsesTheToyTask) {
  auto t = parseTaskText(kToyTask, "toy.yaml");
  ASSERT_TRUE(t) << t.error().message;
  EXPECT_EQ(t->name, "toy_reach");
  EXPECT_EQ(t->knots, 10);
  ASSERT_EQ(t->terms.size(), 6u);
  EXPECT_EQ(t->terms[0].norm.type, cost::NormKind::kSmoothL2);
  ASSERT_EQ(t->phases.size(), 3u);
  EXPECT_DOUBLE_EQ(t->phases[0].duration, 0.1);
  ASSERT_TRUE(t->phases[1].until);
  EXPECT_EQ(t->phases[1].until->term, "hand");
}

TEST(TaskFile, BadInputNamesFileLineAndField) {
  expectError(replaced(kToyTask, "weight: 100", "weight: heavy"), "12",
              "term 'hand', field 'weight': expected a number, got 'heavy'");
  expectError(replaced(kToyTask, "weight: 100", "weight: -1"), "12", "must not be negative");
  // Issue 12: .inf was taken for dt, weights and targets.
  expectError(replaced(kToyTask, "weight: 100", "weight: .inf"), "12", "expected a finite number, got '.inf'");
  expectError(replaced(kToyTask, "dt: 0.02", "dt: .inf"), "5", "expected a finite number, got '.inf'");
  expectError(replaced(kToyTask, "dt: 0.02", "dt: 1e999"), "5", "number");
  expectError(replaced(kToyTask, "target: [0.3, -0.2, 1.2]", "target: [0.3, -.Inf, 1.2]"), "11",
              "expected [x, y, z] in metres");
  expectError(replaced(kToyTask, "hand: [0.3, -0.2, 1.0]", "hand: [0.3, .nan, 1.0]"), "", "expected [x, y, z] in metres");
  expectError(replaced(kToyTask, "weight: 100", "wieght: 100"), "12", "field 'terms[0].wieght': unknown field");
  expectError(replaced(kToyTask, "    weight: 100\n", ""), "8", "term 'hand', field 'weight': missing");
  expectError(replaced(kToyTask, "target: [0.3, -0.2, 1.2]", "target: [0.3, -0.2]"), "11", "3 numbers");
  expectError(replaced(kToyTask, "type: site_position", "type: site_pos"), "9", "not one of");
  expectError(replaced(kToyTask, "knots: 10", "knots: 1000"), "5", "horizon.knots");
  expectError(replaced(kToyTask, "actuation: torque", "actuation: hydraulic"), "3", "model.actuation");
  expectError(replaced(kToyTask, "weights: {torso: 0}", "weights: {tors: 0}"), "21", "no term named 'tors'");
  expectError(replaced(kToyTask, "until: {term: hand, below: 0.05}", "until: {term: hand}"), "21", "needs 'term' and 'below'");
  expectError(replaced(kToyTask, "- {name: velocity", "- {name: velocity, name2: x"), "17", "unknown field");
  expectError(replaced(kToyTask, "terms:\n", "terms:\n  - [\n"), "", "YAML syntax");
  expectError("task: x\n", "1", "terms");
}

TEST(TaskFile, UnknownFileIsAClearError) {
  auto t = parseTaskFile("/nonexistent/task.yaml");
  ASSERT_FALSE(t);
  EXPECT_NE(t.error().message.find("/nonexistent/task.yaml"), std::string::npos);
}

TEST(TaskBuild, NamesTheModelObjectsItCannotFind) {
  Toy toy = loadToy();
  auto spec = parseTaskText(replaced(kToyTask, "site: rsole", "site: right_sole"), "tasks/toy.yaml");
  ASSERT_TRUE(spec);
  auto controls = buildControls(*spec, toy.model.get());
  ASSERT_TRUE(controls);
  auto task = buildTask(*spec, toy.model.get(), controls->nu());
  ASSERT_FALSE(task);
  EXPECT_NE(task.error().message.find("tasks/toy.yaml:14:"), std::string::npos) << task.error().message;
  EXPECT_NE(task.error().message.find("no site named 'right_sole'"), std::string::npos) << task.error().message;

  auto bad_controls = parseTaskText(replaced(kToyTask, "exclude: [waist]", "exclude: [neck]"), "tasks/toy.yaml");
  ASSERT_TRUE(bad_controls);
  auto c = buildControls(*bad_controls, toy.model.get());
  ASSERT_FALSE(c);
  EXPECT_NE(c.error().message.find("tasks/toy.yaml:4:"), std::string::npos) << c.error().message;
  EXPECT_NE(c.error().message.find("'neck'"), std::string::npos);
}

TEST(TaskBuild, PhasesSwitchByTimeAndConditionAndTargetsMove) {
  Toy toy = loadToy();
  const mjModel* m = toy.model.get();
  mjData* d = toy.data.get();
  auto spec = parseTaskText(kToyTask, "toy.yaml");
  ASSERT_TRUE(spec);
  auto controls = buildControls(*spec, m);
  ASSERT_TRUE(controls) << controls.error().message;
  EXPECT_EQ(controls->nu(), m->nu - 1);  // waist excluded
  auto built = buildTask(*spec, m, controls->nu());
  ASSERT_TRUE(built) << built.error().message;
  Task& task = **built;
  std::vector<double> u(static_cast<std::size_t>(controls->nu()), 1.5);
  task.start(m, d, 10.0, u.data());

  const int hand = task.costFunction().indexOf("hand");
  const int torso = task.costFunction().indexOf("torso");
  const int torque = task.costFunction().indexOf("torque");
  EXPECT_EQ(task.phaseDef(0).params[static_cast<std::size_t>(hand)].target[2], 1.0);
  EXPECT_EQ(task.phaseDef(1).params[static_cast<std::size_t>(torso)].weight, 0.0);
  EXPECT_EQ(task.phaseDef(0).params[static_cast<std::size_t>(torso)].weight, 10.0);
  EXPECT_EQ(task.phaseDef(0).params[static_cast<std::size_t>(torque)].ref, u);  // "holding"
  // Inside the horizon the duration-limited first phase hands over to the
  // second at t0 + 0.1; the condition-limited second one lasts.
  EXPECT_EQ(task.phaseAt(10.05), 0);
  EXPECT_EQ(task.phaseAt(10.1), 1);
  EXPECT_EQ(task.phaseAt(99.0), 1);
  EXPECT_FALSE(task.update(m, d, 10.05));
  EXPECT_TRUE(task.update(m, d, 10.12));
  EXPECT_EQ(task.phase(), 1);
  EXPECT_DOUBLE_EQ(task.phaseStart(), 10.1);
  // The condition: the hand within 5 cm of its target at the measured state.
  const int site = mj_name2id(m, mjOBJ_SITE, "hand");
  EXPECT_FALSE(task.update(m, d, 10.2));
  const std::array<double, 3> here = {d->site_xpos[3 * site], d->site_xpos[3 * site + 1], d->site_xpos[3 * site + 2] + 0.02};
  ASSERT_TRUE(task.setTarget("hand", here));
  EXPECT_TRUE(task.update(m, d, 10.3));
  EXPECT_EQ(task.phase(), 2);
  EXPECT_EQ(task.phaseDef(2).params[static_cast<std::size_t>(hand)].target, here);  // operator's target wins
  EXPECT_FALSE(task.setTarget("elbow", here));
  // Issue 12: a decoded target with a non-finite or absurd position reached
  // the cost; setTarget refuses it and keeps the one it had.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(task.setTarget("hand", {nan, 0.0, 1.0}));
  EXPECT_FALSE(task.setTarget("hand", {0.0, std::numeric_limits<double>::infinity(), 1.0}));
  auto far = task.setTarget("hand", {1e9, 0.0, 1.0});
  ASSERT_FALSE(far);
  EXPECT_NE(far.error().message.find("within 10"), std::string::npos) << far.error().message;
  EXPECT_EQ(task.phaseDef(2).params[static_cast<std::size_t>(hand)].target, here);
}

TEST(TaskBuild, WithoutLookaheadAPhaseChangeAppliesToTheWholeHorizonWhenItBegins) {
  Toy toy = loadToy();
  const mjModel* m = toy.model.get();
  mjData* d = toy.data.get();
  std::string yaml = kToyTask;
  yaml.replace(yaml.find("phase_lookahead: true"), 21, "phase_lookahead: false");
  auto spec = parseTaskText(yaml, "toy.yaml");
  ASSERT_TRUE(spec);
  auto controls = buildControls(*spec, m);
  auto task = buildTask(*spec, m, controls->nu());
  ASSERT_TRUE(task);
  std::vector<double> u(static_cast<std::size_t>(controls->nu()), 0.0);
  (*task)->start(m, d, 0.0, u.data());
  EXPECT_EQ((*task)->phaseAt(0.5), 0);  // past the first phase's 0.1 s: still phase 0 for the solver
  EXPECT_TRUE((*task)->update(m, d, 0.12));
  EXPECT_EQ((*task)->phaseAt(0.12), 1);
  EXPECT_EQ((*task)->phaseAt(5.0), 1);
}

TEST(TaskBuild, RateLimitedTargetsMoveFromTheSiteTowardsTheGoal) {
  Toy toy = loadToy();
  const mjModel* m = toy.model.get();
  mjData* d = toy.data.get();
  std::string yaml = kToyTask;
  yaml += "target_speed: 0.5\n";
  auto spec = parseTaskText(yaml, "toy.yaml");
  ASSERT_TRUE(spec) << spec.error().message;
  auto controls = buildControls(*spec, m);
  auto task = buildTask(*spec, m, controls->nu());
  ASSERT_TRUE(task);
  std::vector<double> u(static_cast<std::size_t>(controls->nu()), 0.0);
  (*task)->start(m, d, 0.0, u.data());
  const int hand = (*task)->costFunction().indexOf("hand");
  const int site = mj_name2id(m, mjOBJ_SITE, "hand");
  const std::array<double, 3> h = {d->site_xpos[3 * site], d->site_xpos[3 * site + 1], d->site_xpos[3 * site + 2]};
  const cost::TermParams& p = (*task)->phaseDef(0).params[static_cast<std::size_t>(hand)];
  const std::array<double, 3> goal = p.target;
  const double dist = std::sqrt((goal[0] - h[0]) * (goal[0] - h[0]) + (goal[1] - h[1]) * (goal[1] - h[1]) +
                                (goal[2] - h[2]) * (goal[2] - h[2]));
  ASSERT_GT(dist, 0.2);
  EXPECT_EQ(p.targetAt(0.0), h);  // starts at the site
  const std::array<double, 3> mid = p.targetAt(0.2);  // 0.1 m along the way
  double moved = 0;
  for (int i = 0; i < 3; ++i) moved += (mid[static_cast<std::size_t>(i)] - h[static_cast<std::size_t>(i)]) * (mid[static_cast<std::size_t>(i)] - h[static_cast<std::size_t>(i)]);
  EXPECT_NEAR(std::sqrt(moved), 0.1, 1e-9);
  EXPECT_EQ(p.targetAt(100.0), goal);
  // A new goal is approached from where the reference is, not from the site.
  (*task)->update(m, d, 0.2);
  ASSERT_TRUE((*task)->setTarget("hand", {h[0], h[1], h[2]}));
  EXPECT_EQ((*task)->phase(), 1);  // the first phase lasted 0.1 s
  const cost::TermParams& q = (*task)->phaseDef(1).params[static_cast<std::size_t>(hand)];
  EXPECT_EQ(q.targetAt(0.2), mid);
  EXPECT_EQ(q.targetAt(100.0), h);
}

TEST(TaskBuild, TheToyTaskIsSolvable) {
  Toy toy = loadToy();
  const mjModel* m = toy.model.get();
  mjData* d = toy.data.get();
  auto spec = parseTaskText(kToyTask, "toy.yaml");
  ASSERT_TRUE(spec);
  auto controls = buildControls(*spec, m);
  ASSERT_TRUE(controls);
  auto task = buildTask(*spec, m, controls->nu());
  ASSERT_TRUE(task);
  EXPECT_TRUE(testing::iterationsLowerTheCost(m, d, *controls, **task, spec->knots));
}

}  // namespace
}  // namespace hrp2::task
