# The solver killed (SIGKILL at task time 6 s) while the robot reaches: the
# watchdog holds, then falls back (hold), and the robot is still standing
# 30 s later, through a push of 100 N for 0.2 s at the waist (forward, at
# plant time 12 s) during the fallback. Lockstep waits 10 s of real time for
# the dead solver before its clock runs on.
scenario: fallback_whole_body
description: "whole_body, the solver killed at 6 s: the fallback stands 30 s through a 100 N push"
extends: whole_body
duration: 37
faults:
  - {kill_solver: {at: 6}}
  - {push: {at: 12, force: [100, 0, 0], duration: 0.2}}
criteria: {outage: stand, min_standing_s: 30}
