// offboard/solver/dense_cholesky.h — small in-place Cholesky on raw storage.
//
// Owns the factorisation the box-QP needs for its free block, whose size
// changes from one solve to the next: a lower-triangular L with L Lᵀ = A on
// an n x n row-major buffer of leading dimension ld, and the two triangular
// solves. Allocation-free, header-only; for the small (≤ 64) blocks here.
#pragma once

#include <cmath>

namespace hrp2::solver {

// Factors A (n x n, row-major, leading dimension ld) in place into L (lower
// triangle; the strict upper triangle is left as it was). Returns false
// when A is not positive definite (a pivot <= min_pivot).
inline bool cholFactor(double* A, int n, int ld, double min_pivot = 1e-14) noexcept {
  for (int j = 0; j < n; ++j) {
    double* rj = A + static_cast<long>(j) * ld;
    double s = rj[j];
    for (int k = 0; k < j; ++k) s -= rj[k] * rj[k];
    if (!(s > min_pivot)) return false;
    const double ljj = std::sqrt(s);
    rj[j] = ljj;
    const double inv = 1.0 / ljj;
    for (int i = j + 1; i < n; ++i) {
      double* ri = A + static_cast<long>(i) * ld;
      double t = ri[j];
      for (int k = 0; k < j; ++k) t -= ri[k] * rj[k];
      ri[j] = t * inv;
    }
  }
  return true;
}

// Solves L Lᵀ x = b in place (b becomes x).
inline void cholSolve(const double* L, int n, int ld, double* b) noexcept {
  for (int i = 0; i < n; ++i) {
    const double* ri = L + static_cast<long>(i) * ld;
    double s = b[i];
    for (int k = 0; k < i; ++k) s -= ri[k] * b[k];
    b[i] = s / ri[i];
  }
  for (int i = n - 1; i >= 0; --i) {
    double s = b[i];
    for (int k = i + 1; k < n; ++k) s -= L[static_cast<long>(k) * ld + i] * b[k];
    b[i] = s / L[static_cast<long>(i) * ld + i];
  }
}

}  // namespace hrp2::solver
