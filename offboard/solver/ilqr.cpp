// offboard/solver/ilqr.cpp — the iteration: derivatives, backward pass, line search.
#include "offboard/solver/ilqr.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace hrp2::solver {
namespace {

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

Ilqr::Ilqr(const mjModel* m, const ControlMap& controls, const Objective& objective, const IlqrSettings& s)
    : m_(m),
      controls_(controls),
      objective_(objective),
      s_(s),
      space_(StateSpace::of(m)),
      pool_(s.threads),
      bp_(2 * m->nv + m->na, controls.nu(), s.knots),
      reg_(s.regularization) {}

Ilqr::~Ilqr() = default;

Expected<std::unique_ptr<Ilqr>> Ilqr::create(const mjModel* m, const ControlMap& controls,
                                             const Objective& objective, const IlqrSettings& s) {
  mj::installHandlers();
  if (s.knots < 1) return makeError("solver: knots must be at least 1");
  if (s.derivative_skip < 1) return makeError("solver: derivative_skip must be at least 1");
  if (s.linesearch_steps < 1) return makeError("solver: linesearch_steps must be at least 1");
  if (m->opt.integrator == mjINT_RK4) return makeError("solver: the RK4 integrator has no FD derivatives in MuJoCo");
  if (controls.nu() < 1) return makeError("solver: no controls");
  for (int c = 0; c < controls.nu(); ++c) {
    const int a = controls.actuator[static_cast<std::size_t>(c)];
    if (a < 0 || a >= m->nu) return makeError("solver: control " + std::to_string(c) + " names no actuator");
  }
  if (static_cast<int>(controls.hold.size()) != m->nu) return makeError("solver: ControlMap.hold must have m->nu entries");

  std::unique_ptr<Ilqr> p(new Ilqr(m, controls, objective, s));
  const StateSpace& sp = p->space_;
  const int nu = controls.nu(), N = s.knots, ndx = sp.ndx, nx = sp.nx;
  const int nterms = objective.numTerms();

  p->workers_.resize(static_cast<std::size_t>(p->pool_.size()));
  for (auto& w : p->workers_) {
    auto d = mj::makeData(m);
    if (!d) return d.error();
    w.d = std::move(d.value());
    w.ws = objective.makeWorkspace();
    w.fd = std::make_unique<FdWorkspace>(m);
    // rollout: dx (ndx), ctrl (m->nu)
    w.buf.assign(static_cast<std::size_t>(ndx + m->nu), 0.0);
    w.ro.dx = w.buf.data();
    w.ro.ctrl = w.buf.data() + ndx;
  }
  auto alloc = [&](Trajectory& t) {
    t.allocate(N, nx, nu, m->nv, nterms);
    t.dt = m->opt.timestep;
  };
  alloc(p->nominal_);
  p->candidates_.resize(static_cast<std::size_t>(p->pool_.size()));
  for (auto& t : p->candidates_) alloc(t);
  p->x_ref_.assign(static_cast<std::size_t>((N + 1) * nx), 0.0);
  p->u_ref_.assign(static_cast<std::size_t>(N * nu), 0.0);
  p->K_ref_.assign(static_cast<std::size_t>(N * nu * ndx), 0.0);
  p->x0_.assign(static_cast<std::size_t>(nx), 0.0);
  p->warmstart0_.assign(static_cast<std::size_t>(m->nv), 0.0);
  p->interp_scratch_.assign(static_cast<std::size_t>(ndx), 0.0);
  p->deriv_.allocate(ndx, nu, N);
  p->ready_ = std::make_unique<std::atomic<bool>[]>(static_cast<std::size_t>(N + 1));
  p->alphas_.resize(static_cast<std::size_t>(s.linesearch_steps));
  for (int i = 0; i < s.linesearch_steps; ++i) {
    const double e = s.linesearch_steps == 1 ? 0.0 : s.linesearch_min_log10 * i / (s.linesearch_steps - 1);
    p->alphas_[static_cast<std::size_t>(i)] = std::pow(10.0, e);
  }
  return p;
}

void Ilqr::clearErrors() noexcept {
  for (auto& w : workers_) {
    if (w.failed) mj_resetData(m_, w.d.get());  // its state is unknown after an engine error
    w.failed = false;
    w.error.text[0] = 0;
  }
}

Error Ilqr::workerError(const char* what) const {
  for (const auto& w : workers_)
    if (w.failed) return makeError(std::string(what) + ": MuJoCo error: " + w.error.text);
  return makeError(std::string(what) + ": MuJoCo error");
}

Status Ilqr::rolloutNominal(const RolloutPolicy& pol) {
  Worker& w = workers_[0];
  const double* x0 = x0_.data();
  Status st = mj::guarded("solver rollout", [&] {
    rollout(m_, w.d.get(), controls_, objective_, *w.ws, x0, warmstart0_.data(), pol, nominal_, w.ro);
  });
  if (!st) return st;
  if (nominal_.diverged) return makeError("solver: the nominal rollout diverged (non-finite state or bad acceleration)");
  return Status::Ok();
}

Status Ilqr::reset(const double* x0, double t0, const double* u, const double* K0) {
  const int nu = controls_.nu();
  for (int k = 0; k < s_.knots; ++k) std::copy(u, u + nu, u_ref_.data() + static_cast<std::ptrdiff_t>(k) * nu);
  return resetWithControls(x0, t0, u_ref_.data(), K0);
}

Status Ilqr::resetWithControls(const double* x0, double t0, const double* U, const double* K0) {
  const int nu = controls_.nu();
  if (U != u_ref_.data()) std::copy(U, U + static_cast<std::ptrdiff_t>(s_.knots) * nu, u_ref_.begin());
  std::copy(x0, x0 + space_.nx, x0_.begin());
  std::fill(warmstart0_.begin(), warmstart0_.end(), 0.0);
  nominal_.t0 = t0;
  has_gains_ = false;
  reg_.reset();
  std::fill(bp_.kMutable(0), bp_.kMutable(0) + static_cast<std::ptrdiff_t>(s_.knots) * nu, 0.0);
  RolloutPolicy pol;
  pol.u_ref = u_ref_.data();
  if (K0 != nullptr) {
    const std::ptrdiff_t gain = static_cast<std::ptrdiff_t>(nu) * space_.ndx;
    for (int k = 0; k <= s_.knots; ++k) std::copy(x0, x0 + space_.nx, x_ref_.data() + static_cast<std::ptrdiff_t>(k) * space_.nx);
    for (int k = 0; k < s_.knots; ++k) std::copy(K0, K0 + gain, K_ref_.data() + k * gain);
    pol.x_ref = x_ref_.data();
    pol.K = K_ref_.data();
  }
  return rolloutNominal(pol);
}

Status Ilqr::shift(const double* x0, double t0) {
  const int N = s_.knots, nu = controls_.nu(), nx = space_.nx, ndx = space_.ndx, nv = m_->nv;
  const double dt = nominal_.dt, t_prev = nominal_.t0;
  for (int k = 0; k <= N; ++k) {
    const double s = (t0 + k * dt - t_prev) / dt;
    int i = static_cast<int>(std::floor(s));
    double f = s - i;
    if (i < 0) {
      i = 0;
      f = 0;
    }
    double* xr = x_ref_.data() + static_cast<std::ptrdiff_t>(k) * nx;
    if (i >= N) {
      std::copy(nominal_.xAt(N), nominal_.xAt(N) + nx, xr);
    } else {
      stateInterpolate(m_, nominal_.xAt(i), nominal_.xAt(i + 1), f, xr, interp_scratch_.data());
    }
    if (k == N) break;
    double* ur = u_ref_.data() + static_cast<std::ptrdiff_t>(k) * nu;
    const int i0 = std::min(i, N - 1), i1 = std::min(i + 1, N - 1);
    const double fu = i >= N - 1 ? 0.0 : f;
    for (int c = 0; c < nu; ++c) ur[c] = (1 - fu) * nominal_.uAt(i0)[c] + fu * nominal_.uAt(i1)[c];
    // The gains of the knot interval holding the new knot's time, as the
    // robot's policy evaluation holds them (policy/resample.h: zero-order
    // hold on the knot grid). Rounding to the nearest knot instead gave the
    // warm start a law the robot never executed whenever the shift was
    // half a knot or more past a knot: at every switch the command stepped
    // by (K_round - K_floor)(x0 ⊖ x_ref). The tolerance keeps a whole-knot
    // shift that arrives as 1.9999999 knots on its knot.
    const int ik = std::clamp(static_cast<int>(std::floor(s + 1e-6)), 0, N - 1);
    std::copy(bp_.K(ik), bp_.K(ik) + static_cast<std::ptrdiff_t>(nu) * ndx,
              K_ref_.data() + static_cast<std::ptrdiff_t>(k) * nu * ndx);
    if (k == 0) {
      const int iw = std::min(static_cast<int>(std::lround(s < 0 ? 0 : s)), N - 1);
      std::copy(nominal_.warmstartAt(iw), nominal_.warmstartAt(iw) + nv, warmstart0_.begin());
    }
  }
  // Shift the feedforward too (box-QP warm start).
  for (int k = 0; k < N; ++k) {
    const double s = (t0 + k * dt - t_prev) / dt;
    const int ik = std::clamp(static_cast<int>(std::lround(s)), 0, N - 1);
    if (ik > k) std::copy(bp_.k(ik), bp_.k(ik) + nu, bp_.kMutable(k));  // reads ahead of the writes
  }
  std::copy(x0, x0 + nx, x0_.begin());
  nominal_.t0 = t0;
  RolloutPolicy pol;
  pol.u_ref = u_ref_.data();
  if (s_.warmstart_feedback && has_gains_) {
    pol.x_ref = x_ref_.data();
    pol.K = K_ref_.data();
  }
  return rolloutNominal(pol);
}

bool Ilqr::isFdKnot(int k) const noexcept {
  return s_.derivative_skip <= 1 || k % s_.derivative_skip == 0 || k == s_.knots - 1;
}

bool Ilqr::computeDerivatives(double lambda) {
  const int N = s_.knots;
  // The sweep follows only when every knot has its own derivatives (no interpolation).
  const bool follow = s_.derivative_skip <= 1;
  for (int k = 0; k <= N; ++k) ready_[k].store(false, std::memory_order_relaxed);
  sweep_next_.store(follow ? N : -1, std::memory_order_relaxed);
  sweep_ok_ = follow;
  sweep_lambda_ = lambda;
  sweep_ms_ = 0;
  pool_.parallelFor(N + 1, [&](int i, int wi) {
    const int k = N - i;  // from the last knot back: the order the sweep needs them
    Worker& w = workers_[static_cast<std::size_t>(wi)];
    auto body = [&] { knotDerivatives(k, w); };
    if (!mj::guardedCall(body, w.error)) {
      w.failed = true;
      return;
    }
    if (!follow) return;
    ready_[k].store(true, std::memory_order_release);
    followBackward();
  });
  for (auto& w : workers_)
    if (w.failed) return false;
  interpolateSkipped();
  if (follow) followBackward();  // what no worker took (all knots are in now)
  return true;
}

// Advances the sweep over the knots whose derivatives are in, unless
// another worker holds it; rechecks after letting go so that a knot that
// arrived meanwhile is not left behind.
void Ilqr::followBackward() noexcept {
  const int N = s_.knots;
  auto next_ready = [&] {
    const int t = sweep_next_.load(std::memory_order_relaxed);
    return t >= 0 && ready_[t].load(std::memory_order_acquire);
  };
  while (next_ready()) {
    if (sweep_busy_.test_and_set(std::memory_order_acquire)) return;
    const auto t0 = std::chrono::steady_clock::now();
    for (int t = sweep_next_.load(std::memory_order_relaxed); t >= 0 && ready_[t].load(std::memory_order_acquire);
         --t) {
      if (sweep_ok_) {
        if (t == N) {
          bp_.begin(deriv_);
        } else {
          sweep_ok_ = bp_.step(deriv_, t, nominal_.u.data(), controls_.lower.data(), controls_.upper.data(),
                               sweep_lambda_, s_.box_qp);
        }
      }
      sweep_next_.store(t - 1, std::memory_order_relaxed);
    }
    sweep_ms_ += msSince(t0);
    sweep_busy_.clear(std::memory_order_release);
  }
}

void Ilqr::knotDerivatives(int k, Worker& w) {
  const int N = s_.knots;
  {
    mjData* d = w.d.get();
    setState(m_, d, nominal_.xAt(k));
    d->time = nominal_.timeAt(k);
    const bool terminal = k == N;
    if (!terminal) {
      controls_.apply(nominal_.uAt(k), d->ctrl);
      std::copy(nominal_.warmstartAt(k), nominal_.warmstartAt(k) + m_->nv, d->qacc_warmstart);
    }
    mj_fwdPosition(m_, d);
    mj_fwdVelocity(m_, d);
    const KnotInfo info{k, d->time, terminal};
    objective_.derivatives(m_, d, terminal ? nullptr : nominal_.uAt(k), info, deriv_.costAt(k), *w.ws);
    if (!terminal && isFdKnot(k)) {
      transitionDerivatives(m_, d, controls_, s_.fd, deriv_.Aat(k), deriv_.Bat(k), *w.fd, true);
    }
  }
}

void Ilqr::interpolateSkipped() {
  if (s_.derivative_skip <= 1) return;
  const int N = s_.knots;
  const std::ptrdiff_t nA = static_cast<std::ptrdiff_t>(space_.ndx) * space_.ndx;
  const std::ptrdiff_t nB = static_cast<std::ptrdiff_t>(space_.ndx) * controls_.nu();
  int prev = 0;
  for (int k = 1; k < N; ++k) {
    if (!isFdKnot(k)) continue;
    for (int j = prev + 1; j < k; ++j) {
      const double f = static_cast<double>(j - prev) / (k - prev);
      const double *A0 = deriv_.Aat(prev), *A1 = deriv_.Aat(k), *B0 = deriv_.Bat(prev), *B1 = deriv_.Bat(k);
      double *A = deriv_.Aat(j), *B = deriv_.Bat(j);
      for (std::ptrdiff_t i = 0; i < nA; ++i) A[i] = (1 - f) * A0[i] + f * A1[i];
      for (std::ptrdiff_t i = 0; i < nB; ++i) B[i] = (1 - f) * B0[i] + f * B1[i];
    }
    prev = k;
  }
}

Expected<IterationStats> Ilqr::iterate() {
  IterationStats st;
  const auto t_start = std::chrono::steady_clock::now();
  st.cost_before = nominal_.total;

  // 1. Derivatives, with the first try of the backward pass following them.
  clearErrors();
  st.lambda = std::max(reg_.lambda(), s_.regularization_floor);
  if (!computeDerivatives(st.lambda)) return workerError("solver derivatives");
  st.derivatives_ms = msSince(t_start);

  // 2. Backward pass, raising λ until Q_uu + λI is positive definite.
  const auto t_bp = std::chrono::steady_clock::now();
  bool ok = false, more = true;
  if (s_.derivative_skip <= 1) {  // the followed sweep was the first try
    st.backward_attempts = 1;
    ok = sweep_ok_;
    more = ok || reg_.increase();
  }
  while (!ok && more) {
    ++st.backward_attempts;
    st.lambda = std::max(reg_.lambda(), s_.regularization_floor);
    const auto t_try = std::chrono::steady_clock::now();
    ok = bp_.run(deriv_, nominal_.u.data(), controls_.lower.data(), controls_.upper.data(), st.lambda, s_.box_qp);
    sweep_ms_ += msSince(t_try);
    more = ok || reg_.increase();
  }
  st.backward_ms = msSince(t_bp);
  st.backward_work_ms = sweep_ms_;
  if (!ok) {
    st.backward_failed = true;
    st.total_ms = msSince(t_start);
    st.cost_after = nominal_.total;
    return st;
  }
  has_gains_ = true;
  st.clamped = bp_.clampedControls();

  // 3. Line search, `threads` step sizes per round.
  const auto t_ls = std::chrono::steady_clock::now();
  const int T = pool_.size();
  const int n_alpha = static_cast<int>(alphas_.size());
  int best = -1;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int first = 0; first < n_alpha && best < 0; first += T) {
    const int n = std::min(T, n_alpha - first);
    pool_.parallelFor(n, [&](int i, int wi) {
      Worker& w = workers_[static_cast<std::size_t>(wi)];
      Trajectory& c = candidates_[static_cast<std::size_t>(i)];
      c.t0 = nominal_.t0;
      RolloutPolicy pol;
      pol.x_ref = nominal_.x.data();
      pol.u_ref = nominal_.u.data();
      pol.k = bp_.k(0);
      pol.K = bp_.K(0);
      pol.alpha = alphas_[static_cast<std::size_t>(first + i)];
      auto body = [&] {
        rollout(m_, w.d.get(), controls_, objective_, *w.ws, nominal_.xAt(0), warmstart0_.data(), pol, c, w.ro);
      };
      if (!mj::guardedCall(body, w.error)) w.failed = true;
    });
    for (auto& w : workers_)
      if (w.failed) return workerError("solver line search");
    st.rollouts += n;
    for (int i = 0; i < n; ++i) {
      const Trajectory& c = candidates_[static_cast<std::size_t>(i)];
      if (c.diverged) continue;
      const double alpha = alphas_[static_cast<std::size_t>(first + i)];
      const double expected = -bp_.expectedChange(alpha);
      const double actual = nominal_.total - c.total;
      const double z = expected > 0 ? actual / expected : (actual > 0 ? 1.0 : -1.0);
      if (z > s_.accept_ratio && c.total < best_cost) {
        best = i;
        best_cost = c.total;
        st.alpha = alpha;
        st.expected = expected;
      }
    }
  }
  if (best >= 0) {
    std::swap(nominal_, candidates_[static_cast<std::size_t>(best)]);
    st.accepted = true;
    reg_.decrease();
  } else {
    st.expected = -bp_.expectedChange(alphas_.back());
    reg_.increase();
  }
  st.cost_after = nominal_.total;
  st.linesearch_ms = msSince(t_ls);
  st.total_ms = msSince(t_start);
  return st;
}

}  // namespace hrp2::solver
