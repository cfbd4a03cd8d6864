// offboard/judge/switch_jumps.cpp — the discontinuity metric.
#include "offboard/judge/switch_jumps.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "hal/robot_description.h"

namespace hrp2::judge {

Expected<JointRange> parseJointRange(std::string_view text) {
  const auto bad = [&] {
    return makeError("joint range '" + std::string(text) + "': expected FIRST-LAST or one joint, within 0-" +
                     std::to_string(hal::kNumJoints - 1));
  };
  const std::size_t dash = text.find('-');
  const auto first = csv::parseNumber(text.substr(0, dash));
  const auto last = dash == std::string_view::npos ? first : csv::parseNumber(text.substr(dash + 1));
  if (!first || !last) return bad();
  JointRange r{static_cast<int>(*first), static_cast<int>(*last)};
  if (r.first != *first || r.last != *last || r.first < 0 || r.last < r.first || r.last >= hal::kNumJoints) return bad();
  return r;
}

Expected<SwitchJumps> switchJumps(const csv::CsvTable& rt, JointRange joints, double skip_s) {
  auto c_t = rt.column("t_s"), c_mode = rt.column("mode"), c_seq = rt.column("plan_seq");
  for (const auto* c : {&c_t, &c_mode, &c_seq}) {
    if (!*c) return c->error();
  }
  std::vector<int> c_cmd;
  for (int j = joints.first; j <= joints.last; ++j) {
    auto c = rt.column("cmd" + std::to_string(j));
    if (!c) return c.error();
    c_cmd.push_back(*c);
  }
  const double t0 = rt.at(0, *c_t);
  double switch_sum = 0, switch_max = 0, other_sum = 0;
  int switches = 0;
  std::vector<double> other;
  for (std::size_t r = 1; r < rt.rows(); ++r) {
    const bool counted = rt.text(r, *c_mode) == "tracking" && rt.text(r - 1, *c_mode) == "tracking" &&
                         rt.at(r, *c_t) - t0 >= skip_s;
    if (!counted) continue;
    double d = 0;
    for (const int c : c_cmd) d = std::max(d, std::abs(rt.at(r, c) - rt.at(r - 1, c)));
    if (rt.at(r, *c_seq) != rt.at(r - 1, *c_seq)) {
      ++switches;
      switch_sum += d;
      switch_max = std::max(switch_max, d);
    } else {
      other_sum += d;
      other.push_back(d);
    }
  }
  SwitchJumps s;
  s.switches = switches;
  s.switch_mean_mrad = switches > 0 ? 1000 * switch_sum / switches : 0;
  s.switch_max_mrad = 1000 * switch_max;
  if (!other.empty()) {
    const auto n = static_cast<double>(other.size());
    std::sort(other.begin(), other.end());
    s.other_mean_mrad = 1000 * other_sum / n;
    s.other_p99_mrad = 1000 * other[static_cast<std::size_t>(0.99 * (n - 1))];
  }
  return s;
}

}  // namespace hrp2::judge
