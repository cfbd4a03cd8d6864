// Validation: a good policy passes; each defect is refused with its reason.
#include "policy/validate.h"

#include <gtest/gtest.h>

#include <functional>
#include <limits>

#include "policy_fixtures.h"

namespace hp = hrp2::policy;
namespace {

constexpr std::int64_t kT0 = 10'000'000'000LL;

struct Case {
  const char* name;
  hp::Reject expected;
  std::function<void(hp::Policy&)> damage;
};

class ValidateTest : public ::testing::TestWithParam<Case> {};

TEST(Validate, GoodPolicyPasses) {
  const auto p = hp::testing::makeWavePolicy(kT0, 7);
  EXPECT_TRUE(hp::validate(p, kT0 + 1'000'000, {}, 0, 0).ok());
  EXPECT_TRUE(hp::validate(p, kT0 + 1'000'000, {}, 6, kT0 - 1).ok());
}

TEST_P(ValidateTest, RefusedWithReason) {
  auto p = hp::testing::makeWavePolicy(kT0, 7);
  GetParam().damage(p);
  const auto v = hp::validate(p, kT0 + 1'000'000, {}, 6, kT0 - 50'000'000);
  EXPECT_EQ(v.reason, GetParam().expected) << hp::toString(v.reason);
}

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

INSTANTIATE_TEST_SUITE_P(
    Defects, ValidateTest,
    ::testing::Values(
        Case{"schema", hp::Reject::kWrongSchema, [](hp::Policy& p) { p.schema_version = 99; }},
        Case{"nq", hp::Reject::kWrongSize, [](hp::Policy& p) { p.nq = 36; }},
        Case{"nu0", hp::Reject::kWrongSize, [](hp::Policy& p) { p.resize(p.n_knots, 0); }},
        Case{"short_K", hp::Reject::kWrongSize, [](hp::Policy& p) { p.K.pop_back(); }},
        Case{"one_knot", hp::Reject::kWrongSize, [](hp::Policy& p) { p.n_knots = 1; }},
        Case{"dup_actuated", hp::Reject::kWrongSize, [](hp::Policy& p) { p.actuated[3] = p.actuated[4]; }},
        Case{"bad_joint", hp::Reject::kWrongSize, [](hp::Policy& p) { p.actuated[0] = 30; }},
        Case{"nan_u", hp::Reject::kNonFinite, [](hp::Policy& p) { p.uAt(3)[5] = kNaN; }},
        Case{"inf_K", hp::Reject::kNonFinite, [](hp::Policy& p) { p.K[1234] = kInf; }},
        Case{"nan_q", hp::Reject::kNonFinite, [](hp::Policy& p) { p.qAt(0)[2] = kNaN; }},
        Case{"times", hp::Reject::kTimesNotIncreasing, [](hp::Policy& p) { p.knot_ns[5] = p.knot_ns[4]; }},
        Case{"starts_after_end", hp::Reject::kStartsAfterEnd,
             [](hp::Policy& p) { p.t_apply_ns = p.knot_ns.back() + 1; }},
        Case{"ends_in_past", hp::Reject::kEndsInPast,
             [](hp::Policy& p) {
               for (auto& tk : p.knot_ns) tk -= 2'000'000'000LL;
               p.t_apply_ns -= 2'000'000'000LL;
             }},
        Case{"replayed", hp::Reject::kOutOfOrder,
             [](hp::Policy& p) {  // same measurement as the active one, not a later seq
               p.seq = 6;
               p.t_measured_ns = kT0 - 50'000'000;
             }},
        Case{"old_stamp", hp::Reject::kOutOfOrder, [](hp::Policy& p) { p.t_measured_ns = kT0 - 60'000'000; }},
        Case{"u_range", hp::Reject::kCommandOutOfRange, [](hp::Policy& p) { p.uAt(2)[3] = 3.0; }},
        Case{"q_range", hp::Reject::kCommandOutOfRange, [](hp::Policy& p) { p.qAt(2)[7 + 3] = -0.5; }},
        Case{"quat", hp::Reject::kCommandOutOfRange, [](hp::Policy& p) { p.qAt(1)[3] = 0.5; }},
        Case{"torque", hp::Reject::kCommandOutOfRange,
             [](hp::Policy& p) {
               p.kind = hp::ControlKind::kTorque;
               for (double& u : p.u) u = 0.0;
               p.uAt(0)[0] = 1e4;
             }},
        Case{"gains", hp::Reject::kGainsAbsurd, [](hp::Policy& p) { p.K[77] = 1e9; }}),
    [](const ::testing::TestParamInfo<Case>& tpi) { return std::string(tpi.param.name); });

TEST(Validate, RestartedSolverWithLowSeqButNewerMeasurementPasses) {
  auto p = hp::testing::makeWavePolicy(kT0, 1);
  EXPECT_TRUE(hp::validate(p, kT0 + 1'000'000, {}, 900, kT0 - 50'000'000).ok());
}

TEST(Validate, StaleMeasurement) {
  auto p = hp::testing::makeWavePolicy(kT0, 7);
  hp::ValidationLimits lim;
  lim.max_age_ns = 100'000'000;
  EXPECT_TRUE(hp::validate(p, kT0 + 50'000'000, lim, 0, 0).ok());
  EXPECT_EQ(hp::validate(p, kT0 + 150'000'000, lim, 0, 0).reason, hp::Reject::kStale);
}

TEST(Validate, CountersByReason) {
  hp::RejectCounters c;
  c.count(hp::Reject::kNonFinite);
  c.count(hp::Reject::kNonFinite);
  c.count(hp::Reject::kStale);
  EXPECT_EQ(c.get(hp::Reject::kNonFinite), 2u);
  EXPECT_EQ(c.get(hp::Reject::kStale), 1u);
  EXPECT_EQ(c.total(), 3u);
  for (int i = 0; i < hp::kNumRejectReasons; ++i) EXPECT_NE(hp::toString(static_cast<hp::Reject>(i)), "?");
}

}  // namespace
