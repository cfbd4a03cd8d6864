// offboard/solver/ilqr.h — control-limited iLQR on MuJoCo dynamics.
//
// Owns the solver: a nominal trajectory over N knots of one physics step
// each (the model's timestep is the knot spacing), and one iteration =
//   1. derivatives  — per knot, in parallel on the thread pool: A, B by
//      finite differences (fd_dynamics.h; optionally only every s-th knot,
//      A and B interpolated between) and the cost's Gauss-Newton l_x, l_u,
//      l_xx, l_uu, l_ux (objective.h);
//   2. backward pass — the box-QP Riccati sweep (backward_pass.h), retried
//      with a larger λ while Q_uu + λI is not positive definite. Without
//      derivative skipping the knots' derivatives are taken from the last
//      knot back and the first try of the sweep follows them on whichever
//      worker is free (one at a time, in knot order), so most of the serial
//      sweep hides behind the derivatives;
//   3. line search  — rollouts of u = u + α k + K (x ⊖ x_nom) for
//      α ∈ 10^linspace(0, -3, 11), `threads` of them at a time in parallel;
//      a step is accepted when actual / expected improvement > accept_ratio,
//      the cheapest accepted one of the first round that has any wins.
// λ follows regularization.h (decrease on acceptance, increase otherwise).
// shift() warm-starts a new horizon from the previous solution moved in
// time (states interpolated on the manifold, controls linearly, gains held
// per knot interval as the robot holds them) and rolled out with its
// feedback from the new initial state: its first control is the previous
// policy's law at the new start (a robot executing that policy commands it
// there), so a shift by itself puts no step in the command at a policy switch.
// Everything is allocated in create(); iterate() and shift() do not
// allocate. One Ilqr is used by one thread at a time.
#pragma once

#include <algorithm>
#include <atomic>
#include <memory>
#include <vector>

#include <mujoco/mujoco.h>

#include "offboard/solver/backward_pass.h"
#include "offboard/solver/control_map.h"
#include "offboard/solver/derivative_store.h"
#include "offboard/solver/fd_dynamics.h"
#include "offboard/solver/mujoco_support.h"
#include "offboard/solver/objective.h"
#include "offboard/solver/regularization.h"
#include "offboard/solver/rollout.h"
#include "offboard/solver/state_space.h"
#include "offboard/solver/thread_pool.h"
#include "offboard/solver/trajectory.h"
#include "rt/core/error.h"

namespace hrp2::solver {

struct IlqrSettings {
  int knots = 25;          // N transitions of one physics step (model timestep) each
  int threads = 0;         // 0: one per hardware thread
  FdSettings fd;
  int derivative_skip = 1; // finite differences every s-th knot (and the last); s = 1: all
  RegularizationSettings regularization;
  // The backward pass uses max(λ, floor): with λ at 0 after convergence,
  // Q_uu of weakly costed controls is near singular and the gains explode
  // (10^6 Nm/rad seen on the HRP-2), which a policy executed on a real
  // robot, or its noisy encoders, cannot afford. 0: Tassa's schedule as is.
  double regularization_floor = 0.0;
  BoxQPSettings box_qp;
  int linesearch_steps = 11;         // α = 10^linspace(0, linesearch_min_log10, steps)
  double linesearch_min_log10 = -3;
  double accept_ratio = 0.0;         // z = actual / expected > accept_ratio
  bool warmstart_feedback = true;    // shift(): roll the previous policy out with its gains
};

struct IterationStats {
  bool accepted = false;
  bool backward_failed = false;  // λ hit λ_max without a positive-definite Q_uu
  double alpha = 0;
  double cost_before = 0;
  double cost_after = 0;
  double expected = 0;           // expected decrease of the accepted (or last tried) α
  double lambda = 0;             // λ used by the backward pass
  int backward_attempts = 0;
  int rollouts = 0;
  int clamped = 0;               // clamped controls summed over knots
  // derivatives_ms: the parallel phase (with the sweep that follows it);
  // backward_ms: what remained of the sweep after it, and retries;
  // backward_work_ms: all of the sweep's own time, wherever it ran.
  double derivatives_ms = 0, backward_ms = 0, linesearch_ms = 0, total_ms = 0, backward_work_ms = 0;
};

class Ilqr {
 public:
  static Expected<std::unique_ptr<Ilqr>> create(const mjModel* m, const ControlMap& controls,
                                                const Objective& objective, const IlqrSettings& settings);
  ~Ilqr();
  Ilqr(const Ilqr&) = delete;
  Ilqr& operator=(const Ilqr&) = delete;

  // A fresh problem: x0 (nx) at time t0, constant controls u (nu) on every
  // knot, or per-knot controls U (N x nu). Rolls the nominal out, open loop
  // or, with K0 (nu x ndx), under u_k + K0 (x_k ⊖ x0): a stabilising
  // initial guess for a robot that cannot stand on constant torques.
  Status reset(const double* x0, double t0, const double* u, const double* K0 = nullptr);
  Status resetWithControls(const double* x0, double t0, const double* U, const double* K0 = nullptr);
  // The ctrl of the actuators that are not controls (m->nu values; e.g. the
  // holding controls of the start state, known only once it is measured).
  void setHold(const double* hold) noexcept { std::copy(hold, hold + m_->nu, controls_.hold.begin()); }
  // Warm start: the horizon now starts at t0 from x0 (see the header note).
  Status shift(const double* x0, double t0);
  // One iteration. An Error only for MuJoCo errors; a rejected step is a
  // normal outcome (stats.accepted false).
  Expected<IterationStats> iterate();

  const Trajectory& nominal() const noexcept { return nominal_; }
  bool hasGains() const noexcept { return has_gains_; }
  // K_k (nu x ndx) and k_k (nu) of the last backward pass (zero before one).
  const double* gain(int k) const noexcept { return bp_.K(k); }
  const double* feedforward(int k) const noexcept { return bp_.k(k); }
  const DerivativeStore& derivatives() const noexcept { return deriv_; }

  const mjModel* model() const noexcept { return m_; }
  const ControlMap& controls() const noexcept { return controls_; }
  const Objective& objective() const noexcept { return objective_; }
  const IlqrSettings& settings() const noexcept { return s_; }
  const StateSpace& space() const noexcept { return space_; }
  int knots() const noexcept { return s_.knots; }
  int nu() const noexcept { return controls_.nu(); }
  int threads() const noexcept { return pool_.size(); }
  double dt() const noexcept { return m_->opt.timestep; }
  double lambda() const noexcept { return reg_.lambda(); }
  // mjData of worker 0, for callers that want to evaluate on the model.
  mjData* scratchData() noexcept { return workers_[0].d.get(); }
  ObjectiveWorkspace& scratchWorkspace() noexcept { return *workers_[0].ws; }

 private:
  struct Worker {
    mj::DataPtr d;
    std::unique_ptr<ObjectiveWorkspace> ws;
    std::vector<double> buf;  // scratch for rollouts
    std::unique_ptr<FdWorkspace> fd;
    RolloutScratch ro;
    mj::ErrorText error;
    bool failed = false;
  };
  Ilqr(const mjModel* m, const ControlMap& controls, const Objective& objective, const IlqrSettings& s);
  Status rolloutNominal(const RolloutPolicy& p);
  bool computeDerivatives(double lambda);
  void knotDerivatives(int k, Worker& w);
  void followBackward() noexcept;
  void clearErrors() noexcept;
  Error workerError(const char* what) const;
  void interpolateSkipped();
  bool isFdKnot(int k) const noexcept;

  const mjModel* m_;
  ControlMap controls_;
  const Objective& objective_;
  IlqrSettings s_;
  StateSpace space_;
  ThreadPool pool_;
  std::vector<Worker> workers_;
  Trajectory nominal_;
  std::vector<Trajectory> candidates_;  // one per thread (a line-search round)
  std::vector<double> x0_, x_ref_, u_ref_, K_ref_, warmstart0_, interp_scratch_;
  std::vector<double> alphas_;
  DerivativeStore deriv_;
  BackwardPass bp_;
  Regularization reg_;
  bool has_gains_ = false;
  // The sweep that follows the derivatives (computeDerivatives): knots whose
  // derivatives are in, the next knot of the sweep (N: begin()), who holds it.
  std::unique_ptr<std::atomic<bool>[]> ready_;
  std::atomic<int> sweep_next_{-1};
  std::atomic_flag sweep_busy_ = ATOMIC_FLAG_INIT;
  bool sweep_ok_ = true;     // guarded by sweep_busy_
  double sweep_lambda_ = 0;  // λ of the followed sweep
  double sweep_ms_ = 0;      // its time (sweep_busy_)
};

}  // namespace hrp2::solver
