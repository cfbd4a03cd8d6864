// offboard/task/task.h — a task: one set of cost terms, a sequence of phases.
//
// Owns what the solver minimises over time (the solver's Objective): one
// CostFunction (the terms of the task file) and, per phase, its parameters
// (weights and targets; the paper's multi-contact task is four phases that
// only move the hand targets). Phases end after a duration or when a
// condition holds (a term's residual below a threshold on the measured
// state), seen by update(). By default the whole horizon uses the current
// phase, so a change applies when the phase begins; with the task's
// phase_lookahead, knots beyond a duration-limited phase's end already use
// the next one (on one iteration per cycle, a target jumping at the end of
// the horizon, weighted by the terminal scale, made the motion violent).
// A task with a contact schedule (contact_schedule.h) always looks ahead:
// at start it resolves the schedule from where the limbs are, and gives
// each phase's plan to the terms that follow it (footholds, swings, the
// capture point's support); each phase's parameters carry the phase's
// span once its start is known (a swing's progress). Once a swing's phase
// has ended, update() waits for the limb to be measured down (within
// kTouchdownHeight of its foothold's height), then anchors it where it
// landed and plans the phases after it from there (contact_schedule.h,
// reanchor): a foot held towards a foothold it missed slides, and one
// anchored while still in the air (it lands 50-100 ms after its phase
// on the HRP-2) is held where it was not put down. Operators move targets at run time with
// setTarget() (the paper's 3D mouse): the new target replaces that target
// in the current and every later phase. update() and setTarget() are for
// the MPC thread, between solver iterations; cost() and derivatives() are
// const and run concurrently on the solver's threads without allocating.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "offboard/cost/cost_function.h"
#include "offboard/solver/objective.h"
#include "offboard/task/contact_schedule.h"
#include "offboard/task/task_spec.h"
#include "rt/core/index.h"

namespace hrp2::task {

struct PhaseDef {
  std::string name;
  double duration = 0;          // s (inf: no time limit)
  int condition_term = -1;      // term index, or -1
  double condition_below = 0;   // residual norm threshold
  double min_duration = 0;
  std::vector<cost::TermParams> params;  // one per term
  cost::TermParams& term(int i) noexcept { return rt::at(params, i); }
  const cost::TermParams& term(int i) const noexcept { return rt::at(params, i); }
};

class Task final : public solver::Objective {
 public:
  // m above its foothold's height: a limb is down. The HRP-2's soles,
  // landed, sit 6-7 mm above the start's floor in the estimate after a
  // step (its vertical drift); the last fifth of a swing is vertical, so
  // where a sole is 1 cm up is where it lands.
  static constexpr double kTouchdownHeight = 0.01;
  // contact_sites: the site of each limb of spec.contacts (empty: none).
  Task(TaskSpec spec, std::unique_ptr<cost::CostFunction> f, std::vector<PhaseDef> phases, int nu,
       std::vector<int> contact_sites = {});

  // Objective.
  int numTerms() const override { return f_->numTerms(); }
  std::string_view termName(int i) const override { return f_->term(i).name(); }
  std::unique_ptr<solver::ObjectiveWorkspace> makeWorkspace() const override { return f_->makeWorkspace(); }
  double cost(const mjModel* m, mjData* d, const double* u, const solver::KnotInfo& k, double* term_costs,
              solver::ObjectiveWorkspace& ws) const override;
  double derivatives(const mjModel* m, mjData* d, const double* u, const solver::KnotInfo& k,
                     const solver::CostDerivatives& out, solver::ObjectiveWorkspace& ws) const override;

  // At the initial state (position and velocity stages computed on d):
  // captures the terms' initial references in every phase, sets the
  // control references named "holding" to u_hold (nu), and starts phase 0
  // at time t0 (task clock, s).
  void start(const mjModel* m, mjData* d, double t0, const double* u_hold);
  // Advances phases whose duration has passed or whose condition holds at
  // the measured state in d (stages computed) at time t. Returns true when
  // the phase changed.
  bool update(const mjModel* m, mjData* d, double t);
  // Moves every target named `name` in the current and later phases.
  Status setTarget(std::string_view name, const std::array<double, 3>& p);
  std::vector<std::string> targetNames() const;

  int phase() const noexcept { return phase_; }
  int numPhases() const noexcept { return static_cast<int>(phases_.size()); }
  const PhaseDef& phaseDef(int i) const noexcept { return rt::at(phases_, i); }
  double phaseStart() const noexcept { return phase_start_; }
  // The phase in force at time t (as the solver sees it after the last update()).
  int phaseAt(double t) const noexcept;
  const cost::CostFunction& costFunction() const noexcept { return *f_; }
  const TaskSpec& spec() const noexcept { return spec_; }
  // Residual norm of term i at d (stages computed), with phase p's
  // parameters at time t (a rate-limited target's reference; t = inf: its goal).
  double residualNorm(const mjModel* m, mjData* d, int term, int phase, double t) const;

  // The contact schedule resolved at start() (no limbs: the task has none).
  const ContactSchedule& contactSchedule() const noexcept { return contacts_; }
  // The start of phase p on the task clock, as far as known (inf: not yet).
  double phaseStartTime(int p) const noexcept { return rt::at(starts_, p); }
  // What the schedule plans for `limb` at time t (in the phase of t): its
  // mode and placement, and the phase's plan (LimbPlan::to: the foothold
  // it holds, or lands on when it swings).
  PlannedLimb plannedContact(int limb, double t) const;
  const cost::LimbPlan& limbPlan(int limb, double t) const noexcept {
    return rt::at(rt::at(contacts_.phases, phaseAt(t)).limbs, limb);
  }

 private:
  void schedule() noexcept;
  // The limbs whose swing has ended, anchored where d has them once they are down.
  void touchdowns(const mjData* d);
  void advanceTargets(double t);

  TaskSpec spec_;
  std::unique_ptr<cost::CostFunction> f_;
  std::vector<PhaseDef> phases_;
  int nu_;
  int phase_ = 0;
  double phase_start_ = 0;
  std::vector<double> starts_;  // start time of phases phase_.. (inf beyond the time-based chain)
  std::vector<int> contact_sites_;
  std::vector<std::uint8_t> awaiting_touchdown_;  // per limb: its swing ended, not measured down yet
  ContactSchedule contacts_;
  std::unique_ptr<cost::CostWorkspace> ws_;  // for update()
  std::vector<double> u_zero_;
};

}  // namespace hrp2::task
