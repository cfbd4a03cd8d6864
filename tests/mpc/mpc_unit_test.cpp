// tests/mpc/mpc_unit_test.cpp — the MPC loop's parts on their own:
//   lag estimation; torque plans as servo targets reproduce the planned
//   torque through the servo law; the state prediction, on the position
//   task with one 20 ms step, reproduces the solver's own first step;
//   exported policies pass the runtime's validation. Cost: ~1 s.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "offboard/mpc/lag_estimator.h"
#include "offboard/mpc/policy_export.h"
#include "offboard/mpc/state_predictor.h"
#include "offboard/solver/ilqr.h"
#include "offboard/task/planning_model.h"
#include "offboard/task/task_instance.h"
#include "policy/state_difference.h"
#include "policy/validate.h"

namespace hrp2::mpc {
namespace {

policy::RobotStateMsg stateWith(std::uint64_t active_seq, std::int64_t stamp, std::int64_t measured) {
  policy::RobotStateMsg m;
  m.stamp_ns = stamp;
  m.active_policy_seq = active_seq;
  m.active_policy_measured_ns = measured;
  return m;
}

TEST(LagEstimator, FixedLagIgnoresSamplesAdaptiveFollowsThem) {
  LagEstimator fixed(0.04, false), adaptive(0.04, true, 0.5);
  for (auto* e : {&fixed, &adaptive}) {
    EXPECT_FALSE(e->observe(stateWith(0, 100, 0)));           // no policy active yet
    EXPECT_TRUE(e->observe(stateWith(1, 200'000'000, 120'000'000)));  // 80 ms
    EXPECT_FALSE(e->observe(stateWith(1, 205'000'000, 120'000'000)));  // the same policy: no new sample
    EXPECT_TRUE(e->observe(stateWith(2, 300'000'000, 240'000'000)));   // 60 ms
  }
  EXPECT_DOUBLE_EQ(fixed.tau(), 0.04);
  EXPECT_NEAR(adaptive.tau(), 0.5 * 0.08 + 0.5 * 0.06, 1e-12);  // first sample, then the average
  EXPECT_NEAR(adaptive.lastSample(), 0.06, 1e-12);
  EXPECT_EQ(adaptive.samples(), 2u);
}

TEST(ServoTargets, ReproduceThePlannedTorqueThroughTheServoLaw) {
  std::mt19937 rng(2);
  std::normal_distribution<double> N(0.0, 1.0);
  policy::Policy p;
  p.resize(3, hal::kNumJoints);
  p.kind = policy::ControlKind::kTorque;
  for (int a = 0; a < hal::kNumJoints; ++a) p.actuated[static_cast<std::size_t>(a)] = a;
  for (double& x : p.q) x = 0.05 * N(rng);
  for (int k = 0; k < p.n_knots; ++k)  // joints mid-range: the targets stay inside (no clamping)
    for (int j = 0; j < hal::kNumJoints; ++j) {
      const auto& info = hal::joints()[static_cast<std::size_t>(j)];
      p.qAt(k)[hal::kJointQ0 + j] = 0.5 * (info.lower_rad + info.upper_rad) + 0.05 * N(rng);
    }
  for (double& x : p.v) x = N(rng);
  for (double& x : p.u) x = 2 * N(rng);
  for (double& x : p.K) x = 50 * N(rng);
  const policy::Policy torque = p;
  std::vector<double> k1(hal::kNumJoints), k2(hal::kNumJoints);
  for (int a = 0; a < hal::kNumJoints; ++a) {
    k1[static_cast<std::size_t>(a)] = hal::joints()[static_cast<std::size_t>(a)].servo_kp;
    k2[static_cast<std::size_t>(a)] = hal::joints()[static_cast<std::size_t>(a)].servo_kd;
  }
  convertToServoTargets(k1.data(), k2.data(), nullptr, p);
  EXPECT_EQ(p.kind, policy::ControlKind::kPosition);
  for (int k = 0; k < p.n_knots; ++k) {
    // A state off the plan: x = x* ⊕ dx.
    std::vector<double> dx(policy::kNdx);
    for (double& x : dx) x = 0.01 * N(rng);
    for (int c = 0; c < p.nu; ++c) {
      const int j = p.actuated[static_cast<std::size_t>(c)];
      double tau_plan = torque.uAt(k)[c], q_cmd = p.uAt(k)[c];
      for (int i = 0; i < policy::kNdx; ++i) {
        tau_plan += torque.KAt(k)[c * policy::kNdx + i] * dx[static_cast<std::size_t>(i)];
        q_cmd += p.KAt(k)[c * policy::kNdx + i] * dx[static_cast<std::size_t>(i)];
      }
      const double q = torque.qAt(k)[hal::kJointQ0 + j] + dx[static_cast<std::size_t>(hal::kJointV0 + j)];
      const double qd = torque.vAt(k)[hal::kJointV0 + j] + dx[static_cast<std::size_t>(policy::kNv + hal::kJointV0 + j)];
      const double tau_servo = k1[static_cast<std::size_t>(j)] * (q_cmd - q) - k2[static_cast<std::size_t>(j)] * qd;
      EXPECT_NEAR(tau_servo, tau_plan, 1e-9 * (1 + std::fabs(tau_plan))) << "knot " << k << " joint " << j;
    }
  }
}

// A plan that sank a joint past its range: moved back in, the control law
// u* + K (x ⊖ x*) is the same for any x, and the runtime accepts it.
TEST(PlanLimits, AJointPastItsRangeIsMovedInWithTheSameControlLaw) {
  std::mt19937 rng(3);
  std::normal_distribution<double> N(0.0, 1.0);
  policy::Policy p;
  p.resize(3, hal::kNumJoints);
  p.kind = policy::ControlKind::kPosition;
  for (int a = 0; a < hal::kNumJoints; ++a) p.actuated[static_cast<std::size_t>(a)] = a;
  for (int k = 0; k < p.n_knots; ++k) {
    p.knot_ns[static_cast<std::size_t>(k)] = 1'000'000'000 + k * 20'000'000;
    double* q = p.qAt(k);
    q[3] = 1.0;  // base quaternion w
    for (int j = 0; j < hal::kNumJoints; ++j) {
      const auto& info = hal::joints()[static_cast<std::size_t>(j)];
      q[hal::kJointQ0 + j] = 0.5 * (info.lower_rad + info.upper_rad);
      p.uAt(k)[j] = q[hal::kJointQ0 + j];
    }
  }
  for (double& x : p.K) x = 0.1 * N(rng);
  p.t_measured_ns = p.t_apply_ns = 1'000'000'000;
  const int chest = 13;
  const double upper = hal::joints()[chest].upper_rad;
  p.qAt(1)[hal::kJointQ0 + chest] = upper + 0.3;  // what the table phase did on the wall clock
  ASSERT_FALSE(policy::validate(p, p.t_measured_ns, policy::ValidationLimits{}, 0, 0).ok());
  const policy::Policy before = p;

  const double moved = bringPlanIntoJointRanges(p, 0.04);
  EXPECT_NEAR(moved, 0.26, 1e-12);
  EXPECT_NEAR(p.qAt(1)[hal::kJointQ0 + chest], upper + 0.04, 1e-12);
  EXPECT_TRUE(policy::validate(p, p.t_measured_ns, policy::ValidationLimits{}, 0, 0).ok());
  // The same command for a state off the plan (only joint positions differ).
  for (int k = 0; k < p.n_knots; ++k) {
    std::vector<double> q(hal::kNumJoints);
    for (int j = 0; j < hal::kNumJoints; ++j) q[static_cast<std::size_t>(j)] = before.qAt(k)[hal::kJointQ0 + j] + 0.01 * N(rng);
    for (int c = 0; c < p.nu; ++c) {
      double u0 = before.uAt(k)[c], u1 = p.uAt(k)[c];
      for (int j = 0; j < hal::kNumJoints; ++j) {
        const std::size_t col = static_cast<std::size_t>(c) * policy::kNdx + hal::kJointV0 + static_cast<std::size_t>(j);
        u0 += before.KAt(k)[col] * (q[static_cast<std::size_t>(j)] - before.qAt(k)[hal::kJointQ0 + j]);
        u1 += p.KAt(k)[col] * (q[static_cast<std::size_t>(j)] - p.qAt(k)[hal::kJointQ0 + j]);
      }
      EXPECT_NEAR(u1, u0, 1e-12) << "knot " << k << " control " << c;
    }
  }
  // A plan inside its ranges is left alone.
  policy::Policy inside = before;
  inside.qAt(1)[hal::kJointQ0 + chest] = upper;
  EXPECT_EQ(bringPlanIntoJointRanges(inside, 0.04), 0.0);
}

struct Solved {
  task::TaskInstance ti;
  std::vector<double> x0;
  std::unique_ptr<solver::Ilqr> ilqr;
};

Solved solve(const std::string& name, int iterations) {
  Solved s;
  auto ti = task::loadTaskInstance(task::shippedTaskPath(name));
  EXPECT_TRUE(ti) << (ti ? "" : ti.error().message);
  s.ti = std::move(ti.value());
  s.x0 = *task::settledHalfSitting(s.ti.spec.model, s.ti.spec.dt);
  EXPECT_TRUE(task::startTaskInstance(s.ti, s.x0.data(), 0.0));
  solver::IlqrSettings st;
  st.knots = s.ti.spec.knots;
  st.threads = 2;
  auto ilqr = solver::Ilqr::create(s.ti.planning.model.get(), s.ti.controls, *s.ti.task, st);
  EXPECT_TRUE(ilqr);
  s.ilqr = std::move(ilqr.value());
  EXPECT_TRUE(s.ilqr->reset(s.x0.data(), 0.0, s.ti.u_hold.data(), s.ti.initialGains()));
  for (int i = 0; i < iterations; ++i) EXPECT_TRUE(s.ilqr->iterate());
  return s;
}

TEST(StatePrediction, OneKnotOnThePlanningModelIsTheSolversOwnStep) {
  Solved s = solve("upper_body_reaching", 3);
  const mjModel* m = s.ti.planning.model.get();
  ASSERT_TRUE(checkPolicyLayout(m));
  policy::Policy p;
  exportPolicy(*s.ilqr, policy::ControlKind::kPosition, 0, 0, 1, p);
  auto pred = StatePredictor::create(m, /*max_step_s=*/0.02);
  ASSERT_TRUE(pred) << pred.error().message;
  std::vector<double> x(s.ilqr->nominal().xAt(0), s.ilqr->nominal().xAt(0) + m->nq + m->nv);
  ASSERT_TRUE((*pred)->predict(&p, 0, 20'000'000, x.data()));
  EXPECT_EQ((*pred)->lastSteps(), 1);
  const double* x1 = s.ilqr->nominal().xAt(1);
  for (int i = 0; i < m->nq + m->nv; ++i) EXPECT_NEAR(x[static_cast<std::size_t>(i)], x1[i], 1e-9) << "i " << i;
  // Over 40 ms in 5 ms steps it lands near the plan's x_2 (finer integration).
  std::vector<double> y(s.ilqr->nominal().xAt(0), s.ilqr->nominal().xAt(0) + m->nq + m->nv);
  auto fine = StatePredictor::create(m, 0.005);
  ASSERT_TRUE((*fine)->predict(&p, 0, 40'000'000, y.data()));
  EXPECT_EQ((*fine)->lastSteps(), 8);
  std::vector<double> dx(static_cast<std::size_t>(2 * m->nv));
  solver::stateDifference(m, y.data(), s.ilqr->nominal().xAt(2), dx.data());
  double err = 0;
  for (int i = 0; i < m->nv; ++i) err = std::max(err, std::fabs(dx[static_cast<std::size_t>(i)]));
  EXPECT_LT(err, 0.03);  // rad (m): the same motion; 5 vs 20 ms steps of a fast reach differ by ~1 cm
}

TEST(PolicyExport, ExportedPoliciesPassTheRuntimesValidation) {
  Solved s = solve("whole_body_reaching", 2);
  const mjModel* m = s.ti.planning.model.get();
  ASSERT_TRUE(checkPolicyLayout(m));
  const std::int64_t t_meas = 5'000'000'000, t_apply = t_meas + 40'000'000;
  policy::Policy p;
  exportPolicy(*s.ilqr, policy::ControlKind::kTorque, t_meas, t_apply, 7, p);
  EXPECT_EQ(p.n_knots, s.ti.spec.knots + 1);
  EXPECT_EQ(p.nu, hal::kNumJoints);
  EXPECT_EQ(p.knot_ns.front(), t_apply);
  EXPECT_EQ(p.knot_ns[1] - p.knot_ns[0], 20'000'000);
  // Held actuators (head, grippers: servos in the planning model) carry
  // their hold value, a servo target near the joint's position, and no gains.
  const int head = *hal::jointIndex("HEAD_JOINT0");
  EXPECT_DOUBLE_EQ(p.uAt(0)[head], s.ti.controls.hold[static_cast<std::size_t>(head)]);
  EXPECT_NEAR(p.uAt(0)[head], s.x0[static_cast<std::size_t>(hal::kJointQ0 + head)], 0.05);
  for (int i = 0; i < policy::kNdx; ++i) EXPECT_EQ(p.KAt(3)[head * policy::kNdx + i], 0.0);
  const policy::ValidationLimits limits;
  policy::Verdict v = policy::validate(p, t_meas + 1'000'000, limits, 0, 0);
  EXPECT_TRUE(v.ok()) << "torque policy refused: " << policy::toString(v.reason) << " at " << v.index;
  std::vector<double> k1, k2;
  for (const auto& g : s.ti.planning.gains.joint) {
    k1.push_back(g.k1);
    k2.push_back(g.k2);
  }
  convertToServoTargets(k1.data(), k2.data(), nullptr, p);
  v = policy::validate(p, t_meas + 1'000'000, limits, 0, 0);
  EXPECT_TRUE(v.ok()) << "servo-target policy refused: " << policy::toString(v.reason) << " at " << v.index;
}

}  // namespace
}  // namespace hrp2::mpc
