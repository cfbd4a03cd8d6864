// offboard/task/task.cpp — phase schedule, targets, dispatch to the cost.
#include "offboard/task/task.h"

#include "offboard/cost/frame_terms.h"
#include "policy/validate.h"
#include "rt/core/index.h"

#include <cmath>
#include <limits>

namespace hrp2::task {

Task::Task(TaskSpec spec, std::unique_ptr<cost::CostFunction> f, std::vector<PhaseDef> phases, int nu,
           std::vector<int> contact_sites)
    : spec_(std::move(spec)),
      f_(std::move(f)),
      phases_(std::move(phases)),
      nu_(nu),
      starts_(phases_.size(), std::numeric_limits<double>::infinity()),
      contact_sites_(std::move(contact_sites)),
      awaiting_touchdown_(contact_sites_.size(), 0),
      ws_(f_->makeWorkspace()),
      u_zero_(static_cast<std::size_t>(nu), 0.0) {
  schedule();
}

void Task::schedule() noexcept {
  const double inf = std::numeric_limits<double>::infinity();
  std::fill(starts_.begin(), starts_.end(), inf);
  rt::at(starts_, phase_) = phase_start_;
  // Later phases start at known times only through a chain of durations.
  for (int p = phase_; p + 1 < numPhases(); ++p) {
    const PhaseDef& d = rt::at(phases_, p);
    if (!std::isfinite(d.duration)) break;
    // A condition may end the phase earlier: its switch time is unknown, but
    // the duration still bounds it, so the next phase starts no later than that.
    rt::at(starts_, p + 1) = rt::at(starts_, p) + d.duration;
    if (d.condition_term >= 0) break;
  }
  // Each phase's span where its start is known (a swing's progress).
  for (int p = phase_; p < numPhases(); ++p) {
    const double t0 = rt::at(starts_, p);
    if (!std::isfinite(t0)) break;
    for (cost::TermParams& tp : rt::at(phases_, p).params) {
      tp.phase_t0 = t0;
      tp.phase_t1 = t0 + rt::at(phases_, p).duration;
    }
  }
}

PlannedLimb Task::plannedContact(int limb, double t) const {
  const int p = phaseAt(t);
  return plannedAt(contacts_, p, limb, rt::at(starts_, p), rt::at(starts_, p) + rt::at(phases_, p).duration, t);
}

int Task::phaseAt(double t) const noexcept {
  int p = phase_;
  if (!spec_.phase_lookahead) return p;
  while (p + 1 < numPhases() && t >= rt::at(starts_, p + 1)) ++p;
  return p;
}

double Task::cost(const mjModel* m, mjData* d, const double* u, const solver::KnotInfo& k, double* term_costs,
                  solver::ObjectiveWorkspace& ws) const {
  const auto& p = rt::at(phases_, phaseAt(k.time)).params;
  return f_->value(m, d, u, k.terminal, k.time, p.data(), spec_.terminal_scale, term_costs,
                   static_cast<cost::CostWorkspace&>(ws));
}

double Task::derivatives(const mjModel* m, mjData* d, const double* u, const solver::KnotInfo& k,
                         const solver::CostDerivatives& out, solver::ObjectiveWorkspace& ws) const {
  const auto& p = rt::at(phases_, phaseAt(k.time)).params;
  return f_->derivatives(m, d, u, k.terminal, k.time, p.data(), spec_.terminal_scale, out,
                         static_cast<cost::CostWorkspace&>(ws));
}

void Task::start(const mjModel* m, mjData* d, double t0, const double* u_hold) {
  for (auto& ph : phases_) {
    for (int i = 0; i < f_->numTerms(); ++i) {
      const TermSpec& ts = rt::at(spec_.terms, i);
      cost::TermParams& p = ph.term(i);
      const bool from_file = !ts.reference_values.empty() && ts.reference == "values";
      if (!from_file) f_->term(i).captureInitial(m, d, p);
      // A term on the controls (control) may start from the holding controls.
      if (f_->term(i).needsControls() && ts.reference == "holding" && u_hold != nullptr)
        p.ref.assign(u_hold, u_hold + nu_);
    }
  }
  // The contact schedule from where the limbs are, to the terms that follow it.
  if (!contact_sites_.empty()) {
    std::vector<cost::Placement> initial(contact_sites_.size());
    for (std::size_t l = 0; l < contact_sites_.size(); ++l) {
      const int s = contact_sites_[l];
      std::copy(d->site_xpos + 3 * s, d->site_xpos + 3 * s + 3, initial[l].p.begin());
      std::copy(d->site_xmat + 9 * s, d->site_xmat + 9 * s + 9, initial[l].R.begin());
    }
    contacts_ = resolveContactSchedule(spec_, initial);
    std::fill(awaiting_touchdown_.begin(), awaiting_touchdown_.end(), 0);
    for (int p = 0; p < numPhases(); ++p)
      for (int i = 0; i < f_->numTerms(); ++i)
        f_->term(i).followContacts(rt::at(contacts_.phases, p), rt::at(phases_, p).term(i));
  }
  // Rate-limited targets start from where their site is.
  for (int i = 0; i < f_->numTerms(); ++i) {
    const auto* sp = dynamic_cast<const cost::SitePositionTerm*>(&f_->term(i));
    if (sp == nullptr) continue;
    const double* x = d->site_xpos + 3 * sp->site();
    for (auto& ph : phases_) {
      cost::TermParams& p = ph.term(i);
      p.from = {x[0], x[1], x[2]};
      p.t_from = t0;
      p.speed = spec_.target_speed;
    }
  }
  phase_ = 0;
  phase_start_ = t0;
  schedule();
}

void Task::touchdowns(const mjData* d) {
  bool any = false;
  for (std::size_t l = 0; l < awaiting_touchdown_.size(); ++l) {
    if (awaiting_touchdown_[l] == 0) continue;
    if (rt::at(rt::at(contacts_.phases, phase_).limbs, l).mode == cost::ContactMode::kSwing) {
      awaiting_touchdown_[l] = 0;  // swinging again before it came down: its plan stands
      continue;
    }
    const cost::Placement& planned = rt::at(rt::at(contacts_.footholds, phase_), l);
    const int s = rt::at(contact_sites_, l);
    if (d->site_xpos[3 * s + 2] > planned.p[2] + kTouchdownHeight) continue;  // not down yet
    cost::Placement measured;
    std::copy(d->site_xpos + 3 * s, d->site_xpos + 3 * s + 3, measured.p.begin());
    std::copy(d->site_xmat + 9 * s, d->site_xmat + 9 * s + 9, measured.R.begin());
    reanchor(contacts_, spec_, phase_, static_cast<int>(l), landedAt(planned, measured));
    awaiting_touchdown_[l] = 0;
    any = true;
  }
  if (!any) return;
  for (int p = phase_; p < numPhases(); ++p)
    for (int i = 0; i < f_->numTerms(); ++i)
      f_->term(i).followContacts(rt::at(contacts_.phases, p), rt::at(phases_, p).term(i));
}

void Task::advanceTargets(double t) {
  if (spec_.target_speed <= 0) return;
  for (int i = 0; i < f_->numTerms(); ++i) {
    if (!f_->term(i).hasTarget()) continue;
    const std::array<double, 3> now = rt::at(phases_, phase_).term(i).targetAt(t);
    for (auto& ph : phases_) {
      cost::TermParams& p = ph.term(i);
      p.from = now;
      p.t_from = t;
    }
  }
}

double Task::residualNorm(const mjModel* m, mjData* d, int term, int phase, double time) const {
  const cost::Term& t = f_->term(term);
  const cost::TermContext c{m, d, u_zero_.data(), ws_->scratch.data(), time};
  t.residual(c, rt::at(phases_, phase).term(term), ws_->r.data(), nullptr);
  double s = 0;
  for (int i = 0; i < t.dim(); ++i) s += rt::at(ws_->r, i) * rt::at(ws_->r, i);
  return std::sqrt(s);
}

bool Task::update(const mjModel* m, mjData* d, double t) {
  advanceTargets(t);  // the references move on from where they are now
  bool changed = false;
  while (phase_ + 1 < numPhases()) {
    const PhaseDef& p = rt::at(phases_, phase_);
    const double elapsed = t - phase_start_;
    bool next = elapsed >= p.duration;
    double switch_time = phase_start_ + p.duration;
    if (!next && p.condition_term >= 0 && elapsed >= p.min_duration &&
        residualNorm(m, d, p.condition_term, phase_, std::numeric_limits<double>::infinity()) < p.condition_below) {
      // (at t = inf a rate-limited target is its goal: "the hand reached its target")
      next = true;
      switch_time = t;
    }
    if (!next) break;
    ++phase_;
    phase_start_ = std::min(switch_time, t);
    changed = true;
    for (std::size_t l = 0; l < awaiting_touchdown_.size(); ++l)
      if (rt::at(rt::at(contacts_.phases, phase_ - 1).limbs, l).mode == cost::ContactMode::kSwing) awaiting_touchdown_[l] = 1;
  }
  if (changed) schedule();
  touchdowns(d);
  return changed;
}

Status Task::setTarget(std::string_view name, const std::array<double, 3>& pos) {
  if (!policy::targetPositionOk(pos)) {
    return makeError("task '" + spec_.name + "': target '" + std::string(name) + "' must be finite and within " +
                     std::to_string(policy::kMaxTargetDistanceM) + " m of the world origin");
  }
  bool found = false;
  for (int i = 0; i < f_->numTerms(); ++i) {
    const cost::Term& t = f_->term(i);
    if (!t.hasTarget() || t.targetName() != name) continue;
    found = true;
    for (int p = phase_; p < numPhases(); ++p) rt::at(phases_, p).term(i).target = pos;
  }
  if (!found) {
    std::string names;
    for (const auto& n : targetNames()) names += (names.empty() ? "" : ", ") + n;
    return makeError("task '" + spec_.name + "' has no target named '" + std::string(name) + "' (targets: " + names + ")");
  }
  return {};
}

std::vector<std::string> Task::targetNames() const {
  std::vector<std::string> names;
  for (int i = 0; i < f_->numTerms(); ++i)
    if (f_->term(i).hasTarget()) names.push_back(f_->term(i).targetName());
  return names;
}

}  // namespace hrp2::task
