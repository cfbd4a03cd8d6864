// offboard/cost/norm.h — the scalar penalty applied to a residual vector.
//
// Owns the norms a cost term can use, each with its value, gradient and
// Hessian with respect to the residual r (what Gauss-Newton needs):
//   quadratic   n(r) = ½ rᵀr                      g = r        H = I
//   smooth_l2   n(r) = sqrt(rᵀr + p²) - p         g = r / s    H = (I - r rᵀ / s²) / s
// (s = sqrt(rᵀr + p²); smooth_l2 grows linearly far from the target and is
// quadratic within p, as MJPC's L2 norm). Both Hessians are positive
// semi-definite, so the Gauss-Newton cost Hessian is too.
#pragma once

#include <cmath>
#include <optional>
#include <string_view>

namespace hrp2::cost {

enum class NormKind { kQuadratic, kSmoothL2 };

struct Norm {
  NormKind kind = NormKind::kQuadratic;
  double p = 0.01;  // smooth_l2: the radius of the quadratic region

  double value(const double* r, int n) const noexcept {
    double rr = 0;
    for (int i = 0; i < n; ++i) rr += r[i] * r[i];
    if (kind == NormKind::kQuadratic) return 0.5 * rr;
    return std::sqrt(rr + p * p) - p;
  }
  // g (n) and H (n x n, row-major); H is skipped when null.
  void derivatives(const double* r, int n, double* g, double* H) const noexcept {
    if (kind == NormKind::kQuadratic) {
      for (int i = 0; i < n; ++i) g[i] = r[i];
      if (H != nullptr)
        for (int i = 0; i < n; ++i)
          for (int j = 0; j < n; ++j) H[i * n + j] = i == j ? 1.0 : 0.0;
      return;
    }
    double rr = 0;
    for (int i = 0; i < n; ++i) rr += r[i] * r[i];
    const double s = std::sqrt(rr + p * p);
    for (int i = 0; i < n; ++i) g[i] = r[i] / s;
    if (H != nullptr)
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) H[i * n + j] = ((i == j ? 1.0 : 0.0) - r[i] * r[j] / (s * s)) / s;
  }
  bool isQuadratic() const noexcept { return kind == NormKind::kQuadratic; }
};

inline std::optional<NormKind> parseNorm(std::string_view s) {
  if (s == "quadratic") return NormKind::kQuadratic;
  if (s == "smooth_l2") return NormKind::kSmoothL2;
  return std::nullopt;
}

}  // namespace hrp2::cost
