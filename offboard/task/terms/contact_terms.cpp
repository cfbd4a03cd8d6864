// offboard/task/terms/contact_terms.cpp — the term types of a contact schedule.
//
// Registers foothold (a limb of the task's `contacts` held at its planned
// foothold while in contact and along its swing while it steps,
// offboard/cost/foothold_term.h) and the field it reads, `contact`: the
// limb, by its name in the contacts section (default: the term's name).
// The capture point's `support: schedule` is the support field's
// (term_types.cpp).
#include "offboard/cost/foothold_term.h"
#include "offboard/task/term_builder.h"
#include "offboard/task/term_types.h"

namespace hrp2::task {

void addContactTerms(TermTypes& types) {
  types.addField({"contact", [](const TermReader& r, const YAML::Node& v, TermSpec& t) -> Status {
                    std::string limb;
                    if (Status s = r.yaml().string(v, r.field("contact"), limb); !s) return s;
                    t.values["contact"] = limb;
                    return {};
                  }});
  types.add({"foothold", {},
             [](const TermBuilder& b) -> BuiltTerm {
               const TermSpec& t = b.spec();
               const std::string* named = t.value<std::string>("contact");
               auto l = b.limb(named != nullptr ? *named : t.name, "contact");
               if (!l) return l.error();
               return makeTerm<cost::FootholdTerm>(t.name, b.model(), l->site, l->index, t.orientation_scale, b.norm());
             }});
}

}  // namespace hrp2::task
