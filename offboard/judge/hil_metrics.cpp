// offboard/judge/hil_metrics.cpp — the figures of a run.
#include "offboard/judge/hil_metrics.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace hrp2::judge {
namespace {

using Vec3 = std::array<double, 3>;
double norm3(const Vec3& a, const Vec3& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

// Target of `name` at time t (hold the last point), interpolated linearly
// inside moving segments; false before its first point.
bool targetAt(const std::vector<TargetPoint>& pts, double t, double move_gap, Vec3& out) {
  const TargetPoint* prev = nullptr;
  const TargetPoint* next = nullptr;
  for (const auto& p : pts) {
    if (p.t <= t) prev = &p;
    else if (next == nullptr) next = &p;
  }
  if (prev == nullptr) return false;
  out = prev->p;
  if (next != nullptr && next->t - prev->t < move_gap) {
    const double a = (t - prev->t) / (next->t - prev->t);
    for (int k = 0; k < 3; ++k) out[static_cast<std::size_t>(k)] += a * (next->p[static_cast<std::size_t>(k)] - prev->p[static_cast<std::size_t>(k)]);
  }
  return true;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const auto k = static_cast<std::size_t>(std::min<double>(static_cast<double>(v.size() - 1), q * static_cast<double>(v.size())));
  return v[k];
}

// Signed distance (m) from point to the convex polygon (counter-clockwise), positive inside.
double signedDistanceInside(const std::vector<std::array<double, 2>>& poly, double x, double y) {
  double inside = 1e9;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& a = poly[i];
    const auto& b = poly[(i + 1) % n];
    const double ex = b[0] - a[0], ey = b[1] - a[1];
    const double len = std::hypot(ex, ey);
    if (len < 1e-12) continue;
    inside = std::min(inside, (ex * (y - a[1]) - ey * (x - a[0])) / len);  // left of edge = inside
  }
  return inside;
}

std::vector<std::array<double, 2>> convexHull(std::vector<std::array<double, 2>> p) {
  std::sort(p.begin(), p.end());
  auto cross = [](const auto& o, const auto& a, const auto& b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  };
  std::vector<std::array<double, 2>> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

}  // namespace

Expected<std::vector<TargetPoint>> readTargets(const std::string& path) {
  auto t = CsvTable::read(path);
  if (!t) return t.error();
  std::vector<TargetPoint> out;
  auto ct = t->column("t"), cn = t->column("name"), cx = t->column("x"), cy = t->column("y"), cz = t->column("z");
  for (const auto* c : {&ct, &cn, &cx, &cy, &cz}) {
    if (!*c) return c->error();
  }
  for (std::size_t r = 0; r < t->rows(); ++r) {
    TargetPoint p;
    p.t = t->at(r, *ct);
    p.name = std::string(t->text(r, *cn));
    p.p = {t->at(r, *cx), t->at(r, *cy), t->at(r, *cz)};
    if (!std::isfinite(p.t) || !std::isfinite(p.p[0]) || !std::isfinite(p.p[1]) || !std::isfinite(p.p[2])) {
      return makeError(t->where(r) + "not t,name,x,y,z numbers");
    }
    out.push_back(p);
  }
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.t < b.t; });
  return out;
}

Expected<Metrics> evaluate(const RunLogs& logs, const EvalOptions& opt) {
  const CsvTable& gt = *logs.ground_truth;
  const CsvTable& mpc = *logs.mpc;
  Metrics m;

  // Task time origin on the runtime clock.
  auto c_meas = mpc.column("t_measured_s"), c_task = mpc.column("task_time_s");
  if (!c_meas) return c_meas.error();
  if (!c_task) return c_task.error();
  // The solver restarts its task clock after a superseded warm-up: take the
  // origin it used last.
  const double origin = mpc.at(mpc.rows() - 1, *c_meas) - mpc.at(mpc.rows() - 1, *c_task);

  std::vector<std::string> need = {"stamp_ns", "base_z", "rhand_x", "rhand_y", "rhand_z", "lhand_x", "lhand_y", "lhand_z",
                                   "rfoot_x", "rfoot_y", "rfoot_z", "lfoot_x", "lfoot_y", "lfoot_z", "com_x", "com_y",
                                   "com_z", "fell", "self_penetration_m", "rhand_contact_n", "lhand_contact_n"};
  std::map<std::string, int> c;
  for (const auto& n : need) {
    auto i = gt.column(n);
    if (!i) return i.error();
    c[n] = *i;
  }
  const std::size_t rows = gt.rows();
  std::vector<double> t(rows);
  for (std::size_t r = 0; r < rows; ++r) t[r] = gt.at(r, c["stamp_ns"]) * 1e-9 - origin;
  m.run_s = t.back() - t.front();
  auto hand = [&](std::size_t r, const std::string& name) -> Vec3 {
    const std::string p = name == "left_hand" ? "lhand_" : "rhand_";
    return {gt.at(r, c[p + "x"]), gt.at(r, c[p + "y"]), gt.at(r, c[p + "z"])};
  };

  // Falls, slip, penetration.
  m.min_base_z = 1e9;
  const Vec3 rf0 = {gt.at(0, c["rfoot_x"]), gt.at(0, c["rfoot_y"]), gt.at(0, c["rfoot_z"])};
  const Vec3 lf0 = {gt.at(0, c["lfoot_x"]), gt.at(0, c["lfoot_y"]), gt.at(0, c["lfoot_z"])};
  for (std::size_t r = 0; r < rows; ++r) {
    m.fell = m.fell || gt.at(r, c["fell"]) > 0.5;
    m.min_base_z = std::min(m.min_base_z, gt.at(r, c["base_z"]));
    const Vec3 rf = {gt.at(r, c["rfoot_x"]), gt.at(r, c["rfoot_y"]), gt.at(r, c["rfoot_z"])};
    const Vec3 lf = {gt.at(r, c["lfoot_x"]), gt.at(r, c["lfoot_y"]), gt.at(r, c["lfoot_z"])};
    m.foot_slip_cm = std::max({m.foot_slip_cm, 100 * norm3(rf, rf0), 100 * norm3(lf, lf0)});
    m.penetration_mm = std::max(m.penetration_mm, 1000 * gt.at(r, c["self_penetration_m"]));
  }

  // Balance margin: capture point xi = c + cdot / omega against the feet's polygon.
  m.balance_margin_cm = 1e9;
  constexpr double kHalfL = 0.11, kHalfW = 0.07;  // sole 0.22 x 0.14 m
  const std::size_t stride = std::max<std::size_t>(1, rows / 5000);
  for (std::size_t r = stride; r + stride < rows; r += stride) {
    const double dt = t[r + stride] - t[r - stride];
    if (dt <= 0) continue;
    const double z = gt.at(r, c["com_z"]);
    const double omega = std::sqrt(9.81 / std::max(z, 0.1));
    const double xi_x = gt.at(r, c["com_x"]) + (gt.at(r + stride, c["com_x"]) - gt.at(r - stride, c["com_x"])) / dt / omega;
    const double xi_y = gt.at(r, c["com_y"]) + (gt.at(r + stride, c["com_y"]) - gt.at(r - stride, c["com_y"])) / dt / omega;
    std::vector<std::array<double, 2>> corners;
    for (const char* f : {"rfoot_", "lfoot_"}) {
      const double fx = gt.at(r, c[std::string(f) + "x"]), fy = gt.at(r, c[std::string(f) + "y"]);
      for (double sx : {-kHalfL, kHalfL}) {
        for (double sy : {-kHalfW, kHalfW}) corners.push_back({fx + sx, fy + sy});
      }
    }
    m.balance_margin_cm = std::min(m.balance_margin_cm, 100 * signedDistanceInside(convexHull(corners), xi_x, xi_y));
  }

  // Contact forces over the last second.
  for (const auto& entry : opt.contact_min_n) {
    const std::string& name = entry.first;
    const std::string col = name == "left_hand" ? "lhand_contact_n" : "rhand_contact_n";
    double sum = 0;
    int n = 0;
    for (std::size_t r = 0; r < rows; ++r) {
      if (t[r] >= t.back() - 1.0) {
        sum += gt.at(r, c[col]);
        ++n;
      }
    }
    m.contact_n[name] = n > 0 ? sum / n : 0.0;
  }

  // Targets: static holds and moving segments, per hand.
  std::map<std::string, std::vector<TargetPoint>> per;
  for (const auto& p : logs.targets) per[p.name].push_back(p);
  double track_sq = 0;
  long track_n = 0;
  for (const auto& [name, pts] : per) {
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const double t_end = i + 1 < pts.size() ? pts[i + 1].t : t.back();
      const bool moving_next = i + 1 < pts.size() && pts[i + 1].t - pts[i].t < opt.move_gap_s;
      if (!moving_next && t_end - pts[i].t >= opt.min_hold_s) {
        HoldError h;
        h.name = name;
        h.t_begin = pts[i].t;
        h.t_end = t_end;
        for (const auto& u : opt.unreachable) {
          const auto at = u.find('@');
          if (at != std::string::npos && u.substr(0, at) == name && std::abs(std::stod(u.substr(at + 1)) - pts[i].t) < 1e-6) h.judged = false;
        }
        double sum = 0;
        int n = 0;
        for (std::size_t r = 0; r < rows; ++r) {
          if (t[r] >= t_end - opt.hold_tail_s && t[r] <= t_end) {
            sum += norm3(hand(r, name), pts[i].p);
            ++n;
          }
        }
        if (n == 0) continue;  // the run ended before this hold
        h.error_cm = 100 * sum / n;
        if (h.judged) m.hand_error_cm = std::max(m.hand_error_cm, h.error_cm);
        m.holds.push_back(h);
      }
    }
    // Moving segments: maximal runs of points closer than move_gap.
    std::size_t i = 0;
    while (i + 1 < pts.size()) {
      if (pts[i + 1].t - pts[i].t >= opt.move_gap_s) {
        ++i;
        continue;
      }
      std::size_t j = i;
      while (j + 1 < pts.size() && pts[j + 1].t - pts[j].t < opt.move_gap_s) ++j;
      const double a = pts[i].t + opt.settle_s, b = pts[j].t;
      for (std::size_t r = 0; r < rows; ++r) {
        if (t[r] < a || t[r] > b) continue;
        Vec3 target;
        if (!targetAt(pts, t[r], opt.move_gap_s, target)) continue;
        const double e = norm3(hand(r, name), target);
        track_sq += e * e;
        ++track_n;
      }
      i = j + 1;
    }
  }
  if (track_n > 0) {
    m.tracking_rms_cm = 100 * std::sqrt(track_sq / static_cast<double>(track_n));
    m.tracked_moving = true;
  }

  // Lag at policy switches: the age of the new policy's measurement when it first acts.
  if (logs.rt != nullptr) {
    auto c_seq = logs.rt->column("plan_seq"), c_age = logs.rt->column("plan_age_ms");
    if (!c_seq) return c_seq.error();
    if (!c_age) return c_age.error();
    std::vector<double> lags;
    for (std::size_t r = 1; r < logs.rt->rows(); ++r) {
      if (logs.rt->at(r, *c_seq) != logs.rt->at(r - 1, *c_seq) && logs.rt->at(r, *c_age) >= 0) lags.push_back(logs.rt->at(r, *c_age));
    }
    m.policy_switches = static_cast<int>(lags.size());
    m.lag_p50_ms = quantile(lags, 0.5);
    m.lag_p99_ms = quantile(lags, 0.99);
    m.lag_max_ms = lags.empty() ? 0 : *std::max_element(lags.begin(), lags.end());
  }
  return m;
}

}  // namespace hrp2::judge
