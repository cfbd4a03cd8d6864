// offboard/task/task_builder.h — binding a parsed task to a MuJoCo model.
//
// Owns the step from TaskSpec (names) to objects on a compiled model (ids):
// the solver's controls (the actuators driving the named joints) and the
// Task (its cost terms and phases). Names that the model lacks — a site, a
// body, a joint, a target used by a phase — are errors naming the task
// file, the line and the field.
#pragma once

#include <memory>

#include <mujoco/mujoco.h>

#include "offboard/solver/control_map.h"
#include "offboard/task/task.h"
#include "offboard/task/task_spec.h"
#include "offboard/task/term_types.h"

namespace hrp2::task {

// Controls from spec.controls: every actuator with a joint transmission
// (minus `exclude`), or the actuators of the listed joints in that order.
// Hold values are left at zero (see setHoldValues).
Expected<solver::ControlMap> buildControls(const TaskSpec& spec, const mjModel* m);

// The terms and phases of spec on m, for the solver's nu controls; each
// term built by its type in TermTypes::shipped() (term_types.h), or in `types`.
Expected<std::unique_ptr<Task>> buildTask(const TaskSpec& spec, const mjModel* m, int nu);
Expected<std::unique_ptr<Task>> buildTask(const TaskSpec& spec, const mjModel* m, int nu, const TermTypes& types);

}  // namespace hrp2::task
