// tests/launch/launch_parts_test.cpp — what the launcher starts and how:
// the command lines of a run, DDS domain leases, child processes, and
// hrp2-launch stopped by SIGINT mid-run (it stops its children, reports
// their ends and exits 130).
#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "offboard/launch/child_process.h"
#include "offboard/launch/domain_lease.h"
#include "offboard/launch/run_matrix.h"
#include "offboard/launch/run_plan.h"
#include "offboard/scenario/scenario_flags.h"

namespace {

using namespace hrp2::launch;
namespace sc = hrp2::scenario;

Binaries fakeBinaries() {
  Binaries b;
  b.rt = "/bin/rt";
  b.mpc = "/bin/mpc";
  b.sim = "/bin/sim";
  b.vdrives = "/bin/vdrives";
  return b;
}

bool has(const std::vector<std::string>& argv, const std::string& a) {
  return std::find(argv.begin(), argv.end(), a) != argv.end();
}

RunRequest request(const std::string& scenario) {
  auto s = sc::parseScenarioFile(scenario);
  EXPECT_TRUE(s) << (s ? "" : s.error().message);
  RunRequest r;
  r.spec = *s;
  r.out_dir = "/tmp/run";
  return r;
}

TEST(RunPlan, LockstepInTheRuntimeIsOneSolverAndOneRuntimeOnTheLeasedDomain) {
  auto p = planRun(request("upper_body"), 181, fakeBinaries());
  ASSERT_TRUE(p) << p.error().message;
  ASSERT_EQ(p->before_robot.size(), 1u);
  const auto& mpc = p->before_robot[0].argv;
  EXPECT_EQ(mpc[0], "/bin/mpc");
  EXPECT_TRUE(has(mpc, "--link=dds:domain=181,config=loopback"));
  EXPECT_TRUE(has(mpc, "0.0400"));  // --lag: tau = the lockstep lag, 40 ms
  EXPECT_TRUE(has(mpc, "--reg-floor=1"));
  EXPECT_TRUE(has(mpc, "2.1:right_hand=0.3,-0.3097,0.9063"));  // the circle's second point, as --target takes it
  EXPECT_FALSE(has(mpc, "--estimate-lag"));
  const auto& rt = p->robot.argv;
  EXPECT_TRUE(has(rt, "--clock=lockstep"));
  EXPECT_TRUE(has(rt, "--hal=sim:mode=lockstep,scene=flat,log=/tmp/run/gt.csv"));
  EXPECT_TRUE(has(rt, "--lockstep-lag-ms=40"));
  EXPECT_TRUE(has(rt, "--duration=8"));
  EXPECT_EQ(p->judge.tags.front(), (std::pair<std::string, std::string>{"plant", "nominal"}));
  EXPECT_TRUE(p->judge.criteria.zero_overruns);
  EXPECT_TRUE(p->wait_for_path.empty());
}

TEST(RunPlan, OverCanThePlantTheDrivesAndTheSensorsAreStartedFirst) {
  RunRequest r = request("whole_body");
  r.spec.clock = sc::Clock::kWallclock;
  r.spec.robot.path = sc::RobotPath::kCan;
  r.spec.robot.plant = "realistic";
  r.gains_file = "/m/gains.yaml";
  auto p = planRun(r, 190, fakeBinaries());
  ASSERT_TRUE(p) << p.error().message;
  ASSERT_EQ(p->before_robot.size(), 3u);
  EXPECT_EQ(p->before_robot[1].name, "hrp2-sim");
  EXPECT_EQ(p->before_robot[2].name, "hrp2-vdrives");
  EXPECT_EQ(p->wait_for_path, "/tmp/run/can4.sock");
  EXPECT_TRUE(has(p->before_robot[0].argv, "--estimate-lag"));
  EXPECT_TRUE(has(p->before_robot[0].argv, "/m/gains.yaml"));
  bool can_hal = false, sensors = false;
  for (const auto& a : p->robot.argv) {
    can_hal = can_hal || a.rfind("--hal=can:unix:/tmp/run/can0.sock,", 0) == 0;
    sensors = sensors || a.rfind("--sensors=shm:name=/hrp2-sim-190-", 0) == 0;
  }
  EXPECT_TRUE(can_hal);
  EXPECT_TRUE(sensors);
  EXPECT_TRUE(has(p->before_robot[1].argv, "scene=flat,log=/tmp/run/gt.csv,plant=realistic"));
  EXPECT_EQ(p->judge.tags[1].second, "identified");
  EXPECT_FALSE(p->judge.criteria.zero_overruns);
}

TEST(RunPlan, FaultsBecomeTheirFlagsAndTheJudgesWindow) {
  auto p = planRun(request("fallback_whole_body"), 183, fakeBinaries());
  ASSERT_TRUE(p) << p.error().message;
  ASSERT_EQ(p->solver_faults.size(), 1u);  // the kill, timed on the solver's task time
  EXPECT_TRUE(has(p->robot.argv, "--hal=sim:mode=lockstep,scene=flat,log=/tmp/run/gt.csv,push=12:100:0:0:0.2"));
  ASSERT_TRUE(p->judge.criteria.outage);
  EXPECT_DOUBLE_EQ(p->judge.criteria.outage->after_task_s, 5.9);
  EXPECT_EQ(p->judge.criteria.outage->push_n, 100);
  auto q = planRun(request("pause_500ms"), 183, fakeBinaries());
  ASSERT_TRUE(q);
  EXPECT_TRUE(has(q->robot.argv, "--link-outage=4.5:500"));
  EXPECT_TRUE(q->solver_faults.empty());
  // A SIGSTOP of the solver stops real time: refused in lockstep, with why.
  RunRequest r = request("pause_solver");
  r.spec.clock = sc::Clock::kLockstep;
  auto bad = planRun(r, 183, fakeBinaries());
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("on the wall clock only"), std::string::npos) << bad.error().message;
}

TEST(RunMatrix, TheAxesMultiplyAndRepeatsHaveTheirTagsAndFolders) {
  Axes ax;
  ax.scenarios = {"whole_body"};
  ax.clocks = {"lockstep"};
  ax.lags_ms = {15, 30};
  ax.seeds = {1, 2};
  ax.plants = {"realistic"};
  ax.models = {"nominal"};
  MatrixOptions opt;
  opt.out_root = "/tmp/m";
  opt.dry_run = true;
  auto runs = expandAxes(ax, opt, fakeBinaries(), stdout);
  ASSERT_TRUE(runs) << runs.error().message;
  ASSERT_EQ(runs->size(), 4u);
  EXPECT_EQ((*runs)[1].request.out_dir, "/tmp/m/whole_body_lockstep_realistic_seed2_lag15_model-nominal");
  EXPECT_EQ((*runs)[2].request.spec.lag_ms, 30);
  EXPECT_EQ(*sc::findKey((*runs)[1].request.spec.robot.sim, "seed"), "2");
  auto parsed = parseNumberList("10:60:5");
  ASSERT_TRUE(parsed);
  EXPECT_EQ(parsed->size(), 11u);
  EXPECT_EQ(parsed->back(), 60);
  EXPECT_FALSE(parseNumberList("10:5:5"));
  EXPECT_FALSE(parseNumberList("ten"));
}

TEST(RunMatrix, PassRatesGroupRunsThatDifferOnlyBySeedOrRepeat) {
  std::vector<MatrixRun> runs(3);
  for (int i = 0; i < 3; ++i) {
    runs[i].request = request("whole_body");
    runs[i].request.extra_tags = {{"seed", std::to_string(i + 1)}};
    RunOutcome o;
    o.verdict.pass = i != 1;
    o.verdict.metrics.hand_error_cm = 0.5 + i;
    o.verdict.metrics.foot_slip_cm = 0.1 * (3 - i);
    runs[i].outcome = o;
  }
  const auto lines = passRates(runs);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0], "RESULT pass-rate scenario=whole_body mode=lockstep plant=nominal robot=sim model=nominal runs=3 passed=2 "
                      "worst_hand_cm=2.50 worst_feet_cm=0.30 worst_drift_cm=-");
}

TEST(DomainLease, TwoRunsNeverShareADomainAndAFreedOneIsFreeAgain) {
  const std::string dir = testing::TempDir() + "/domains";
  std::filesystem::remove_all(dir);
  setenv("HRP2_DDS_DOMAIN_DIR", dir.c_str(), 1);
  setenv("HRP2_DDS_DOMAINS", "200-201", 1);
  unsigned first = 0;
  {
    auto a = DomainLease::acquire(0);
    auto b = DomainLease::acquire(0);
    ASSERT_TRUE(a && b);
    EXPECT_NE(a->domain(), b->domain());
    first = a->domain();
    auto c = DomainLease::acquire(0);  // the range is full
    ASSERT_FALSE(c);
    EXPECT_NE(c.error().message.find("every one is in use"), std::string::npos) << c.error().message;
    EXPECT_FALSE(DomainLease::acquireExactly(first, 0));
  }
  auto again = DomainLease::acquireExactly(first, 0);
  EXPECT_TRUE(again);
  unsetenv("HRP2_DDS_DOMAINS");
  unsetenv("HRP2_DDS_DOMAIN_DIR");
}

TEST(ChildProcess, ExitCodesSignalsAndOutputFilesAreReported) {
  const std::string out = testing::TempDir() + "/child.txt";
  auto c = ChildProcess::spawn(spawnSpec("sh", {"/bin/sh", "-c", "echo hello; echo oops >&2; exit 3"}, out, "=stdout"));
  ASSERT_TRUE(c) << c.error().message;
  ASSERT_TRUE(c->wait(10));
  EXPECT_EQ(c->exitCode(), 3);
  EXPECT_EQ(c->endText(), "exit 3");
  std::ifstream in(out);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(text, "hello\noops\n");
  // One that ignores SIGTERM is killed after the grace period.
  auto stubborn = ChildProcess::spawn(spawnSpec("sh", {"/bin/sh", "-c", "trap '' TERM; sleep 30"}, "/dev/null", "/dev/null"));
  ASSERT_TRUE(stubborn);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the trap is set
  stopAll({&stubborn.value()}, SIGTERM, 0.5);
  EXPECT_TRUE(stubborn->ended());
  EXPECT_EQ(stubborn->endText(), "killed by SIGKILL");
  auto missing = ChildProcess::spawn(spawnSpec("nothing", {"/no/such/program"}, "", ""));
  EXPECT_TRUE(!missing || (missing->wait(5), missing->exitCode() == 127));
}

// hrp2-launch itself: SIGINT mid-run stops the robot's runtime (with its
// summary) and the solver, reports them and exits 130.
TEST(Launcher, SigintStopsTheRunAndItsChildren) {
  const std::string out = testing::TempDir() + "/sigint";
  std::filesystem::remove_all(out);
  auto c = ChildProcess::spawn(spawnSpec("hrp2-launch", {HRP2_LAUNCH_BIN, "run", "whole_body", "--duration", "60", "--out", out},
                                         out + ".txt", "=stdout"));
  ASSERT_TRUE(c) << c.error().message;
  // Once the robot's runtime is up (its log grows), interrupt.
  for (int i = 0; i < 600 && !(std::filesystem::exists(out + "/rt.csv") && std::filesystem::file_size(out + "/rt.csv") > 10000); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ASSERT_TRUE(std::filesystem::exists(out + "/rt.csv")) << "the run never started";
  c->signal(SIGINT);
  ASSERT_TRUE(c->wait(60)) << "hrp2-launch did not stop";
  EXPECT_EQ(c->exitCode(), 130);
  std::ifstream in(out + "/rt.txt");
  std::string rt((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(rt.find("RTSUMMARY "), std::string::npos) << "the runtime stopped without its summary";
  std::ifstream log(out + ".txt");
  std::string text((std::istreambuf_iterator<char>(log)), {});
  EXPECT_NE(text.find("processes: hrp2-mpc: exit 0, hrp2-rt: exit 0"), std::string::npos) << text;
}

}  // namespace
