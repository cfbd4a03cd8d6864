// offboard/task/terms/joint_space_terms.cpp — the term types on joints and controls.
//
// Registers joint_velocity (the listed joints' velocities), posture (their
// positions to the initial posture or given values) and control (the
// solver's controls to zero, the holding controls or given values): each
// type's references and its cost term (offboard/cost/joint_terms.h).
#include "offboard/cost/joint_terms.h"
#include "offboard/task/term_builder.h"
#include "offboard/task/term_types.h"

namespace hrp2::task {

void addJointSpaceTerms(TermTypes& types) {
  types.add({"joint_velocity", {},
             [](const TermBuilder& b) -> BuiltTerm {
               auto j = b.joints();
               if (!j) return j.error();
               return makeTerm<cost::JointVelocityTerm>(b.spec().name, b.model(), *j, b.norm());
             }});

  types.add({"posture",
             [](const TermReader& r, TermSpec& t) -> Status {
               if (t.reference != "initial" && t.reference != "values")
                 return r.at("reference", "posture takes 'initial' or a list of joint positions");
               return {};
             },
             [](const TermBuilder& b) -> BuiltTerm {
               const TermSpec& t = b.spec();
               auto j = b.joints();
               if (!j) return j.error();
               if (t.reference == "values" && t.reference_values.size() != j->size())
                 return b.error("reference", "has " + std::to_string(t.reference_values.size()) + " values for " +
                                                 std::to_string(j->size()) + " joints");
               return makeTerm<cost::PostureTerm>(t.name, b.model(), *j, b.norm());
             }});

  // reference: zero (default), holding (the controls that hold the start
  // posture, task.h) or nu values.
  types.add({"control",
             [](const TermReader& /*r*/, TermSpec& t) -> Status {
               if (t.reference == "initial") t.reference = "zero";
               return {};
             },
             [](const TermBuilder& b) -> BuiltTerm {
               const TermSpec& t = b.spec();
               if (t.reference == "values" && static_cast<int>(t.reference_values.size()) != b.nu())
                 return b.error("reference", "has " + std::to_string(t.reference_values.size()) + " values for " +
                                                 std::to_string(b.nu()) + " controls");
               const mjModel* m = b.model();
               return makeTerm<cost::ControlTerm>(t.name, 2 * m->nv + m->na, b.nu(), b.norm());
             }});
}

}  // namespace hrp2::task
