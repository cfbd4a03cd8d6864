// offboard/task/yaml_reader.cpp — the checked reads, and SourceRef's error form.
#include "offboard/task/yaml_reader.h"

#include <cmath>

namespace hrp2::task {

Error SourceRef::error(const std::string& field, const std::string& what) const {
  std::string s = file;
  if (line > 0) s += ":" + std::to_string(line);
  s += ": ";
  // A bare path is quoted as a field; a context that already quotes its
  // object ("term 'hand', field 'weight'") is printed as it is.
  if (!field.empty()) s += (field.find('\'') == std::string::npos ? "field '" + field + "'" : field) + ": ";
  return makeError(s + what);
}

Status YamlReader::requireMap(const YAML::Node& n, const std::string& field) const {
  if (!n.IsMap()) return err(n, field, "expected a mapping");
  return {};
}

Status YamlReader::checkKeys(const YAML::Node& n, const std::string& field, const std::set<std::string>& allowed) const {
  for (const auto& kv : n) {
    const std::string key = kv.first.Scalar();
    if (!allowed.count(key)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      return err(kv.first, field.empty() ? key : field + "." + key, "unknown field (expected one of: " + list + ")");
    }
  }
  return {};
}

Status YamlReader::number(const YAML::Node& n, const std::string& field, double& out) const {
  if (!n.IsScalar()) return err(n, field, "expected a number");
  try {
    out = n.as<double>();
  } catch (const YAML::Exception&) {
    return err(n, field, "expected a number, got '" + n.Scalar() + "'");
  }
  // yaml-cpp reads .nan, .inf and out-of-range literals as doubles: only finite numbers are taken.
  if (!std::isfinite(out)) return err(n, field, "expected a finite number, got '" + n.Scalar() + "'");
  return {};
}

Status YamlReader::positive(const YAML::Node& n, const std::string& field, double& out) const {
  if (Status s = number(n, field, out); !s) return s;
  if (!(out > 0)) return err(n, field, "must be positive, got " + n.Scalar());
  return {};
}

Status YamlReader::nonNegative(const YAML::Node& n, const std::string& field, double& out) const {
  if (Status s = number(n, field, out); !s) return s;
  if (!(out >= 0)) return err(n, field, "must not be negative, got " + n.Scalar());
  return {};
}

Status YamlReader::integer(const YAML::Node& n, const std::string& field, int& out) const {
  if (!n.IsScalar()) return err(n, field, "expected an integer");
  try {
    out = n.as<int>();
  } catch (const YAML::Exception&) {
    return err(n, field, "expected an integer, got '" + n.Scalar() + "'");
  }
  return {};
}

Status YamlReader::boolean(const YAML::Node& n, const std::string& field, bool& out) const {
  if (!n.IsScalar() || (n.Scalar() != "true" && n.Scalar() != "false")) return err(n, field, "expected true or false");
  out = n.Scalar() == "true";
  return {};
}

Status YamlReader::string(const YAML::Node& n, const std::string& field, std::string& out) const {
  if (!n.IsScalar() || n.Scalar().empty()) return err(n, field, "expected a non-empty string");
  out = n.Scalar();
  return {};
}

Status YamlReader::oneOf(const YAML::Node& n, const std::string& field, const std::set<std::string>& values,
                         std::string& out) const {
  if (Status s = string(n, field, out); !s) return s;
  if (!values.count(out)) {
    std::string list;
    for (const auto& v : values) list += (list.empty() ? "" : ", ") + v;
    return err(n, field, "'" + out + "' is not one of: " + list);
  }
  return {};
}

Status YamlReader::strings(const YAML::Node& n, const std::string& field, std::vector<std::string>& out) const {
  if (!n.IsSequence()) return err(n, field, "expected a list of names");
  out.clear();
  for (const auto& e : n) {
    std::string s;
    if (Status st = string(e, field, s); !st) return st;
    out.push_back(s);
  }
  return {};
}

Status YamlReader::numbers(const YAML::Node& n, const std::string& field, std::vector<double>& out) const {
  if (!n.IsSequence()) return err(n, field, "expected a list of numbers");
  out.clear();
  for (const auto& e : n) {
    double v = 0;
    if (Status st = number(e, field, v); !st) return st;
    out.push_back(v);
  }
  return {};
}

Status YamlReader::point(const YAML::Node& n, const std::string& field, std::array<double, 3>& out) const {
  std::vector<double> v;
  if (Status st = numbers(n, field, v); !st) return err(n, field, "expected [x, y, z] in metres");
  if (v.size() != 3) return err(n, field, "expected [x, y, z] (3 numbers), got " + std::to_string(v.size()));
  out = {v[0], v[1], v[2]};
  return {};
}

}  // namespace hrp2::task
