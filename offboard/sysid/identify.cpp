// offboard/sysid/identify.cpp — windows, replay in MuJoCo, Levenberg-Marquardt.
#include "offboard/sysid/identify.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <thread>

#include <Eigen/Dense>
#include <unsupported/Eigen/NonLinearOptimization>
#include <unsupported/Eigen/NumericalDiff>

#include "offboard/model/mujoco_errors.h"

namespace hrp2::sysid {
namespace {

constexpr double kMoveEps = 1e-6;      // rad: a command "moves" beyond this
constexpr double kSettleTail = 0.25;   // s replayed after the command stops moving
constexpr double kDivergedResidual = 1.0;

std::string jointName(int j) { return std::string(hal::joints()[static_cast<std::size_t>(j)].name); }

struct Window {
  std::size_t a = 0, b = 0;  // rows [a, b]
};

Expected<Window> findWindow(const SysidLog& log, int j, const IdentifyOptions& o) {
  const JointSeries& s = log.joint[static_cast<std::size_t>(j)];
  const std::vector<double>& u = s.u;
  std::size_t first = u.size(), last = 0;
  for (std::size_t k = 1; k < u.size(); ++k) {
    if (std::abs(u[k] - u[k - 1]) > kMoveEps) {
      first = std::min(first, k - 1);
      last = k;
    }
  }
  const std::string name = jointName(j);
  if (first == u.size()) return makeError("sysid: too little excitation for " + name + ": its command u_" + name + " never moves");
  Window w;
  w.a = first;
  w.b = last;
  while (w.b + 1 < log.rows() && log.t[w.b + 1] - log.t[last] <= kSettleTail) ++w.b;
  const double span = log.t[w.b] - log.t[w.a];
  double lo = u[w.a], hi = u[w.a], sum_v2 = 0.0;
  for (std::size_t k = w.a + 1; k <= w.b; ++k) {
    lo = std::min(lo, u[k]);
    hi = std::max(hi, u[k]);
    const double v = (u[k] - u[k - 1]) / (log.t[k] - log.t[k - 1]);
    sum_v2 += v * v;
  }
  const double amplitude = 0.5 * (hi - lo);
  const double rms_v = std::sqrt(sum_v2 / static_cast<double>(w.b - w.a));
  auto fmt = [](double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", x);
    return std::string(buf);
  };
  if (span < o.min_window_s || amplitude < o.min_amplitude_rad || rms_v < o.min_rms_velocity) {
    return makeError("sysid: too little excitation for " + name + ": its command moves " + fmt(amplitude) + " rad (RMS " +
                     fmt(rms_v) + " rad/s) over " + fmt(span) + " s; need >= " + fmt(o.min_amplitude_rad) + " rad, >= " +
                     fmt(o.min_rms_velocity) + " rad/s, >= " + fmt(o.min_window_s) + " s");
  }
  return w;
}

// One worker's replay machinery: its own model copy (gains are edited) and data.
struct Replay {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  const model::Hrp2Ids* ids = nullptr;
  const SysidLog* log = nullptr;
  double velocity_weight = 0.0;
  // Set per joint.
  int joint = -1;
  Window w;
  std::vector<int> substeps;  // per interval
};

struct ReplayCall {
  Replay* r;
  double* residual;  // preallocated, size = values
  bool diverged;
};

// Plain C-like body (no objects with destructors): may be left by a MuJoCo error.
void replayBody(void* p) {
  auto* c = static_cast<ReplayCall*>(p);
  Replay& r = *c->r;
  const mjModel* m = r.m;
  mjData* d = r.d;
  const SysidLog& log = *r.log;
  mj_resetData(m, d);
  d->qpos[2] = 1.0;  // hung from the crane (scene_hanging.xml)
  for (int i = 0; i < hal::kNumJoints; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const JointSeries& s = log.joint[k];
    d->qpos[r.ids->qpos_adr[k]] = s.has_q ? s.q[r.w.a] : hal::joints()[k].half_sitting_rad;
    d->qvel[r.ids->dof_adr[k]] = s.has_qd ? s.qd[r.w.a] : 0.0;
  }
  const auto j = static_cast<std::size_t>(r.joint);
  const JointSeries& sj = log.joint[j];
  const int qa = r.ids->qpos_adr[j], va = r.ids->dof_adr[j];
  std::size_t out = 0;
  c->diverged = false;
  for (std::size_t k = r.w.a; k < r.w.b; ++k) {
    for (int i = 0; i < hal::kNumJoints; ++i) {
      const auto ii = static_cast<std::size_t>(i);
      const JointSeries& s = log.joint[ii];
      d->ctrl[r.ids->actuator[ii]] = s.has_u ? s.u[k] : hal::joints()[ii].half_sitting_rad;
    }
    for (int n = 0; n < r.substeps[k - r.w.a]; ++n) mj_step(m, d);
    const bool finite = std::isfinite(d->qpos[qa]) && std::isfinite(d->qvel[va]);
    if (!finite) c->diverged = true;
    c->residual[out++] = finite ? d->qpos[qa] - sj.q[k + 1] : kDivergedResidual;
    if (sj.has_qd) c->residual[out++] = finite ? r.velocity_weight * (d->qvel[va] - sj.qd[k + 1]) : kDivergedResidual;
  }
}

void setJointGains(mjModel* m, int actuator, double k1, double k2) {
  m->actuator_gainprm[actuator * mjNGAIN] = k1;
  m->actuator_biasprm[actuator * mjNBIAS] = 0.0;
  m->actuator_biasprm[actuator * mjNBIAS + 1] = -k1;
  m->actuator_biasprm[actuator * mjNBIAS + 2] = -k2;
}

// The least-squares problem of one joint, in Eigen's functor form.
// Parameters x = (K1 / K1_prior, K2 / K2_prior).
struct GainResiduals {
  using Scalar = double;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };
  using InputType = Eigen::VectorXd;
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;

  Replay* r = nullptr;
  model::JointGains prior;
  int n_values = 0;
  int* evaluations = nullptr;
  char* error = nullptr;  // first MuJoCo error, if any (size 256)

  int inputs() const { return 2; }
  int values() const { return n_values; }
  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& f) const {
    ++*evaluations;
    const double k1 = prior.k1 * std::max(x[0], 0.02), k2 = prior.k2 * std::max(x[1], 0.02);
    setJointGains(r->m, r->ids->actuator[static_cast<std::size_t>(r->joint)], k1, k2);
    f.resize(n_values);
    ReplayCall call{r, f.data(), false};
    char err[256];
    if (!model::guarded(replayBody, &call, err, sizeof err)) {
      if (error[0] == '\0') std::snprintf(error, 256, "%s", err);
      f.setConstant(kDivergedResidual);
    }
    return 0;
  }
};

Expected<JointFit> fitJoint(Replay& r, int joint, const Window& w, const model::ServoGains& gains,
                            const IdentifyOptions& o) {
  r.joint = joint;
  r.w = w;
  r.substeps.clear();
  const double h = r.m->opt.timestep;
  for (std::size_t k = w.a; k < w.b; ++k) {
    r.substeps.push_back(std::max(1, static_cast<int>(std::lround((r.log->t[k + 1] - r.log->t[k]) / h))));
  }
  for (int i = 0; i < hal::kNumJoints; ++i) {
    const auto k = static_cast<std::size_t>(i);
    setJointGains(r.m, r.ids->actuator[k], gains.joint[k].k1, gains.joint[k].k2);
  }
  const bool has_qd = r.log->joint[static_cast<std::size_t>(joint)].has_qd;
  GainResiduals fn;
  fn.r = &r;
  fn.prior = o.prior.joint[static_cast<std::size_t>(joint)];
  fn.n_values = static_cast<int>((w.b - w.a) * (has_qd ? 2 : 1));
  int evaluations = 0;
  char error[256] = {};
  fn.evaluations = &evaluations;
  fn.error = error;

  // Forward differences with a 0.1 % step: large against the constraint
  // solver's tolerance, small against the gains' effect.
  Eigen::NumericalDiff<GainResiduals> diff(fn, 1e-6);
  Eigen::LevenbergMarquardt<Eigen::NumericalDiff<GainResiduals>> lm(diff);
  lm.parameters.maxfev = 60;
  lm.parameters.xtol = 1e-5;
  lm.parameters.ftol = 1e-10;
  Eigen::VectorXd x(2);
  const auto& g0 = gains.joint[static_cast<std::size_t>(joint)];
  x << g0.k1 / fn.prior.k1, g0.k2 / fn.prior.k2;
  lm.minimize(x);
  const std::string name = jointName(joint);
  if (error[0] != '\0') return makeError("sysid: " + name + ": MuJoCo error during the replay: " + error);

  // Fit quality and the gains' standard errors from the Jacobian there.
  Eigen::VectorXd f(fn.n_values);
  fn(x, f);
  Eigen::MatrixXd J(fn.n_values, 2);
  diff.df(x, J);
  const double dof = std::max(1, fn.n_values - 2);
  const double sigma2 = f.squaredNorm() / dof;
  const Eigen::Matrix2d JtJ = J.transpose() * J;
  JointFit fit;
  fit.joint = joint;
  fit.gains = {fn.prior.k1 * x[0], fn.prior.k2 * x[1]};
  fit.window_s = r.log->t[w.b] - r.log->t[w.a];
  fit.evaluations = evaluations;
  double sq = 0;
  for (int k = 0; k < fn.n_values; k += has_qd ? 2 : 1) sq += f[k] * f[k];
  fit.rms_error_rad = std::sqrt(sq / (has_qd ? fn.n_values / 2 : fn.n_values));
  Eigen::FullPivLU<Eigen::Matrix2d> lu(JtJ);
  if (!lu.isInvertible() || !(x[0] > 0.02 && x[1] > 0.02)) {
    return makeError("sysid: " + name + ": K1, K2 are not determined by this log (too little excitation)");
  }
  const Eigen::Matrix2d cov = sigma2 * lu.inverse();
  fit.rel_std_error_k1 = std::sqrt(std::max(0.0, cov(0, 0))) / x[0];
  fit.rel_std_error_k2 = std::sqrt(std::max(0.0, cov(1, 1))) / x[1];
  return fit;
}

}  // namespace

Expected<IdentifyResult> identify(const SysidLog& log, const IdentifyOptions& o) {
  // Which joints.
  std::vector<int> joints = o.joints;
  if (joints.empty()) {
    for (int j = 0; j < hal::kNumJoints; ++j) {
      const JointSeries& s = log.joint[static_cast<std::size_t>(j)];
      if (!s.has_u || !s.has_q) continue;
      bool moves = false;
      for (std::size_t k = 1; k < s.u.size() && !moves; ++k) moves = std::abs(s.u[k] - s.u[k - 1]) > kMoveEps;
      if (moves) joints.push_back(j);
    }
    if (joints.empty()) return makeError("sysid: too little excitation: no joint's command moves in this log");
  }
  std::vector<Window> windows;
  for (int j : joints) {
    if (j < 0 || j >= hal::kNumJoints) return makeError("sysid: joint index " + std::to_string(j) + " out of range");
    const JointSeries& s = log.joint[static_cast<std::size_t>(j)];
    if (!s.has_u) return makeError("sysid: the log is missing column u_" + jointName(j));
    if (!s.has_q) return makeError("sysid: the log is missing column q_" + jointName(j));
    auto w = findWindow(log, j, o);
    if (!w) return w.error();
    windows.push_back(*w);
  }
  if (o.passes < 1 || o.threads < 1) return makeError("sysid: passes and threads must be >= 1");

  model::ModelOptions mo;
  mo.scene = model::Scene::kHanging;
  mo.timestep = o.timestep;
  mo.model_dir = o.model_dir;
  auto hm = model::loadHrp2(mo);
  if (!hm) return hm.error();
  const model::Hrp2Ids ids = hm->ids;

  const int workers = std::min<int>(o.threads, static_cast<int>(joints.size()));
  struct Worker {
    model::ModelPtr m;
    model::DataPtr d;
  };
  std::vector<Worker> pool;
  for (int k = 0; k < workers; ++k) {
    model::ModelPtr m(mj_copyModel(nullptr, hm->model.get()));
    if (!m) return makeError("sysid: cannot copy the model (out of memory)");
    auto d = model::makeData(m.get());
    if (!d) return d.error();
    pool.push_back({std::move(m), std::move(d.value())});
  }

  IdentifyResult result;
  result.gains = o.prior;
  std::vector<Expected<JointFit>> fits(joints.size(), Expected<JointFit>(makeError("not run")));
  for (int pass = 0; pass < o.passes; ++pass) {
    const model::ServoGains current = result.gains;
    std::atomic<std::size_t> next{0};
    auto work = [&](int wk) {
      Replay r;
      r.m = pool[static_cast<std::size_t>(wk)].m.get();
      r.d = pool[static_cast<std::size_t>(wk)].d.get();
      r.ids = &ids;
      r.log = &log;
      r.velocity_weight = o.velocity_weight;
      for (std::size_t i = next++; i < joints.size(); i = next++) fits[i] = fitJoint(r, joints[i], windows[i], current, o);
    };
    std::vector<std::thread> threads;
    for (int k = 1; k < workers; ++k) threads.emplace_back(work, k);
    work(0);
    for (auto& t : threads) t.join();
    for (std::size_t i = 0; i < joints.size(); ++i) {
      if (!fits[i]) return fits[i].error();
      result.gains.joint[static_cast<std::size_t>(joints[i])] = fits[i]->gains;
    }
  }
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const JointFit& f = fits[i].value();
    if (f.rel_std_error_k1 > o.max_rel_std_error || f.rel_std_error_k2 > o.max_rel_std_error) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.1f %% / %.1f %%", 100 * f.rel_std_error_k1, 100 * f.rel_std_error_k2);
      return makeError("sysid: too little excitation for " + jointName(joints[i]) +
                       ": K1 / K2 relative standard errors " + buf + " exceed " +
                       std::to_string(static_cast<int>(100 * o.max_rel_std_error)) + " %");
    }
    result.fits.push_back(f);
  }
  return result;
}

}  // namespace hrp2::sysid
