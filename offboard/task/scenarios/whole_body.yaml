# (b) Whole-body reaching of a moving target while balancing, torque-driven
# model, the plan executed by the joint servos (paper V-B). The target
# holds, moves along two thirds of a 6 cm circle, then holds again.
scenario: whole_body
description: "(b) whole-body reaching of a moving target while balancing (paper V-B)"
task: whole_body_reaching
duration: 8
targets:
  points:
    - {t: 0, name: right_hand, at: [0.300, -0.300, 0.800]}
    - {circle: {name: right_hand, from: 2.0, to: 4.0, centre: [0.30, -0.25, 0.85], radius: 0.06, step: 0.1}}
