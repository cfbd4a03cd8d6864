// offboard/task/task_builder.cpp — names to ids, specs to terms (by their types) and phases.
#include "offboard/task/task_builder.h"

#include <algorithm>
#include <limits>

#include "offboard/task/term_builder.h"
#include "offboard/task/term_types.h"

namespace hrp2::task {
namespace {

std::string jointOfActuator(const mjModel* m, int a) {
  if (m->actuator_trntype[a] != mjTRN_JOINT) return {};
  const char* n = mj_id2name(m, mjOBJ_JOINT, m->actuator_trnid[2 * a]);
  return n != nullptr ? n : "";
}

int actuatorOfJoint(const mjModel* m, const std::string& joint) {
  for (int a = 0; a < m->nu; ++a)
    if (jointOfActuator(m, a) == joint) return a;
  return -1;
}

// The term's type builds it (term_types.h); the target's alias is common.
BuiltTerm buildTerm(const TermTypes& types, const TaskSpec& spec, const TermSpec& t, const mjModel* m, int nu) {
  const TermType* type = types.find(t.type);
  if (type == nullptr || !type->build)
    return t.where.error("term '" + t.name + "', field 'type'", "unknown type '" + t.type + "'");
  auto term = type->build(TermBuilder(t, m, nu, &spec));
  if (!term) return term.error();
  if (!t.target_name.empty()) (*term)->setTargetName(t.target_name);
  return term;
}

}  // namespace

Expected<solver::ControlMap> buildControls(const TaskSpec& spec, const mjModel* m) {
  const ControlsSpec& c = spec.controls;
  std::vector<std::string> names;
  if (c.all) {
    for (const auto& x : c.exclude)
      if (actuatorOfJoint(m, x) < 0)
        return c.where.error("controls.exclude", "no actuator drives a joint named '" + x + "'");
    for (int a = 0; a < m->nu; ++a) {
      const std::string j = jointOfActuator(m, a);
      if (j.empty()) continue;
      if (std::find(c.exclude.begin(), c.exclude.end(), j) != c.exclude.end()) continue;
      names.push_back(j);
    }
  } else {
    names = c.include;
  }
  std::vector<std::string> actuators;
  for (const auto& j : names) {
    const int a = actuatorOfJoint(m, j);
    if (a < 0) return c.where.error("controls", "no actuator drives a joint named '" + j + "'");
    const char* an = mj_id2name(m, mjOBJ_ACTUATOR, a);
    if (an == nullptr) return c.where.error("controls", "the actuator of joint '" + j + "' has no name");
    actuators.emplace_back(an);
  }
  if (actuators.empty()) return c.where.error("controls", "no controls left");
  auto map = solver::ControlMap::named(m, actuators);
  if (!map) return c.where.error("controls", map.error().message);
  return map;
}

Expected<std::unique_ptr<Task>> buildTask(const TaskSpec& spec, const mjModel* m, int nu) {
  return buildTask(spec, m, nu, TermTypes::shipped());
}

Expected<std::unique_ptr<Task>> buildTask(const TaskSpec& spec, const mjModel* m, int nu, const TermTypes& types) {
  auto f = std::make_unique<cost::CostFunction>(m, nu);
  std::vector<cost::TermParams> base;
  for (const auto& ts : spec.terms) {
    auto t = buildTerm(types, spec, ts, m, nu);
    if (!t) return t.error();
    cost::TermParams p;
    p.weight = ts.weight;
    if (ts.target) p.target = *ts.target;
    if (ts.reference == "values") p.ref = ts.reference_values;
    f->add(std::move(t.value()));
    base.push_back(std::move(p));
  }
  std::vector<PhaseDef> phases;
  if (spec.phases.empty()) {
    PhaseDef d;
    d.name = "main";
    d.duration = std::numeric_limits<double>::infinity();
    d.params = base;
    phases.push_back(std::move(d));
  }
  for (const auto& ps : spec.phases) {
    PhaseDef d;
    d.name = ps.name;
    d.duration = ps.duration;
    d.min_duration = ps.min_duration;
    d.params = phases.empty() ? base : phases.back().params;  // a phase starts from the previous one
    if (ps.until) {
      d.condition_term = f->indexOf(ps.until->term);
      d.condition_below = ps.until->below;
    }
    for (const auto& [name, w] : ps.weights) d.term(f->indexOf(name)).weight = w;
    for (const auto& [name, pos] : ps.targets) {
      bool found = false;
      for (int i = 0; i < f->numTerms(); ++i) {
        if (!f->term(i).hasTarget() || f->term(i).targetName() != name) continue;
        d.term(i).target = pos;
        found = true;
      }
      if (!found) return ps.where.error("phase '" + ps.name + "', field 'targets." + name + "'", "no term tracks a target named '" + name + "'");
    }
    phases.push_back(std::move(d));
  }
  std::vector<int> contact_sites;
  for (const auto& c : spec.contacts) {
    const int id = mj_name2id(m, mjOBJ_SITE, c.site.c_str());
    if (id < 0) return c.where.error("contacts." + c.name + ".site", "no site named '" + c.site + "' in the model");
    contact_sites.push_back(id);
  }
  return std::make_unique<Task>(spec, std::move(f), std::move(phases), nu, std::move(contact_sites));
}

}  // namespace hrp2::task
