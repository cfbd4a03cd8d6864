# The solver killed at task time 3.5 s, the right hand pressing on the
# table; the robot stands 30 s on the fallback (hold), through a 100 N push
# for 0.2 s at the waist at plant time 12 s.
scenario: fallback_multi_contact
description: "multi_contact, the solver killed at 3.5 s (hand on the table): stands 30 s, 100 N push"
extends: multi_contact
duration: 35
faults:
  - {kill_solver: {at: 3.5}}
  - {push: {at: 12, force: [100, 0, 0], duration: 0.2}}
criteria: {outage: stand, min_standing_s: 30}
