# A real 1 s stall of the solver on the wall clock: hrp2-mpc is stopped
# (SIGSTOP) at task time 4.5 s for 1000 ms, then continued (SIGCONT), as a
# scheduler stall or a Wi-Fi blip would. The runtime holds and resumes. On
# make run's robot: the realistic plant, the solver on its identified model.
scenario: pause_solver
description: "make run's robot, the solver stopped 1 s at task time 4.5 s (wall clock): hold, resume"
extends: whole_body
clock: wallclock
duration: 11
robot: {plant: realistic, model: ../../model/identified/realistic.yaml}
faults:
  - {pause_solver: {at: 4.5, ms: 1000}}
criteria: {outage: resume}
