// offboard/cost/so3.h — rotation helpers for orientation residuals.
//
// Owns the small SO(3) algebra the frame terms need, on row-major 3x3
// matrices as MuJoCo stores xmat: the log map (rotation vector of R), the
// exp map (its inverse), the inverse of the right Jacobian, Jr⁻¹(θ), with which the derivative of
// log(R0ᵀ R) under a body-frame rotation φ is Jr⁻¹(log(R0ᵀR)) φ.
// Header-only and allocation-free.
#pragma once

#include <cmath>

namespace hrp2::cost {

// θ = log(R) (rotation vector), R row-major 3x3.
inline void so3Log(const double* R, double* th) noexcept {
  const double c = std::fmax(-1.0, std::fmin(1.0, 0.5 * (R[0] + R[4] + R[8] - 1.0)));
  const double angle = std::acos(c);
  const double v[3] = {R[7] - R[5], R[2] - R[6], R[3] - R[1]};
  if (angle < 1e-6) {
    for (int i = 0; i < 3; ++i) th[i] = 0.5 * v[i];
    return;
  }
  if (angle > M_PI - 1e-6) {
    // Near π: axis from the diagonal.
    int k = 0;
    if (R[4] > R[0]) k = 1;
    if (R[8] > R[3 * k + k]) k = 2;
    double a[3];
    a[k] = std::sqrt(std::fmax(0.0, 0.5 * (R[3 * k + k] + 1.0)));
    for (int i = 0; i < 3; ++i)
      if (i != k) a[i] = 0.5 * (R[3 * i + k] + R[3 * k + i]) / (2.0 * a[k]);
    const double n = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    for (int i = 0; i < 3; ++i) th[i] = angle * a[i] / n;
    return;
  }
  const double s = angle / (2.0 * std::sin(angle));
  for (int i = 0; i < 3; ++i) th[i] = s * v[i];
}

// R = exp(θ) (Rodrigues), row-major.
inline void so3Exp(const double* th, double* R) noexcept {
  const double t2 = th[0] * th[0] + th[1] * th[1] + th[2] * th[2];
  const double t = std::sqrt(t2);
  // a = sin t / t, b = (1 - cos t) / t², by their series near 0.
  const double a = t < 1e-6 ? 1.0 - t2 / 6.0 : std::sin(t) / t;
  const double b = t < 1e-6 ? 0.5 - t2 / 24.0 : (1.0 - std::cos(t)) / t2;
  const double W[9] = {0, -th[2], th[1], th[2], 0, -th[0], -th[1], th[0], 0};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double w2 = 0;
      for (int k = 0; k < 3; ++k) w2 += W[3 * i + k] * W[3 * k + j];
      R[3 * i + j] = (i == j ? 1.0 : 0.0) + a * W[3 * i + j] + b * w2;
    }
}

// Jr⁻¹(θ) = I + ½[θ]× + (1/|θ|² - (1 + cos|θ|) / (2 |θ| sin|θ|)) [θ]×², row-major.
inline void so3RightJacobianInverse(const double* th, double* J) noexcept {
  const double t2 = th[0] * th[0] + th[1] * th[1] + th[2] * th[2];
  const double t = std::sqrt(t2);
  double b;
  if (t < 1e-4) {
    b = 1.0 / 12.0;
  } else {
    b = 1.0 / t2 - (1.0 + std::cos(t)) / (2.0 * t * std::sin(t));
  }
  const double W[9] = {0, -th[2], th[1], th[2], 0, -th[0], -th[1], th[0], 0};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double w2 = 0;
      for (int k = 0; k < 3; ++k) w2 += W[3 * i + k] * W[3 * k + j];
      J[3 * i + j] = (i == j ? 1.0 : 0.0) + 0.5 * W[3 * i + j] + b * w2;
    }
}

}  // namespace hrp2::cost
