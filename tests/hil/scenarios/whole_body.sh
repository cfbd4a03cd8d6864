# (b) Whole-body reaching of a moving target while balancing, torque-driven
# model, the plan executed by the joint servos (paper V-B).
TASK=whole_body_reaching
SCENE=flat
DURATION=8
TRACKING=feedback
MPC_TARGETS=1
targets() {
  echo "0,right_hand,0.300,-0.300,0.800"
  circle right_hand 2.0 4.0 0.30 -0.25 0.85 0.06 0.1
}
EVAL_ARGS=""
