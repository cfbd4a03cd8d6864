// offboard/task/task_instance.h — a task file made ready to solve on the HRP-2.
//
// Owns the set-up every user of a task shares (hrp2-mpc, the tests, the
// benchmark): parse the file, load the planning model it names, build the
// solver's controls and the task, and, given the state the robot is in,
// set the held actuators (not controls: head and hands, or the legs of the
// upper-body task) to hold that state, compute the controls that hold it
// (the torque-driven initial guess) and start the task's phases.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "offboard/model/hrp2_model.h"
#include "offboard/solver/control_map.h"
#include "offboard/task/task.h"
#include "offboard/task/task_spec.h"

namespace hrp2::task {

struct TaskInstance {
  TaskSpec spec;
  model::Hrp2Model planning;  // the model the solver plans on
  solver::ControlMap controls;
  std::unique_ptr<Task> task;
  std::vector<double> u_hold;  // the solver's controls that hold the start state
  double hold_residual = 0;    // base wrench no actuator can produce at that state (N, Nm)
  // Torque-driven tasks: a joint PD at 20 % of the servo gains (nu x ndx,
  // u = u_hold + K0 (x ⊖ x0)), the initial guess that keeps the robot
  // standing at 20 ms (offboard/model's tests); empty when position-driven.
  std::vector<double> K0;
  // Torque-driven tasks: the actuators that are not controls, turned back
  // into position servos (the robot's servos hold those joints); their hold
  // values are servo targets.
  std::vector<int> servo_held;
  const double* initialGains() const noexcept { return K0.empty() ? nullptr : K0.data(); }
};

Expected<TaskInstance> loadTaskInstance(const std::string& task_file);
Expected<TaskInstance> makeTaskInstance(TaskSpec spec);

// At state x (nq + nv) and task time t0: holds, holding controls, task start.
Status startTaskInstance(TaskInstance& ti, const double* x, double t0);

// A shipped task file by name ("whole_body_reaching" -> .../tasks/whole_body_reaching.yaml).
std::string shippedTaskPath(const std::string& name);

}  // namespace hrp2::task
