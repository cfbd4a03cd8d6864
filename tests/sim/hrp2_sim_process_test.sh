#!/usr/bin/env bash
# tests/sim/hrp2_sim_process_test.sh HRP2_SIM HRP2_RT [HRP2_VDRIVES]
#
# The simulated robot in its own process: hrp2-sim serves the plant through
# shared memory and hrp2-rt drives it with --hal=shm, as make run does.
#   1. hrp2-rt holds half-sitting for 4 s: it exits 0 with no RT allocation,
#      and hrp2-sim's summary and ground truth show the robot up all along.
#   2. hrp2-sim is killed (SIGKILL) under a running hrp2-rt: the runtime
#      names the dead simulator (a no-response HAL fault), goes to its
#      fault mode and exits 4 (ended in a HAL fault), never crashes.
#   3. (with HRP2_VDRIVES) the hardware's code path on MuJoCo physics:
#      hrp2-sim <-shm-> hrp2-vdrives --plant=shm <-CAN (AF_UNIX)-> hrp2-rt
#      --hal=can, its IMU and F/T from hrp2-sim beside the bus (--sensors=shm), holds
#      the robot up for 4 s; then (without --sensors) hrp2-sim is killed and
#      every drive reports a sensor EMCY, which hrp2-rt names (exit 4).
set -u
sim_bin=$1 rt_bin=$2 vd_bin=${3:-}
dir=$(mktemp -d)
name=/hrp2-sim-test-$$
trap 'kill -9 $sim_pid ${vd_pid:-} ${rt_pid:-} 2>/dev/null; rm -f /dev/shm${name}; rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; for f in "$dir"/*.txt; do echo "--- $f"; cat "$f"; done; exit 1; }

# 1. A run with the robot standing.
"$sim_bin" --shm "$name" --sim "log=$dir/gt.csv" > "$dir/sim.txt" 2> "$dir/sim_err.txt" &
sim_pid=$!
"$rt_bin" --hal="shm:name=$name,wait_s=30" --duration 4 --quiet > "$dir/rt.txt" 2>&1
rc=$?
kill -TERM $sim_pid; wait $sim_pid; sim_rc=$?
[ $rc -eq 0 ] || fail "hrp2-rt exited $rc"
[ $sim_rc -eq 0 ] || fail "hrp2-sim exited $sim_rc on SIGTERM"
grep -q 'RTSUMMARY.*allocs=0 minflt=0 majflt=0' "$dir/rt.txt" || fail "RT allocations or page faults on the RT thread"
grep -q 'RTSUMMARY.*mode=fault' "$dir/rt.txt" && fail "the runtime ended in fault mode"
grep -q 'attached' "$dir/sim_err.txt" || fail "hrp2-sim never saw hrp2-rt attach"
grep -q 'hrp2-sim summary:.* fell 0' "$dir/sim.txt" || fail "hrp2-sim's summary does not say the robot stayed up"
tail -n 1 "$dir/sim.txt" | grep -qE '^SIMSUMMARY seconds=[0-9.]+ steps=[1-9][0-9]* .*fell=0 ' || fail "hrp2-sim's last line is not its SIMSUMMARY"
[ -e "/dev/shm$name" ] && fail "hrp2-sim left its shared memory behind"
awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
         { rows++; if ($c["base_z"] < 0.60 || $c["fell"] == 1) bad++ ; t = $c["t"] }
         END { printf "ground truth: %d rows to t = %.2f s, %d below 0.60 m\n", rows, t, bad; exit !(rows > 600 && t > 3.5 && bad == 0) }' \
  "$dir/gt.csv" || fail "the ground truth does not show the robot standing for the run"
echo "step 1: hrp2-rt drove hrp2-sim for 4 s, robot up, RT allocations 0"

# 2. The simulator dies under the runtime.
"$sim_bin" --shm "$name" > "$dir/sim2.txt" 2> "$dir/sim2_err.txt" &
sim_pid=$!
"$rt_bin" --hal="shm:name=$name,wait_s=30,stale_ms=200" --duration 30 --quiet > "$dir/rt2.txt" 2>&1 &
rt_pid=$!
for _ in $(seq 300); do grep -q attached "$dir/sim2_err.txt" && break; sleep 0.1; done
grep -q attached "$dir/sim2_err.txt" || fail "hrp2-rt never attached"
sleep 1
kill -9 $sim_pid; wait $sim_pid 2>/dev/null
# The runtime keeps its loop (holding its fault mode) until --duration or a signal.
sleep 2
kill -TERM $rt_pid; wait $rt_pid; rc=$?
rm -f "/dev/shm$name"
[ $rc -eq 4 ] || fail "hrp2-rt exited $rc after the simulator died (expected 4: ended in a HAL fault)"
grep -q 'no-response' "$dir/rt2.txt" || fail "the fault does not say no-response"
grep -q 'hrp2-sim published no frame for 200 ms' "$dir/rt2.txt" || fail "the fault does not name the dead simulator"
grep -q 'RTSUMMARY.*mode=fault' "$dir/rt2.txt" || fail "the runtime is not in its fault mode"
echo "step 2: hrp2-sim killed: $(grep -m1 -o 'no-response[^,]*' "$dir/rt2.txt" | head -1)"

if [ -n "$vd_bin" ]; then
  buses=(); for b in 0 1 2 3 4; do buses+=("unix:$dir/can$b.sock"); done
  can_hal="can:$(IFS=,; echo "${buses[*]}"),deadline=40"
  run_can() {  # SECONDS TAG SENSORS: hrp2-sim + hrp2-vdrives + hrp2-rt over CAN, in the background
    "$sim_bin" --shm "$name" --sim "log=$dir/gt_$2.csv" > "$dir/sim_$2.txt" 2> "$dir/sim_$2_err.txt" &
    sim_pid=$!
    "$vd_bin" --plant "shm:name=$name,wait_s=30" "${buses[@]}" > "$dir/vd_$2.txt" 2> "$dir/vd_$2_err.txt" &
    vd_pid=$!
    for _ in $(seq 300); do [ -S "$dir/can4.sock" ] && break; sleep 0.1; done
    "$rt_bin" --hal="$can_hal" --sensors="$3" --duration "$1" --quiet > "$dir/rt_$2.txt" 2>&1 &
    rt_pid=$!
  }
  run_can 4 can "shm:name=$name,wait_s=30"
  wait $rt_pid; rc=$?
  kill -TERM $sim_pid; wait $sim_pid; wait $vd_pid
  [ $rc -eq 0 ] || fail "hrp2-rt over CAN exited $rc"
  grep -q 'RTSUMMARY.*allocs=0' "$dir/rt_can.txt" || fail "RT allocations over CAN"
  grep -q 'hrp2-sim summary:.* fell 0' "$dir/sim_can.txt" || fail "the robot did not stay up over CAN"
  frames=$(sed -n 's/.*: \([0-9]*\) frames sensed.*/\1/p' "$dir/vd_can.txt")
  [ "${frames:-0}" -gt 1000 ] || fail "hrp2-vdrives sensed ${frames:-0} plant frames (expected > 1000 in 4 s)"
  echo "step 3: hrp2-rt --hal=can --sensors=shm drove the MuJoCo plant through hrp2-vdrives for 4 s ($frames plant frames), robot up"

  run_can 30 can_kill none
  for _ in $(seq 300); do grep -q attached "$dir/sim_can_kill_err.txt" && break; sleep 0.1; done
  sleep 2
  kill -9 $sim_pid; wait $sim_pid 2>/dev/null
  sleep 2
  kill -TERM $rt_pid; wait $rt_pid; rc=$?
  kill -TERM $vd_pid 2>/dev/null; wait $vd_pid
  rm -f "/dev/shm$name"
  [ $rc -eq 4 ] || fail "hrp2-rt over CAN exited $rc after the simulator died (expected 4)"
  grep -q 'EMCY 0x7300 sensor' "$dir/rt_can_kill.txt" || fail "hrp2-rt does not name the drives' sensor EMCY"
  grep -q 'the plant faulted' "$dir/vd_can_kill_err.txt" || fail "hrp2-vdrives did not notice the plant die"
  echo "step 4: hrp2-sim killed under CAN: $(grep -m1 -o 'cause emergency.*' "$dir/rt_can_kill.txt")"
fi
echo "PASS"
