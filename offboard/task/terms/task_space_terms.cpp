// offboard/task/terms/task_space_terms.cpp — the term types on frames and points of the robot.
//
// Registers site_position (a site to a target point), site_placement (a
// site held at its initial placement), capture_point (balance over the
// support sites, or each phase's support set of a contact schedule) and upright (a site's or body's z axis vertical): each
// type's required fields and its cost term (offboard/cost/frame_terms.h,
// capture_point_term.h).
#include <cmath>

#include "offboard/cost/capture_point_term.h"
#include "offboard/cost/frame_terms.h"
#include "offboard/task/term_builder.h"
#include "offboard/task/term_types.h"

namespace hrp2::task {

void addTaskSpaceTerms(TermTypes& types) {
  types.add({"site_position",
             [](const TermReader& r, TermSpec& t) -> Status {
               if (Status s = r.need(!t.site.empty(), "site"); !s) return s;
               return r.need(t.target.has_value(), "target");
             },
             [](const TermBuilder& b) -> BuiltTerm {
               auto s = b.site(b.spec().site, "site");
               if (!s) return s.error();
               return makeTerm<cost::SitePositionTerm>(b.spec().name, b.model(), *s, b.norm());
             }});

  types.add({"site_placement",
             [](const TermReader& r, TermSpec& t) { return r.need(!t.site.empty(), "site"); },
             [](const TermBuilder& b) -> BuiltTerm {
               const TermSpec& t = b.spec();
               auto s = b.site(t.site, "site");
               if (!s) return s.error();
               return makeTerm<cost::SitePlacementTerm>(t.name, b.model(), *s, t.orientation_scale, b.norm());
             }});

  // ω = sqrt(g / com_height) when given, else measured at task start.
  types.add({"capture_point",
             [](const TermReader& r, TermSpec& t) -> Status {
               if (t.support.empty() && !t.support_from_schedule)
                 return r.missing("support", "the support sites, e.g. the soles, or 'schedule'");
               return {};
             },
             [](const TermBuilder& b) -> BuiltTerm {
               const TermSpec& t = b.spec();
               const mjModel* m = b.model();
               int body = -1;
               if (!t.body.empty()) {
                 auto id = b.body(t.body, "body");
                 if (!id) return id.error();
                 body = *id;
               } else {
                 for (int j = 0; j < m->njnt && body < 0; ++j)
                   if (m->jnt_type[j] == mjJNT_FREE) body = m->jnt_bodyid[j];
                 if (body < 0) return b.error("body", "the model has no free joint; name the robot's root body");
               }
               std::vector<int> sites;
               for (const auto& n : t.support) {
                 auto s = b.site(n, "support");
                 if (!s) return s.error();
                 sites.push_back(*s);
               }
               double omega = 0;
               if (t.com_height > 0) {
                 const double g = std::sqrt(m->opt.gravity[0] * m->opt.gravity[0] + m->opt.gravity[1] * m->opt.gravity[1] +
                                            m->opt.gravity[2] * m->opt.gravity[2]);
                 omega = std::sqrt(g / t.com_height);
               }
               return makeTerm<cost::CapturePointTerm>(t.name, m, body, sites, omega, b.norm());
             }});

  // A site when given, else the body.
  types.add({"upright",
             [](const TermReader& r, TermSpec& t) -> Status {
               if (t.site.empty() && t.body.empty()) return r.missing("site", "upright needs a site or a body");
               return {};
             },
             [](const TermBuilder& b) -> BuiltTerm {
               const TermSpec& t = b.spec();
               const bool site = !t.site.empty();
               auto id = site ? b.site(t.site, "site") : b.body(t.body, "body");
               if (!id) return id.error();
               return makeTerm<cost::UprightTerm>(t.name, b.model(), site ? mjOBJ_SITE : mjOBJ_BODY, *id, b.norm());
             }});
}

}  // namespace hrp2::task
