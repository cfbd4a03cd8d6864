# fallback_whole_body on the wall clock, on make run's robot (the realistic
# plant, the solver on its identified model); the push at plant time 20 s:
# past the solver's warm-up and the trip.
scenario: fallback_whole_body_wallclock
description: "fallback_whole_body on the wall clock, on make run's robot"
extends: fallback_whole_body
clock: wallclock
duration: 45
robot: {plant: realistic, model: ../../model/identified/realistic.yaml}
faults:
  - {kill_solver: {at: 6}}
  - {push: {at: 20, force: [100, 0, 0], duration: 0.2}}
