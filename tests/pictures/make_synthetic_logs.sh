#!/usr/bin/env bash
# tests/pictures/make_synthetic_logs.sh — small, deterministic runtime and
# solver logs with the real headers (hrp2-rt --log, hrp2-mpc --csv), so the
# picture tests need neither the solver nor a simulation.
#
#   make_synthetic_logs.sh OUT_DIR [--seconds S] [--jump J] [--name PREFIX]
#
# Writes OUT_DIR/PREFIXrt.csv (200 Hz ticks), OUT_DIR/PREFIXmpc.csv (one
# cycle per 40 ms policy) and OUT_DIR/PREFIXtargets.csv (t,name,x,y,z).
# The robot stands in half-sitting (the HAL's pose, base at 0.6487 m) and
# moves its arms and legs on slow sines; while a policy is in force every
# command carries an offset of J * (lag - 40 ms) / 10 ms rad (J default
# 0.02), so the control derivative spikes at the policy switches.
# Policy lags cycle 40, 45, 55 ms against an expected 40 ms.
set -euo pipefail
[ $# -ge 1 ] || { echo "usage: make_synthetic_logs.sh OUT_DIR [--seconds S] [--jump J] [--name PREFIX]" >&2; exit 2; }
out=$1
shift
seconds=2 jump=0.02 name=""
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds=$2; shift 2 ;;
    --jump) jump=$2; shift 2 ;;
    --name) name=$2; shift 2 ;;
    *) echo "make_synthetic_logs: unknown option '$1'" >&2; exit 2 ;;
  esac
done
mkdir -p "$out"

awk -v seconds="$seconds" -v jump="$jump" -v rt="$out/${name}rt.csv" -v mpc="$out/${name}mpc.csv" \
    -v targets="$out/${name}targets.csv" 'BEGIN {
  # Half-sitting, hal/robot_description.cpp, degrees, in hal::joints() order.
  split("0 0 -26 50 -24 0 0 0 -26 50 -24 0 0 0 0 0 15 -10 0 -30 0 0 0 15 10 0 -30 0 0 0", hs_deg, " ")
  for (j = 0; j < 30; ++j) hs[j] = hs_deg[j + 1] * 3.14159265358979 / 180
  hs[22] = 0.1; hs[29] = 0.1
  dt = 0.005; period = 8     # ticks per policy (40 ms)
  split("40 45 55", lags, " ")

  printf "tick,t_s,mode,applied,plan_seq,plan_age_ms,plan_tick,clamped,compute_us" > rt
  for (j = 0; j < 30; ++j) printf ",q%d", j > rt
  for (j = 0; j < 30; ++j) printf ",cmd%d", j > rt
  printf ",base_x,base_y,base_z,base_qw,base_qx,base_qy,base_qz\n" > rt

  printf "cycle,seq,t_measured_s,t_apply_s,task_time_s,phase,iterations,accepted,warm,alpha,lambda,solve_ms,shift_ms,derivatives_ms,backward_ms,linesearch_ms,predict_ms,cycle_ms,tau_ms,lag_sample_ms,cost,cost_right_hand,cost_right_foot,cost_left_foot,cost_capture_point,cost_joint_velocity,error\n" > mpc

  ticks = int(seconds / dt + 0.5)
  seq = 0; offset = 0; age = -1
  for (k = 0; k < ticks; ++k) {
    t = (k + 1) * dt
    if (k >= period && k % period == 0) {
      seq++
      lag = lags[(seq - 1) % 3 + 1]
      age = lag
      offset = jump * (lag - 40) / 10
      tm = t - lag / 1000
      c = 10 * exp(-t) + 0.5
      printf "%d,%d,%.6f,%.6f,%.6f,%s,3,3,1,1,0.01,30.0,0.5,25.0,2.0,1.0,0.5,31.0,40.000,%.3f,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,\n", \
        seq, seq, tm, t, tm, (t < seconds / 2 ? "reach" : "hold"), lag, c, 0.6 * c, 0.05, 0.05, 0.1 * c, 0 > mpc
    } else if (seq > 0) age += 5
    mode = seq > 0 ? "tracking" : "waiting"
    printf "%d,%.6f,%s,feedback,%d,%.3f,%d,0,150.0", k, t, mode, seq, age, (seq > 0 ? k % period : -1) > rt
    for (j = 0; j < 30; ++j) { a = (j >= 16) ? 0.3 : 0.05; qv[j] = hs[j] + a * sin(2 * 3.14159265 * 0.5 * t + j) }
    for (j = 0; j < 30; ++j) printf ",%.6f", qv[j] > rt
    for (j = 0; j < 30; ++j) printf ",%.6f", qv[j] + offset > rt
    printf ",0.000000,0.000000,0.648700,1.000000,0.000000,0.000000,0.000000\n" > rt
  }
  print "t,name,x,y,z" > targets
  print "0,right_hand,0.30,-0.25,0.80" > targets
  print "0,left_hand,0.30,0.25,0.80" > targets
  printf "%.3f,right_hand,0.35,-0.10,0.95\n", seconds / 2 > targets
}'
