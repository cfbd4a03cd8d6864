// tests/solver/terms_fd_test.cpp — analytic residual Jacobians of every
// cost term against central finite differences, the FD control columns
// against mjd_transitionFD, and the policy's state difference against
// mj_differentiatePos. Cost: < 1 s.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "offboard/cost/capture_point_term.h"
#include "offboard/cost/foothold_term.h"
#include "offboard/cost/frame_terms.h"
#include "offboard/cost/joint_terms.h"
#include "offboard/solver/fd_dynamics.h"
#include "offboard/solver/mujoco_support.h"
#include "offboard/solver/state_space.h"
#include "policy/state_difference.h"
#include "test_models.h"

namespace hrp2::solver {
namespace {

struct Fixture {
  mj::ModelPtr model;
  mj::DataPtr data;
};

Fixture load(const std::string& xml) {
  auto m = mj::loadModelFromString(xml);
  EXPECT_TRUE(m) << (m ? "" : m.error().message);
  Fixture f;
  f.model = std::move(m.value());
  auto d = mj::makeData(f.model.get());
  EXPECT_TRUE(d);
  f.data = std::move(d.value());
  return f;
}

// A random state: joints and base orientation perturbed, random velocities.
void randomState(const mjModel* m, mjData* d, std::mt19937& rng) {
  std::normal_distribution<double> N(0.0, 1.0);
  mj_resetData(m, d);
  std::vector<double> dq(static_cast<std::size_t>(m->nv));
  for (auto& x : dq) x = 0.3 * N(rng);
  mj_integratePos(m, d->qpos, dq.data(), 1.0);
  for (int i = 0; i < m->nv; ++i) d->qvel[i] = N(rng);
  mj_fwdPosition(m, d);
  mj_fwdVelocity(m, d);
}

// Central differences of r along the columns of the term's block (z =
// [dq, dv, du]), all of them or only the dq or the dv block.
enum class Columns { kAll, kDqOnly, kDvOnly };

void checkJacobian(const mjModel* m, mjData* d, const cost::Term& t, const cost::TermParams& p,
                   std::vector<double> u, double tol, Columns which = Columns::kAll) {
  const int nv = m->nv, ndx = 2 * nv, n = t.dim(), w = t.width();
  std::vector<double> scratch(static_cast<std::size_t>(cost::TermContext::kScratchPerNv * nv));
  std::vector<double> r0(static_cast<std::size_t>(n)), rp(r0), rm(r0), J(static_cast<std::size_t>(n * w));
  cost::TermContext c{m, d, u.data(), scratch.data()};
  t.residual(c, p, r0.data(), J.data());
  std::vector<double> qpos0(d->qpos, d->qpos + m->nq), qvel0(d->qvel, d->qvel + nv);
  const double eps = 1e-6;
  for (int col = t.col0(); col < t.col0() + w; ++col) {
    if (which == Columns::kDqOnly && col >= nv) continue;
    if (which == Columns::kDvOnly && (col < nv || col >= ndx)) continue;
    for (int sgn = -1; sgn <= 1; sgn += 2) {
      std::copy(qpos0.begin(), qpos0.end(), d->qpos);
      std::copy(qvel0.begin(), qvel0.end(), d->qvel);
      std::vector<double> uu = u;
      if (col < nv) {
        std::vector<double> dq(static_cast<std::size_t>(nv), 0.0);
        dq[static_cast<std::size_t>(col)] = sgn * eps;
        mj_integratePos(m, d->qpos, dq.data(), 1.0);
      } else if (col < ndx) {
        d->qvel[col - nv] += sgn * eps;
      } else {
        uu[static_cast<std::size_t>(col - ndx)] += sgn * eps;
      }
      mj_fwdPosition(m, d);
      mj_fwdVelocity(m, d);
      cost::TermContext cp{m, d, uu.data(), scratch.data()};
      t.residual(cp, p, (sgn > 0 ? rp : rm).data(), nullptr);
    }
    for (int i = 0; i < n; ++i) {
      const double fd = (rp[static_cast<std::size_t>(i)] - rm[static_cast<std::size_t>(i)]) / (2 * eps);
      EXPECT_NEAR(J[static_cast<std::size_t>(i * w + col - t.col0())], fd, tol)
          << t.name() << " row " << i << " column " << col;
    }
  }
  std::copy(qpos0.begin(), qpos0.end(), d->qpos);
  std::copy(qvel0.begin(), qvel0.end(), d->qvel);
  mj_fwdPosition(m, d);
  mj_fwdVelocity(m, d);
}

TEST(CostTerms, AnalyticJacobiansMatchFiniteDifferences) {
  Fixture f = load(testing::kToyBipedXml);
  const mjModel* m = f.model.get();
  mjData* d = f.data.get();
  std::mt19937 rng(5);
  const int hand = mj_name2id(m, mjOBJ_SITE, "hand");
  const int rsole = mj_name2id(m, mjOBJ_SITE, "rsole");
  const int lsole = mj_name2id(m, mjOBJ_SITE, "lsole");
  const int torso = mj_name2id(m, mjOBJ_SITE, "torso_site");
  const cost::Norm quad{};
  std::vector<int> hinges;
  for (int j = 1; j < m->njnt; ++j) hinges.push_back(j);
  std::vector<double> u(static_cast<std::size_t>(m->nu), 0.3);

  for (int trial = 0; trial < 5; ++trial) {
    randomState(m, d, rng);
    cost::SitePositionTerm hand_t("hand", m, hand, quad);
    cost::TermParams hp;
    hp.target = {0.3, -0.2, 1.1};
    checkJacobian(m, d, hand_t, hp, u, 1e-6);

    cost::SitePlacementTerm foot("foot", m, rsole, 0.5, quad);
    cost::TermParams fp;
    {  // reference: a different random placement
      std::vector<double> q(d->qpos, d->qpos + m->nq), v(d->qvel, d->qvel + m->nv);
      randomState(m, d, rng);
      foot.captureInitial(m, d, fp);
      std::copy(q.begin(), q.end(), d->qpos);
      std::copy(v.begin(), v.end(), d->qvel);
      mj_fwdPosition(m, d);
      mj_fwdVelocity(m, d);
    }
    checkJacobian(m, d, foot, fp, u, 1e-5);

    cost::UprightTerm up("torso", m, torso, quad);
    checkJacobian(m, d, up, {}, u, 1e-6);

    cost::JointVelocityTerm jv("velocity", m, hinges, quad);
    checkJacobian(m, d, jv, {}, u, 1e-6);

    cost::PostureTerm post("posture", m, hinges, quad);
    cost::TermParams pp;
    pp.ref.assign(hinges.size(), 0.1);
    checkJacobian(m, d, post, pp, u, 1e-6);

    cost::ControlTerm ctl("control", 2 * m->nv, m->nu, quad);
    cost::TermParams cp;
    cp.ref.assign(static_cast<std::size_t>(m->nu), -0.2);
    checkJacobian(m, d, ctl, cp, u, 1e-6);

    // The capture point drops ∂(J_c v)/∂q (Gauss-Newton): exact at rest.
    cost::CapturePointTerm cpt("capture_point", m, 1, {rsole, lsole}, 3.47, quad);
    checkJacobian(m, d, cpt, {}, u, 1e-6, Columns::kDvOnly);
    std::fill(d->qvel, d->qvel + m->nv, 0.0);
    mj_fwdVelocity(m, d);
    checkJacobian(m, d, cpt, {}, u, 1e-6, Columns::kDqOnly);
  }
}

// The foothold term (a contact schedule's limb) in stance, mid-swing
// (its reference turning and lifting) and free, and the capture point
// that follows the schedule (a fixed planned support centre).
TEST(CostTerms, ContactScheduleTermsJacobiansMatchFiniteDifferences) {
  Fixture f = load(testing::kToyBipedXml);
  const mjModel* m = f.model.get();
  mjData* d = f.data.get();
  std::mt19937 rng(11);
  const int rsole = mj_name2id(m, mjOBJ_SITE, "rsole");
  const cost::Norm quad{};
  std::vector<double> u(static_cast<std::size_t>(m->nu), 0.3);
  for (int trial = 0; trial < 5; ++trial) {
    randomState(m, d, rng);
    cost::FootholdTerm foot("right", m, rsole, 0, 0.3, quad);
    cost::LimbPlan plan;
    plan.mode = cost::ContactMode::kSwing;
    plan.from.p = {0.01, -0.1, 0.0};
    plan.to.p = {0.25, -0.08, 0.02};
    const double yaw = 0.4, c = std::cos(yaw), sn = std::sin(yaw);
    plan.to.R = {c, -sn, 0, sn, c, 0, 0, 0, 1};
    plan.height = 0.05;
    cost::PhaseContacts pc;
    pc.limbs = {plan};
    cost::TermParams fp;
    foot.captureInitial(m, d, fp);  // stance where it is: zero residual
    {
      std::vector<double> scratch(static_cast<std::size_t>(cost::TermContext::kScratchPerNv * m->nv)), r(6);
      cost::TermContext cc{m, d, u.data(), scratch.data()};
      foot.residual(cc, fp, r.data(), nullptr);
      for (double x : r) EXPECT_NEAR(x, 0.0, 1e-12);
    }
    foot.followContacts(pc, fp);
    fp.phase_t0 = -0.3;  // the knot's time (0) a little past the swing's middle
    fp.phase_t1 = 0.5;
    checkJacobian(m, d, foot, fp, u, 1e-5);
    pc.limbs[0].mode = cost::ContactMode::kStance;
    foot.followContacts(pc, fp);
    checkJacobian(m, d, foot, fp, u, 1e-5);
    pc.limbs[0].mode = cost::ContactMode::kFree;
    foot.followContacts(pc, fp);
    checkJacobian(m, d, foot, fp, u, 1e-12);

    cost::CapturePointTerm cpt("capture_point", m, 1, {}, 3.47, quad);
    cost::TermParams cp;
    pc.support_centre = {0.05, 0.08};
    cpt.followContacts(pc, cp);
    EXPECT_EQ(cp.target[1], 0.08);
    checkJacobian(m, d, cpt, cp, u, 1e-6, Columns::kDvOnly);
    std::fill(d->qvel, d->qvel + m->nv, 0.0);
    mj_fwdVelocity(m, d);
    checkJacobian(m, d, cpt, cp, u, 1e-6, Columns::kDqOnly);
  }
}

TEST(CostTerms, SmoothL2NormDerivativesMatchFiniteDifferences) {
  const cost::Norm n{cost::NormKind::kSmoothL2, 0.05};
  const double r[3] = {0.03, -0.2, 0.07};
  double g[3], H[9];
  n.derivatives(r, 3, g, H);
  for (int j = 0; j < 3; ++j) {
    double rp[3] = {r[0], r[1], r[2]}, rm[3] = {r[0], r[1], r[2]};
    rp[j] += 1e-6;
    rm[j] -= 1e-6;
    EXPECT_NEAR(g[j], (n.value(rp, 3) - n.value(rm, 3)) / 2e-6, 1e-8);
    double gp[3], gm[3];
    n.derivatives(rp, 3, gp, nullptr);
    n.derivatives(rm, 3, gm, nullptr);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(H[i * 3 + j], (gp[i] - gm[i]) / 2e-6, 1e-6);
  }
}

// Our control columns (one mj_step1, one mj_step2 per nudge) equal the
// columns mjd_transitionFD computes, on a state with feet in contact.
TEST(FdDynamics, ControlSubsetColumnsEqualMjdTransitionFD) {
  Fixture f = load(testing::kToyBipedXml);
  const mjModel* m = f.model.get();
  mjData* d = f.data.get();
  mj_resetData(m, d);
  for (int i = 0; i < 10; ++i) mj_step(m, d);  // settle onto the floor
  ASSERT_GT(d->ncon, 0);
  for (int a = 0; a < m->nu; ++a) d->ctrl[a] = 10.0 * std::sin(a);
  d->ctrl[2] = 150.0;  // at the upper bound: one-sided difference
  const int ndx = 2 * m->nv;
  std::vector<double> A(static_cast<std::size_t>(ndx * ndx)), B(static_cast<std::size_t>(ndx * m->nu));
  const double t0 = d->time;
  mjd_transitionFD(m, d, 1e-6, 0, A.data(), B.data(), nullptr, nullptr);
  d->time = t0;

  auto sub = ControlMap::named(m, {"elbow", "rknee", "lankle", "waist"});
  ASSERT_TRUE(sub) << sub.error().message;
  std::vector<double> As(A.size()), Bs(static_cast<std::size_t>(ndx * sub->nu()));
  FdWorkspace w(m);
  std::vector<double> q0(d->qpos, d->qpos + m->nq);
  FdSettings mjd;
  mjd.exact_constraints = false;
  transitionDerivatives(m, d, *sub, mjd, As.data(), Bs.data(), w);
  EXPECT_EQ(d->time, t0);
  for (int i = 0; i < m->nq; ++i) EXPECT_EQ(d->qpos[i], q0[static_cast<std::size_t>(i)]);
  for (std::size_t i = 0; i < A.size(); ++i) EXPECT_NEAR(As[i], A[i], 1e-9);
  for (int r = 0; r < ndx; ++r)
    for (int c = 0; c < sub->nu(); ++c) {
      const int a = sub->actuator[static_cast<std::size_t>(c)];
      EXPECT_NEAR(Bs[static_cast<std::size_t>(r * sub->nu() + c)], B[static_cast<std::size_t>(r * m->nu + a)],
                  1e-7 * (1 + std::fabs(B[static_cast<std::size_t>(r * m->nu + a)])))
          << "row " << r << " actuator " << a;
    }
}

// policy/state_difference.h (what the RT tick uses with K) is MuJoCo's
// mj_differentiatePos for a free base + 30 hinges (what K was computed in).
TEST(StateDifference, PolicyDifferenceAgreesWithMjDifferentiatePos) {
  Fixture f = load(testing::freeBasePlus30HingesXml());
  const mjModel* m = f.model.get();
  ASSERT_EQ(m->nq, hal::kNq);
  ASSERT_EQ(m->nv, hal::kNv);
  std::mt19937 rng(9);
  std::normal_distribution<double> N(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> qa(static_cast<std::size_t>(m->nq)), qb(qa), va(static_cast<std::size_t>(m->nv)), vb(va);
    std::vector<double> dqa(static_cast<std::size_t>(m->nv)), dqb(dqa);
    std::copy(m->qpos0, m->qpos0 + m->nq, qa.begin());
    std::copy(m->qpos0, m->qpos0 + m->nq, qb.begin());
    const double scale = trial < 100 ? 0.3 : 2.0;  // small and large rotations
    for (int i = 0; i < m->nv; ++i) {
      dqa[static_cast<std::size_t>(i)] = scale * N(rng);
      dqb[static_cast<std::size_t>(i)] = scale * N(rng);
      va[static_cast<std::size_t>(i)] = N(rng);
      vb[static_cast<std::size_t>(i)] = N(rng);
    }
    mj_integratePos(m, qa.data(), dqa.data(), 1.0);
    mj_integratePos(m, qb.data(), dqb.data(), 1.0);
    std::vector<double> xa(qa), xb(qb);
    xa.insert(xa.end(), va.begin(), va.end());
    xb.insert(xb.end(), vb.begin(), vb.end());
    std::vector<double> ref(static_cast<std::size_t>(2 * m->nv)), got(ref);
    stateDifference(m, xa.data(), xb.data(), ref.data());  // mj_differentiatePos(b -> a)
    policy::differenceState(qa.data(), va.data(), qb.data(), vb.data(), got.data());
    for (int i = 0; i < 2 * m->nv; ++i)
      EXPECT_NEAR(got[static_cast<std::size_t>(i)], ref[static_cast<std::size_t>(i)], 1e-9) << "trial " << trial << " i " << i;
  }
}

}  // namespace
}  // namespace hrp2::solver
