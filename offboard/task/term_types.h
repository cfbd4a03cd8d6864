// offboard/task/term_types.h — the kinds of cost term a task file can name.
//
// Owns the one place a cost-term type is defined: its name, the check that
// runs once a term's fields are read (the fields the type requires, its
// defaults) and the builder that turns the spec into an offboard/cost term
// on a model, plus the fields a term may carry (each with its checked
// read). The parser (task_parser.cpp) and the builder (task_builder.cpp)
// know no type: they ask this registry. The shipped types are registered
// in terms/*.cpp, one file per family (tasks/README.md, "Adding a cost
// term"); a test or a tool may copy shipped() and add its own.
//
// Why not rt/core/registry.h: that one picks one implementation by a
// `NAME:ARGS` string and calls its one factory, once, at start-up. A term
// type has two steps at two times — reading a YAML mapping with no model
// (parseTaskText), building on a compiled model (buildTask) — and the
// fields it reads are accepted on every term; two rt::Registry instances
// keyed by the same names could drift apart. This one keeps both steps in
// one entry and keeps registration order, the order messages list the
// types in. Like rt::Registry, an unknown name is one line listing what is
// registered.
//
// Fields are shared: every term accepts and checks every registered field
// (a file naming `joints` on a site_position term is read and checked as
// before), and a type's check says which it needs. The shipped fields fill
// TermSpec's members; a field a new type adds fills TermSpec::values.
//
// This header and the parser need no MuJoCo; the builder's side
// (term_builder.h) and so the families in terms/, whose entries hold both
// steps, do: hrp2_task_spec (TaskSpec.cmake) links MuJoCo and the cost
// terms, not the solver.
#pragma once

#include <functional>
#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "offboard/task/task_spec.h"
#include "offboard/task/yaml_reader.h"
#include "rt/core/error.h"

namespace hrp2::cost {
class Term;
}

namespace hrp2::task {

class TermBuilder;  // term_builder.h
// What a type's builder returns: the cost term, or the error.
using BuiltTerm = Expected<std::unique_ptr<cost::Term>>;

// What a field's read and a type's check see: the file's reader, the
// term's mapping, and the term's name and type for messages.
class TermReader {
 public:
  TermReader(const YamlReader& r, const YAML::Node& term, const TermSpec& t) : r_(r), n_(term), t_(t) {}

  const YamlReader& yaml() const { return r_; }
  const YAML::Node& node() const { return n_; }
  // "term 'NAME', field 'KEY'": how messages name a field of this term.
  std::string field(const std::string& key) const;
  // At the term's first line: "field: missing (why)".
  Error missing(const std::string& key, const std::string& why) const;
  // Missing unless present: "missing (required by type TYPE)".
  Status need(bool present, const std::string& key) const;
  // At the line of the field's value.
  Error at(const std::string& key, const std::string& what) const;

 private:
  const YamlReader& r_;
  const YAML::Node& n_;
  const TermSpec& t_;
};

// A field a term may carry: its key and its checked read into the spec.
struct TermField {
  std::string key;
  std::function<Status(const TermReader&, const YAML::Node& value, TermSpec&)> read;
};

struct TermType {
  std::string name;
  // Once every field of the term is read: what the type requires, its
  // defaults. Empty: nothing required.
  std::function<Status(const TermReader&, TermSpec&)> check;
  // The spec on a model (term_builder.h): the cost term, or an error naming
  // the file, line and field.
  std::function<BuiltTerm(const TermBuilder&)> build;
};

class TermTypes {
 public:
  // The types and fields this project ships (terms/*.cpp).
  static const TermTypes& shipped();

  // A later entry with the same name or key replaces the earlier one.
  void add(TermType type);
  void addField(TermField field);

  const TermType* find(std::string_view name) const;
  // In registration order: "site_position, site_placement, ...".
  std::string list() const;
  std::set<std::string> names() const;
  // The fields, in the order they are read (an error names the first bad one).
  const std::vector<TermField>& fields() const { return fields_; }
  // Every key a term mapping may have: the common ones and every field's.
  std::set<std::string> keys() const;

 private:
  std::vector<TermType> types_;
  std::vector<TermField> fields_;
};

}  // namespace hrp2::task
