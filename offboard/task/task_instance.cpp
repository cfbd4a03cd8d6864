// offboard/task/task_instance.cpp — file -> model -> controls -> task -> start.
#include "offboard/task/task_instance.h"

#include <algorithm>

#include "offboard/solver/holding_controls.h"
#include "offboard/solver/mujoco_support.h"
#include "offboard/solver/state_space.h"
#include "offboard/task/planning_model.h"
#include "offboard/task/task_builder.h"
#include "rt/core/index.h"

namespace hrp2::task {

std::string shippedTaskPath(const std::string& name) { return std::string(HRP2_TASK_DIR) + "/" + name + ".yaml"; }

Expected<TaskInstance> makeTaskInstance(TaskSpec spec) {
  TaskInstance ti;
  auto hm = loadPlanningModel(spec.model, spec.dt);
  if (!hm) return spec.model.where.error("model", hm.error().message);
  ti.planning = std::move(hm.value());
  const mjModel* m = ti.planning.model.get();
  auto c = buildControls(spec, m);
  if (!c) return c.error();
  ti.controls = std::move(c.value());
  auto t = buildTask(spec, m, ti.controls.nu());
  if (!t) return t.error();
  ti.task = std::move(t.value());
  ti.u_hold.assign(static_cast<std::size_t>(ti.controls.nu()), 0.0);
  if (spec.model.actuation == model::Actuation::kTorque) {
    // The servo gains of the joint actuator a drives (the loader checked
    // dof = 6 + HAL index).
    const auto gainsOf = [&](int a) -> const model::JointGains& {
      return rt::at(ti.planning.gains.joint, m->jnt_dofadr[m->actuator_trnid[2 * a]] - hal::kJointV0);
    };
    // The joints the solver does not plan are held by the robot's servos:
    // model them as such (a constant torque lets them drift in the plan).
    mjModel* mm = ti.planning.model.get();
    for (int a = 0; a < mm->nu; ++a) {
      if (std::find(ti.controls.actuator.begin(), ti.controls.actuator.end(), a) != ti.controls.actuator.end()) continue;
      model::makeServoDriven(mm, a, gainsOf(a));
      ti.servo_held.push_back(a);
    }
    if (spec.model.integrator == "euler") {
      useEulerWithJointDamping(mm);  // their K2 into joint damping
      stabiliseServos(mm);
    }
    const int nu = ti.controls.nu(), ndx = 2 * m->nv + m->na;
    ti.K0.assign(static_cast<std::size_t>(nu * ndx), 0.0);
    for (int i = 0; i < nu; ++i) {
      const int a = rt::at(ti.controls.actuator, i);
      const int dof = m->jnt_dofadr[m->actuator_trnid[2 * a]];
      const model::JointGains& g = gainsOf(a);
      rt::at(ti.K0, i * ndx + dof) = -0.2 * g.k1;
      rt::at(ti.K0, i * ndx + m->nv + dof) = -0.2 * g.k2;
    }
  }
  ti.spec = std::move(spec);
  return ti;
}

Expected<TaskInstance> loadTaskInstance(const std::string& task_file) {
  auto spec = parseTaskFile(task_file);
  if (!spec) return spec.error();
  return makeTaskInstance(std::move(spec.value()));
}

Status startTaskInstance(TaskInstance& ti, const double* x, double t0) {
  const mjModel* m = ti.planning.model.get();
  auto d = model::makeData(m);
  if (!d) return d.error();
  mjData* dd = d->get();
  solver::setState(m, dd, x);
  // Every actuator's holding control; the held ones keep theirs.
  const solver::ControlMap all = solver::ControlMap::allActuators(m);
  std::vector<double> u_all(static_cast<std::size_t>(m->nu));
  auto r = solver::holdingControls(m, dd, all, u_all.data());
  if (!r) return r.error();
  ti.hold_residual = r->base_residual;
  ti.controls.hold = u_all;
  ti.controls.extract(u_all.data(), ti.u_hold.data());
  solver::setState(m, dd, x);
  Status st = mj::guarded("task start", [&] {
    mj_fwdPosition(m, dd);
    mj_fwdVelocity(m, dd);
  });
  if (!st) return st;
  ti.task->start(m, dd, t0, ti.u_hold.data());
  return {};
}

}  // namespace hrp2::task
