// policy/state_difference.h — x ⊖ x* on the robot's state manifold.
//
// Owns the one definition of the tangent-space state deviation that gains K
// multiply, identical to MuJoCo's mj_differentiatePos(dt = 1) for a free
// joint followed by hinges (the solver's convention; offboard tests check
// the two agree):
//   dq[0:3]  = p - p*                       (world frame)
//   dq[3:6]  = log(conj(quat*) * quat)      (rotation vector, base frame)
//   dq[6:36] = q_j - q*_j
//   dv       = v - v*
// Header-only and allocation-free: it runs in the RT tick.
#pragma once

#include <cmath>

#include "hal/robot_description.h"

namespace hrp2::policy {

// Rotation vector of conj(b) * a (w x y z), i.e. MuJoCo's mju_subQuat(a, b).
inline void subQuat(const double* a, const double* b, double* out3) noexcept {
  // dq = conj(b) * a
  const double w = b[0] * a[0] + b[1] * a[1] + b[2] * a[2] + b[3] * a[3];
  double x = b[0] * a[1] - b[1] * a[0] - b[2] * a[3] + b[3] * a[2];
  double y = b[0] * a[2] + b[1] * a[3] - b[2] * a[0] - b[3] * a[1];
  double z = b[0] * a[3] - b[1] * a[2] + b[2] * a[1] - b[3] * a[0];
  double ww = w;
  if (ww < 0) {  // shortest rotation
    ww = -ww;
    x = -x;
    y = -y;
    z = -z;
  }
  const double s = std::sqrt(x * x + y * y + z * z);
  if (s < 1e-12) {
    out3[0] = 2 * x;
    out3[1] = 2 * y;
    out3[2] = 2 * z;
    return;
  }
  const double angle = 2.0 * std::atan2(s, ww);
  out3[0] = x / s * angle;
  out3[1] = y / s * angle;
  out3[2] = z / s * angle;
}

// dq (nv = 36) = q ⊖ q_ref, both of size nq = 37.
inline void differencePos(const double* q, const double* q_ref, double* dq) noexcept {
  for (int i = 0; i < 3; ++i) dq[i] = q[i] - q_ref[i];
  subQuat(q + 3, q_ref + 3, dq + 3);
  for (int j = 0; j < hal::kNumJoints; ++j) dq[6 + j] = q[hal::kJointQ0 + j] - q_ref[hal::kJointQ0 + j];
}

// dx (72) = x ⊖ x_ref with x = (q, v).
inline void differenceState(const double* q, const double* v, const double* q_ref, const double* v_ref,
                            double* dx) noexcept {
  differencePos(q, q_ref, dx);
  for (int i = 0; i < hal::kNv; ++i) dx[hal::kNv + i] = v[i] - v_ref[i];
}

// Spherical interpolation of unit quaternions (w x y z), t in [0, 1].
inline void slerp(const double* a, const double* b, double t, double* out) noexcept {
  double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  double sign = 1.0;
  if (dot < 0) {
    dot = -dot;
    sign = -1.0;
  }
  double wa = 1.0 - t, wb = t;
  if (dot < 0.9995) {
    const double th = std::acos(dot);
    const double s = std::sin(th);
    wa = std::sin((1.0 - t) * th) / s;
    wb = std::sin(t * th) / s;
  }
  double n = 0;
  for (int i = 0; i < 4; ++i) {
    out[i] = wa * a[i] + sign * wb * b[i];
    n += out[i] * out[i];
  }
  n = std::sqrt(n);
  for (int i = 0; i < 4; ++i) out[i] /= n;
}

}  // namespace hrp2::policy
