// tests/hil/kill_restart_test.cpp — the link's dead-peer path end to end
// (issue 5 §5), with the real processes on the wall clock.
//
// hrp2-rt (the built-in joint model as HAL) tracks hrp2-mpc (upper-body
// reaching: this HAL has no base, so no balance task) over DDS; hrp2-mpc is
// killed with SIGKILL mid-run. The runtime must hold within T1 of the last
// policy (sooner: the DDS deadline reports the solver lost), fall back at
// T2 = 2 s (the default fallback, hold), and stay there until re-armed, even
// once a restarted hrp2-mpc sends fresh policies; SIGUSR1 (the documented
// re-arm) then resumes tracking. Judged from the runtime's tick log (by
// column name) and its RTSUMMARY line. (The standing MuJoCo robot through a
// kill: the fallback_* scenarios.)
#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "offboard/csv/csv_table.h"
#include "offboard/launch/child_process.h"
#include "offboard/launch/domain_lease.h"
#include "rt/core/summary_line.h"

namespace {

using namespace hrp2;
using launch::ChildProcess;
using launch::spawnSpec;

void sleepS(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }

struct ModeChange {
  double t_s = 0;
  std::string mode;
  double plan_age_ms = 0;
};

TEST(KillRestart, HoldThenFallbackThenTrackingAgainOnlyAfterTheRearm) {
  const std::string out = testing::TempDir() + "/kill_restart";
  std::filesystem::remove_all(out);
  std::filesystem::create_directories(out);
  auto lease = launch::DomainLease::acquire();
  ASSERT_TRUE(lease) << lease.error().message;
  const std::string link = "dds:domain=" + std::to_string(lease->domain()) + ",config=loopback";
  auto mpc = [&](int n) {
    return ChildProcess::spawn(spawnSpec("hrp2-mpc",
                                         {HRP2_BIN_MPC, "--link=" + link, "--task", "upper_body_reaching", "--reg-floor", "1",
                                          "--estimate-lag", "--lag", "0.06", "--status", "off", "--state-timeout", "30", "--csv",
                                          out + "/mpc_" + std::to_string(n) + ".csv"},
                                         out + "/mpc_" + std::to_string(n) + ".txt", "=stdout"));
  };
  auto rt = ChildProcess::spawn(spawnSpec("hrp2-rt",
                                          {HRP2_BIN_RT, "--hal=model", "--policy=" + link, "--state=dds", "--duration=14",
                                           "--log=" + out + "/rt.csv", "--status-every", "1"},
                                          out + "/rt.txt", out + "/rt.err"));
  ASSERT_TRUE(rt) << rt.error().message;
  auto m1 = mpc(1);
  ASSERT_TRUE(m1) << m1.error().message;
  sleepS(5);  // tracking by now (warm-up ~1 s)
  m1->signal(SIGKILL);
  m1->wait(5);
  sleepS(3.5);  // past T2 = 2 s
  auto m2 = mpc(2);
  ASSERT_TRUE(m2) << m2.error().message;
  sleepS(2.5);  // the new solver is up and sending
  rt->signal(SIGUSR1);  // re-arm
  ASSERT_TRUE(rt->wait(60));
  launch::stopAll({&m2.value()}, SIGTERM, 10);
  ASSERT_EQ(rt->exitCode(), 0) << rt->endText();

  auto log = csv::CsvTable::read(out + "/rt.csv");
  ASSERT_TRUE(log) << log.error().message;
  auto c_t = log->column("t_s"), c_mode = log->column("mode"), c_age = log->column("plan_age_ms");
  ASSERT_TRUE(c_t && c_mode && c_age);
  std::vector<ModeChange> changes;
  for (std::size_t r = 0; r < log->rows(); ++r) {
    const std::string mode(log->text(r, *c_mode));
    if (changes.empty() || changes.back().mode != mode) changes.push_back({log->at(r, *c_t), mode, log->at(r, *c_age)});
  }
  std::string seq;
  for (const auto& c : changes) seq += (seq.empty() ? "" : " ") + c.mode;
  ASSERT_GE(changes.size(), 5u) << seq;
  EXPECT_EQ(seq.rfind("waiting tracking hold fallback tracking", 0), 0u) << "modes: " << seq;
  const ModeChange& hold = changes[2];
  const ModeChange& fallback = changes[3];
  // Hold no later than T1 after the last policy's measurement (its age at the trip, within a tick).
  EXPECT_LE(hold.plan_age_ms, 405) << "hold came at policy age " << hold.plan_age_ms << " ms > T1";
  // The fallback once the last policy is 2 s old.
  const double since_last = fallback.t_s - (hold.t_s - hold.plan_age_ms / 1000);
  EXPECT_GT(since_last, 1.99);
  EXPECT_LT(since_last, 2.1);

  std::ifstream in(out + "/rt.txt");
  auto summary = rt::SummaryLine::find(std::string(std::istreambuf_iterator<char>(in), {}), "RTSUMMARY");
  ASSERT_TRUE(summary) << summary.error().message;
  auto rearms = summary->integer("rearms"), resumes = summary->integer("resumes"), lost = summary->integer("trips_peer_lost");
  ASSERT_TRUE(rearms && resumes && lost);
  EXPECT_EQ(*rearms, 1) << "one re-arm";
  EXPECT_EQ(*resumes, 0) << "the fallback was left without the re-arm";
  // The DDS deadline usually reports the solver lost before T1; either trip is right.
  std::printf("modes: %s; the trip was %s\n", seq.c_str(), *lost == 1 ? "the link's dead-peer report" : "the policy's age (T1)");
}

}  // namespace
