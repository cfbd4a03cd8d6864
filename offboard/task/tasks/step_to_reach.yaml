# Step to reach (issue 21, experiment 1): the right hand's target is beyond
# what the robot reaches standing (1.0 m ahead of the feet at 0.9 m: the
# whole-body task standing falls on it, scenarios/standing_reach_far.yaml),
# so the task steps first: the weight goes onto the left foot, the right
# foot steps 0.25 m forward (a 0.05 m swing, jrl-walkgen's HRP-2 step of
# 0.8 s), the weight goes onto it, the left foot steps beside it, and the
# hand reaches from the new stance (a staggered stance after one step
# wedged the feet apart: they crept 1.5 cm while the hand held). The whole-body
# reaching task otherwise: the feet and the capture point follow the
# contact schedule (tasks/README.md, "Contact schedules"), the horizon
# covers a step (32 knots of 25 ms, 0.8 s).
task: step_to_reach
description: step forward with the right foot, then reach beyond the standing reach
model:
  scene: flat
  actuation: torque
  integrator: euler
  solver_iterations: 10
  contact_timeconst: 0.04
  effort_scale: 0.7
controls: {exclude: [HEAD_JOINT0, HEAD_JOINT1, RARM_JOINT6, LARM_JOINT6]}
horizon: {knots: 32, dt: 0.025}
terminal_scale: 5
target_speed: 0.3
contacts:
  right_foot: {site: right_foot}
  left_foot: {site: left_foot}
terms:
  - name: right_hand
    type: site_position
    site: right_hand
    target: [1.00, -0.25, 0.90]
    weight: 0
    norm: {type: smooth_l2, p: 0.05}
  - {name: right_foot, type: foothold, orientation_scale: 0.3, weight: 2000}
  - {name: left_foot, type: foothold, orientation_scale: 0.3, weight: 2000}
  - {name: capture_point, type: capture_point, body: waist, support: schedule, weight: 200}
  - {name: torso_upright, type: upright, body: CHEST_LINK1, weight: 20}
  - {name: waist_upright, type: upright, body: waist, weight: 20}
  - {name: joint_velocity, type: joint_velocity, weight: 0.5}
  - {name: joint_torque, type: control, reference: holding, weight: 0.0001}
  - {name: posture, type: posture, reference: initial, weight: 0.5}
phases:
  - name: stand
    duration: 0.5
  - name: weight_on_left          # the capture point over the left sole before the right one lifts
    duration: 0.8
    support: [left_foot]
    weights: {capture_point: 1000}
  - name: step_right
    duration: 0.8
    swing: {right_foot: {offset: [0.25, 0], height: 0.05}}
    support: [left_foot]
    weights: {right_foot: 8000}   # the swing tracked closely: a toe that drags stubs short of the foothold
  - name: weight_on_right         # both feet down, the capture point over the right sole
    duration: 0.8
    support: [right_foot]
    weights: {right_foot: 2000}
  - name: step_left               # the left foot beside the right one, at the start's stance width
    duration: 0.8
    swing: {left_foot: {offset: [0, 0.19], from: right_foot, height: 0.05}}
    support: [right_foot]
    weights: {left_foot: 8000}
  - name: weight_on_both
    duration: 0.6
    weights: {capture_point: 200, left_foot: 2000}
  - name: reach
    weights: {right_hand: 100}
    targets: {right_hand: [1.00, -0.25, 0.90]}
