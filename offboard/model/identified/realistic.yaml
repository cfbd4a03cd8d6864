# offboard/model/identified/realistic.yaml — the solver's model of the
# realistic simulated HRP-2 (drivers/sim plant=realistic, seed 1), identified
# on that plant the paper's way (§III): standing still on the ankle F/T
# sensors for the mass, then the hanging excitation for K1, K2 (with each
# joint's dry friction and the command latency fitted beside them).
# identified on: plant=realistic (seed=1), hrp2-sysid at commit a8cfea2
# command: build/offboard/sysid/hrp2-sysid flow --sim plant=realistic --out out/identify
#   (then this file is out/identify/gains.yaml with these lines on top; the
#   flow was tests/hil/identify.sh at a8cfea2, which called the same program)
# judged against the plant's truth (hrp2-sysid judge; only the judge reads it):
#   RESULT identify plant=realistic gains_max_error_pct=11.45 gains_mean_error_pct=1.51 mass_error_pct=0.14
# make run, make hil and the realistic wall-clock tests plan on it
# (hrp2-mpc --gains). sysid_shipped_model_matches_the_plant (tests/sysid)
# fails when the realistic preset moves away from it: identify again then.
#
# identified by hrp2-sysid from out/identify/hanging.csv
# start gains and mass scale from out/identify/mass.yaml
# command latency found 2 ms
# per joint: standard errors of K1, K2 (%), dry friction (Nm) +- its standard error
#   RLEG_JOINT0   se 0.11 % / 0.12 %, friction 0.994 +- 0.006 Nm
#   RLEG_JOINT1   se 0.02 % / 0.06 %, friction 0.980 +- 0.009 Nm
#   RLEG_JOINT2   se 0.07 % / 0.25 %, friction 0.800 +- 0.036 Nm
#   RLEG_JOINT3   se 0.22 % / 0.34 %, friction 0.841 +- 0.030 Nm
#   RLEG_JOINT4   se 0.15 % / 0.14 %, friction 0.995 +- 0.011 Nm
#   RLEG_JOINT5   se 0.19 % / 0.18 %, friction 0.978 +- 0.009 Nm
#   LLEG_JOINT0   se 0.15 % / 0.16 %, friction 1.003 +- 0.008 Nm
#   LLEG_JOINT1   se 0.02 % / 0.08 %, friction 1.006 +- 0.011 Nm
#   LLEG_JOINT2   se 0.07 % / 0.21 %, friction 0.834 +- 0.032 Nm
#   LLEG_JOINT3   se 0.14 % / 0.20 %, friction 0.876 +- 0.019 Nm
#   LLEG_JOINT4   se 0.15 % / 0.14 %, friction 1.015 +- 0.011 Nm
#   LLEG_JOINT5   se 0.20 % / 0.19 %, friction 1.004 +- 0.009 Nm
#   CHEST_JOINT0  se 0.36 % / 0.97 %, friction 1.218 +- 0.092 Nm
#   CHEST_JOINT1  se 0.15 % / 0.50 %, friction 1.331 +- 0.047 Nm
#   HEAD_JOINT0   se 0.23 % / 0.21 %, friction 1.001 +- 0.004 Nm
#   HEAD_JOINT1   se 0.15 % / 0.18 %, friction 0.999 +- 0.003 Nm
#   RARM_JOINT0   se 0.37 % / 1.03 %, friction 1.086 +- 0.041 Nm
#   RARM_JOINT1   se 0.06 % / 0.15 %, friction 0.995 +- 0.007 Nm
#   RARM_JOINT2   se 0.27 % / 0.29 %, friction 0.980 +- 0.007 Nm
#   RARM_JOINT3   se 0.57 % / 0.88 %, friction 1.000 +- 0.024 Nm
#   RARM_JOINT4   se 0.52 % / 0.50 %, friction 1.008 +- 0.007 Nm
#   RARM_JOINT5   se 0.34 % / 0.33 %, friction 0.995 +- 0.005 Nm
#   RARM_JOINT6   se 0.24 % / 0.49 %, friction 0.998 +- 0.003 Nm
#   LARM_JOINT0   se 0.38 % / 0.86 %, friction 1.036 +- 0.035 Nm
#   LARM_JOINT1   se 0.06 % / 0.16 %, friction 0.996 +- 0.007 Nm
#   LARM_JOINT2   se 0.25 % / 0.27 %, friction 1.003 +- 0.006 Nm
#   LARM_JOINT3   se 0.52 % / 0.78 %, friction 0.984 +- 0.021 Nm
#   LARM_JOINT4   se 0.53 % / 0.51 %, friction 0.984 +- 0.007 Nm
#   LARM_JOINT5   se 0.34 % / 0.33 %, friction 0.993 +- 0.005 Nm
#   LARM_JOINT6   se 0.25 % / 0.55 %, friction 1.001 +- 0.003 Nm
# mu = K1 (u - q) - K2 qdot; k1 in Nm/rad, k2 in Nm s/rad
joints:
  RLEG_JOINT0: {k1: 1458.808043, k2: 14.77864689}
  RLEG_JOINT1: {k1: 2875.148313, k2: 31.82535513}
  RLEG_JOINT2: {k1: 3020.167079, k2: 32.354302}
  RLEG_JOINT3: {k1: 2792.027676, k2: 29.26840503}
  RLEG_JOINT4: {k1: 3181.067323, k2: 31.27042141}
  RLEG_JOINT5: {k1: 2368.637116, k2: 23.04356836}
  LLEG_JOINT0: {k1: 1406.923101, k2: 15.42391206}
  LLEG_JOINT1: {k1: 3175.077178, k2: 28.54725323}
  LLEG_JOINT2: {k1: 3025.028812, k2: 33.9164481}
  LLEG_JOINT3: {k1: 3381.192712, k2: 34.25447155}
  LLEG_JOINT4: {k1: 3513.543899, k2: 29.2471264}
  LLEG_JOINT5: {k1: 2117.747212, k2: 24.26397331}
  CHEST_JOINT0: {k1: 2448.141292, k2: 27.77266228}
  CHEST_JOINT1: {k1: 2150.171855, k2: 25.21555354}
  HEAD_JOINT0: {k1: 232.0184111, k2: 2.335703947}
  HEAD_JOINT1: {k1: 243.9161545, k2: 2.422902756}
  RARM_JOINT0: {k1: 1323.636957, k2: 11.42129001}
  RARM_JOINT1: {k1: 1150.616541, k2: 11.60890133}
  RARM_JOINT2: {k1: 744.6290221, k2: 8.210902678}
  RARM_JOINT3: {k1: 803.6440568, k2: 8.927046956}
  RARM_JOINT4: {k1: 385.4830656, k2: 4.280386553}
  RARM_JOINT5: {k1: 404.7679076, k2: 3.753209599}
  RARM_JOINT6: {k1: 175.4213544, k2: 1.767666294}
  LARM_JOINT0: {k1: 1222.530472, k2: 13.71890515}
  LARM_JOINT1: {k1: 1264.017705, k2: 11.55282739}
  LARM_JOINT2: {k1: 775.6271331, k2: 8.448513863}
  LARM_JOINT3: {k1: 734.9067177, k2: 9.675175571}
  LARM_JOINT4: {k1: 409.6287404, k2: 4.023103489}
  LARM_JOINT5: {k1: 352.7078954, k2: 3.801466179}
  LARM_JOINT6: {k1: 159.1249091, k2: 1.771826037}
# every link's mass and inertia x scale
mass: {scale: 1.098480493}
