// tests/solver/hrp2_solver_test.cpp — the solver on the HRP-2 planning model.
//   - FD A, B (forward, as the solver uses them) agree with centred
//     differences, standing in contact (~0.2 s);
//   - the policy's state difference is mj_differentiatePos on this model;
//   - model.contacts keeps the named geoms' collisions only;
//   - the planning copy's servos stay stable under Euler at the knot
//     spacing: untouched at 20 ms, the lightest given armature at 25 ms;
//     the settled half-sitting stands for both;
//   - cost decreases on the whole-body reaching task (N = 25, ~1 s);
//   - solved open-loop over a 2 s horizon (100 knots, FD every 2nd knot),
//     the right hand ends within 2 cm of a reachable target and the capture
//     point stays inside the support polygon at every knot (~5-10 s on the
//     2-core VM, about 15 iterations: the slowest test of the label).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "offboard/cost/capture_point_term.h"
#include "offboard/solver/ilqr.h"
#include "offboard/task/planning_model.h"
#include "offboard/task/task_instance.h"
#include "policy/state_difference.h"

namespace hrp2 {
namespace {

struct Hrp2Setup {
  task::TaskInstance ti;
  std::vector<double> x0;
};

Hrp2Setup load(const std::string& name) {
  Hrp2Setup s;
  auto ti = task::loadTaskInstance(task::shippedTaskPath(name));
  EXPECT_TRUE(ti) << (ti ? "" : ti.error().message);
  if (!ti) return s;
  s.ti = std::move(ti.value());
  auto x0 = task::settledHalfSitting(s.ti.spec.model, s.ti.spec.dt);
  EXPECT_TRUE(x0);
  s.x0 = *x0;
  Status st = task::startTaskInstance(s.ti, s.x0.data(), 0.0);
  EXPECT_TRUE(st) << (st ? "" : st.error().message);
  return s;
}

TEST(Hrp2Solver, ForwardDifferencesAgreeWithCentredDifferences) {
  Hrp2Setup s = load("whole_body_reaching");
  const mjModel* m = s.ti.planning.model.get();
  ASSERT_EQ(m->nv, hal::kNv);
  auto d = model::makeData(m);
  ASSERT_TRUE(d);
  mjData* dd = d->get();
  solver::setState(m, dd, s.x0.data());
  s.ti.controls.apply(s.ti.u_hold.data(), dd->ctrl);
  mj_forward(m, dd);
  ASSERT_GE(dd->ncon, 8);  // both soles on the floor
  const int n = 2 * m->nv, nu = s.ti.controls.nu();
  std::vector<double> A(static_cast<std::size_t>(n * n)), B(static_cast<std::size_t>(n * nu));
  std::vector<double> Ac(A.size()), Bc(B.size());
  solver::FdWorkspace w(m);
  solver::transitionDerivatives(m, dd, s.ti.controls, {1e-6, false, true}, A.data(), B.data(), w);
  solver::transitionDerivatives(m, dd, s.ti.controls, {1e-6, true, true}, Ac.data(), Bc.data(), w);
  // Entry-wise, relative to the size of the matrices (contacts make a few
  // entries of the forward difference one-sided, so no tighter bound).
  auto maxAbs = [](const std::vector<double>& v) {
    double x = 0;
    for (double e : v) x = std::max(x, std::fabs(e));
    return x;
  };
  double dA = 0, dB = 0;
  for (std::size_t i = 0; i < A.size(); ++i) dA = std::max(dA, std::fabs(A[i] - Ac[i]));
  for (std::size_t i = 0; i < B.size(); ++i) dB = std::max(dB, std::fabs(B[i] - Bc[i]));
  EXPECT_LT(dA, 1e-3 * maxAbs(Ac)) << "max |A - A_centred| " << dA << " of " << maxAbs(Ac);
  EXPECT_LT(dB, 1e-3 * maxAbs(Bc)) << "max |B - B_centred| " << dB << " of " << maxAbs(Bc);
  // A is not trivially the identity: the step couples positions and velocities.
  double off = 0;
  for (int i = 0; i < m->nv; ++i) off = std::max(off, std::fabs(A[static_cast<std::size_t>(i * n + m->nv + i)]));
  EXPECT_NEAR(off, m->opt.timestep, 0.5 * m->opt.timestep);
}

// model.contacts: only the named geoms collide in the planning copy; a
// standing robot then touches the floor with its soles only, and a name
// the scene does not have is refused with its name.
TEST(PlanningModel, ContactsKeepOnlyTheNamedGeoms) {
  task::ModelSpec spec;
  spec.scene = model::Scene::kTable;
  auto all = task::loadPlanningModel(spec, 0.02);
  ASSERT_TRUE(all) << all.error().message;
  spec.contacts = {"floor", "right_sole", "left_sole", "table_top", "RARM_hand"};
  auto some = task::loadPlanningModel(spec, 0.02);
  ASSERT_TRUE(some) << some.error().message;
  const mjModel* ma = all->model.get();
  const mjModel* ms = some->model.get();
  int kept = 0;
  for (int g = 0; g < ms->ngeom; ++g) {
    const std::string name = mj_id2name(ms, mjOBJ_GEOM, g) != nullptr ? mj_id2name(ms, mjOBJ_GEOM, g) : "";
    const bool named = std::find(spec.contacts.begin(), spec.contacts.end(), name) != spec.contacts.end();
    kept += named ? 1 : 0;
    EXPECT_EQ(ms->geom_contype[g], named ? ma->geom_contype[g] : 0) << name;
    EXPECT_EQ(ms->geom_conaffinity[g], named ? ma->geom_conaffinity[g] : 0) << name;
  }
  EXPECT_EQ(kept, 5);
  auto x = task::settledHalfSitting(spec, 0.02);
  ASSERT_TRUE(x);
  auto d = model::makeData(ms);
  solver::setState(ms, d->get(), x->data());
  mj_forward(ms, d->get());
  EXPECT_EQ((*d)->ncon, 8);
  for (int c = 0; c < (*d)->ncon; ++c) {
    const int g1 = (*d)->contact[c].geom1, g2 = (*d)->contact[c].geom2;
    EXPECT_TRUE(g1 == some->ids.floor_geom || g2 == some->ids.floor_geom);
  }
  spec.contacts = {"floor", "no_such_geom"};
  auto bad = task::loadPlanningModel(spec, 0.02);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("no_such_geom"), std::string::npos) << bad.error().message;
}

// A servo under Euler is stable while h² K1 <= 4 I + 2 h K2: at 20 ms
// every one of the 30 is (nothing changes for the paper's tasks); at
// 25 ms the grippers were not, and get the armature that makes them.
TEST(PlanningModel, ServosStayStableUnderEulerAtTheKnotSpacing) {
  task::ModelSpec spec;
  spec.actuation = model::Actuation::kPosition;
  for (const double dt : {0.02, 0.025}) {
    auto raw = model::loadHrp2(task::modelOptions(spec, dt));
    ASSERT_TRUE(raw) << raw.error().message;
    mjModel* m = raw->model.get();
    task::useEulerWithJointDamping(m);
    std::vector<double> armature(m->dof_armature, m->dof_armature + m->nv);
    const int changed = task::stabiliseServos(m);
    if (dt == 0.02) {
      EXPECT_EQ(changed, 0);
    } else {
      EXPECT_GT(changed, 0);
      for (const char* j : {"RARM_JOINT6", "LARM_JOINT6"}) {
        const int dof = m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, j)];
        EXPECT_GT(m->dof_armature[dof], armature[static_cast<std::size_t>(dof)]) << j;
      }
    }
    EXPECT_EQ(task::stabiliseServos(m), 0) << "stable after one pass";
    // The settled start state stands (at 25 ms it is settled at 20 ms:
    // on all 30 servos at 25 ms the robot bounces off the floor).
    auto x = task::settledHalfSitting(spec, dt);
    ASSERT_TRUE(x);
    EXPECT_GT((*x)[2], 0.6) << "dt " << dt;
  }
}

TEST(Hrp2Solver, PolicyStateDifferenceIsMjDifferentiatePos) {
  Hrp2Setup s = load("whole_body_reaching");
  const mjModel* m = s.ti.planning.model.get();
  std::mt19937 rng(4);
  std::normal_distribution<double> N(0.0, 0.4);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> xa = s.x0, xb = s.x0, dqa(static_cast<std::size_t>(m->nv)), dqb(dqa);
    for (int i = 0; i < m->nv; ++i) {
      dqa[static_cast<std::size_t>(i)] = N(rng);
      dqb[static_cast<std::size_t>(i)] = N(rng);
      xa[static_cast<std::size_t>(m->nq + i)] = N(rng);
    }
    mj_integratePos(m, xa.data(), dqa.data(), 1.0);
    mj_integratePos(m, xb.data(), dqb.data(), 1.0);
    std::vector<double> ref(static_cast<std::size_t>(2 * m->nv)), got(ref);
    solver::stateDifference(m, xa.data(), xb.data(), ref.data());
    policy::differenceState(xa.data(), xa.data() + m->nq, xb.data(), xb.data() + m->nq, got.data());
    for (std::size_t i = 0; i < ref.size(); ++i) ASSERT_NEAR(got[i], ref[i], 1e-9) << "trial " << trial << " i " << i;
  }
}

TEST(Hrp2Solver, CostDecreasesOnTheWholeBodyReachingTask) {
  Hrp2Setup s = load("whole_body_reaching");
  solver::IlqrSettings st;
  st.knots = s.ti.spec.knots;
  st.threads = 2;
  auto ilqr = solver::Ilqr::create(s.ti.planning.model.get(), s.ti.controls, *s.ti.task, st);
  ASSERT_TRUE(ilqr) << ilqr.error().message;
  ASSERT_TRUE((*ilqr)->reset(s.x0.data(), 0.0, s.ti.u_hold.data(), s.ti.initialGains()));
  const double c0 = (*ilqr)->nominal().total;
  double prev = c0;
  int accepted = 0;
  for (int i = 0; i < 6; ++i) {
    auto it = (*ilqr)->iterate();
    ASSERT_TRUE(it) << it.error().message;
    EXPECT_LE((*ilqr)->nominal().total, prev);
    prev = (*ilqr)->nominal().total;
    accepted += it->accepted;
  }
  EXPECT_GE(accepted, 5);
  EXPECT_LT(prev, 0.5 * c0);
}

TEST(Hrp2Solver, TwoSecondOpenLoopSolveReachesTheTargetInBalance) {
  Hrp2Setup s = load("whole_body_reaching");
  const mjModel* m = s.ti.planning.model.get();
  // A reachable target: 25 cm forward, 10 cm inward and 25 cm up from the
  // right hand at half-sitting.
  auto d = model::makeData(m);
  ASSERT_TRUE(d);
  solver::setState(m, d->get(), s.x0.data());
  mj_forward(m, d->get());
  const int hand = s.ti.planning.ids.right_hand_site;
  const double* h = (*d)->site_xpos + 3 * hand;
  const std::array<double, 3> target = {h[0] + 0.25, h[1] + 0.10, h[2] + 0.25};
  ASSERT_TRUE(s.ti.task->setTarget("right_hand", target));

  solver::IlqrSettings st;
  st.knots = 100;  // 2 s of 20 ms knots
  st.threads = 2;
  st.derivative_skip = 2;
  auto ilqr = solver::Ilqr::create(m, s.ti.controls, *s.ti.task, st);
  ASSERT_TRUE(ilqr) << ilqr.error().message;
  solver::Ilqr& I = **ilqr;
  ASSERT_TRUE(I.reset(s.x0.data(), 0.0, s.ti.u_hold.data(), s.ti.initialGains()));
  // The initial guess stands (holding torques + a soft joint PD); from
  // there it converges in ~15 iterations.
  int iterations = 0;
  for (int rejected = 0; iterations < 30 && rejected < 3; ++iterations) {
    auto it = I.iterate();
    ASSERT_TRUE(it) << it.error().message;
    rejected = it->accepted ? 0 : rejected + 1;
    if (it->accepted && it->cost_before - it->cost_after < 1e-5 * it->cost_before) break;
  }
  RecordProperty("iterations", iterations);
  const auto& cpt = dynamic_cast<const cost::CapturePointTerm&>(
      s.ti.task->costFunction().term(s.ti.task->costFunction().indexOf("capture_point")));
  const auto& cp_params = s.ti.task->phaseDef(0).params[static_cast<std::size_t>(s.ti.task->costFunction().indexOf("capture_point"))];
  std::vector<double> scratch(static_cast<std::size_t>(3 * m->nv));
  for (int k = 0; k <= st.knots; ++k) {
    solver::setState(m, d->get(), I.nominal().xAt(k));
    mj_forward(m, d->get());
    double xi[2], centre[2];
    cpt.capturePoint(m, d->get(), cp_params, xi, centre, scratch.data());
    ASSERT_TRUE(cpt.insideSupport(m, d->get(), xi, 0.0)) << "capture point (" << xi[0] << ", " << xi[1]
                                                         << ") outside the support polygon at knot " << k;
  }
  const double* hf = (*d)->site_xpos + 3 * hand;  // last knot
  const double err = std::sqrt((hf[0] - target[0]) * (hf[0] - target[0]) + (hf[1] - target[1]) * (hf[1] - target[1]) +
                               (hf[2] - target[2]) * (hf[2] - target[2]));
  EXPECT_LT(err, 0.02) << "hand at (" << hf[0] << ", " << hf[1] << ", " << hf[2] << ")";
}

}  // namespace
}  // namespace hrp2
