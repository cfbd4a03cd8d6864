// offboard/scenario/scenario_parser.cpp — YAML to ScenarioSpec, with file:line errors.
//
// Read with the task parser's machinery (offboard/task/yaml_reader.h): every
// node's type is checked before it is read and every mapping for unknown
// keys. A file that extends another is read on top of it: keys it sets
// replace the base's (maps merge key by key: robot, robot.sim, solver,
// runtime, criteria, criteria.contact; lists replace: targets.points,
// faults, criteria.unreachable).
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "offboard/scenario/scenario_flags.h"
#include "offboard/scenario/scenario_spec.h"
#include "offboard/task/task_instance.h"
#include "offboard/task/yaml_reader.h"
#include "rt/core/input_file.h"

namespace hrp2::scenario {

using task::YamlReader;

std::string_view toString(Clock c) { return c == Clock::kLockstep ? "lockstep" : "wallclock"; }

std::string_view toString(RobotPath p) {
  switch (p) {
    case RobotPath::kSim: return "sim";
    case RobotPath::kShm: return "shm";
    case RobotPath::kCan: return "can";
  }
  return "?";
}

std::string_view toString(Fault::Kind k) {
  switch (k) {
    case Fault::Kind::kKillSolver: return "kill_solver";
    case Fault::Kind::kPauseSolver: return "pause_solver";
    case Fault::Kind::kLinkOutage: return "link_outage";
    case Fault::Kind::kPush: return "push";
    case Fault::Kind::kLinkImpairment: return "link_impairment";
  }
  return "?";
}

std::string shippedScenarioPath(const std::string& name) {
  return std::string(HRP2_SCENARIO_DIR) + "/" + name + ".yaml";
}

namespace {

constexpr std::uintmax_t kMaxScenarioFileBytes = 1 << 20;
constexpr int kMaxExtends = 8;

std::string relativeTo(const std::string& file, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute()) return path;
  return (std::filesystem::path(file).parent_path() / p).lexically_normal().string();
}

// `value` as the flag value text: a number (finite), true/false or a word.
Status scalarValue(const YamlReader& r, const YAML::Node& n, const std::string& field, const FlagDef& def,
                   std::string& out) {
  switch (def.type) {
    case FlagType::kNumber: {
      double v = 0;
      if (Status s = r.number(n, field, v); !s) return s;
      if (v < def.min || v > def.max) {
        return r.err(n, field, "must be in [" + formatNumber(def.min) + ", " + formatNumber(def.max) + "], got " + n.Scalar());
      }
      out = n.Scalar();
      return {};
    }
    case FlagType::kBool: {
      bool b = false;
      if (Status s = r.boolean(n, field, b); !s) return s;
      out = b ? "true" : "false";
      return {};
    }
    case FlagType::kWord: {
      std::set<std::string> allowed(def.words.begin(), def.words.end());
      return r.oneOf(n, field, allowed, out);
    }
  }
  return {};
}

// A map of settings with known keys (solver:, runtime:), merged into `out`.
Status parseSettings(const YamlReader& r, const YAML::Node& n, const std::string& field,
                     const std::vector<FlagDef>& defs, KeyValues& out) {
  if (Status s = r.requireMap(n, field); !s) return s;
  std::set<std::string> allowed;
  for (const auto& d : defs) allowed.insert(d.key);
  if (Status s = r.checkKeys(n, field, allowed); !s) return s;
  for (const auto& kv : n) {
    const std::string key = kv.first.Scalar();
    std::string text;
    if (Status s = scalarValue(r, kv.second, field + "." + key, *findFlag(defs, key), text); !s) return s;
    setKey(out, key, text);
  }
  return {};
}

Status parseRobot(const YamlReader& r, const YAML::Node& n, RobotSpec& robot) {
  robot.where = r.ref(n);
  if (Status s = r.requireMap(n, "robot"); !s) return s;
  if (Status s = r.checkKeys(n, "robot", {"plant", "sim", "path", "model"}); !s) return s;
  if (n["plant"]) {
    if (Status s = r.oneOf(n["plant"], "robot.plant", {"nominal", "realistic"}, robot.plant); !s) return s;
  }
  if (const auto sim = n["sim"]) {
    if (Status s = r.requireMap(sim, "robot.sim"); !s) return s;
    for (const auto& kv : sim) {
      const std::string key = kv.first.Scalar();
      if (key == "plant" || key == "scene" || key == "log" || key == "mode") {
        return r.err(kv.first, "robot.sim." + key, "set by the scenario itself (robot.plant, the task's scene, the run's logs, the clock)");
      }
      std::string v;
      if (Status s = r.string(kv.second, "robot.sim." + key, v); !s) return s;
      if (v.find_first_of(", ") != std::string::npos) return r.err(kv.second, "robot.sim." + key, "a value without commas or spaces");
      setKey(robot.sim, key, v);
    }
  }
  if (n["path"]) {
    std::string p;
    if (Status s = r.oneOf(n["path"], "robot.path", {"sim", "shm", "can"}, p); !s) return s;
    robot.path = p == "sim" ? RobotPath::kSim : p == "shm" ? RobotPath::kShm : RobotPath::kCan;
  }
  if (n["model"]) {
    if (Status s = r.string(n["model"], "robot.model", robot.model); !s) return s;
    if (robot.model != "nominal" && robot.model != "identify") robot.model = relativeTo(r.file(), robot.model);
  }
  return {};
}

Status parseTargetItem(const YamlReader& r, const YAML::Node& n, const std::string& f, TargetItem& item) {
  item.where = r.ref(n);
  if (Status s = r.requireMap(n, f); !s) return s;
  if (n["circle"]) {
    if (Status s = r.checkKeys(n, f, {"circle"}); !s) return s;
    const YAML::Node c = n["circle"];
    const std::string g = f + ".circle";
    if (Status s = r.requireMap(c, g); !s) return s;
    if (Status s = r.checkKeys(c, g, {"name", "from", "to", "centre", "radius", "step", "period"}); !s) return s;
    for (const char* k : {"name", "from", "to", "centre", "radius"}) {
      if (!c[k]) return r.err(c, g + "." + k, "missing");
    }
    item.circle = true;
    if (Status s = r.string(c["name"], g + ".name", item.point.name); !s) return s;
    if (Status s = r.nonNegative(c["from"], g + ".from", item.from); !s) return s;
    if (Status s = r.number(c["to"], g + ".to", item.to); !s) return s;
    if (item.to >= 0 && item.to < item.from) return r.err(c["to"], g + ".to", "before 'from'");
    if (Status s = r.point(c["centre"], g + ".centre", item.centre); !s) return s;
    if (Status s = r.positive(c["radius"], g + ".radius", item.radius); !s) return s;
    if (c["step"]) {
      if (Status s = r.positive(c["step"], g + ".step", item.step); !s) return s;
    }
    if (c["period"]) {
      if (Status s = r.positive(c["period"], g + ".period", item.period); !s) return s;
    }
    return {};
  }
  if (Status s = r.checkKeys(n, f, {"t", "name", "at"}); !s) return s;
  for (const char* k : {"t", "name", "at"}) {
    if (!n[k]) return r.err(n, f + "." + k, "missing (a point is {t, name, at}; or {circle: {...}})");
  }
  if (Status s = r.nonNegative(n["t"], f + ".t", item.point.t); !s) return s;
  if (Status s = r.string(n["name"], f + ".name", item.point.name); !s) return s;
  return r.point(n["at"], f + ".at", item.point.p);
}

Status parseTargets(const YamlReader& r, const YAML::Node& n, ScenarioSpec& s) {
  if (Status st = r.requireMap(n, "targets"); !st) return st;
  if (Status st = r.checkKeys(n, "targets", {"send", "from_task", "points"}); !st) return st;
  if (n["send"]) {
    if (Status st = r.boolean(n["send"], "targets.send", s.send_targets); !st) return st;
  }
  if (n["from_task"]) {
    if (Status st = r.boolean(n["from_task"], "targets.from_task", s.targets_from_task); !st) return st;
  }
  if (const auto pts = n["points"]) {
    if (!pts.IsSequence()) return r.err(pts, "targets.points", "expected a list of points and circles");
    s.targets.clear();
    for (std::size_t i = 0; i < pts.size(); ++i) {
      TargetItem item;
      if (Status st = parseTargetItem(r, pts[i], "targets.points[" + std::to_string(i) + "]", item); !st) return st;
      s.targets.push_back(item);
    }
  }
  return {};
}

Status parseFault(const YamlReader& r, const YAML::Node& n, const std::string& f, Fault& fault) {
  fault.where = r.ref(n);
  static const std::set<std::string> kinds = {"kill_solver", "pause_solver", "link_outage", "push", "link_impairment"};
  if (!n.IsMap() || n.size() != 1) {
    return r.err(n, f, "a fault is one of {kill_solver: ..}, {pause_solver: ..}, {link_outage: ..}, {push: ..}, {link_impairment: ..}");
  }
  if (Status s = r.checkKeys(n, f, kinds); !s) return s;
  const std::string kind = n.begin()->first.Scalar();
  const YAML::Node a = n.begin()->second;
  const std::string g = f + "." + kind;
  if (Status s = r.requireMap(a, g); !s) return s;
  auto need = [&](std::initializer_list<const char*> keys) -> Status {
    for (const char* k : keys) {
      if (!a[k]) return r.err(a, g + "." + k, "missing");
    }
    return {};
  };
  if (kind == "kill_solver") {
    fault.kind = Fault::Kind::kKillSolver;
    if (Status s = r.checkKeys(a, g, {"at"}); !s) return s;
    if (Status s = need({"at"}); !s) return s;
  } else if (kind == "pause_solver" || kind == "link_outage") {
    fault.kind = kind == "pause_solver" ? Fault::Kind::kPauseSolver : Fault::Kind::kLinkOutage;
    if (Status s = r.checkKeys(a, g, {"at", "ms"}); !s) return s;
    if (Status s = need({"at", "ms"}); !s) return s;
    if (Status s = r.positive(a["ms"], g + ".ms", fault.ms); !s) return s;
  } else if (kind == "push") {
    fault.kind = Fault::Kind::kPush;
    if (Status s = r.checkKeys(a, g, {"at", "force", "duration"}); !s) return s;
    if (Status s = need({"at", "force", "duration"}); !s) return s;
    if (Status s = r.point(a["force"], g + ".force", fault.force_n); !s) return r.err(a["force"], g + ".force", "expected [fx, fy, fz] in newtons");
    if (Status s = r.positive(a["duration"], g + ".duration", fault.duration_s); !s) return s;
  } else {
    fault.kind = Fault::Kind::kLinkImpairment;
    if (Status s = r.checkKeys(a, g, {"loss_pct", "delay_ms", "jitter_ms"}); !s) return s;
    if (a["loss_pct"]) {
      if (Status s = r.nonNegative(a["loss_pct"], g + ".loss_pct", fault.loss_pct); !s) return s;
      if (fault.loss_pct > 100) return r.err(a["loss_pct"], g + ".loss_pct", "at most 100");
    }
    if (a["delay_ms"]) {
      if (Status s = r.nonNegative(a["delay_ms"], g + ".delay_ms", fault.delay_ms); !s) return s;
    }
    if (a["jitter_ms"]) {
      if (Status s = r.nonNegative(a["jitter_ms"], g + ".jitter_ms", fault.jitter_ms); !s) return s;
      if (fault.jitter_ms > fault.delay_ms) return r.err(a["jitter_ms"], g + ".jitter_ms", "at most delay_ms (a policy never arrives early)");
    }
    return {};
  }
  return r.nonNegative(a["at"], g + ".at", fault.at_s);
}

Status parseCriteria(const YamlReader& r, const YAML::Node& n, ScenarioSpec& s) {
  if (Status st = r.requireMap(n, "criteria"); !st) return st;
  if (Status st = r.checkKeys(n, "criteria",
                              {"hand_error_cm", "tracking_rms_cm", "foot_slip_cm", "penetration_mm", "min_base_z",
                               "zero_overruns", "contact", "unreachable", "min_hold_s", "settle_s", "outage",
                               "min_standing_s", "switch_jumps"});
      !st)
    return st;
  judge::Criteria& c = s.criteria;
  const std::pair<const char*, double*> limits[] = {{"hand_error_cm", &c.max_hand_error_cm},
                                                    {"tracking_rms_cm", &c.max_tracking_rms_cm},
                                                    {"foot_slip_cm", &c.max_foot_slip_cm},
                                                    {"penetration_mm", &c.max_penetration_mm},
                                                    {"min_base_z", &c.min_base_z},
                                                    {"min_hold_s", &s.eval.min_hold_s},
                                                    {"settle_s", &s.eval.settle_s}};
  for (const auto& [key, dst] : limits) {
    if (n[key]) {
      if (Status st = r.positive(n[key], std::string("criteria.") + key, *dst); !st) return st;
    }
  }
  if (n["zero_overruns"]) {
    if (Status st = r.boolean(n["zero_overruns"], "criteria.zero_overruns", c.zero_overruns); !st) return st;
  }
  if (const auto ct = n["contact"]) {
    if (Status st = r.requireMap(ct, "criteria.contact"); !st) return st;
    if (Status st = r.checkKeys(ct, "criteria.contact", {"right_hand", "left_hand"}); !st) return st;
    for (const auto& kv : ct) {
      double v = 0;
      if (Status st = r.positive(kv.second, "criteria.contact." + kv.first.Scalar(), v); !st) return st;
      c.contact_min_n[kv.first.Scalar()] = v;
    }
  }
  if (const auto u = n["unreachable"]) {
    std::vector<std::string> items;
    if (Status st = r.strings(u, "criteria.unreachable", items); !st) return st;
    for (const auto& it : items) {
      const auto at = it.find('@');
      char* end = nullptr;
      if (at == std::string::npos || at == 0 || (std::strtod(it.c_str() + at + 1, &end), *end != '\0') || at + 1 == it.size()) {
        return r.err(u, "criteria.unreachable", "'" + it + "': expected NAME@T (the hold starting at task time T)");
      }
    }
    s.eval.unreachable = items;
  }
  if (n["outage"]) {
    std::string e;
    if (Status st = r.oneOf(n["outage"], "criteria.outage", {"resume", "fallback", "stand"}, e); !st) return st;
    judge::OutageCriteria oc = c.outage.value_or(judge::OutageCriteria{});
    oc.expect = e == "resume" ? judge::OutageExpect::kResume
                : e == "fallback" ? judge::OutageExpect::kFallback
                                  : judge::OutageExpect::kStand;
    c.outage = oc;
  }
  if (n["min_standing_s"]) {
    judge::OutageCriteria oc = c.outage.value_or(judge::OutageCriteria{});
    if (Status st = r.positive(n["min_standing_s"], "criteria.min_standing_s", oc.min_standing_s); !st) return st;
    c.outage = oc;
  }
  if (n["switch_jumps"]) {
    std::string text;
    if (Status st = r.string(n["switch_jumps"], "criteria.switch_jumps", text); !st) return st;
    auto range = judge::parseJointRange(text);
    if (!range) return r.err(n["switch_jumps"], "criteria.switch_jumps", range.error().message);
    s.switch_jumps = *range;
  }
  return {};
}

Status parseRoot(const YamlReader& r, const YAML::Node& root, ScenarioSpec& s, bool extended) {
  if (!root.IsMap()) return r.err(root, "", "a scenario file is a mapping (scenario, task, robot, targets, faults, criteria)");
  if (Status st = r.checkKeys(root, "",
                              {"scenario", "description", "extends", "task", "duration", "tracking", "clock", "lag_ms",
                               "tau_ms", "robot", "solver", "runtime", "targets", "faults", "criteria"});
      !st)
    return st;
  s.file = r.file();
  s.where = r.ref(root);
  if (!root["scenario"]) return r.err(root, "scenario", "missing (the scenario's name)");
  if (Status st = r.string(root["scenario"], "scenario", s.name); !st) return st;
  if (s.name.find_first_of(" =,/") != std::string::npos) return r.err(root["scenario"], "scenario", "a name without spaces, '=', ',' or '/'");
  if (root["description"]) {
    if (Status st = r.string(root["description"], "description", s.description); !st) return st;
  }
  if (root["task"]) {
    if (Status st = r.string(root["task"], "task", s.task); !st) return st;
    const bool is_path = s.task.find('/') != std::string::npos || s.task.ends_with(".yaml");
    s.task = is_path ? relativeTo(r.file(), s.task) : task::shippedTaskPath(s.task);
  } else if (!extended) {
    return r.err(root, "task", "missing (a shipped task's name or a task file)");
  }
  if (root["duration"]) {
    if (Status st = r.positive(root["duration"], "duration", s.duration_s); !st) return st;
  }
  if (root["tracking"]) {
    if (Status st = r.oneOf(root["tracking"], "tracking", {"feedback", "feedforward", "reference"}, s.tracking); !st) return st;
  }
  if (root["clock"]) {
    std::string c;
    if (Status st = r.oneOf(root["clock"], "clock", {"lockstep", "wallclock"}, c); !st) return st;
    s.clock = c == "lockstep" ? Clock::kLockstep : Clock::kWallclock;
  }
  if (root["lag_ms"]) {
    if (Status st = r.positive(root["lag_ms"], "lag_ms", s.lag_ms); !st) return st;
    if (s.lag_ms > 1000) return r.err(root["lag_ms"], "lag_ms", "at most 1000");
  }
  if (root["tau_ms"]) {
    double t = 0;
    if (Status st = r.nonNegative(root["tau_ms"], "tau_ms", t); !st) return st;
    if (t > 1000) return r.err(root["tau_ms"], "tau_ms", "at most 1000");
    s.tau_ms = t;
  }
  if (root["robot"]) {
    if (Status st = parseRobot(r, root["robot"], s.robot); !st) return st;
  }
  if (root["solver"]) {
    if (Status st = parseSettings(r, root["solver"], "solver", solverFlags(), s.solver); !st) return st;
  }
  if (root["runtime"]) {
    if (Status st = parseSettings(r, root["runtime"], "runtime", runtimeFlags(), s.runtime); !st) return st;
  }
  if (root["targets"]) {
    if (Status st = parseTargets(r, root["targets"], s); !st) return st;
  }
  if (const auto f = root["faults"]) {
    if (!f.IsSequence()) return r.err(f, "faults", "expected a list of faults");
    s.faults.clear();
    for (std::size_t i = 0; i < f.size(); ++i) {
      Fault fault;
      if (Status st = parseFault(r, f[i], "faults[" + std::to_string(i) + "]", fault); !st) return st;
      s.faults.push_back(fault);
    }
  }
  if (root["criteria"]) {
    if (Status st = parseCriteria(r, root["criteria"], s); !st) return st;
  }
  return {};
}

Expected<std::string> readFile(const std::string& path) {
  if (Status st = rt::checkInputFile(path, kMaxScenarioFileBytes); !st) {
    return makeError(path + ": cannot open the scenario file (" + st.error().message + ")");
  }
  std::ifstream in(path);
  if (!in) return makeError(path + ": cannot open the scenario file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Expected<ScenarioSpec> parseChain(const std::string& path, int depth);

Expected<ScenarioSpec> parseWithBase(const std::string& yaml, const std::string& source, const ScenarioSpec* base,
                                     int depth) {
  const YamlReader r(source);
  if (yaml.size() > kMaxScenarioFileBytes) {
    return makeError(source + ": " + std::to_string(yaml.size()) + " bytes: a scenario file is at most " +
                     std::to_string(kMaxScenarioFileBytes));
  }
  try {
    const YAML::Node root = YAML::Load(yaml);
    ScenarioSpec s = base != nullptr ? *base : ScenarioSpec{};
    if (root.IsMap() && root["extends"]) {
      std::string ext;
      if (Status st = r.string(root["extends"], "extends", ext); !st) return st.error();
      if (base != nullptr) return r.err(root["extends"], "extends", "given a base already");
      if (depth >= kMaxExtends) return r.err(root["extends"], "extends", "more than 8 levels (a loop?)");
      const bool is_path = ext.find('/') != std::string::npos || ext.ends_with(".yaml");
      auto b = parseChain(is_path ? relativeTo(source, ext) : shippedScenarioPath(ext), depth + 1);
      if (!b) return r.err(root["extends"], "extends", b.error().message);
      s = *b;
    }
    if (Status st = parseRoot(r, root, s, base != nullptr || (root.IsMap() && root["extends"])); !st) return st.error();
    return s;
  } catch (const YAML::Exception& e) {
    SourceRef where{source, e.mark.line >= 0 ? e.mark.line + 1 : 0};
    return where.error("", "YAML syntax: " + e.msg);
  }
}

Expected<ScenarioSpec> parseChain(const std::string& path, int depth) {
  auto text = readFile(path);
  if (!text) return text.error();
  return parseWithBase(*text, path, nullptr, depth);
}

}  // namespace

Expected<ScenarioSpec> parseScenarioText(const std::string& yaml, const std::string& source, const ScenarioSpec* base) {
  return parseWithBase(yaml, source, base, 0);
}

Expected<Fault> parseFaultText(const std::string& yaml, const std::string& source) {
  const YamlReader r(source);
  try {
    Fault f;
    if (Status st = parseFault(r, YAML::Load(yaml), "fault", f); !st) return st.error();
    return f;
  } catch (const YAML::Exception& e) {
    return makeError(source + ": YAML syntax: " + e.msg);
  }
}

Expected<ScenarioSpec> parseScenarioFile(const std::string& path) {
  const bool is_path = path.find('/') != std::string::npos || path.ends_with(".yaml");
  return parseChain(is_path ? path : shippedScenarioPath(path), 0);
}

}  // namespace hrp2::scenario
