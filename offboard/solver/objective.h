// offboard/solver/objective.h — what the solver minimises, as it sees it.
//
// Owns the interface between the iLQR solver and a cost: the value of one
// knot and its Gauss-Newton derivatives (gradient and Hessian from residual
// Jacobians) in the solver's spaces: x in the tangent space of the state
// (ndx = 2 nv + na, see state_space.h) and u the solver's controls (see
// control_map.h). The solver calls these from its worker threads, each with
// its own workspace and mjData, so implementations must be const-safe and
// must not allocate in cost()/derivatives(). Implementations live in
// offboard/cost (one weighted sum of terms) and offboard/task (a sequence
// of those switched in time).
#pragma once

#include <memory>
#include <string_view>

#include <mujoco/mujoco.h>

namespace hrp2::solver {

struct KnotInfo {
  int knot = 0;           // 0..N (N: the terminal state)
  double time = 0;        // seconds on the task's clock
  bool terminal = false;  // no controls at the terminal knot
};

// Views into the solver's storage for one knot. Row-major. The objective
// overwrites every entry (lu, luu, lux are left untouched at the terminal
// knot, where the solver ignores them).
struct CostDerivatives {
  double* lx = nullptr;   // ndx
  double* lu = nullptr;   // nu
  double* lxx = nullptr;  // ndx x ndx
  double* luu = nullptr;  // nu x nu
  double* lux = nullptr;  // nu x ndx
};

class ObjectiveWorkspace {
 public:
  virtual ~ObjectiveWorkspace() = default;
};

class Objective {
 public:
  virtual ~Objective() = default;
  virtual int numTerms() const = 0;
  virtual std::string_view termName(int i) const = 0;
  // One per solver thread, made once.
  virtual std::unique_ptr<ObjectiveWorkspace> makeWorkspace() const = 0;
  // The state of d has had its position and velocity stages computed (what
  // mj_step1 leaves); u are the solver's controls (unused when terminal).
  // Adds each term's cost into term_costs[numTerms()] when it is not null.
  virtual double cost(const mjModel* m, mjData* d, const double* u, const KnotInfo& k, double* term_costs,
                      ObjectiveWorkspace& ws) const = 0;
  // Cost and its Gauss-Newton derivatives.
  virtual double derivatives(const mjModel* m, mjData* d, const double* u, const KnotInfo& k,
                             const CostDerivatives& out, ObjectiveWorkspace& ws) const = 0;
};

}  // namespace hrp2::solver
