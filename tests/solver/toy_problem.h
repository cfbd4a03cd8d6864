// tests/solver/toy_problem.h — a balancing-and-reaching problem on the toy biped.
//
// Owns the set-up shared by the solver tests that need a nonlinear problem
// with contacts: the toy biped (test_models.h) settled on the floor under
// a joint PD, its holding torques, and the whole-body reaching cost of the
// paper on it (hand to a target, feet at their initial placement, capture
// point over the feet, torso upright, joint velocities, torques).
#pragma once

#include <memory>
#include <vector>

#include "offboard/cost/capture_point_term.h"
#include "offboard/cost/cost_function.h"
#include "offboard/cost/frame_terms.h"
#include "offboard/cost/joint_terms.h"
#include "offboard/solver/holding_controls.h"
#include "offboard/solver/ilqr.h"
#include "test_models.h"

namespace hrp2::solver::testing {

struct ToyProblem {
  mj::ModelPtr model;
  mj::DataPtr data;
  ControlMap controls;
  std::unique_ptr<cost::CostFunction> cost;
  std::unique_ptr<cost::CostObjective> objective;
  std::vector<double> x0, u_hold;
  std::array<double, 3> target{};

  // Builds everything; failures are reported through gtest by the caller.
  bool build() {
    auto m = mj::loadModelFromString(kToyBipedXml);
    if (!m) return false;
    model = std::move(m.value());
    const mjModel* mm = model.get();
    auto d = mj::makeData(mm);
    if (!d) return false;
    data = std::move(d.value());
    mjData* dd = data.get();
    controls = ControlMap::allActuators(mm);

    // Settle 2 s under a stiff joint PD around qpos0, at a fine timestep
    // (an explicit PD this stiff is unstable at the planning step).
    mjModel* mw = model.get();
    const double dt = mw->opt.timestep;
    mw->opt.timestep = 0.002;
    mj_resetData(mm, dd);
    for (int i = 0; i < 1000; ++i) {
      for (int a = 0; a < mm->nu; ++a) {
        const int j = mm->actuator_trnid[2 * a];
        const double q = dd->qpos[mm->jnt_qposadr[j]], v = dd->qvel[mm->jnt_dofadr[j]];
        dd->ctrl[a] = -400.0 * (q - mm->qpos0[mm->jnt_qposadr[j]]) - 20.0 * v;
      }
      mj_step(mm, dd);
    }
    mw->opt.timestep = dt;
    std::fill(dd->qvel, dd->qvel + mm->nv, 0.0);
    x0.assign(static_cast<std::size_t>(mm->nq + mm->nv), 0.0);
    getState(mm, dd, x0.data());
    u_hold.assign(static_cast<std::size_t>(mm->nu), 0.0);
    if (!holdingControls(mm, dd, controls, u_hold.data())) return false;
    mj_forward(mm, dd);

    const int hand = mj_name2id(mm, mjOBJ_SITE, "hand");
    const int rsole = mj_name2id(mm, mjOBJ_SITE, "rsole");
    const int lsole = mj_name2id(mm, mjOBJ_SITE, "lsole");
    const int torso = mj_name2id(mm, mjOBJ_SITE, "torso_site");
    const double* h = dd->site_xpos + 3 * hand;
    target = {h[0] + 0.25, h[1], h[2] + 0.3};  // forward and up: reachable

    cost = std::make_unique<cost::CostFunction>(mm, controls.nu());
    const cost::Norm quad{};
    std::vector<int> hinges;
    for (int j = 1; j < mm->njnt; ++j) hinges.push_back(j);
    cost->add(std::make_unique<cost::SitePositionTerm>("hand", mm, hand, quad));
    cost->add(std::make_unique<cost::SitePlacementTerm>("right_foot", mm, rsole, 0.3, quad));
    cost->add(std::make_unique<cost::SitePlacementTerm>("left_foot", mm, lsole, 0.3, quad));
    cost->add(std::make_unique<cost::CapturePointTerm>("capture_point", mm, 1, std::vector<int>{rsole, lsole},
                                                       std::sqrt(9.81 / 0.9), quad));
    cost->add(std::make_unique<cost::UprightTerm>("torso", mm, torso, quad));
    cost->add(std::make_unique<cost::JointVelocityTerm>("velocity", mm, hinges, quad));
    cost->add(std::make_unique<cost::ControlTerm>("torque", 2 * mm->nv, controls.nu(), quad));
    auto params = cost->initialParams(mm, dd);
    const double w[] = {200, 500, 500, 100, 20, 0.5, 1e-4};
    for (std::size_t i = 0; i < params.size(); ++i) params[i].weight = w[i];
    params[0].target = target;
    params[6].ref = u_hold;
    objective = std::make_unique<cost::CostObjective>(*cost, params, 5.0);
    return true;
  }
};

}  // namespace hrp2::solver::testing
