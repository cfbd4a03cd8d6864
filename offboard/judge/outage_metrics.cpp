// offboard/judge/outage_metrics.cpp — trips, resumes, fallbacks, falls.
#include "offboard/judge/outage_metrics.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "hal/robot_description.h"

namespace hrp2::judge {

Expected<OutageFigures> outageFigures(const CsvTable& rt, const CsvTable& gt, double after_s, double min_base_z) {
  OutageFigures f;
  auto c_t = rt.column("t_s"), c_mode = rt.column("mode");
  if (!c_t) return c_t.error();
  if (!c_mode) return c_mode.error();
  std::vector<int> c_cmd;
  for (int j = 0; j < hal::kNumJoints; ++j) {
    auto c = rt.column("cmd" + std::to_string(j));
    if (!c) return c.error();
    c_cmd.push_back(*c);
  }
  if (rt.rows() < 2) return makeError(rt.path() + ": fewer than two ticks");
  const double period = rt.at(1, *c_t) - rt.at(0, *c_t);

  bool was_tracking = false;
  for (std::size_t r = 0; r < rt.rows(); ++r) {
    const std::string_view mode = rt.text(r, *c_mode);
    const double t = rt.at(r, *c_t);
    if (!f.tripped) {
      if (mode == "tracking") was_tracking = true;
      if (was_tracking && mode == "hold" && t >= after_s) {
        f.tripped = true;
        f.t_trip = t;
      }
      continue;
    }
    if (!f.resumed && !f.fallback && mode == "tracking" && r > 0) {
      f.resumed = true;
      f.t_resume = t;
      f.resume_after_ms = (t - f.t_trip) * 1e3;
      for (int j = 0; j < hal::kNumJoints; ++j) {
        const double step = std::abs(rt.at(r, c_cmd[static_cast<std::size_t>(j)]) - rt.at(r - 1, c_cmd[static_cast<std::size_t>(j)]));
        if (step > f.resume_step_rad) {
          f.resume_step_rad = step;
          f.resume_step_limit = hal::joints()[static_cast<std::size_t>(j)].max_velocity_rad_s * period;
        }
      }
    }
    if (!f.fallback && (mode == "fallback" || mode == "damping")) {
      f.fallback = true;
      f.t_fallback = t;
    }
  }
  f.last_mode = std::string(rt.text(rt.rows() - 1, *c_mode));

  auto c_stamp = gt.column("stamp_ns"), c_fell = gt.column("fell"), c_z = gt.column("base_z");
  if (!c_stamp) return c_stamp.error();
  if (!c_fell) return c_fell.error();
  if (!c_z) return c_z.error();
  if (gt.rows() == 0) return makeError(gt.path() + ": no samples");
  f.t_end = gt.at(gt.rows() - 1, *c_stamp) * 1e-9;
  for (std::size_t r = 0; r < gt.rows(); ++r) {
    if (gt.at(r, *c_fell) > 0.5 || gt.at(r, *c_z) < min_base_z) {
      f.fell = true;
      f.t_fall = gt.at(r, *c_stamp) * 1e-9;
      break;
    }
  }
  // A plant that stopped (a fall ends the run in a HAL fault) has no more samples.
  const double end = f.fell ? f.t_fall : std::max(f.t_end, rt.at(rt.rows() - 1, *c_t));
  f.seconds_standing = f.tripped ? std::max(0.0, end - f.t_trip) : 0.0;
  return f;
}

}  // namespace hrp2::judge
