# (a) Upper-body reaching of a moving target, position-driven model (paper V-A):
# arms and torso planned, legs held by their servos. The target holds, moves
# along two thirds of a 6 cm circle at ~6 cm/s, then holds again.
TASK=upper_body_reaching
SCENE=flat
DURATION=8
TRACKING=feedback
MPC_TARGETS=1
targets() {
  echo "0,right_hand,0.300,-0.300,0.850"
  circle right_hand 2.0 4.0 0.30 -0.25 0.90 0.06 0.1   # name t0 t1 cx cy cz r step
}
EVAL_ARGS=""
# The position-driven model's feedback gains are strong enough to shake the
# robot on its feet (feet slid 1-2 cm) once the lag exceeds ~40 ms; a
# regularisation floor of 1 conditions them (feet then move < 2 mm).
MPC_ARGS="--reg-floor 1"
