// tests/mpc/mpc_inprocess_test.cpp — hrp2-mpc's loop against the robot-side
// runtime in the same process (offboard/mpc/inprocess_robot.h: rt::Runtime on
// the lockstep drivers/sim plant, 1 kHz physics, 5 ms control ticks, 40 ms
// policy lag held by the lockstep cadence) over policy::InProcessLink, one
// solver iteration per measurement, for the paper's three tasks:
//   whole-body reaching (torque-driven, 2 s, ~50 cycles, ~4 s),
//   upper-body reaching (position-driven, legs held, 2 s, ~4 s),
//   multi-contact (torque-driven, table, 4.5 s: lean on the table and reach
//   towards the ball, ~110 cycles, ~8 s).
// Each run must not fall; the hands must end within 3 cm of their targets
// (the robot's ground truth, not the plan); every policy sent must pass the
// validation (here, and the runtime's receiver refuses none); the runtime
// tracks to the end; the lag the robot reports must be the simulated one.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <thread>

#include "offboard/mpc/inprocess_robot.h"
#include "offboard/mpc/mpc_loop.h"
#include "offboard/task/task_instance.h"
#include "policy/validate.h"

namespace hrp2::mpc {
namespace {

// Validates every policy before passing it on, as the robot's receiver does.
class ValidatingSink final : public policy::PolicySink {
 public:
  explicit ValidatingSink(policy::PolicySink& next) : next_(next) {}
  void send(const policy::Policy& p) override {
    const policy::Verdict v = policy::validate(p, p.t_measured_ns, policy::ValidationLimits{}, last_seq_, last_measured_);
    if (v.ok()) {
      last_seq_ = p.seq;
      last_measured_ = p.t_measured_ns;
      ++accepted;
    } else {
      ++refused;
      reason = std::string(policy::toString(v.reason)) + " at index " + std::to_string(v.index);
    }
    next_.send(p);
  }
  int accepted = 0, refused = 0;
  std::string reason;

 private:
  policy::PolicySink& next_;
  std::uint64_t last_seq_ = 0;
  std::int64_t last_measured_ = 0;
};

class Collect final : public CycleObserver {
 public:
  void onCycle(const CycleReport& r, const MpcLoop&) override {
    ++cycles;
    if (!r.error.empty()) errors.push_back(r.error);
    if (r.lag_sample_s >= 0) last_lag = r.lag_sample_s;
    if (r.seq == 0) ++unsent;
  }
  int cycles = 0, unsent = 0;
  double last_lag = -1;
  std::vector<std::string> errors;
};

struct TaskRun {
  bool fell = true;
  double t_end = 0, min_base_z = 0, max_tilt_rad = 0;
  sim::GroundTruth last;
  std::uint64_t runtime_accepted = 0, runtime_refused = 0;
  policy::RuntimeMode mode = policy::RuntimeMode::kWaiting;
  std::string finish_error;
  int cycles = 0, accepted = 0, refused = 0, unsent = 0;
  double last_lag = -1;
  std::vector<std::string> errors;
  std::string refusal;
};

TaskRun runTask(const std::string& name, double seconds, bool estimate_lag) {
  TaskRun out;
  auto ti = task::loadTaskInstance(task::shippedTaskPath(name));
  EXPECT_TRUE(ti) << (ti ? "" : ti.error().message);
  MpcConfig cfg;
  cfg.lag_s = estimate_lag ? 0.02 : 0.04;  // estimated: starts wrong, must find 40 ms
  cfg.estimate_lag = estimate_lag;
  cfg.solver.threads = 2;
  auto loop = MpcLoop::create(*ti, cfg);
  EXPECT_TRUE(loop) << (loop ? "" : loop.error().message);
  InProcessSettings rs;
  rs.scene = ti ? model::toString(ti->spec.model.scene) : "flat";
  rs.robot.lockstep_lag_ms = 40.0;
  rs.robot.duration_s = seconds;
  auto robot = InProcessRobot::create(rs);
  EXPECT_TRUE(robot) << (robot ? "" : robot.error().message);
  if (!ti || !loop || !robot) return out;

  ValidatingSink sink((*robot)->policies());
  Collect collect;
  std::atomic<bool> stop{false};
  EXPECT_TRUE((*robot)->start().ok());
  std::thread watcher([&] {
    while (!(*robot)->finished()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    stop.store(true);
    (*robot)->close();
  });
  Status st = (*loop)->run((*robot)->states(), sink, nullptr, stop, &collect);
  watcher.join();
  EXPECT_TRUE(st) << (st ? "" : st.error().message);
  std::FILE* devnull = std::fopen("/dev/null", "w");
  const Status fin = (*robot)->finish(devnull);
  std::fclose(devnull);
  if (!fin) out.finish_error = fin.error().message;
  const sim::GroundTruthSummary gt = (*robot)->plant().groundTruthSummary();
  out.fell = gt.fell;
  out.t_end = gt.last.t;
  out.min_base_z = gt.min_base_z;
  out.max_tilt_rad = gt.max_tilt_rad;
  out.last = gt.last;
  const rt::RuntimeStatus rst = (*robot)->robot().status().runtime;
  out.runtime_accepted = rst.receiver.accepted;
  out.runtime_refused = (*robot)->robot().rejects()->total();
  out.mode = rst.mode;
  out.cycles = collect.cycles;
  out.accepted = sink.accepted;
  out.refused = sink.refused;
  out.refusal = sink.reason;
  out.unsent = collect.unsent;
  out.last_lag = collect.last_lag;
  out.errors = collect.errors;
  return out;
}

double dist(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

void expectHealthy(const TaskRun& r, double seconds) {
  EXPECT_FALSE(r.fell);
  EXPECT_TRUE(r.finish_error.empty()) << r.finish_error;
  EXPECT_NEAR(r.t_end, seconds, 0.01);
  EXPECT_EQ(r.refused, 0) << r.refusal;
  EXPECT_EQ(r.runtime_refused, 0u);
  EXPECT_EQ(r.mode, policy::RuntimeMode::kTracking);  // the watchdog never tripped
  EXPECT_EQ(r.unsent, 0);
  EXPECT_TRUE(r.errors.empty()) << r.errors.front();
  // Every policy sent reached the runtime; the one answering the last
  // measurement may still be on its way when the run ends.
  EXPECT_GE(r.runtime_accepted + 1, static_cast<std::uint64_t>(r.accepted));
  EXPECT_LE(r.runtime_accepted, static_cast<std::uint64_t>(r.accepted));
  EXPECT_GE(r.cycles, static_cast<int>(seconds / 0.04) - 1);
  EXPECT_NEAR(r.last_lag, 0.04, 1e-6);  // what the robot reports: the simulated lag
  EXPECT_LT(r.max_tilt_rad, 20.0 * M_PI / 180.0);
}

TEST(MpcInProcess, WholeBodyReachingTorqueDriven) {
  const TaskRun r = runTask("whole_body_reaching", 2.0, /*estimate_lag=*/true);
  expectHealthy(r, 2.0);
  EXPECT_LT(dist(r.last.right_hand_pos, {0.30, -0.30, 0.80}), 0.03);
  EXPECT_GT(r.min_base_z, 0.6);
}

TEST(MpcInProcess, UpperBodyReachingPositionDriven) {
  const TaskRun r = runTask("upper_body_reaching", 2.0, false);
  expectHealthy(r, 2.0);
  EXPECT_LT(dist(r.last.right_hand_pos, {0.30, -0.30, 0.85}), 0.03);
}

TEST(MpcInProcess, MultiContactLeansOnTheTableAndReaches) {
  const TaskRun r = runTask("multi_contact", 4.5, false);
  expectHealthy(r, 4.5);
  // The right hand rests on the table top (z 0.70 + the hand's 3 cm)...
  EXPECT_LT(std::fabs(r.last.right_hand_pos[2] - 0.73), 0.03);
  EXPECT_GT(r.last.right_hand_contact_n, 5.0);
  // ... while the left one reaches the third phase's target.
  EXPECT_LT(dist(r.last.left_hand_pos, {0.30, 0.25, 0.85}), 0.03);
}

}  // namespace
}  // namespace hrp2::mpc
