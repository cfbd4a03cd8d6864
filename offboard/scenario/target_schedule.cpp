// offboard/scenario/target_schedule.cpp — a scenario's target points, circles and the task's phases as one schedule.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>

#include "offboard/scenario/scenario_spec.h"
#include "offboard/task/task_spec.h"

namespace hrp2::scenario {
namespace {

// `v` as printf's %.Nf writes it, read back: the rounding the solver's
// --target text carries (and the schedule files always had).
double rounded(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return std::strtod(buf, nullptr);
}

void expandCircle(const TargetItem& c, double duration_s, std::vector<TargetPoint>& out) {
  const double to = c.to < 0 ? duration_s + c.to : c.to;
  const double w = 2 * std::numbers::pi / c.period;
  // Accumulated steps, not from + i * step: the schedule's points are
  // defined by this walk (the shell scripts' awk did the same).
  for (double t = c.from; t <= to + 1e-9; t += c.step) {
    const double a = w * (t - c.from);
    TargetPoint p;
    p.t = rounded(t, 2);
    p.name = c.point.name;
    p.p = {rounded(c.centre[0], 4), rounded(c.centre[1] - c.radius * std::cos(a), 4),
           rounded(c.centre[2] + c.radius * std::sin(a), 4)};
    out.push_back(p);
  }
}

}  // namespace

Expected<std::vector<TargetPoint>> targetSchedule(const ScenarioSpec& s) {
  std::vector<TargetPoint> out;
  for (const TargetItem& item : s.targets) {
    if (item.circle) expandCircle(item, s.duration_s, out);
    else out.push_back(item.point);
  }
  if (s.targets_from_task) {
    auto task = task::parseTaskFile(s.task);
    if (!task) return task.error();
    double t = 0;
    for (std::size_t i = 0; i < task->phases.size(); ++i) {
      const task::PhaseSpec& ph = task->phases[i];
      for (const auto& [name, p] : ph.targets) out.push_back(TargetPoint{t, name, p});
      if (ph.until || !std::isfinite(ph.duration)) {
        // The next phase's start is not known in advance: nothing after it can be judged by time.
        for (std::size_t k = i + 1; k < task->phases.size(); ++k) {
          if (!task->phases[k].targets.empty()) {
            return ph.where.error("phase '" + ph.name + "'",
                                  "ends on a condition or never, so the targets of phase '" + task->phases[k].name +
                                      "' have no time to be judged at (scenario " + s.file + ", targets.from_task)");
          }
        }
        break;
      }
      t += ph.duration;
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const TargetPoint& a, const TargetPoint& b) { return a.t < b.t; });
  return out;
}

}  // namespace hrp2::scenario
