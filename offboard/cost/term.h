// offboard/cost/term.h — one residual term of a cost: r(x, u) and ∂r/∂(x, u).
//
// Owns the interface every cost term implements and the parameters that
// may change while the solver runs (per phase of a task, or when the
// operator moves a target): the weight and, for terms that track a point,
// the target. A term's Jacobian is given in the space z = [dq (nv),
// dv (nv), da (na), du (nu)] — the solver's tangent state followed by its
// controls — restricted to one contiguous column block [col0, col0 + width)
// that the term declares, so kinematic terms cost O(nv) and not O(ndx + nu).
// Terms are immutable after construction and evaluated concurrently from
// several threads; everything mutable lives in TermParams and the caller's
// scratch.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "offboard/cost/contact_plan.h"
#include "offboard/cost/norm.h"

namespace hrp2::cost {

struct TermParams {
  double weight = 0;
  std::array<double, 3> target{};  // used by terms with hasTarget(): the goal
  // A rate-limited target (speed > 0): the reference starts at `from` at
  // time t_from and moves straight to `target` at `speed` (m/s).
  std::array<double, 3> from{};
  double t_from = 0;
  double speed = 0;
  std::vector<double> ref;         // a term's own reference (initial placement, posture), sized at set-up
  // The span of the phase these parameters belong to, on the task clock
  // (set by the task when the phase's start is known): a swing's progress.
  double phase_t0 = 0, phase_t1 = 0;

  // The target in force at time t.
  std::array<double, 3> targetAt(double t) const noexcept;
};

struct TermContext {
  const mjModel* m = nullptr;
  mjData* d = nullptr;        // position and velocity stages computed
  const double* u = nullptr;  // the solver's controls (null at the terminal knot)
  double* scratch = nullptr;  // kScratchPerNv * nv doubles
  double time = 0;            // the knot's time (task clock, s)
  static constexpr int kScratchPerNv = 12;
};

inline std::array<double, 3> TermParams::targetAt(double t) const noexcept {
  if (speed <= 0) return target;
  const double d[3] = {target[0] - from[0], target[1] - from[1], target[2] - from[2]};
  const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  const double go = std::max(0.0, speed * (t - t_from));
  if (len <= go || len == 0) return target;
  const double f = go / len;
  return {from[0] + f * d[0], from[1] + f * d[1], from[2] + f * d[2]};
}

class Term {
 public:
  Term(std::string name, int dim, int col0, int width, Norm norm)
      : name_(std::move(name)), dim_(dim), col0_(col0), width_(width), norm_(norm) {}
  virtual ~Term() = default;

  const std::string& name() const noexcept { return name_; }
  int dim() const noexcept { return dim_; }
  int col0() const noexcept { return col0_; }
  int width() const noexcept { return width_; }
  const Norm& norm() const noexcept { return norm_; }
  // Terms on controls are skipped at the terminal knot.
  virtual bool needsControls() const noexcept { return false; }
  // Terms that track a point expose it as a target (movable at run time).
  virtual bool hasTarget() const noexcept { return false; }
  // Name operators use to move the target ("right_hand"); the term name by default.
  const std::string& targetName() const noexcept { return target_name_.empty() ? name_ : target_name_; }
  void setTargetName(std::string n) { target_name_ = std::move(n); }

  // r (dim) and, when J is not null, ∂r/∂z on the term's block (dim x width, row-major).
  virtual void residual(const TermContext& c, const TermParams& p, double* r, double* J) const = 0;
  // Called once at task start with the initial state's stages computed:
  // terms whose reference is "the initial placement" record it in p.
  virtual void captureInitial(const mjModel* /*m*/, mjData* /*d*/, TermParams& /*p*/) const {}
  // A task with a contact schedule: once per phase, after captureInitial,
  // terms that follow the schedule take that phase's plan into p.
  virtual void followContacts(const PhaseContacts& /*plan*/, TermParams& /*p*/) const {}

 private:
  std::string name_;
  std::string target_name_;
  int dim_, col0_, width_;
  Norm norm_;
};

}  // namespace hrp2::cost
