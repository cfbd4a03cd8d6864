// tests/solver/term_types_test.cpp — a cost-term type is one registration
// (offboard/task/term_types.h): a type this test registers, which the
// project does not ship, is read from a task file, checked, built on the
// toy biped and solved, with the parser and the builder untouched; unknown
// and missing types list what is registered; the shipped registry still
// takes exactly the fields and types it took before. Cost: < 1 s.
#include <gtest/gtest.h>

#include <vector>

#include "offboard/task/task_builder.h"
#include "offboard/task/term_builder.h"
#include "offboard/task/term_types.h"
#include "solve_task.h"
#include "task_text.h"
#include "test_models.h"

namespace hrp2::task {
namespace {

// The test's own term: a site's height to `height`, r = z_site - h (1).
class SiteHeightTerm final : public cost::Term {
 public:
  SiteHeightTerm(std::string name, const mjModel* m, int site, double height, cost::Norm norm)
      : Term(std::move(name), 1, 0, m->nv, norm), site_(site), height_(height) {}
  void residual(const cost::TermContext& c, const cost::TermParams& /*p*/, double* r, double* J) const override {
    r[0] = c.d->site_xpos[3 * site_ + 2] - height_;
    if (J == nullptr) return;
    double* jacp = c.scratch;  // 3 x nv
    mj_jacSite(c.m, c.d, jacp, nullptr, site_);
    for (int i = 0; i < c.m->nv; ++i) J[i] = jacp[2 * c.m->nv + i];
  }
  double height() const { return height_; }

 private:
  int site_;
  double height_;
};

// Everything a new type is: its field, its requirement, its builder.
TermTypes withSiteHeight() {
  TermTypes types = TermTypes::shipped();
  types.addField({"height", [](const TermReader& r, const YAML::Node& v, TermSpec& t) -> Status {
                    double h = 0;
                    if (Status s = r.yaml().positive(v, r.field("height"), h); !s) return s;
                    t.values["height"] = h;
                    return {};
                  }});
  types.add({"site_height",
             [](const TermReader& r, TermSpec& t) -> Status {
               if (Status s = r.need(!t.site.empty(), "site"); !s) return s;
               return r.need(t.value<double>("height") != nullptr, "height");
             },
             [](const TermBuilder& b) -> BuiltTerm {
               auto s = b.site(b.spec().site, "site");
               if (!s) return s.error();
               return makeTerm<SiteHeightTerm>(b.spec().name, b.model(), *s, *b.spec().value<double>("height"), b.norm());
             }});
  return types;
}

constexpr const char* kLiftTask = R"(task: lift
model: {actuation: torque}
controls: {exclude: [waist]}
horizon: {knots: 10, dt: 0.02}
terms:
  - {name: hand_height, type: site_height, site: hand,
     height: 1.1, weight: 100}
  - {name: right_foot, type: site_placement, site: rsole, weight: 300}
  - {name: torque, type: control, reference: holding, weight: 0.0001}
)";

using testing::replaced;

std::string errorOf(const std::string& yaml, const TermTypes& types) {
  auto t = parseTaskText(yaml, "tasks/lift.yaml", types);
  EXPECT_FALSE(t) << "accepted";
  return t ? std::string() : t.error().message;
}

TEST(TermTypes, ATypeRegisteredByATestIsReadBuiltAndSolved) {
  const TermTypes types = withSiteHeight();
  auto spec = parseTaskText(kLiftTask, "tasks/lift.yaml", types);
  ASSERT_TRUE(spec) << spec.error().message;
  ASSERT_EQ(spec->terms.size(), 3u);
  ASSERT_NE(spec->terms[0].value<double>("height"), nullptr);
  EXPECT_EQ(*spec->terms[0].value<double>("height"), 1.1);

  auto model = mj::loadModelFromString(solver::testing::kToyBipedXml);
  ASSERT_TRUE(model);
  const mjModel* m = model->get();
  auto data = mj::makeData(m);
  ASSERT_TRUE(data);
  mjData* d = data->get();
  mj_forward(m, d);
  auto controls = buildControls(*spec, m);
  ASSERT_TRUE(controls) << controls.error().message;
  auto task = buildTask(*spec, m, controls->nu(), types);
  ASSERT_TRUE(task) << task.error().message;
  const int lift = (*task)->costFunction().indexOf("hand_height");
  ASSERT_EQ(lift, 0);
  const auto* term = dynamic_cast<const SiteHeightTerm*>(&(*task)->costFunction().term(lift));
  ASSERT_NE(term, nullptr);
  EXPECT_EQ(term->height(), 1.1);
  EXPECT_EQ((*task)->phaseDef(0).params[0].weight, 100.0);

  // In the objective: iterations lower the cost.
  EXPECT_TRUE(testing::iterationsLowerTheCost(m, d, *controls, **task, spec->knots));
}

TEST(TermTypes, TheNewTypesFieldsAndRequirementsNameFileLineAndField) {
  const TermTypes types = withSiteHeight();
  std::string e = errorOf(replaced(kLiftTask, "height: 1.1", "height: -1"), types);
  EXPECT_NE(e.find("tasks/lift.yaml:7: term 'hand_height', field 'height': must be positive"), std::string::npos) << e;
  e = errorOf(replaced(kLiftTask, "     height: 1.1, weight: 100}", "     weight: 100}"), types);
  EXPECT_NE(e.find("tasks/lift.yaml:6: term 'hand_height', field 'height': missing (required by type site_height)"),
            std::string::npos)
      << e;
  e = errorOf(replaced(kLiftTask, "height: 1.1", "hieght: 1.1"), types);
  EXPECT_NE(e.find("tasks/lift.yaml:7: field 'terms[0].hieght': unknown field (expected one of: "), std::string::npos) << e;
  EXPECT_NE(e.find("height"), std::string::npos) << e;

  // The model's names are checked by the type's builder, with the file's line.
  auto spec = parseTaskText(replaced(kLiftTask, "site: hand,", "site: palm,"), "tasks/lift.yaml", types);
  ASSERT_TRUE(spec) << spec.error().message;
  auto model = mj::loadModelFromString(solver::testing::kToyBipedXml);
  ASSERT_TRUE(model);
  auto controls = buildControls(*spec, model->get());
  ASSERT_TRUE(controls);
  auto task = buildTask(*spec, model->get(), controls->nu(), types);
  ASSERT_FALSE(task);
  EXPECT_EQ(task.error().message, "tasks/lift.yaml:6: term 'hand_height', field 'site': no site named 'palm' in the model");
}

TEST(TermTypes, AnUnknownOrMissingTypeListsTheRegisteredNames) {
  const TermTypes types = withSiteHeight();
  std::string e = errorOf(replaced(kLiftTask, "type: site_height", "type: site_hieght"), types);
  EXPECT_EQ(e, "tasks/lift.yaml:6: field 'terms[0].type': 'site_hieght' is not one of: capture_point, control, "
               "foothold, joint_velocity, posture, site_height, site_placement, site_position, upright");
  e = errorOf(replaced(kLiftTask, "type: site_height, ", ""), types);
  EXPECT_EQ(e, "tasks/lift.yaml:6: field 'terms[0].type': missing (one of site_position, site_placement, "
               "capture_point, upright, joint_velocity, posture, control, foothold, site_height)");
  // The shipped registry does not know the test's type; a spec that names
  // it anyway is refused by the builder.
  e = errorOf(replaced(kLiftTask, "     height: 1.1, weight: 100}", "     weight: 100}"), TermTypes::shipped());
  EXPECT_NE(e.find("'site_height' is not one of: capture_point, control, foothold, joint_velocity, posture, "
                   "site_placement, site_position, upright"),
            std::string::npos)
      << e;
  auto spec = parseTaskText(kLiftTask, "tasks/lift.yaml", types);
  ASSERT_TRUE(spec);
  auto model = mj::loadModelFromString(solver::testing::kToyBipedXml);
  ASSERT_TRUE(model);
  auto task = buildTask(*spec, model->get(), 1);
  ASSERT_FALSE(task);
  EXPECT_EQ(task.error().message, "tasks/lift.yaml:6: term 'hand_height', field 'type': unknown type 'site_height'");
}

TEST(TermTypes, TheShippedRegistryTakesTheFieldsAndTypesItTook) {
  const TermTypes& t = TermTypes::shipped();
  EXPECT_EQ(t.list(), "site_position, site_placement, capture_point, upright, joint_velocity, posture, control, foothold");
  const std::set<std::string> keys = {"name",   "type",   "weight",      "norm",
                                      "site",   "body",   "support",     "joints",
                                      "target", "target_name", "orientation_scale", "com_height",
                                      "reference", "contact"};
  EXPECT_EQ(t.keys(), keys);
  std::vector<std::string> order;
  for (const auto& f : t.fields()) order.push_back(f.key);
  const std::vector<std::string> read_order = {"site",        "body",              "support",    "joints",   "target",
                                               "target_name", "orientation_scale", "com_height", "reference", "contact"};
  EXPECT_EQ(order, read_order);
  for (const char* name : {"site_position", "site_placement", "capture_point", "upright", "joint_velocity", "posture",
                           "control", "foothold"}) {
    const TermType* type = t.find(name);
    ASSERT_NE(type, nullptr) << name;
    EXPECT_TRUE(type->build) << name;
  }
}

}  // namespace
}  // namespace hrp2::task
