// offboard/task/planning_model.h — the HRP-2 model the solver plans on.
//
// Owns the solver's own levers on top of offboard/model's planning copy
// (20 ms step, softened contacts, few constraint iterations): the
// integrator and what it implies. MuJoCo 2.2.2's implicit integrator makes a
// finite-difference derivative ~3x dearer than semi-implicit Euler on this
// model (8 vs 2.5 ms per knot torque-driven, 17 vs 2 ms position-driven,
// measured on the 2-core VM), so the task files plan with Euler. Euler
// integrates joint damping implicitly but actuator damping explicitly, so
// for the position servos mu = K1 (u - q) - K2 q̇ the K2 term is moved
// from the actuator's bias into the joint's damping: the same force law,
// stable at 20 ms (h K1 ≤ 2 K2 + 4 I / h holds with K2 = K1 / 100), except
// that the servo's force limit no longer clips the damping part.
// That bound is the knot spacing's: a knot spacing longer than 20 ms (the
// stepping task's 25 ms) leaves it for the lightest servos (the grippers:
// 5 against 4.8 at 25 ms), so stabiliseServos() gives such a joint the
// armature that keeps its servo stable, with a quarter of margin (in the
// planning copy only; nothing changes at 20 ms).
// Torque-driven copies bound the torques at effort_scale times the effort
// limits (model.effort_scale). The identified model (model.gains, or
// hrp2-mpc --gains: servo gains and mass scale) reaches every copy through
// modelOptions(). Also here: the settled half-sitting state a test or benchmark starts
// from (the position planning copy standing on its own servos).
#pragma once

#include <vector>

#include "offboard/model/hrp2_model.h"
#include "offboard/task/task_spec.h"

namespace hrp2::task {

model::ModelOptions modelOptions(const ModelSpec& spec, double dt);
// Loads the planning copy for the task's model section and knot spacing.
Expected<model::Hrp2Model> loadPlanningModel(const ModelSpec& spec, double dt);
// The Euler lever on a compiled model (see the header note).
void useEulerWithJointDamping(mjModel* m);
// Every position servo (affine bias on a joint) whose Euler step is
// unstable, h² K1 > 4 I + 2 h K2 (K2 in the joint's damping, I the mass
// matrix's diagonal at qpos0), gets armature up to 1.25 (h² K1 − 2 h K2) / 4.
// Returns how many joints it changed. After useEulerWithJointDamping.
int stabiliseServos(mjModel* m);
// Only the named geoms collide (ModelSpec::contacts); an unknown name is an error.
Status keepContacts(mjModel* m, const std::vector<std::string>& geoms);

// x = (qpos, qvel) of the robot in half-sitting after `seconds` standing on
// its position servos in the planning copy of `spec`'s scene (so contacts
// carry the weight at the planning model's own penetration), stepped at
// dt but at most 20 ms: at 25 ms the robot standing on all 30 servos
// bounces off the softened floor and falls (the torque-driven copy at
// 25 ms, held by the solver, stands).
Expected<std::vector<double>> settledHalfSitting(const ModelSpec& spec, double dt, double seconds = 4.0);

}  // namespace hrp2::task
