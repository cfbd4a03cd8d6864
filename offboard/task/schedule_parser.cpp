// offboard/task/schedule_parser.cpp — contacts, per-phase contacts, support and swings.
#include "offboard/task/schedule_parser.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace hrp2::task {

int TaskSpec::contactIndex(const std::string& limb) const {
  for (std::size_t i = 0; i < contacts.size(); ++i)
    if (contacts[i].name == limb) return static_cast<int>(i);
  return -1;
}

namespace {

std::string limbList(const TaskSpec& t) {
  std::string s;
  for (const auto& c : t.contacts) s += (s.empty() ? "" : ", ") + c.name;
  return s;
}

bool has(const std::vector<std::string>& v, const std::string& x) { return std::find(v.begin(), v.end(), x) != v.end(); }

// [x, y] or [x, y, z] in metres.
Status readXyz(const YamlReader& r, const YAML::Node& n, const std::string& field, FootholdRule& to) {
  std::vector<double> v;
  if (Status s = r.numbers(n, field, v); !s) return r.err(n, field, "expected [x, y] or [x, y, z] in metres");
  if (v.size() != 2 && v.size() != 3)
    return r.err(n, field, "expected [x, y] or [x, y, z] (2 or 3 numbers), got " + std::to_string(v.size()));
  to.xyz = {v[0], v[1], v.size() == 3 ? v[2] : 0.0};
  to.has_z = v.size() == 3;
  return {};
}

// g(key): "phase 'P', field 'swing.LIMB.key'", how messages name a field of this swing.
template <class Field>
Status parseSwing(const YamlReader& r, const YAML::Node& n, const Field& g, SwingSpec& s) {
  s.where = r.ref(n);
  if (Status st = r.requireMap(n, g("")); !st) return st;
  static const std::set<std::string> kKeys = {"at", "offset", "from", "height", "yaw_deg"};
  for (const auto& kv : n)
    if (!kKeys.count(kv.first.Scalar()))
      return r.err(kv.first, g("." + kv.first.Scalar()), "unknown field (expected one of: at, from, height, offset, yaw_deg)");
  if (static_cast<bool>(n["at"]) == static_cast<bool>(n["offset"]))
    return r.err(n, g(""), "needs one of 'at' (a world point) or 'offset' (from a foothold)");
  if (n["at"]) {
    s.to.kind = FootholdRule::Kind::kAt;
    if (Status st = readXyz(r, n["at"], g(".at"), s.to); !st) return st;
    if (n["from"]) return r.err(n["from"], g(".from"), "goes with 'offset', not 'at'");
  } else {
    s.to.kind = FootholdRule::Kind::kOffset;
    if (Status st = readXyz(r, n["offset"], g(".offset"), s.to); !st) return st;
    if (n["from"]) {
      if (Status st = r.string(n["from"], g(".from"), s.to.from); !st) return st;
    }
  }
  if (n["height"]) {
    if (Status st = r.nonNegative(n["height"], g(".height"), s.height); !st) return st;
  }
  if (n["yaw_deg"]) {
    if (Status st = r.number(n["yaw_deg"], g(".yaw_deg"), s.yaw_deg); !st) return st;
    if (std::abs(s.yaw_deg) > 90) return r.err(n["yaw_deg"], g(".yaw_deg"), "must be within [-90, 90] degrees");
  }
  return {};
}

// Every name in `names` is a declared limb.
Status checkLimbs(const YamlReader& r, const YAML::Node& n, const std::string& field, const TaskSpec& t,
                  const std::vector<std::string>& names) {
  for (const auto& x : names)
    if (t.contactIndex(x) < 0)
      return r.err(n, field, "no contact named '" + x + "' (contacts: " + limbList(t) + ")");
  return {};
}

}  // namespace

Status parseContacts(const YamlReader& r, const YAML::Node& n, std::vector<ContactSpec>& out) {
  if (!n.IsMap() || n.size() == 0) return r.err(n, "contacts", "expected a mapping of limbs, e.g. {right_foot: {site: right_foot}}");
  for (const auto& kv : n) {
    ContactSpec c;
    c.name = kv.first.Scalar();
    c.where = r.ref(kv.first);
    const std::string f = "contacts." + c.name;
    if (Status s = r.requireMap(kv.second, f); !s) return s;
    if (Status s = r.checkKeys(kv.second, f, {"site"}); !s) return s;
    if (!kv.second["site"]) return r.err(kv.second, f + ".site", "missing (the limb's site: its placement is its foothold)");
    if (Status s = r.string(kv.second["site"], f + ".site", c.site); !s) return s;
    for (const auto& o : out)
      if (o.name == c.name) return r.err(kv.first, f, "duplicate contact name");
    out.push_back(std::move(c));
  }
  return {};
}

Status parsePhaseSchedule(const YamlReader& r, const YAML::Node& n, PhaseSpec& p) {
  auto g = [&](const std::string& k) { return "phase '" + p.name + "', field '" + k + "'"; };
  if (n["contacts"]) {
    std::vector<std::string> v;
    if (Status s = r.strings(n["contacts"], g("contacts"), v); !s) return s;
    p.contacts = std::move(v);
  }
  if (n["support"]) {
    std::vector<std::string> v;
    if (Status s = r.strings(n["support"], g("support"), v); !s) return s;
    p.support = std::move(v);
  }
  if (const auto sw = n["swing"]) {
    if (!sw.IsMap() || sw.size() == 0) return r.err(sw, g("swing"), "expected a mapping of limbs to their swings");
    for (const auto& kv : sw) {
      SwingSpec s;
      const std::string limb = kv.first.Scalar();
      const auto field = [&](const std::string& k) { return g("swing." + limb + k); };
      if (Status st = parseSwing(r, kv.second, field, s); !st) return st;
      p.swings[kv.first.Scalar()] = std::move(s);
    }
  }
  return {};
}

Status checkSchedule(const YamlReader& r, const YAML::Node& root, bool lookahead_given, TaskSpec& t) {
  const YAML::Node phases = root["phases"];
  auto g = [&](const PhaseSpec& p, const std::string& k) { return "phase '" + p.name + "', field '" + k + "'"; };
  if (t.contacts.empty()) {
    for (std::size_t i = 0; i < t.phases.size(); ++i) {
      const PhaseSpec& p = t.phases[i];
      for (const char* k : kScheduleKeys)
        if (phases[i][k]) return r.err(phases[i][k], g(p, k), "needs the task's contacts section (the limbs that may touch)");
    }
    for (const auto& term : t.terms)
      if (term.support_from_schedule)
        return term.at("support").error("term '" + term.name + "', field 'support'",
                                        "'schedule' needs the task's contacts section");
    return {};
  }
  if (lookahead_given && !t.phase_lookahead)
    return r.err(root["phase_lookahead"], "phase_lookahead",
                 "a task with contacts plans each knot in the phase of its time: must be true");
  t.phase_lookahead = true;
  const bool cp_follows = std::any_of(t.terms.begin(), t.terms.end(), [](const TermSpec& x) { return x.support_from_schedule; });
  std::vector<std::string> all;
  for (const auto& c : t.contacts) all.push_back(c.name);
  std::vector<std::string> prev = all, landed;
  for (std::size_t i = 0; i < t.phases.size(); ++i) {
    PhaseSpec& p = t.phases[i];
    const YAML::Node n = phases[i];
    if (p.contacts) {
      if (Status s = checkLimbs(r, n["contacts"], g(p, "contacts"), t, *p.contacts); !s) return s;
    }
    if (p.support) {
      if (Status s = checkLimbs(r, n["support"], g(p, "support"), t, *p.support); !s) return s;
    }
    std::vector<std::string> swinging;
    for (const auto& [limb, sw] : p.swings) {
      const YAML::Node sn = n["swing"][limb];
      if (t.contactIndex(limb) < 0)
        return r.err(sn, g(p, "swing." + limb), "no contact named '" + limb + "' (contacts: " + limbList(t) + ")");
      if (!sw.to.from.empty() && t.contactIndex(sw.to.from) < 0)
        return r.err(sn["from"], g(p, "swing." + limb + ".from"),
                     "no contact named '" + sw.to.from + "' (contacts: " + limbList(t) + ")");
      if (!std::isfinite(p.duration))
        return r.err(sn, g(p, "swing." + limb), "a swing lands at its phase's end: the phase needs a duration");
      if (p.until)
        return r.err(n["until"], g(p, "until"), "a phase with a swing ends at its duration, not on a condition");
      swinging.push_back(limb);
    }
    if (p.contacts) {
      for (const auto& limb : swinging)
        if (has(*p.contacts, limb))
          return r.err(n["contacts"], g(p, "contacts"), "'" + limb + "' swings in this phase: it is not in contact");
    } else {
      std::vector<std::string> c;
      for (const auto& limb : all)
        if ((i == 0 || has(prev, limb) || has(landed, limb)) && !has(swinging, limb)) c.push_back(limb);
      p.contacts = std::move(c);
    }
    if (p.support) {
      for (const auto& limb : *p.support)
        if (!has(*p.contacts, limb))
          return r.err(n["support"], g(p, "support"), "'" + limb + "' is not in contact in this phase");
    } else {
      p.support = p.contacts;
    }
    if (cp_follows && p.support->empty())
      return r.err(n, g(p, "support"), "empty: the capture point follows the schedule and needs a support limb");
    prev = *p.contacts;
    landed = swinging;
  }
  return {};
}

}  // namespace hrp2::task
