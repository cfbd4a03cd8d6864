// offboard/solver/control_map.cpp — actuator selection and bounds.
#include "offboard/solver/control_map.h"

#include <algorithm>
#include <limits>
#include <string>

namespace hrp2::solver {
namespace {

void fillBounds(const mjModel* m, ControlMap& c) {
  const double inf = std::numeric_limits<double>::infinity();
  c.lower.resize(c.actuator.size());
  c.upper.resize(c.actuator.size());
  for (std::size_t i = 0; i < c.actuator.size(); ++i) {
    const int a = c.actuator[i];
    const bool limited = m->actuator_ctrllimited[a] != 0;
    c.lower[i] = limited ? m->actuator_ctrlrange[2 * a] : -inf;
    c.upper[i] = limited ? m->actuator_ctrlrange[2 * a + 1] : inf;
  }
  c.hold.assign(static_cast<std::size_t>(m->nu), 0.0);
}

}  // namespace

bool ControlMap::all(const mjModel* m) const noexcept {
  if (nu() != m->nu) return false;
  for (int c = 0; c < nu(); ++c)
    if (actuator[static_cast<std::size_t>(c)] != c) return false;
  return true;
}

ControlMap ControlMap::allActuators(const mjModel* m) {
  ControlMap c;
  for (int a = 0; a < m->nu; ++a) c.actuator.push_back(a);
  fillBounds(m, c);
  return c;
}

Expected<ControlMap> ControlMap::named(const mjModel* m, const std::vector<std::string>& names) {
  ControlMap c;
  for (const auto& n : names) {
    const int a = mj_name2id(m, mjOBJ_ACTUATOR, n.c_str());
    if (a < 0) return makeError("no actuator named '" + n + "' in the model");
    if (std::find(c.actuator.begin(), c.actuator.end(), a) != c.actuator.end())
      return makeError("actuator '" + n + "' listed twice");
    c.actuator.push_back(a);
  }
  fillBounds(m, c);
  return c;
}

void ControlMap::apply(const double* u, double* ctrl) const noexcept {
  std::copy(hold.begin(), hold.end(), ctrl);
  for (std::size_t c = 0; c < actuator.size(); ++c) ctrl[actuator[c]] = u[c];
}

void ControlMap::extract(const double* ctrl, double* u) const noexcept {
  for (std::size_t c = 0; c < actuator.size(); ++c) u[c] = ctrl[actuator[c]];
}

void ControlMap::clamp(double* u) const noexcept {
  for (std::size_t c = 0; c < actuator.size(); ++c) u[c] = std::clamp(u[c], lower[c], upper[c]);
}

}  // namespace hrp2::solver
