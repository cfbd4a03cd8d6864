// offboard/solver/box_qp.cpp — projected-Newton box QP.
#include "offboard/solver/box_qp.h"

#include <algorithm>
#include <cmath>

#include "offboard/solver/dense_cholesky.h"

namespace hrp2::solver {
namespace {

inline double clampTo(double v, double lo, double hi) noexcept { return v < lo ? lo : (v > hi ? hi : v); }

}  // namespace

BoxQP::BoxQP(int max_n)
    : max_n_(max_n),
      L_(static_cast<std::size_t>(max_n) * static_cast<std::size_t>(max_n)),
      grad_(static_cast<std::size_t>(max_n)),
      search_(static_cast<std::size_t>(max_n)),
      xc_(static_cast<std::size_t>(max_n)),
      tmp_(static_cast<std::size_t>(max_n)),
      clamped_(static_cast<std::size_t>(max_n)),
      old_clamped_(static_cast<std::size_t>(max_n)),
      free_index_(static_cast<std::size_t>(max_n)) {}

double BoxQP::value(const double* H, const double* g, const double* x, int n) noexcept {
  double v = 0;
  for (int i = 0; i < n; ++i) {
    const double* hi = H + static_cast<long>(i) * n;
    double hx = 0;
    for (int j = 0; j < n; ++j) hx += hi[j] * x[j];
    v += x[i] * (g[i] + 0.5 * hx);
  }
  return v;
}

bool BoxQP::factorFree(const double* H, int n) noexcept {
  n_free_ = 0;
  for (int i = 0; i < n; ++i)
    if (!clamped_[static_cast<std::size_t>(i)]) free_index_[static_cast<std::size_t>(n_free_++)] = i;
  for (int a = 0; a < n_free_; ++a) {
    const double* hrow = H + static_cast<long>(free_index_[static_cast<std::size_t>(a)]) * n;
    double* lrow = L_.data() + static_cast<long>(a) * max_n_;
    for (int b = 0; b <= a; ++b) lrow[b] = hrow[free_index_[static_cast<std::size_t>(b)]];
  }
  ++factorizations_;
  return cholFactor(L_.data(), n_free_, max_n_);
}

void BoxQP::solveFree(double* b) const noexcept { cholSolve(L_.data(), n_free_, max_n_, b); }

BoxQPStatus BoxQP::solve(const double* H, const double* g, const double* lower, const double* upper, int n,
                         double* x, const BoxQPSettings& s) {
  iterations_ = 0;
  factorizations_ = 0;
  n_free_ = 0;
  std::fill(clamped_.begin(), clamped_.begin() + n, std::uint8_t{0});
  for (int i = 0; i < n; ++i) {
    x[i] = clampTo(x[i], lower[i], upper[i]);
    if (!std::isfinite(x[i])) x[i] = 0;
  }
  double val = value(H, g, x, n);
  double old_val = 0;
  BoxQPStatus status = BoxQPStatus::kMaxIterations;
  bool factored = false;

  for (int iter = 0; iter < s.max_iterations; ++iter) {
    iterations_ = iter + 1;
    if (iter > 0 && (old_val - val) < s.min_relative_improvement * std::fabs(old_val)) {
      status = BoxQPStatus::kSmallImprovement;
      break;
    }
    old_val = val;

    // Gradient and clamped set.
    bool changed = false, all_clamped = true;
    for (int i = 0; i < n; ++i) {
      const double* hi = H + static_cast<long>(i) * n;
      double gr = g[i];
      for (int j = 0; j < n; ++j) gr += hi[j] * x[j];
      grad_[static_cast<std::size_t>(i)] = gr;
      const auto ii = static_cast<std::size_t>(i);
      old_clamped_[ii] = clamped_[ii];
      clamped_[ii] = static_cast<std::uint8_t>((x[i] == lower[i] && gr > 0) || (x[i] == upper[i] && gr < 0));
      changed = changed || clamped_[ii] != old_clamped_[ii];
      all_clamped = all_clamped && clamped_[ii];
    }
    if (all_clamped) {
      n_free_ = 0;
      status = BoxQPStatus::kAllClamped;
      break;
    }
    if (!factored || changed) {
      if (!factorFree(H, n)) return BoxQPStatus::kNotPositiveDefinite;
      factored = true;
    }

    double gnorm = 0;
    for (int a = 0; a < n_free_; ++a) {
      const double gr = grad_[static_cast<std::size_t>(free_index_[static_cast<std::size_t>(a)])];
      gnorm += gr * gr;
    }
    if (std::sqrt(gnorm) < s.min_gradient) {
      status = BoxQPStatus::kSmallGradient;
      break;
    }

    // Newton step on the free block: with x_c = x on clamped entries and 0
    // on free ones, x_free* = -H_ff⁻¹ (g + H x_c)_f.
    for (int a = 0; a < n_free_; ++a) {
      const int i = free_index_[static_cast<std::size_t>(a)];
      const double* hi = H + static_cast<long>(i) * n;
      double gc = g[i];
      for (int j = 0; j < n; ++j)
        if (clamped_[static_cast<std::size_t>(j)]) gc += hi[j] * x[j];
      tmp_[static_cast<std::size_t>(a)] = gc;
    }
    solveFree(tmp_.data());
    std::fill(search_.begin(), search_.begin() + n, 0.0);
    double sdotg = 0;
    for (int a = 0; a < n_free_; ++a) {
      const auto i = static_cast<std::size_t>(free_index_[static_cast<std::size_t>(a)]);
      search_[i] = -tmp_[static_cast<std::size_t>(a)] - x[i];
      sdotg += search_[i] * grad_[i];
    }
    if (sdotg >= 0) {
      status = BoxQPStatus::kNoDescent;
      break;
    }

    // Projected Armijo backtracking.
    double step = 1.0, vc = 0;
    bool found = false;
    for (;;) {
      for (int i = 0; i < n; ++i)
        xc_[static_cast<std::size_t>(i)] = clampTo(x[i] + step * search_[static_cast<std::size_t>(i)], lower[i], upper[i]);
      vc = value(H, g, xc_.data(), n);
      if ((vc - val) / (step * sdotg) >= s.armijo) {
        found = true;
        break;
      }
      step *= s.step_decrease;
      if (step < s.min_step) break;
    }
    if (!found) {
      status = BoxQPStatus::kMaxLineSearch;
      break;
    }
    std::copy(xc_.begin(), xc_.begin() + n, x);
    val = vc;
  }

  // The gains need the factor of the free set at the returned x.
  bool changed = false;
  for (int i = 0; i < n; ++i) {
    const double* hi = H + static_cast<long>(i) * n;
    double gr = g[i];
    for (int j = 0; j < n; ++j) gr += hi[j] * x[j];
    const auto ii = static_cast<std::size_t>(i);
    const auto c = static_cast<std::uint8_t>((x[i] == lower[i] && gr > 0) || (x[i] == upper[i] && gr < 0));
    changed = changed || c != clamped_[ii];
    clamped_[ii] = c;
  }
  if (changed || !factored) {
    if (!factorFree(H, n)) return BoxQPStatus::kNotPositiveDefinite;
  }
  return status;
}

}  // namespace hrp2::solver
