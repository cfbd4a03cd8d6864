// offboard/mpc/mpc_loop.h — the MPC cycle of the paper (section II-D, II-E).
//
// Owns the solver side of the control loop. For each measurement x̂_i
// taken at t_i (from a policy::StateSource):
//   1. apply the operator's new targets (policy::TargetSource) and the
//      task's phase switches on x̂_i;
//   2. choose t_apply: the first knot-grid instant at or after t_i + τ̄
//      (apply_time.h; τ̄ fixed, or estimated online from the lags the robot
//      reports, lag_estimator.h), and predict the state there by
//      integrating the previous policy from x̂_i (state_predictor.h) while
//      the robot tracks (in hold it is predicted to stay at x̂_i);
//   3. blend that prediction into the previous plan's state at t_apply
//      (state_update.h: the state update as a filter of time constant T),
//      warm-start the solver by shifting its previous solution to start
//      there by whole knots (the first cycle: a fresh problem and a few more
//      iterations), then run the configured number of iterations (one by
//      default: the real-time iteration scheme);
//   4. emit the policy stamped t_measured = t_i, t_apply through
//      a policy::PolicySink (a torque-driven solution as servo targets, see
//      TorqueOutput), and report the cycle (timing split, cost by term, lag)
//      to an observer (status line, CSV).
// The transport is only the three seams of policy/link.h. cycle() is also
// callable on its own (tests, lockstep runs). After create(), a cycle
// allocates nothing except when a target message names an unknown target.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "offboard/mpc/lag_estimator.h"
#include "offboard/mpc/state_predictor.h"
#include "offboard/mpc/state_update.h"
#include "offboard/solver/ilqr.h"
#include "offboard/task/task_instance.h"
#include "policy/link.h"

namespace hrp2::mpc {

// How a torque-driven solution is sent: as servo targets that make the
// robot's position servos produce the planned torques (policy_export.h,
// the default), or as the planned states x* alone for the servos to track
// (the paper's section V-B scheme; the servos' gravity sag then
// accumulates from cycle to cycle on this model).
enum class TorqueOutput { kServoTargets, kReference };

// The solver settings MPC runs with: the Tassa schedule with a floor of
// 0.01 under λ (well-conditioned gains for a robot that executes them;
// 0.1 and above over-damp one iteration per cycle on the HRP-2).
inline solver::IlqrSettings defaultSolverSettings() {
  solver::IlqrSettings s;
  s.regularization_floor = 0.01;
  return s;
}

struct MpcConfig {
  TorqueOutput torque_output = TorqueOutput::kServoTargets;
  double lag_s = 0.04;          // τ̄, or its initial value when estimated
  // State update (paper II-E, Fig. 3): each cycle starts from the
  // measurement (predicted to t_apply), filtered into the previous plan's
  // state with this time constant (state_update.h; 0: the paper's update,
  // the plan restarts from the measurement every cycle). Off: from the
  // previous plan's own state at t_apply, the measurement ignored (the
  // paper's robot runs).
  bool state_update = true;
  double state_update_tau_s = 0.2;
  // Policies start on the knot grid of the first one (apply_time.h), so
  // the warm start shifts by whole knots; off: t_apply = t_i + τ̄ exactly.
  // Without state prediction (τ̄ = 0) t_apply is t_i either way.
  bool knot_grid = true;
  bool estimate_lag = false;    // τ̄ from the robot's reported lags
  int iterations = 1;           // solver iterations per cycle
  int first_iterations = 10;    // on the first measurement (the robot holds until then)
  solver::IlqrSettings solver = defaultSolverSettings();  // knots: the task's unless set (> 0)
  double predict_step_s = 0.005;
  std::int64_t state_timeout_ns = 1'000'000'000;  // run(): give up after this long without a state
};

struct CycleReport {
  std::uint64_t cycle = 0;         // 1, 2, ...
  std::uint64_t seq = 0;           // the policy's seq (0: none sent this cycle)
  std::int64_t t_measured_ns = 0;  // t_i
  std::int64_t t_apply_ns = 0;     // the first knot-grid instant at or after t_i + τ̄
  double task_time = 0;            // s since the first measurement
  int phase = 0;
  const char* phase_name = "";
  int iterations = 0, accepted = 0;
  bool warm = false;               // shifted (false: a fresh problem)
  double alpha = 0, lambda = 0;
  double cost = 0;
  const double* term_cost = nullptr;  // numTerms() values (the loop's storage)
  double predict_ms = 0, shift_ms = 0, derivatives_ms = 0, backward_ms = 0, linesearch_ms = 0;
  double solve_ms = 0;             // shift + iterations
  double cycle_ms = 0;             // measurement in -> policy out (this process's compute)
  double tau_s = 0;                // τ̄ used
  double update_gain = 1;          // β of the state update (1: the measurement, 0: the plan's own state)
  double lag_sample_s = -1;        // the robot's newest reported lag (-1: none this cycle)
  std::uint64_t targets_applied = 0;
  double limit_excess_rad = 0;     // how far the plan's q* sank past a joint range (moved back in)
  std::string error;               // non-empty: this cycle sent nothing
};

class MpcLoop;
class CycleObserver {
 public:
  virtual ~CycleObserver() = default;
  virtual void onCycle(const CycleReport& r, const MpcLoop& loop) = 0;
};

class MpcLoop {
 public:
  static Expected<std::unique_ptr<MpcLoop>> create(task::TaskInstance& ti, const MpcConfig& config);

  // One cycle on measurement `msg`; the policy to send is policy() when
  // the report's seq is non-zero.
  const CycleReport& cycle(const policy::RobotStateMsg& msg, policy::TargetSource* targets);
  const policy::Policy& policy() const noexcept { return policy_; }

  // Cycles on every new state until `stop`, the source closes or times out.
  Status run(policy::StateSource& states, policy::PolicySink& sink, policy::TargetSource* targets,
             const std::atomic<bool>& stop, CycleObserver* observer);

  const solver::Ilqr& solver() const noexcept { return *solver_; }
  const task::Task& task() const noexcept { return *ti_.task; }
  const task::TaskInstance& instance() const noexcept { return ti_; }
  const LagEstimator& lag() const noexcept { return lag_; }
  const StatePredictor& predictor() const noexcept { return *predictor_; }
  // The servo gains torque plans are converted with (the planning model's).
  const std::vector<double>& servoK1() const noexcept { return k1_; }
  const std::vector<double>& servoK2() const noexcept { return k2_; }
  std::uint64_t cycles() const noexcept { return report_.cycle; }
  // Policies policy::validate refused (they were sent; the robot refuses them).
  std::uint64_t refusable() const noexcept { return refusable_; }
  policy::ControlKind kind() const noexcept { return kind_; }

 private:
  MpcLoop(task::TaskInstance& ti, const MpcConfig& c);
  void applyTargets(policy::TargetSource* targets);

  task::TaskInstance& ti_;
  MpcConfig cfg_;
  std::unique_ptr<solver::Ilqr> solver_;
  std::unique_ptr<StatePredictor> predictor_;
  std::unique_ptr<StateUpdate> update_;
  LagEstimator lag_;
  policy::ControlKind kind_;
  std::vector<double> k1_, k2_;  // servo gains of the 30 joints
  std::vector<std::uint8_t> is_torque_;  // policy control a is a planned torque
  std::vector<double> x_, x_pred_, term_cost_;
  model::DataPtr d_;  // the measured state's kinematics (phase conditions)
  policy::Policy policy_;
  bool have_policy_ = false;
  bool started_ = false;
  std::int64_t t0_ns_ = 0;
  std::int64_t last_measured_ns_ = 0;  // the previous cycle's t_i
  std::int64_t grid_origin_ns_ = 0;    // a knot instant of the first policy (apply_time.h)
  bool grid_set_ = false;
  std::int64_t start_apply_ns_ = 0;    // where the policies sent while the robot waits start
  std::uint64_t seq_ = 0;
  std::uint64_t refusable_ = 0;
  CycleReport report_;
};

}  // namespace hrp2::mpc
