// offboard/task/contact_schedule.h — a task's contact schedule as placements and times.
//
// Owns the step from a parsed schedule (task_spec.h: the limbs, each
// phase's contacts, support set and swings) to what is planned, given
// where the limbs start: per phase and limb whether it is in contact, free
// or swinging, its footholds (the one it holds or leaves, the one it lands
// on, by the phase's foothold rules), the swing height, and the support
// centre (cost/contact_plan.h). The Task hands each phase's plan to its
// terms (Term::followContacts); the same resolution, from the same file
// and the limbs' start placements, is what the robot side and a judge can
// hold a run against: plannedAt() gives, at a time in a phase, each limb's
// mode and the placement the plan puts it at (a swing's reference is
// foothold_term.h's). No MuJoCo; allocates only when resolving.
#pragma once

#include <string>
#include <vector>

#include "offboard/cost/contact_plan.h"
#include "offboard/task/task_spec.h"

namespace hrp2::task {

struct ContactSchedule {
  std::vector<std::string> limbs;            // the task's contacts, in file order
  std::vector<cost::PhaseContacts> phases;   // one per task phase (one when the task has none)
  // Each limb's foothold at the start of phase p (p = 0..phases): where it
  // stands or, if it swings in p, where it lifts off.
  std::vector<std::vector<cost::Placement>> footholds;
};

// initial: each limb's placement at task start (its site), in limbs order.
ContactSchedule resolveContactSchedule(const TaskSpec& spec, const std::vector<cost::Placement>& initial);

// A limb that has landed is held where it landed, not where the plan
// meant it to (a stance foot pulled towards a foothold it missed slides):
// from phase `phase` on, `limb` starts on `at`, and the phases from there
// are resolved again (later footholds by their rules from it, the swings'
// lift-offs, the support centres). Allocation-free.
void reanchor(ContactSchedule& s, const TaskSpec& spec, int phase, int limb, const cost::Placement& at);
// Where a landed limb is anchored: its measured position and heading, the
// planned foothold's height and tilt (a sole that touched down late is
// not held in the air).
cost::Placement landedAt(const cost::Placement& planned, const cost::Placement& measured);

// What the plan says for `limb` in phase `phase` at time t, the phase
// spanning [t0, t1] on the task clock: its mode, and the placement it
// should have (the foothold in stance and when free, the swing reference
// while it swings).
struct PlannedLimb {
  cost::ContactMode mode = cost::ContactMode::kStance;
  cost::Placement at;
};
PlannedLimb plannedAt(const ContactSchedule& s, int phase, int limb, double t0, double t1, double t);

// The heading of a placement: the angle of its x axis about the vertical.
double heading(const cost::Placement& p) noexcept;

}  // namespace hrp2::task
