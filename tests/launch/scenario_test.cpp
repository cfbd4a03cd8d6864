// tests/launch/scenario_test.cpp — scenario files: every shipped one reads,
// errors name file, line and field, extends merges, schedules expand.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "offboard/scenario/scenario_flags.h"
#include "offboard/scenario/scenario_spec.h"

namespace {

using namespace hrp2::scenario;

std::string errorOf(const std::string& yaml, const ScenarioSpec* base = nullptr) {
  auto s = parseScenarioText(yaml, "/tmp/x/bad.yaml", base);
  return s ? std::string("(parsed)") : s.error().message;
}

TEST(ScenarioFile, EveryShippedScenarioReadsAndHasATaskAndADescription) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(HRP2_SCENARIO_DIR)) {
    if (e.path().extension() != ".yaml") continue;
    auto s = parseScenarioFile(e.path().string());
    ASSERT_TRUE(s) << s.error().message;
    EXPECT_EQ(s->name, e.path().stem().string()) << "the scenario's name is its file's";
    EXPECT_TRUE(std::filesystem::exists(s->task)) << s->task;
    EXPECT_FALSE(s->description.empty()) << e.path();
    auto sched = targetSchedule(*s);
    EXPECT_TRUE(sched) << (sched ? "" : sched.error().message);
    ++n;
  }
  EXPECT_GE(n, 13);
}

TEST(ScenarioFile, ErrorsNameTheFileTheLineAndTheField) {
  EXPECT_EQ(errorOf("scenario: a\ntask: whole_body_reaching\nduraton: 3\n"),
            "/tmp/x/bad.yaml:3: field 'duraton': unknown field (expected one of: clock, criteria, description, duration, "
            "extends, faults, lag_ms, robot, runtime, scenario, solver, targets, task, tau_ms, tracking)");
  EXPECT_EQ(errorOf("scenario: a\ntask: whole_body_reaching\nsolver: {reg_floor: -1}\n"),
            "/tmp/x/bad.yaml:3: field 'solver.reg_floor': must be in [0, 1e+06], got -1");
  EXPECT_EQ(errorOf("scenario: a\ntask: whole_body_reaching\nrobot: {path: wifi}\n"),
            "/tmp/x/bad.yaml:3: field 'robot.path': 'wifi' is not one of: can, shm, sim");
  EXPECT_EQ(errorOf("scenario: a\ntask: whole_body_reaching\nfaults:\n  - {kill_solver: {}}\n"),
            "/tmp/x/bad.yaml:4: field 'faults[0].kill_solver.at': missing");
  EXPECT_EQ(errorOf("scenario: a\ntask: whole_body_reaching\nfaults:\n  - {explode: {at: 1}}\n"),
            "/tmp/x/bad.yaml:4: field 'faults[0].explode': unknown field (expected one of: kill_solver, link_impairment, "
            "link_outage, pause_solver, push)");
  EXPECT_EQ(errorOf("scenario: a\ntask: whole_body_reaching\ncriteria: {unreachable: [right_hand]}\n"),
            "/tmp/x/bad.yaml:3: field 'criteria.unreachable': 'right_hand': expected NAME@T (the hold starting at task time T)");
  EXPECT_EQ(errorOf("scenario: a\ntask: whole_body_reaching\nrobot: {sim: {log: x.csv}}\n"),
            "/tmp/x/bad.yaml:3: field 'robot.sim.log': set by the scenario itself (robot.plant, the task's scene, the run's "
            "logs, the clock)");
  EXPECT_EQ(errorOf("scenario: a\n"), "/tmp/x/bad.yaml:1: field 'task': missing (a shipped task's name or a task file)");
  EXPECT_NE(errorOf("scenario: a\ntask: [\n").find("/tmp/x/bad.yaml:"), std::string::npos);
  EXPECT_EQ(errorOf("scenario: a\nextends: no_such_scenario\n").rfind("/tmp/x/bad.yaml:2: field 'extends': ", 0), 0u);
}

TEST(ScenarioFile, ExtendsKeepsTheBaseAndReplacesWhatItSets) {
  auto s = parseScenarioFile("pause_1000ms");
  ASSERT_TRUE(s) << s.error().message;
  auto base = parseScenarioFile("whole_body");
  ASSERT_TRUE(base);
  EXPECT_EQ(s->name, "pause_1000ms");
  EXPECT_EQ(s->task, base->task);
  EXPECT_EQ(s->duration_s, base->duration_s);
  EXPECT_EQ(s->targets.size(), base->targets.size());
  ASSERT_EQ(s->faults.size(), 1u);
  EXPECT_EQ(s->faults[0].kind, Fault::Kind::kLinkOutage);
  EXPECT_EQ(s->faults[0].ms, 1000);
  ASSERT_TRUE(s->criteria.outage);
  EXPECT_EQ(s->criteria.outage->expect, hrp2::judge::OutageExpect::kResume);
  // Maps merge key by key, lists replace.
  auto w = parseScenarioFile("fallback_whole_body_wallclock");
  ASSERT_TRUE(w) << w.error().message;
  EXPECT_EQ(w->clock, Clock::kWallclock);
  EXPECT_EQ(w->robot.plant, "realistic");
  EXPECT_EQ(w->robot.path, RobotPath::kSim);
  ASSERT_EQ(w->faults.size(), 2u);
  EXPECT_EQ(w->faults[1].at_s, 20);
  EXPECT_EQ(w->criteria.outage->expect, hrp2::judge::OutageExpect::kStand);
  EXPECT_TRUE(w->robot.model.ends_with("offboard/model/identified/realistic.yaml")) << w->robot.model;
  EXPECT_TRUE(std::filesystem::exists(w->robot.model)) << w->robot.model;
}

TEST(TargetSchedule, CirclesExpandToRoundedPointsAsTheSolverTakesThem) {
  auto s = parseScenarioFile("whole_body");
  ASSERT_TRUE(s);
  auto t = targetSchedule(*s);
  ASSERT_TRUE(t) << t.error().message;
  ASSERT_EQ(t->size(), 22u);  // the hold, then 21 points from 2.0 to 4.0 s every 0.1 s
  EXPECT_EQ((*t)[0].t, 0);
  EXPECT_EQ((*t)[0].p[2], 0.8);
  EXPECT_EQ((*t)[1].t, 2.0);
  EXPECT_EQ((*t)[1].p[1], -0.31);   // the lowest-y point: -0.25 - 0.06
  EXPECT_EQ((*t)[1].p[2], 0.85);
  EXPECT_EQ((*t)[2].t, 2.1);
  EXPECT_EQ((*t)[2].p[1], -0.3097);  // rounded to 0.1 mm
  EXPECT_EQ((*t)[21].t, 4.0);
  // A circle that ends 4 s before the run's end follows the duration.
  auto run = parseScenarioFile("run");
  ASSERT_TRUE(run);
  run->duration_s = 30;
  auto r = targetSchedule(*run);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->back().t, 26.0);
}

TEST(TargetSchedule, FromTaskTakesThePhasesTargetsAtTheirStartTimes) {
  auto s = parseScenarioFile("multi_contact");
  ASSERT_TRUE(s);
  auto t = targetSchedule(*s);
  ASSERT_TRUE(t) << t.error().message;
  ASSERT_EQ(t->size(), 4u);
  EXPECT_EQ((*t)[0].name, "right_hand");
  EXPECT_EQ((*t)[1].t, 1.5);
  EXPECT_EQ((*t)[1].p[2], 0.71);
  EXPECT_EQ((*t)[2].name, "left_hand");
  EXPECT_EQ((*t)[2].t, 3.0);
  EXPECT_EQ((*t)[3].t, 4.5);
  EXPECT_FALSE(s->send_targets);
}

TEST(TargetSchedule, APhaseThatEndsOnAConditionBeforeTimedTargetsIsAnError) {
  const std::string dir = testing::TempDir() + "/until_task";
  std::filesystem::create_directories(dir);
  {
    std::FILE* f = std::fopen((dir + "/t.yaml").c_str(), "w");
    std::fputs("task: t\nterms:\n  - {name: right_hand, type: site_position, site: right_hand, target: [0.3, -0.3, 0.8], weight: 1}\n"
               "phases:\n  - {name: press, until: {term: right_hand, below: 0.03}}\n  - {name: later, targets: {right_hand: [0.3, -0.3, 0.9]}}\n",
               f);
    std::fclose(f);
  }
  auto s = parseScenarioText("scenario: u\ntask: t.yaml\ntargets: {send: false, from_task: true}\n", dir + "/u.yaml");
  ASSERT_TRUE(s) << s.error().message;
  auto t = targetSchedule(*s);
  ASSERT_FALSE(t);
  EXPECT_NE(t.error().message.find("phase 'press'"), std::string::npos) << t.error().message;
  EXPECT_NE(t.error().message.find("phase 'later'"), std::string::npos) << t.error().message;
}

TEST(ScenarioFlags, SettingsBecomeTheirFlags) {
  KeyValues kv;
  setKey(kv, "reg_floor", "1");
  setKey(kv, "state_update", "false");
  setKey(kv, "estimate_lag", "true");
  setKey(kv, "reg_floor", "2");  // replaces, keeps its place
  EXPECT_EQ(flagArgs(solverFlags(), kv), (std::vector<std::string>{"--reg-floor=2", "--no-state-update", "--estimate-lag"}));
  KeyValues rt;
  setKey(rt, "auto_resume", "true");  // the default: no flag
  setKey(rt, "fallback", "half-sitting");
  EXPECT_EQ(flagArgs(runtimeFlags(), rt), (std::vector<std::string>{"--fallback=half-sitting"}));
  EXPECT_EQ(formatNumber(0.1), "0.1");
  EXPECT_EQ(formatNumber(40), "40");
  EXPECT_EQ(formatNumber(-0.3097), "-0.3097");
}

TEST(ScenarioFault, ACommandLineFaultReadsAsAScenarioEntry) {
  auto f = parseFaultText("{push: {at: 3, force: [160, 0, 0], duration: 0.2}}", "--fault");
  ASSERT_TRUE(f) << f.error().message;
  EXPECT_EQ(f->kind, Fault::Kind::kPush);
  EXPECT_EQ(f->force_n[0], 160);
  auto bad = parseFaultText("{link_impairment: {delay_ms: 10, jitter_ms: 20}}", "--fault");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("at most delay_ms"), std::string::npos) << bad.error().message;
}

}  // namespace
