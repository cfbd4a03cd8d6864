// tests/mpc/mpc_unit_test.cpp — the MPC loop's parts on their own:
//   lag estimation; torque plans as servo targets reproduce the planned
//   torque through the servo law; the state prediction, on the position
//   task with one 20 ms step, reproduces the solver's own first step;
//   exported policies pass the runtime's validation; apply times on the
//   knot grid; the state update's filter (its rate does not depend on how
//   often it runs, its blend from the plan to the measurement) and, on the
//   loop, each plan starting on the knot grid where the filter puts it.
//   Cost: ~1 s.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "offboard/mpc/apply_time.h"
#include "offboard/mpc/lag_estimator.h"
#include "offboard/mpc/mpc_loop.h"
#include "offboard/mpc/policy_export.h"
#include "offboard/mpc/state_predictor.h"
#include "offboard/mpc/state_update.h"
#include "offboard/solver/ilqr.h"
#include "offboard/task/planning_model.h"
#include "offboard/task/task_instance.h"
#include "policy/resample.h"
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

TEST(ApplyTime, EveryPolicyStartsOnTheFirstPolicysKnotGridAtOrAfterItsExpectedLag) {
  const std::int64_t dt = 20'000'000, origin = 5'000'000'000 + 40'000'000;
  for (const std::int64_t tau : {15'000'000LL, 30'000'000LL, 40'000'000LL}) {
    for (std::int64_t t_i = 4'000'000'000; t_i < 6'000'000'000; t_i += 5'000'000) {
      const std::int64_t t = applyTimeOnGrid(t_i + tau, origin, dt);
      EXPECT_GE(t, t_i + tau);
      EXPECT_LT(t, t_i + tau + dt);
      EXPECT_EQ((t - origin) % dt, 0) << "t_i " << t_i << " tau " << tau;
    }
  }
  EXPECT_EQ(applyTimeOnGrid(origin, origin, dt), origin);
  EXPECT_EQ(applyTimeOnGrid(123, origin, 0), 123);  // no grid
}

TEST(StateUpdate, TheMeasurementEntersThePlanAtARateThatDoesNotDependOnTheCycle) {
  EXPECT_EQ(stateUpdateGain(0.03, 0.0), 1.0);  // T = 0: the paper's update
  EXPECT_EQ(stateUpdateGain(0.0, 0.1), 0.0);   // no time passed: nothing new
  EXPECT_NEAR(stateUpdateGain(0.1, 0.1), 1.0 - std::exp(-1.0), 1e-15);
  // What is left of a deviation after 60 ms, in cycles of 10, 15, 20 or 30 ms.
  const double left = 1.0 - stateUpdateGain(0.06, 0.1);
  for (const int n : {6, 4, 3, 2}) {
    const double b = stateUpdateGain(0.06 / n, 0.1);
    EXPECT_NEAR(std::pow(1.0 - b, n), left, 1e-12) << n << " cycles";
  }
}

// A policy of two knots 20 ms apart standing in `x` (the planning model's layout).
policy::Policy standingPolicy(const mjModel* m, const std::vector<double>& x) {
  policy::Policy p;
  p.resize(2, hal::kNumJoints);
  for (int k = 0; k < 2; ++k) {
    p.knot_ns[static_cast<std::size_t>(k)] = 1'000'000'000 + k * 20'000'000LL;
    std::copy(x.begin(), x.begin() + m->nq, p.qAt(k));
    std::copy(x.begin() + m->nq, x.end(), p.vAt(k));
  }
  p.t_apply_ns = p.knot_ns[0];
  return p;
}

TEST(StateUpdate, TheBlendGoesFromThePlansStateToTheMeasurement) {
  auto ti = task::loadTaskInstance(task::shippedTaskPath("upper_body_reaching"));
  ASSERT_TRUE(ti) << ti.error().message;
  const mjModel* m = ti->planning.model.get();
  const std::vector<double> plan = *task::settledHalfSitting(ti->spec.model, ti->spec.dt);
  const policy::Policy p = standingPolicy(m, plan);
  // The measurement: the base turned 0.2 rad about z, a joint 0.1 rad off, every velocity 0.5 off.
  std::vector<double> meas = plan;
  const double yaw = 0.2, c = std::cos(yaw / 2), sz = std::sin(yaw / 2);
  const double* pq = plan.data() + 3;
  double* mq = meas.data() + 3;  // q_plan * (cos, 0, 0, sin): a turn in the base frame
  mq[0] = pq[0] * c - pq[3] * sz;
  mq[1] = pq[1] * c + pq[2] * sz;
  mq[2] = pq[2] * c - pq[1] * sz;
  mq[3] = pq[3] * c + pq[0] * sz;
  const std::size_t knee = static_cast<std::size_t>(hal::kJointQ0 + *hal::jointIndex("RLEG_JOINT3"));
  meas[knee] += 0.1;
  for (int i = 0; i < m->nv; ++i) meas[static_cast<std::size_t>(m->nq + i)] += 0.5;
  StateUpdate update(m);
  const std::int64_t t = p.knot_ns[0] + 10'000'000;
  std::vector<double> x = meas;
  update.blend(p, t, 1.0, x.data());
  EXPECT_EQ(x, meas);  // β = 1: the measurement itself
  x = meas;
  update.blend(p, t, 0.0, x.data());
  EXPECT_EQ(x, plan);  // β = 0: the plan's own state
  x = meas;
  update.blend(p, t, 0.25, x.data());
  EXPECT_NEAR(x[knee], plan[knee] + 0.025, 1e-12);
  for (int i = 0; i < m->nv; ++i) EXPECT_NEAR(x[static_cast<std::size_t>(m->nq + i)], plan[static_cast<std::size_t>(m->nq + i)] + 0.125, 1e-12);
  double rot[3], norm = 0;
  policy::subQuat(x.data() + 3, plan.data() + 3, rot);
  for (int i = 0; i < 4; ++i) norm += x[static_cast<std::size_t>(3 + i)] * x[static_cast<std::size_t>(3 + i)];
  EXPECT_NEAR(std::sqrt(norm), 1.0, 1e-12);
  EXPECT_NEAR(rot[0], 0.0, 1e-12);
  EXPECT_NEAR(rot[1], 0.0, 1e-12);
  EXPECT_NEAR(rot[2], 0.25 * yaw, 1e-12);  // a quarter of the turn
}

// Two cycles of upper-body reaching 30 ms apart with τ̄ = 30 ms (1.5
// knots), the second measured with the whole robot yawing on its hip-yaw
// servos (the fast mode of issue 20). The second policy must start on the
// first one's knot grid, at or after t_i + τ̄, from the blend by β of the
// first policy's state there toward the measurement predicted there.
// Upper-body reaching with tau = 30 ms (1.5 knots) on 2 threads.
MpcConfig thirtyMsLag(int first_iterations) {
  MpcConfig cfg;
  cfg.lag_s = 0.03;
  cfg.first_iterations = first_iterations;
  cfg.solver.threads = 2;
  return cfg;
}

// The robot standing still in half-sitting, in the runtime mode given.
policy::RobotStateMsg standing(const task::TaskInstance& ti, policy::RuntimeMode mode) {
  const mjModel* m = ti.planning.model.get();
  const std::vector<double> x0 = *task::settledHalfSitting(ti.spec.model, ti.spec.dt);
  policy::RobotStateMsg msg;
  msg.mode = mode;
  std::copy(x0.begin(), x0.begin() + m->nq, msg.q.begin());
  std::copy(x0.begin() + m->nq, x0.end(), msg.v.begin());
  return msg;
}

void secondPlanStartsWhereTheFilterPutsIt(double state_update_tau_s) {
  auto ti = task::loadTaskInstance(task::shippedTaskPath("upper_body_reaching"));
  ASSERT_TRUE(ti) << ti.error().message;
  MpcConfig cfg = thirtyMsLag(3);
  cfg.state_update_tau_s = state_update_tau_s;
  auto loop = MpcLoop::create(*ti, cfg);
  ASSERT_TRUE(loop) << loop.error().message;
  const mjModel* m = ti->planning.model.get();
  policy::RobotStateMsg msg = standing(*ti, policy::RuntimeMode::kTracking);
  msg.seq = 1;
  msg.stamp_ns = 1'000'000'000;
  const std::int64_t apply1 = (*loop)->cycle(msg, nullptr).t_apply_ns;
  const policy::Policy first = (*loop)->policy();
  msg.seq = 2;
  msg.stamp_ns += 30'000'000;
  msg.v[5] += 0.5;  // the base yaws, the hips yaw back: the feet stay
  msg.v[static_cast<std::size_t>(hal::kJointV0 + *hal::jointIndex("RLEG_JOINT0"))] -= 0.5;
  msg.v[static_cast<std::size_t>(hal::kJointV0 + *hal::jointIndex("LLEG_JOINT0"))] -= 0.5;
  const CycleReport& r = (*loop)->cycle(msg, nullptr);
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_EQ(apply1, 1'030'000'000);  // the first policy lays the grid down
  EXPECT_EQ((r.t_apply_ns - apply1) % 20'000'000, 0);
  EXPECT_GE(r.t_apply_ns, msg.stamp_ns + 30'000'000);
  EXPECT_LT(r.t_apply_ns, msg.stamp_ns + 50'000'000);
  const double beta = state_update_tau_s > 0 ? -std::expm1(-0.03 / state_update_tau_s) : 1.0;
  EXPECT_NEAR(r.update_gain, beta, 1e-12);
  // The measurement predicted to the switch with the first policy, then filtered.
  std::vector<double> x(msg.q.begin(), msg.q.end());
  x.insert(x.end(), msg.v.begin(), msg.v.end());
  auto pred = StatePredictor::create((*loop)->predictor().model());
  ASSERT_TRUE(pred);
  ASSERT_TRUE((*pred)->predict(&first, msg.stamp_ns, r.t_apply_ns - msg.stamp_ns, x.data()));
  const std::vector<double> predicted = x;
  StateUpdate(m).blend(first, r.t_apply_ns, beta, x.data());
  const policy::Policy& second = (*loop)->policy();
  ASSERT_EQ(second.knot_ns[0], r.t_apply_ns);
  double off_prediction = 0;
  for (int i = 0; i < m->nq; ++i) EXPECT_NEAR(second.qAt(0)[i], x[static_cast<std::size_t>(i)], 1e-12) << "q " << i;
  for (int i = 0; i < m->nv; ++i) {
    EXPECT_NEAR(second.vAt(0)[i], x[static_cast<std::size_t>(m->nq + i)], 1e-12) << "v " << i;
    off_prediction = std::max(off_prediction, std::abs(second.vAt(0)[i] - predicted[static_cast<std::size_t>(m->nq + i)]));
  }
  // The paper's update starts from the prediction itself; the filter from
  // part of the way there (the yaw rate mostly left to the robot's gains).
  if (beta == 1.0) {
    EXPECT_EQ(off_prediction, 0.0);
  } else {
    EXPECT_GT(off_prediction, 0.1);
  }
}

TEST(StateUpdate, TheLoopStartsEachPlanOnTheKnotGridWhereTheFilterPutsIt) {
  secondPlanStartsWhereTheFilterPutsIt(MpcConfig{}.state_update_tau_s);
  secondPlanStartsWhereTheFilterPutsIt(0.0);  // the paper's state update
}

// While the robot waits for its first policy (wall clock: several are in
// flight before the first comes into force), every policy starts where the
// first does, from the state the robot stands in; the robot takes the
// newest at that instant. Once the robot waits past it (that policy came
// late or was lost), the next starts one lag later again, on the grid.
TEST(StateUpdate, PoliciesSentWhileTheRobotWaitsAllStartWhereTheFirstDoes) {
  auto ti = task::loadTaskInstance(task::shippedTaskPath("upper_body_reaching"));
  ASSERT_TRUE(ti) << ti.error().message;
  auto loop = MpcLoop::create(*ti, thirtyMsLag(2));
  ASSERT_TRUE(loop) << loop.error().message;
  policy::RobotStateMsg msg = standing(*ti, policy::RuntimeMode::kWaiting);
  double gain = 0;
  auto cycleAt = [&](std::uint64_t seq, std::int64_t stamp_ns) {
    msg.seq = seq;
    msg.stamp_ns = stamp_ns;
    const CycleReport& r = (*loop)->cycle(msg, nullptr);
    EXPECT_TRUE(r.error.empty()) << r.error;
    EXPECT_EQ((*loop)->policy().knot_ns[0], r.t_apply_ns);
    gain = r.update_gain;
    return r.t_apply_ns;
  };
  EXPECT_EQ(cycleAt(1, 1'000'000'000), 1'030'000'000);
  EXPECT_EQ(cycleAt(2, 1'010'000'000), 1'030'000'000);  // still waiting: the same start,
  EXPECT_NEAR(gain, -std::expm1(-0.01 / MpcConfig{}.state_update_tau_s), 1e-12);  // its noise filtered
  EXPECT_EQ(cycleAt(3, 1'025'000'000), 1'030'000'000);
  EXPECT_EQ(cycleAt(4, 1'035'000'000), 1'070'000'000);  // waited past it: t_i + tau on the grid,
  EXPECT_EQ(gain, 1.0);                                  // from the whole measurement
  msg.mode = policy::RuntimeMode::kTracking;
  EXPECT_EQ(cycleAt(5, 1'040'000'000), 1'070'000'000);  // tracking: t_i + tau on the grid as ever
  EXPECT_EQ(cycleAt(6, 1'060'000'000), 1'090'000'000);
}

}  // namespace
}  // namespace hrp2::mpc
