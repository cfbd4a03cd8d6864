// offboard/task/yaml_reader.h — typed, checked reads of a yaml-cpp tree.
//
// Owns the checks every YAML file of the project goes through (task files,
// scenario files): each node's type is checked before it is read, every
// mapping for unknown keys, numbers for being finite (and positive or
// non-negative where asked), and each failure is one Error in SourceRef's
// form, naming the file, the line and the field. Nothing here throws:
// yaml-cpp's conversion exceptions are caught and turned into that form.
// Syntax errors (YAML::Load's exceptions) are the caller's to catch.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <set>
#include <string>
#include <vector>

#include "offboard/task/source_ref.h"
#include "rt/core/error.h"

namespace hrp2::task {

class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}

  SourceRef ref(const YAML::Node& n) const { return {file_, n.Mark().line >= 0 ? n.Mark().line + 1 : 0}; }
  Error err(const YAML::Node& n, const std::string& field, const std::string& what) const {
    return ref(n).error(field, what);
  }
  const std::string& file() const { return file_; }

  Status requireMap(const YAML::Node& n, const std::string& field) const;
  // Every key of mapping `n` is one of `allowed`.
  Status checkKeys(const YAML::Node& n, const std::string& field, const std::set<std::string>& allowed) const;
  Status number(const YAML::Node& n, const std::string& field, double& out) const;
  Status positive(const YAML::Node& n, const std::string& field, double& out) const;
  Status nonNegative(const YAML::Node& n, const std::string& field, double& out) const;
  Status integer(const YAML::Node& n, const std::string& field, int& out) const;
  Status boolean(const YAML::Node& n, const std::string& field, bool& out) const;
  Status string(const YAML::Node& n, const std::string& field, std::string& out) const;
  Status oneOf(const YAML::Node& n, const std::string& field, const std::set<std::string>& values,
               std::string& out) const;
  // One of `values`, turned into an enum by `parse` (which knows them all).
  template <class Enum, class Parse>
  Status oneOf(const YAML::Node& n, const std::string& field, const std::set<std::string>& values, Parse parse,
               Enum& out) const {
    std::string text;
    if (Status s = oneOf(n, field, values, text); !s) return s;
    auto e = parse(text);
    if (!e) return err(n, field, "'" + text + "' is not a known value");
    out = *e;
    return {};
  }
  Status strings(const YAML::Node& n, const std::string& field, std::vector<std::string>& out) const;
  Status numbers(const YAML::Node& n, const std::string& field, std::vector<double>& out) const;
  // [x, y, z] in metres.
  Status point(const YAML::Node& n, const std::string& field, std::array<double, 3>& out) const;

 private:
  std::string file_;
};

}  // namespace hrp2::task
