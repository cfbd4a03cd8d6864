// offboard/judge/estimator_metrics.cpp — the estimate against the ground truth.
#include "offboard/judge/estimator_metrics.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace hrp2::judge {
namespace {

struct Columns {
  std::array<int, 3> pos{}, vel{};
  std::array<int, 4> quat{};
};

// Two ground-truth samples further apart than this (a control period is
// 5 ms at 200 Hz, 1 ms at 1 kHz) are not interpolated across.
constexpr double kMaxGap_s = 0.012;

Expected<Columns> columns(const CsvTable& t) {
  Columns c;
  const char* axes[3] = {"x", "y", "z"};
  const char* qs[4] = {"qw", "qx", "qy", "qz"};
  for (int k = 0; k < 3; ++k) {
    auto p = t.column(std::string("base_") + axes[k]);
    if (!p) return p.error();
    auto v = t.column(std::string("base_v") + axes[k]);
    if (!v) return v.error();
    c.pos[static_cast<std::size_t>(k)] = *p;
    c.vel[static_cast<std::size_t>(k)] = *v;
  }
  for (int k = 0; k < 4; ++k) {
    auto q = t.column(std::string("base_") + qs[k]);
    if (!q) return q.error();
    c.quat[static_cast<std::size_t>(k)] = *q;
  }
  return c;
}

// Rotation matrix columns of a w x y z quaternion: the base z axis and the heading.
std::array<double, 3> zAxis(double w, double x, double y, double z) {
  return {2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)};
}
double heading(double w, double x, double y, double z) {
  return std::atan2(2 * (x * y + w * z), 1 - 2 * (y * y + z * z));
}

}  // namespace

Expected<EstimatorErrors> estimatorErrors(const CsvTable& gt, const CsvTable& rt) {
  auto gc = columns(gt);
  if (!gc) return gc.error();
  auto rc = columns(rt);
  if (!rc) return rc.error();
  auto gstamp = gt.column("stamp_ns");
  if (!gstamp) return gstamp.error();
  auto rstamp = rt.column("t_s");
  if (!rstamp) return rstamp.error();

  EstimatorErrors e;
  double vel2 = 0.0, tilt2 = 0.0;
  std::size_t g = 0;
  std::array<double, 3> tp{}, tv{};
  std::array<double, 4> tq{};
  for (std::size_t r = 0; r < rt.rows(); ++r) {
    const double t = rt.at(r, *rstamp);
    if (!std::isfinite(t)) continue;
    // The truth at the tick's measurement instant. Both are stamped on the
    // runtime's clock; the ground truth once per control period of plant
    // time, a frame at any physics step (on the wall clock the runtime's
    // ticks and the plant's steps have a phase of their own): interpolate
    // between the two samples around the tick, when they are neighbours.
    while (g + 1 < gt.rows() && gt.at(g + 1, *gstamp) * 1e-9 <= t + 1e-7) ++g;
    const double t0 = gt.at(g, *gstamp) * 1e-9;
    double w = 0.0;  // the weight of sample g + 1
    if (std::abs(t0 - t) > 1e-7) {
      if (g + 1 >= gt.rows() || t < t0) continue;
      const double t1 = gt.at(g + 1, *gstamp) * 1e-9;
      if (!(t1 - t0 <= kMaxGap_s)) continue;
      w = (t - t0) / (t1 - t0);
    }
    const std::size_t g1 = std::min(g + 1, gt.rows() - 1);
    auto lerp = [&](int col) { return (1.0 - w) * gt.at(g, col) + w * gt.at(g1, col); };
    for (std::size_t k = 0; k < 3; ++k) {
      tp[k] = lerp(gc->pos[k]);
      tv[k] = lerp(gc->vel[k]);
    }
    // The quaternions: normalised linear interpolation on the near side.
    const double sign = [&] {
      double d = 0.0;
      for (std::size_t k = 0; k < 4; ++k) d += gt.at(g, gc->quat[k]) * gt.at(g1, gc->quat[k]);
      return d < 0.0 ? -1.0 : 1.0;
    }();
    double qn = 0.0;
    for (std::size_t k = 0; k < 4; ++k) {
      tq[k] = (1.0 - w) * gt.at(g, gc->quat[k]) + w * sign * gt.at(g1, gc->quat[k]);
      qn += tq[k] * tq[k];
    }
    for (auto& c : tq) c /= std::sqrt(qn);

    double dp2 = 0.0, dv2 = 0.0;
    for (std::size_t k = 0; k < 3; ++k) {
      const double dp = rt.at(r, rc->pos[k]) - tp[k];
      const double dv = rt.at(r, rc->vel[k]) - tv[k];
      dp2 += dp * dp;
      dv2 += dv * dv;
    }
    auto q = [&](int i) { return rt.at(r, rc->quat[static_cast<std::size_t>(i)]); };
    const auto ze = zAxis(q(0), q(1), q(2), q(3));
    const auto zt = zAxis(tq[0], tq[1], tq[2], tq[3]);
    const double ne = std::sqrt(ze[0] * ze[0] + ze[1] * ze[1] + ze[2] * ze[2]);
    const double nt = std::sqrt(zt[0] * zt[0] + zt[1] * zt[1] + zt[2] * zt[2]);
    const double c = (ze[0] * zt[0] + ze[1] * zt[1] + ze[2] * zt[2]) / (ne * nt);
    const double tilt = std::acos(std::max(-1.0, std::min(1.0, c)));
    const double yaw =
        std::remainder(heading(q(0), q(1), q(2), q(3)) - heading(tq[0], tq[1], tq[2], tq[3]), 2.0 * std::numbers::pi);
    if (!std::isfinite(dp2 + dv2 + tilt + yaw)) {
      ++e.non_finite;
      continue;
    }
    e.pos_drift_cm = std::max(e.pos_drift_cm, 100.0 * std::sqrt(dp2));
    e.pos_final_cm = 100.0 * std::sqrt(dp2);
    vel2 += dv2;
    tilt2 += tilt * tilt;
    e.yaw_drift_deg = std::max(e.yaw_drift_deg, std::abs(yaw) * 180.0 / std::numbers::pi);
    ++e.samples;
  }
  if (e.samples == 0) return makeError(rt.path() + ": no tick meets a ground-truth sample of " + gt.path());
  const double n = static_cast<double>(e.samples);
  e.vel_rms_cm_s = 100.0 * std::sqrt(vel2 / n);
  e.tilt_rms_deg = std::sqrt(tilt2 / n) * 180.0 / std::numbers::pi;
  return e;
}

}  // namespace hrp2::judge
