// offboard/mpc/mpc_loop.cpp — measurement -> prediction -> iteration -> policy.
#include "offboard/mpc/mpc_loop.h"

#include <algorithm>
#include <chrono>
#include <cstring>

#include "offboard/mpc/apply_time.h"
#include "offboard/mpc/policy_export.h"
#include "offboard/solver/mujoco_support.h"
#include "offboard/solver/state_space.h"
#include "offboard/task/planning_model.h"
#include "policy/resample.h"
#include "policy/validate.h"

namespace hrp2::mpc {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

void accumulate(CycleReport& r, const solver::IterationStats& it) {
  ++r.iterations;
  r.accepted += it.accepted ? 1 : 0;
  r.alpha = it.alpha;
  r.lambda = it.lambda;
  r.derivatives_ms += it.derivatives_ms;
  r.backward_ms += it.backward_ms;
  r.linesearch_ms += it.linesearch_ms;
}

}  // namespace

MpcLoop::MpcLoop(task::TaskInstance& ti, const MpcConfig& c)
    : ti_(ti),
      cfg_(c),
      lag_(c.lag_s, c.estimate_lag),
      kind_(ti.spec.model.actuation == model::Actuation::kPosition ? policy::ControlKind::kPosition
                                                                     : policy::ControlKind::kTorque) {}

Expected<std::unique_ptr<MpcLoop>> MpcLoop::create(task::TaskInstance& ti, const MpcConfig& config) {
  if (config.iterations < 1 || config.first_iterations < 1) return makeError("mpc: iterations must be at least 1");
  if (config.lag_s < 0 || config.lag_s > 1.0) return makeError("mpc: the expected lag must be in [0, 1] s");
  if (!(config.state_update_tau_s >= 0 && config.state_update_tau_s <= 10.0))
    return makeError("mpc: the state update's time constant must be in [0, 10] s");
  std::unique_ptr<MpcLoop> p(new MpcLoop(ti, config));
  const mjModel* m = ti.planning.model.get();
  if (Status st = checkPolicyLayout(m); !st) return st.error();
  solver::IlqrSettings s = config.solver;
  if (s.knots <= 0 || s.knots == solver::IlqrSettings{}.knots) s.knots = ti.spec.knots;
  if (s.knots + 1 > policy::kMaxKnots) return makeError("mpc: horizon longer than a policy holds");
  if (std::abs(m->opt.timestep - ti.spec.dt) > 1e-12) return makeError("mpc: the planning timestep is not the knot spacing");
  p->cfg_.solver = s;
  auto solver = solver::Ilqr::create(m, ti.controls, *ti.task, s);
  if (!solver) return solver.error();
  p->solver_ = std::move(solver.value());
  // The robot executes every policy through its joint position servos:
  // predict on the position-servo copy of the planning model.
  // It keeps K2 inside the servo's force limit, as a real servo (and the
  // simulated robot) does, so it integrates implicitly: 8 steps a cycle.
  task::ModelSpec ms = ti.spec.model;
  ms.actuation = model::Actuation::kPosition;
  ms.integrator = "implicit";
  auto servo_hm = task::loadPlanningModel(ms, ti.spec.dt);
  if (!servo_hm) return servo_hm.error();
  model::ModelPtr servo = std::move(servo_hm->model);
  const mjModel* servo_model = servo.get();
  auto pred = StatePredictor::create(servo_model, config.predict_step_s);
  if (!pred) return pred.error();
  // Servo gains of every joint (torque plans sent as servo targets).
  for (const auto& g : ti.planning.gains.joint) {
    p->k1_.push_back(g.k1);
    p->k2_.push_back(g.k2);
  }
  p->is_torque_.assign(static_cast<std::size_t>(m->nu), 0);
  if (p->kind_ == policy::ControlKind::kTorque)
    for (int a : ti.controls.actuator) p->is_torque_[static_cast<std::size_t>(a)] = 1;
  p->predictor_ = std::move(pred.value());
  p->update_ = std::make_unique<StateUpdate>(m);
  auto d = model::makeData(m);
  if (!d) return d.error();
  p->d_ = std::move(d.value());
  p->x_.assign(static_cast<std::size_t>(m->nq + m->nv), 0.0);
  p->x_pred_ = p->x_;
  p->term_cost_.assign(static_cast<std::size_t>(ti.task->numTerms()), 0.0);
  return p;
}

void MpcLoop::applyTargets(policy::TargetSource* targets) {
  if (targets == nullptr) return;
  policy::TargetMsg t;
  while (targets->poll(t)) {
    for (int i = 0; i < std::min(t.n, policy::kMaxTargets); ++i) {
      const auto& e = t.targets[static_cast<std::size_t>(i)];
      const std::string_view name(e.name.data(), strnlen(e.name.data(), e.name.size()));
      Status st = ti_.task->setTarget(name, e.pos);
      if (st) {
        ++report_.targets_applied;
      } else {
        report_.error = st.error().message;  // shown, the cycle still runs
      }
    }
  }
}

const CycleReport& MpcLoop::cycle(const policy::RobotStateMsg& msg, policy::TargetSource* targets) {
  const auto t_start = Clock::now();
  const std::uint64_t n = report_.cycle + 1;
  const std::uint64_t applied = report_.targets_applied;
  report_ = CycleReport{};
  report_.cycle = n;
  report_.targets_applied = applied;
  report_.term_cost = term_cost_.data();
  const mjModel* m = ti_.planning.model.get();
  auto fail = [&](const std::string& what) -> const CycleReport& {
    report_.error = what;
    report_.cycle_ms = msSince(t_start);
    return report_;
  };

  // The measurement, in the model's layout (the policy layout; checked).
  std::copy(msg.q.begin(), msg.q.end(), x_.begin());
  std::copy(msg.v.begin(), msg.v.end(), x_.begin() + m->nq);
  if (!started_) t0_ns_ = msg.stamp_ns;
  report_.task_time = static_cast<double>(msg.stamp_ns - t0_ns_) * 1e-9;
  if (lag_.observe(msg)) report_.lag_sample_s = lag_.lastSample();
  report_.tau_s = lag_.tau();
  const auto tau_ns = static_cast<std::int64_t>(std::llround(report_.tau_s * 1e9));
  report_.t_measured_ns = msg.stamp_ns;
  report_.t_apply_ns = msg.stamp_ns + tau_ns;
  if (cfg_.knot_grid && tau_ns > 0) {
    if (!grid_set_) {
      grid_origin_ns_ = report_.t_apply_ns;
      grid_set_ = true;
    }
    const auto dt_ns = static_cast<std::int64_t>(std::llround(ti_.spec.dt * 1e9));
    report_.t_apply_ns = applyTimeOnGrid(report_.t_apply_ns, grid_origin_ns_, dt_ns);
  }
  // The robot waits standing until a policy comes into force at its t_apply,
  // and it takes the newest one it holds. While it waits, every policy starts
  // where the first one does, from the state the robot stands in: whichever
  // arrives last before that instant then starts it from a state it is in.
  // (A later t_apply would be planned for a robot still standing at t_i, one
  // that by then tracks the earlier policy: the start kick of issue 20.)
  const bool waiting = msg.mode == policy::RuntimeMode::kWaiting;
  const bool same_start = waiting && start_apply_ns_ > msg.stamp_ns;
  if (same_start) report_.t_apply_ns = start_apply_ns_;
  const std::int64_t lead_ns = report_.t_apply_ns - msg.stamp_ns;  // the prediction's horizon
  const double t_apply = static_cast<double>(report_.t_apply_ns - t0_ns_) * 1e-9;

  if (!started_) {
    if (Status st = task::startTaskInstance(ti_, x_.data(), 0.0); !st) return fail(st.error().message);
    solver_->setHold(ti_.controls.hold.data());  // the held actuators hold the measured start state
    applyTargets(targets);
  } else {
    applyTargets(targets);
    solver::setState(m, d_.get(), x_.data());
    Status st = mj::guarded("phase conditions", [&] {
      mj_fwdPosition(m, d_.get());
      mj_fwdVelocity(m, d_.get());
    });
    if (!st) return fail(st.error().message);
    ti_.task->update(m, d_.get(), report_.task_time);
  }
  report_.phase = ti_.task->phase();
  report_.phase_name = ti_.task->phaseDef(report_.phase).name.c_str();

  // Prediction to t_apply with the previous policy, then the state update
  // (state_update.h). The robot executes the policy only while tracking: in
  // hold (an outage, a trip) its targets are frozen and it is predicted to
  // stay where it was measured, so the policy that ends the hold starts
  // from where the robot stands (the whole measurement, β = 1).
  const auto t_pred = Clock::now();
  x_pred_ = x_;
  const bool robot_tracks = msg.mode == policy::RuntimeMode::kTracking;
  report_.update_gain = 1.0;
  if (have_policy_ && !cfg_.state_update) {
    report_.update_gain = 0.0;
    update_->blend(policy_, report_.t_apply_ns, 0.0, x_pred_.data());
  } else if (have_policy_ && (robot_tracks || same_start)) {
    // Still waiting, with the previous policy starting at the same instant
    // from where the robot stood a cycle ago, the robot is at rest: no
    // prediction, and what moves in its measurement is noise (the
    // estimator's base velocity and tilt), which the filter keeps out as
    // it does while tracking, so the policies in flight agree.
    if (robot_tracks) {
      if (Status st = predictor_->predict(&policy_, msg.stamp_ns, lead_ns, x_pred_.data()); !st) {
        x_pred_ = x_;  // fall back to the measurement
        report_.error = st.error().message;
      }
    }
    report_.update_gain = stateUpdateGain(static_cast<double>(msg.stamp_ns - last_measured_ns_) * 1e-9, cfg_.state_update_tau_s);
    update_->blend(policy_, report_.t_apply_ns, report_.update_gain, x_pred_.data());
  }
  last_measured_ns_ = msg.stamp_ns;
  report_.predict_ms = msSince(t_pred);

  // Warm start (or a fresh problem), then the iterations.
  const auto t_solve = Clock::now();
  Status ws = Status::Ok();
  if (started_) {
    ws = solver_->shift(x_pred_.data(), t_apply);
    report_.warm = static_cast<bool>(ws);
  }
  if (!started_ || !ws) {
    ws = solver_->reset(x_pred_.data(), t_apply, ti_.u_hold.data(), ti_.initialGains());
    if (!ws) return fail(ws.error().message);
  }
  report_.shift_ms = msSince(t_solve);
  const int iters = started_ ? cfg_.iterations : cfg_.first_iterations;
  for (int i = 0; i < iters; ++i) {
    auto it = solver_->iterate();
    if (!it) return fail(it.error().message);
    accumulate(report_, *it);
  }
  report_.solve_ms = msSince(t_solve);
  started_ = true;

  const solver::Trajectory& tr = solver_->nominal();
  report_.cost = tr.total;
  std::copy(tr.term_cost.begin(), tr.term_cost.end(), term_cost_.begin());
  exportPolicy(*solver_, kind_, report_.t_measured_ns, report_.t_apply_ns, ++seq_, policy_);
  if (kind_ == policy::ControlKind::kTorque && cfg_.torque_output == TorqueOutput::kServoTargets)
    convertToServoTargets(k1_.data(), k2_.data(), is_torque_.data(), policy_);
  report_.limit_excess_rad = bringPlanIntoJointRanges(policy_, kPlanLimitSlackRad);
  policy_.stats.cost = tr.total;
  policy_.stats.solve_ms = report_.solve_ms;
  policy_.stats.derivatives_ms = report_.derivatives_ms;
  policy_.stats.backward_ms = report_.backward_ms;
  policy_.stats.linesearch_ms = report_.linesearch_ms;
  policy_.stats.iterations = report_.iterations;
  policy_.stats.regularization = solver_->lambda();
  // What the robot's receiver will check: a refusal is reported here (the
  // policy still goes out; the robot decides).
  const policy::Verdict v = policy::validate(policy_, policy_.t_measured_ns, policy::ValidationLimits{}, 0, 0);
  if (!v.ok()) {
    ++refusable_;
    report_.error = "the runtime will refuse this policy: " + std::string(policy::toString(v.reason)) + " at " +
                    std::to_string(v.index);
  }
  have_policy_ = true;
  if (waiting) start_apply_ns_ = report_.t_apply_ns;
  report_.seq = seq_;
  report_.cycle_ms = msSince(t_start);
  return report_;
}

Status MpcLoop::run(policy::StateSource& states, policy::PolicySink& sink, policy::TargetSource* targets,
                    const std::atomic<bool>& stop, CycleObserver* observer) {
  std::uint64_t last_seq = 0;
  policy::RobotStateMsg msg;
  auto last_state = Clock::now();
  while (!stop.load(std::memory_order_relaxed)) {
    if (!states.waitNewer(last_seq, msg, 100'000'000)) {
      if (std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - last_state).count() > cfg_.state_timeout_ns)
        return makeError("mpc: no robot state for " + std::to_string(cfg_.state_timeout_ns / 1'000'000) + " ms");
      continue;
    }
    last_state = Clock::now();
    last_seq = msg.seq;
    const bool warm_up = !started_;
    const CycleReport& r = cycle(msg, targets);
    // The warm-up cycle runs many iterations. When the robot has published
    // newer states meanwhile (wall clock), its policy would arrive stale
    // (often already past its horizon): go on from the newest state instead.
    // In lockstep no newer state comes before an answer, so it is sent.
    policy::RobotStateMsg newer;
    const bool superseded = warm_up && states.waitNewer(last_seq, newer, 0);
    if (r.seq != 0 && !superseded) sink.send(policy_);
    // The robot held still during the warm-up: the task clock starts now,
    // or time-based references (rate-limited targets, phases) would have run
    // ahead and the first policy would lunge to catch up.
    // The grid restarts with the next policy too (its knots are task time).
    if (superseded) {
      t0_ns_ = newer.stamp_ns;
      grid_set_ = false;
      start_apply_ns_ = 0;  // that policy was never sent
    }
    if (observer != nullptr) observer->onCycle(r, *this);
  }
  return {};
}

}  // namespace hrp2::mpc
