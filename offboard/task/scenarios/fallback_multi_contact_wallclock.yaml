# fallback_multi_contact on the wall clock, on make run's robot; the push at
# plant time 20 s.
scenario: fallback_multi_contact_wallclock
description: "fallback_multi_contact on the wall clock, on make run's robot"
extends: fallback_multi_contact
clock: wallclock
duration: 45
robot: {plant: realistic, model: ../../model/identified/realistic.yaml}
faults:
  - {kill_solver: {at: 3.5}}
  - {push: {at: 20, force: [100, 0, 0], duration: 0.2}}
