// offboard/task/term_types.cpp — the registry, and the fields the shipped types read.
#include "offboard/task/term_types.h"

#include <algorithm>

namespace hrp2::task {

// The families of shipped types (terms/*.cpp). A new family: its file in
// terms/ and its two lines here.
void addTaskSpaceTerms(TermTypes& types);
void addJointSpaceTerms(TermTypes& types);
void addContactTerms(TermTypes& types);

std::string TermReader::field(const std::string& key) const {
  return "term '" + t_.name + "', field '" + key + "'";
}

Error TermReader::missing(const std::string& key, const std::string& why) const {
  return r_.err(n_, field(key), "missing (" + why + ")");
}

Status TermReader::need(bool present, const std::string& key) const {
  if (!present) return missing(key, "required by type " + t_.type);
  return {};
}

Error TermReader::at(const std::string& key, const std::string& what) const {
  return r_.err(n_[key], field(key), what);
}

void TermTypes::add(TermType type) {
  const auto it = std::find_if(types_.begin(), types_.end(), [&](const TermType& t) { return t.name == type.name; });
  if (it != types_.end())
    *it = std::move(type);
  else
    types_.push_back(std::move(type));
}

void TermTypes::addField(TermField field) {
  const auto it = std::find_if(fields_.begin(), fields_.end(), [&](const TermField& f) { return f.key == field.key; });
  if (it != fields_.end())
    *it = std::move(field);
  else
    fields_.push_back(std::move(field));
}

const TermType* TermTypes::find(std::string_view name) const {
  const auto it = std::find_if(types_.begin(), types_.end(), [&](const TermType& t) { return t.name == name; });
  return it == types_.end() ? nullptr : &*it;
}

std::string TermTypes::list() const {
  std::string out;
  for (const auto& t : types_) out += (out.empty() ? "" : ", ") + t.name;
  return out;
}

std::set<std::string> TermTypes::names() const {
  std::set<std::string> out;
  for (const auto& t : types_) out.insert(t.name);
  return out;
}

std::set<std::string> TermTypes::keys() const {
  std::set<std::string> out = {"name", "type", "weight", "norm"};
  for (const auto& f : fields_) out.insert(f.key);
  return out;
}

namespace {

// A field holding one name, into `member`.
TermField nameField(const std::string& key, std::string TermSpec::*member) {
  return {key, [key, member](const TermReader& r, const YAML::Node& v, TermSpec& t) {
            return r.yaml().string(v, r.field(key), t.*member);
          }};
}

// The fields of the shipped types, into TermSpec's members, in the order
// they are read.
void addShippedFields(TermTypes& types) {
  types.addField(nameField("site", &TermSpec::site));
  types.addField(nameField("body", &TermSpec::body));
  // Support sites, or `schedule`: the support set of each phase (a task's contact schedule).
  types.addField({"support", [](const TermReader& r, const YAML::Node& v, TermSpec& t) -> Status {
                    if (v.IsScalar() && v.Scalar() == "schedule") {
                      t.support.clear();
                      t.support_from_schedule = true;
                      return {};
                    }
                    return r.yaml().strings(v, r.field("support"), t.support);
                  }});
  types.addField({"joints", [](const TermReader& r, const YAML::Node& v, TermSpec& t) -> Status {
                    if (v.IsScalar() && v.Scalar() == "all") {
                      t.joints.clear();
                      return {};
                    }
                    return r.yaml().strings(v, r.field("joints"), t.joints);
                  }});
  types.addField({"target", [](const TermReader& r, const YAML::Node& v, TermSpec& t) -> Status {
                    std::array<double, 3> p{};
                    if (Status s = r.yaml().point(v, r.field("target"), p); !s) return s;
                    t.target = p;
                    return {};
                  }});
  types.addField(nameField("target_name", &TermSpec::target_name));
  types.addField({"orientation_scale", [](const TermReader& r, const YAML::Node& v, TermSpec& t) {
                    return r.yaml().nonNegative(v, r.field("orientation_scale"), t.orientation_scale);
                  }});
  types.addField({"com_height", [](const TermReader& r, const YAML::Node& v, TermSpec& t) {
                    return r.yaml().positive(v, r.field("com_height"), t.com_height);
                  }});
  // A list of values, or a named reference (which types take which: their checks).
  types.addField({"reference", [](const TermReader& r, const YAML::Node& v, TermSpec& t) -> Status {
                    if (v.IsSequence()) {
                      t.reference = "values";
                      return r.yaml().numbers(v, r.field("reference"), t.reference_values);
                    }
                    return r.yaml().oneOf(v, r.field("reference"), {"initial", "zero", "holding"}, t.reference);
                  }});
}

}  // namespace

const TermTypes& TermTypes::shipped() {
  static const TermTypes types = [] {
    TermTypes t;
    addShippedFields(t);
    addTaskSpaceTerms(t);
    addJointSpaceTerms(t);
    addContactTerms(t);
    return t;
  }();
  return types;
}

}  // namespace hrp2::task
