// offboard/mpc/scripted_targets.cpp — "T:NAME=x,y,z" parsing and release.
#include "offboard/mpc/scripted_targets.h"

#include <cmath>
#include <cstdlib>
#include <cstring>

namespace hrp2::mpc {
namespace {

bool parseNumber(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end != nullptr && *end == '\0' && std::isfinite(out);
}

}  // namespace

Status ScriptedTargets::add(const std::string& spec) {
  const auto bad = [&](const std::string& why) {
    return makeError("--target '" + spec + "': " + why + " (expected NAME=x,y,z or T:NAME=x,y,z)");
  };
  Entry e;
  std::string rest = spec;
  const auto colon = rest.find(':');
  const auto eq = rest.find('=');
  if (eq == std::string::npos) return bad("no '='");
  if (colon != std::string::npos && colon < eq) {
    if (!parseNumber(rest.substr(0, colon), e.t) || e.t < 0) return bad("the time is not a non-negative number");
    rest = rest.substr(colon + 1);
  }
  const auto eq2 = rest.find('=');
  e.name = rest.substr(0, eq2);
  if (e.name.empty() || e.name.size() >= policy::EndEffectorTarget{}.name.size()) return bad("bad target name");
  std::string xyz = rest.substr(eq2 + 1);
  for (int i = 0; i < 3; ++i) {
    const auto comma = xyz.find(',');
    const std::string num = i < 2 ? xyz.substr(0, comma) : xyz;
    if ((i < 2 && comma == std::string::npos) || !parseNumber(num, e.pos[static_cast<std::size_t>(i)]))
      return bad("the position is not three numbers");
    if (i < 2) xyz = xyz.substr(comma + 1);
  }
  entries_.push_back(std::move(e));
  return {};
}

bool ScriptedTargets::poll(policy::TargetMsg& out) {
  out = policy::TargetMsg{};
  for (auto& e : entries_) {
    if (e.sent || e.t > now_ || out.n >= policy::kMaxTargets) continue;
    auto& t = out.targets[static_cast<std::size_t>(out.n++)];
    std::strncpy(t.name.data(), e.name.c_str(), t.name.size() - 1);
    t.pos = e.pos;
    e.sent = true;
  }
  if (out.n == 0) return false;
  out.seq = ++seq_;
  return true;
}

void ScriptedTargets::onCycle(const CycleReport& r, const MpcLoop& /*loop*/) { now_ = r.task_time; }

}  // namespace hrp2::mpc
