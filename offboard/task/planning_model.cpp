// offboard/task/planning_model.cpp — integrator lever and settled start state.
#include "offboard/task/planning_model.h"

#include <algorithm>
#include <string>
#include <vector>

#include "offboard/solver/mujoco_support.h"
#include "offboard/solver/state_space.h"

namespace hrp2::task {

model::ModelOptions modelOptions(const ModelSpec& spec, double dt) {
  model::ModelOptions o;
  o.scene = spec.scene;
  o.actuation = spec.actuation;
  o.planning = true;
  o.planning_options.timestep = dt;
  o.planning_options.iterations = spec.solver_iterations;
  o.planning_options.contact_timeconst = spec.contact_timeconst;
  o.gains_file = spec.gains_file;  // identified gains and mass scale
  return o;
}

void useEulerWithJointDamping(mjModel* m) {
  m->opt.integrator = mjINT_EULER;
  for (int a = 0; a < m->nu; ++a) {
    double* bias = m->actuator_biasprm + mjNBIAS * a;
    if (m->actuator_biastype[a] != mjBIAS_AFFINE || bias[2] == 0 || m->actuator_trntype[a] != mjTRN_JOINT) continue;
    const int dof = m->jnt_dofadr[m->actuator_trnid[2 * a]];
    const double gear = m->actuator_gear[6 * a];
    m->dof_damping[dof] += -bias[2] * gear * gear;
    bias[2] = 0;
  }
}

int stabiliseServos(mjModel* m) {
  auto d = model::makeData(m);
  if (!d) return 0;
  mjData* dd = d->get();
  mj_resetData(m, dd);
  mj_forward(m, dd);
  const double h = m->opt.timestep;
  int changed = 0;
  for (int a = 0; a < m->nu; ++a) {
    const double* bias = m->actuator_biasprm + mjNBIAS * a;
    if (m->actuator_biastype[a] != mjBIAS_AFFINE || bias[1] >= 0 || m->actuator_trntype[a] != mjTRN_JOINT) continue;
    const int dof = m->jnt_dofadr[m->actuator_trnid[2 * a]];
    const double gear = m->actuator_gear[6 * a];
    const double k1 = -bias[1] * gear * gear;
    const double k2 = m->dof_damping[dof] - bias[2] * gear * gear;
    const double inertia = dd->qM[m->dof_Madr[dof]];
    const double need = (h * h * k1 - 2 * h * k2) / 4;
    if (inertia >= need) continue;
    m->dof_armature[dof] += 1.25 * need - inertia;
    ++changed;
  }
  return changed;
}

Status keepContacts(mjModel* m, const std::vector<std::string>& geoms) {
  std::vector<bool> keep(static_cast<std::size_t>(m->ngeom), false);
  for (const std::string& name : geoms) {
    const int g = mj_name2id(m, mjOBJ_GEOM, name.c_str());
    if (g < 0) return makeError(ErrorCode::kInvalid, "model.contacts: no geom '" + name + "' in the planning model's scene");
    keep[static_cast<std::size_t>(g)] = true;
  }
  for (int g = 0; g < m->ngeom; ++g) {
    if (keep[static_cast<std::size_t>(g)]) continue;
    m->geom_contype[g] = 0;
    m->geom_conaffinity[g] = 0;
  }
  return Status::Ok();
}

Expected<model::Hrp2Model> loadPlanningModel(const ModelSpec& spec, double dt) {
  auto hm = model::loadHrp2(modelOptions(spec, dt));
  if (!hm) return hm.error();
  mjModel* m = hm->model.get();
  if (spec.actuation == model::Actuation::kTorque && spec.effort_scale < 1.0) {
    for (int a = 0; a < m->nu; ++a) {
      m->actuator_ctrlrange[2 * a] *= spec.effort_scale;
      m->actuator_ctrlrange[2 * a + 1] *= spec.effort_scale;
    }
  }
  if (spec.integrator == "euler") {
    useEulerWithJointDamping(m);
    stabiliseServos(m);
  }
  if (!spec.contacts.empty()) {
    if (Status st = keepContacts(m, spec.contacts); !st) return st.error();
  }
  // Nothing reads the planning copy's sensors (the IMU and F/T of hrp2.xml
  // are the plant's): the solver's rollouts skip them (5 % of an mj_step).
  m->opt.disableflags |= mjDSBL_SENSOR;
  return hm;
}

Expected<std::vector<double>> settledHalfSitting(const ModelSpec& spec, double dt, double seconds) {
  ModelSpec pos = spec;
  pos.actuation = model::Actuation::kPosition;
  auto hm = loadPlanningModel(pos, std::min(dt, 0.02));
  if (!hm) return hm.error();
  const mjModel* m = hm->model.get();
  auto d = model::makeData(m);
  if (!d) return d.error();
  mjData* dd = d->get();
  model::resetHalfSitting(*hm, dd);
  const int steps = static_cast<int>(seconds / m->opt.timestep + 0.5);
  Status st = mj::guarded("settling half-sitting", [&] {
    for (int i = 0; i < steps; ++i) mj_step(m, dd);
  });
  if (!st) return st.error();
  std::vector<double> x(static_cast<std::size_t>(m->nq + m->nv));
  solver::getState(m, dd, x.data());
  return x;
}

}  // namespace hrp2::task
