# (a) Upper-body reaching of a moving target, position-driven model (paper
# V-A): arms and torso planned, legs held by their servos. The target holds,
# moves along two thirds of a 6 cm circle at ~6 cm/s, then holds again.
scenario: upper_body
description: "(a) upper-body reaching of a moving target, position-driven model (paper V-A)"
task: upper_body_reaching
duration: 8
# The position-driven model's feedback gains are strong enough to shake the
# robot on its feet (feet slid 1-2 cm) once the lag exceeds ~40 ms; a
# regularisation floor of 1 conditions them (feet then move < 2 mm).
solver: {reg_floor: 1}
targets:
  points:
    - {t: 0, name: right_hand, at: [0.300, -0.300, 0.850]}
    - {circle: {name: right_hand, from: 2.0, to: 4.0, centre: [0.30, -0.25, 0.90], radius: 0.06, step: 0.1}}
