// offboard/task/term_builder.h — what a term type's builder sees.
//
// Owns the lookups every builder (term_types.h, terms/*.cpp) makes on the
// compiled model, each failing with the task file's line and the term's
// field: a site, a body or the joints by name, a limb of the task's
// contact schedule, the term's norm, the solver's control count. A builder returns the cost term; buildTask
// (task_builder.h) adds it, with its weight, target and reference.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <mujoco/mujoco.h>

#include "offboard/cost/term.h"
#include "offboard/task/task_spec.h"
#include "offboard/task/term_types.h"
#include "rt/core/error.h"

namespace hrp2::task {

class TermBuilder {
 public:
  // task: the whole file (its contact schedule's limbs); may be null.
  TermBuilder(const TermSpec& spec, const mjModel* m, int nu, const TaskSpec* task = nullptr)
      : t_(spec), m_(m), nu_(nu), task_(task) {}

  const TermSpec& spec() const { return t_; }
  const mjModel* model() const { return m_; }
  int nu() const { return nu_; }  // the solver's controls
  cost::Norm norm() const;

  // "file:line: term 'NAME', field 'FIELD': what" (the field's line when the file has it).
  Error error(const std::string& field, const std::string& what) const;
  // The id of the site, the body named `name`, which the term's `field` gave.
  Expected<int> site(const std::string& name, const std::string& field) const;
  Expected<int> body(const std::string& name, const std::string& field) const;
  // The ids of the term's `joints` (hinge or slide); every hinge and slide when empty.
  Expected<std::vector<int>> joints() const;
  // The limb named `name` of the task's contacts (its index there) and its site's id.
  struct Limb {
    int index = -1;
    int site = -1;
  };
  Expected<Limb> limb(const std::string& name, const std::string& field) const;

 private:
  const TermSpec& t_;
  const mjModel* m_;
  int nu_;
  const TaskSpec* task_;
};

// A builder's result: a new T (a cost term) from args.
template <class T, class... Args>
BuiltTerm makeTerm(Args&&... args) {
  return std::unique_ptr<cost::Term>(std::make_unique<T>(std::forward<Args>(args)...));
}

}  // namespace hrp2::task
