// offboard/task/task_parser.cpp — YAML to TaskSpec, with file:line errors.
//
// Every node is checked for its type before it is read, and every mapping
// for unknown keys (yaml_reader.h), so a typo is reported as what it is
// instead of being silently ignored. yaml-cpp's own exceptions (syntax
// errors) are caught at the top and turned into the same one-line form.
// Which term types exist, the fields they read and require: term_types.h.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "offboard/task/schedule_parser.h"
#include "offboard/task/task_spec.h"
#include "offboard/task/term_types.h"
#include "offboard/task/yaml_reader.h"
#include "rt/core/input_file.h"

namespace hrp2::task {

SourceRef TermSpec::at(const std::string& field) const {
  SourceRef r = where;
  auto it = field_line.find(field);
  if (it != field_line.end()) r.line = it->second;
  return r;
}

namespace {

constexpr std::uintmax_t kMaxTaskFileBytes = 1 << 20;

Status parseModel(const YamlReader& r, const YAML::Node& n, ModelSpec& m) {
  m.where = r.ref(n);
  if (Status s = r.requireMap(n, "model"); !s) return s;
  if (Status s = r.checkKeys(n, "model", {"scene", "actuation", "integrator", "solver_iterations", "contact_timeconst",
                                          "effort_scale", "contacts", "gains"});
      !s)
    return s;
  if (n["scene"]) {
    if (Status s = r.oneOf(n["scene"], "model.scene", {"flat", "table"}, model::parseScene, m.scene); !s) return s;
  }
  if (n["actuation"]) {
    if (Status s = r.oneOf(n["actuation"], "model.actuation", {"torque", "position"}, model::parseActuation, m.actuation);
        !s)
      return s;
  }
  if (n["integrator"]) {
    if (Status s = r.oneOf(n["integrator"], "model.integrator", {"euler", "implicit"}, m.integrator); !s) return s;
  }
  if (n["solver_iterations"]) {
    if (Status s = r.integer(n["solver_iterations"], "model.solver_iterations", m.solver_iterations); !s) return s;
    if (m.solver_iterations < 1) return r.err(n["solver_iterations"], "model.solver_iterations", "must be at least 1");
  }
  if (n["effort_scale"]) {
    if (Status s = r.positive(n["effort_scale"], "model.effort_scale", m.effort_scale); !s) return s;
    if (m.effort_scale > 1.0) return r.err(n["effort_scale"], "model.effort_scale", "must be in (0, 1]");
  }
  if (n["contact_timeconst"]) {
    if (Status s = r.positive(n["contact_timeconst"], "model.contact_timeconst", m.contact_timeconst); !s) return s;
  }
  if (n["contacts"]) {
    if (Status s = r.strings(n["contacts"], "model.contacts", m.contacts); !s) return s;
  }
  if (n["gains"]) {
    if (Status s = r.string(n["gains"], "model.gains", m.gains_file); !s) return s;
    const std::filesystem::path p(m.gains_file);
    if (p.is_relative()) m.gains_file = (std::filesystem::path(r.file()).parent_path() / p).string();
  }
  return {};
}

Status parseControls(const YamlReader& r, const YAML::Node& n, ControlsSpec& c) {
  c.where = r.ref(n);
  if (n.IsScalar()) {
    if (n.Scalar() != "all") return r.err(n, "controls", "expected 'all', a list of joint names, or {exclude: [...]}");
    c.all = true;
    return {};
  }
  if (n.IsSequence()) {
    c.all = false;
    return r.strings(n, "controls", c.include);
  }
  if (Status s = r.requireMap(n, "controls"); !s) return s;
  if (Status s = r.checkKeys(n, "controls", {"exclude"}); !s) return s;
  c.all = true;
  if (n["exclude"]) return r.strings(n["exclude"], "controls.exclude", c.exclude);
  return {};
}

// The common fields, then every registered field the mapping has (in
// registration order), then what the term's type requires
// (term_types.h): no term type is known here.
Status parseTerm(const TermTypes& types, const YamlReader& r, const YAML::Node& n, TermSpec& t, int index) {
  const std::string f = "terms[" + std::to_string(index) + "]";
  t.where = r.ref(n);
  if (Status s = r.requireMap(n, f); !s) return s;
  if (Status s = r.checkKeys(n, f, types.keys()); !s) return s;
  for (const auto& kv : n) t.field_line[kv.first.Scalar()] = kv.first.Mark().line + 1;
  if (!n["type"]) return r.err(n, f + ".type", "missing (one of " + types.list() + ")");
  if (Status s = r.oneOf(n["type"], f + ".type", types.names(), t.type); !s) return s;
  if (!n["name"]) return r.err(n, f + ".name", "missing");
  if (Status s = r.string(n["name"], f + ".name", t.name); !s) return s;
  const TermReader tr(r, n, t);
  if (!n["weight"]) return r.err(n, tr.field("weight"), "missing");
  if (Status s = r.nonNegative(n["weight"], tr.field("weight"), t.weight); !s) return s;
  if (const auto nn = n["norm"]) {
    if (nn.IsScalar()) {
      if (Status s = r.oneOf(nn, tr.field("norm"), {"quadratic", "smooth_l2"}, cost::parseNorm, t.norm.type); !s)
        return s;
    } else {
      if (Status s = r.requireMap(nn, tr.field("norm")); !s) return s;
      if (Status s = r.checkKeys(nn, tr.field("norm"), {"type", "p"}); !s) return s;
      if (nn["type"]) {
        if (Status s = r.oneOf(nn["type"], tr.field("norm.type"), {"quadratic", "smooth_l2"}, cost::parseNorm,
                               t.norm.type);
            !s)
          return s;
      }
      if (nn["p"]) {
        if (Status s = r.positive(nn["p"], tr.field("norm.p"), t.norm.p); !s) return s;
      }
    }
  }
  for (const TermField& field : types.fields()) {
    if (const auto v = n[field.key]) {
      if (Status s = field.read(tr, v, t); !s) return s;
    }
  }
  const TermType* type = types.find(t.type);
  if (type != nullptr && type->check) return type->check(tr, t);
  return {};
}

Status parsePhase(const YamlReader& r, const YAML::Node& n, PhaseSpec& p, int index) {
  const std::string f = "phases[" + std::to_string(index) + "]";
  p.where = r.ref(n);
  if (Status s = r.requireMap(n, f); !s) return s;
  std::set<std::string> keys = {"name", "duration", "until", "min_duration", "targets", "weights"};
  keys.insert(std::begin(kScheduleKeys), std::end(kScheduleKeys));
  if (Status s = r.checkKeys(n, f, keys); !s) return s;
  p.name = "phase" + std::to_string(index);
  if (n["name"]) {
    if (Status s = r.string(n["name"], f + ".name", p.name); !s) return s;
  }
  auto g = [&](const std::string& k) { return "phase '" + p.name + "', field '" + k + "'"; };
  if (n["duration"]) {
    if (Status s = r.positive(n["duration"], g("duration"), p.duration); !s) return s;
  }
  if (const auto u = n["until"]) {
    if (Status s = r.requireMap(u, g("until")); !s) return s;
    if (Status s = r.checkKeys(u, g("until"), {"term", "below"}); !s) return s;
    ConditionSpec c;
    if (!u["term"] || !u["below"]) return r.err(u, g("until"), "needs 'term' and 'below' (residual norm threshold)");
    if (Status s = r.string(u["term"], g("until.term"), c.term); !s) return s;
    if (Status s = r.positive(u["below"], g("until.below"), c.below); !s) return s;
    p.until = c;
  }
  if (n["min_duration"]) {
    if (Status s = r.nonNegative(n["min_duration"], g("min_duration"), p.min_duration); !s) return s;
  }
  if (const auto t = n["targets"]) {
    if (Status s = r.requireMap(t, g("targets")); !s) return s;
    for (const auto& kv : t) {
      std::array<double, 3> pt{};
      if (Status s = r.point(kv.second, g("targets.") + kv.first.Scalar(), pt); !s) return s;
      p.targets[kv.first.Scalar()] = pt;
    }
  }
  if (const auto w = n["weights"]) {
    if (Status s = r.requireMap(w, g("weights")); !s) return s;
    for (const auto& kv : w) {
      double v = 0;
      if (Status s = r.nonNegative(kv.second, g("weights.") + kv.first.Scalar(), v); !s) return s;
      p.weights[kv.first.Scalar()] = v;
    }
  }
  return parsePhaseSchedule(r, n, p);
}

Expected<TaskSpec> parseRoot(const TermTypes& types, const YamlReader& r, const YAML::Node& root) {
  TaskSpec t;
  t.file = r.file();
  if (!root.IsMap()) return r.err(root, "", "a task file is a mapping (task, model, horizon, terms, phases)");
  if (Status s = r.checkKeys(root, "",
                             {"task", "description", "model", "controls", "horizon", "terminal_scale", "phase_lookahead", "target_speed", "terms",
                              "phases", "contacts"});
      !s)
    return s.error();
  if (!root["task"]) return r.err(root, "task", "missing (the task's name)");
  if (Status s = r.string(root["task"], "task", t.name); !s) return s.error();
  if (root["description"]) {
    if (Status s = r.string(root["description"], "description", t.description); !s) return s.error();
  }
  if (root["model"]) {
    if (Status s = parseModel(r, root["model"], t.model); !s) return s.error();
  }
  if (root["controls"]) {
    if (Status s = parseControls(r, root["controls"], t.controls); !s) return s.error();
  }
  if (const auto h = root["horizon"]) {
    if (Status s = r.requireMap(h, "horizon"); !s) return s.error();
    if (Status s = r.checkKeys(h, "horizon", {"knots", "dt"}); !s) return s.error();
    if (h["knots"]) {
      if (Status s = r.integer(h["knots"], "horizon.knots", t.knots); !s) return s.error();
      if (t.knots < 2 || t.knots > 63) return r.err(h["knots"], "horizon.knots", "must be in [2, 63] (policy size)");
    }
    if (h["dt"]) {
      if (Status s = r.positive(h["dt"], "horizon.dt", t.dt); !s) return s.error();
    }
  }
  if (root["terminal_scale"]) {
    if (Status s = r.nonNegative(root["terminal_scale"], "terminal_scale", t.terminal_scale); !s) return s.error();
  }
  if (const auto la = root["phase_lookahead"]) {
    if (Status s = r.boolean(la, "phase_lookahead", t.phase_lookahead); !s) return s.error();
  }
  if (root["target_speed"]) {
    if (Status s = r.nonNegative(root["target_speed"], "target_speed", t.target_speed); !s) return s.error();
  }
  if (root["contacts"]) {
    if (Status s = parseContacts(r, root["contacts"], t.contacts); !s) return s.error();
  }
  const auto terms = root["terms"];
  if (!terms) return r.err(root, "terms", "missing (the cost terms)");
  if (!terms.IsSequence() || terms.size() == 0) return r.err(terms, "terms", "expected a non-empty list of terms");
  std::set<std::string> names;
  for (std::size_t i = 0; i < terms.size(); ++i) {
    TermSpec ts;
    if (Status s = parseTerm(types, r, terms[i], ts, static_cast<int>(i)); !s) return s.error();
    if (!names.insert(ts.name).second) return r.err(terms[i]["name"], "terms[" + std::to_string(i) + "].name", "duplicate term name '" + ts.name + "'");
    t.terms.push_back(std::move(ts));
  }
  if (const auto phases = root["phases"]) {
    if (!phases.IsSequence()) return r.err(phases, "phases", "expected a list of phases");
    for (std::size_t i = 0; i < phases.size(); ++i) {
      PhaseSpec ps;
      if (Status s = parsePhase(r, phases[i], ps, static_cast<int>(i)); !s) return s.error();
      for (const auto& [name, w] : ps.weights)
        if (!names.count(name))
          return r.err(phases[i]["weights"], "phase '" + ps.name + "', field 'weights." + name + "'", "no term named '" + name + "'");
      if (ps.until) {
        if (!names.count(ps.until->term))
          return r.err(phases[i]["until"], "phase '" + ps.name + "', field 'until.term'", "no term named '" + ps.until->term + "'");
      }
      t.phases.push_back(std::move(ps));
    }
  }
  if (Status s = checkSchedule(r, root, static_cast<bool>(root["phase_lookahead"]), t); !s) return s.error();
  return t;
}

}  // namespace

Expected<TaskSpec> parseTaskText(const std::string& yaml, const std::string& source) {
  return parseTaskText(yaml, source, TermTypes::shipped());
}

Expected<TaskSpec> parseTaskText(const std::string& yaml, const std::string& source, const TermTypes& types) {
  const YamlReader r(source);
  if (yaml.size() > kMaxTaskFileBytes) {
    return makeError(source + ": " + std::to_string(yaml.size()) + " bytes: a task file is at most " +
                     std::to_string(kMaxTaskFileBytes));
  }
  try {
    const YAML::Node root = YAML::Load(yaml);
    return parseRoot(types, r, root);
  } catch (const YAML::Exception& e) {
    SourceRef where{source, e.mark.line >= 0 ? e.mark.line + 1 : 0};
    return where.error("", "YAML syntax: " + e.msg);
  }
}

Expected<TaskSpec> parseTaskFile(const std::string& path) { return parseTaskFile(path, TermTypes::shipped()); }

Expected<TaskSpec> parseTaskFile(const std::string& path, const TermTypes& types) {
  // A regular file of task size: not a FIFO or a device that never ends.
  if (Status st = rt::checkInputFile(path, kMaxTaskFileBytes); !st) {
    return makeError(path + ": cannot open the task file (" + st.error().message + ")");
  }
  std::ifstream in(path);
  if (!in) return makeError(path + ": cannot open the task file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parseTaskText(ss.str(), path, types);
}

}  // namespace hrp2::task
