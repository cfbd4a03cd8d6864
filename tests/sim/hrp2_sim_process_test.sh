#!/usr/bin/env bash
# tests/sim/hrp2_sim_process_test.sh HRP2_SIM HRP2_RT
#
# The simulated robot in its own process: hrp2-sim serves the plant through
# shared memory and hrp2-rt drives it with --hal=shm, as make run does.
#   1. hrp2-rt holds half-sitting for 4 s: it exits 0 with no RT allocation,
#      and hrp2-sim's summary and ground truth show the robot up all along.
#   2. hrp2-sim is killed (SIGKILL) under a running hrp2-rt: the runtime
#      names the dead simulator (a no-response HAL fault), goes to its
#      fault mode and exits 4 (ended in a HAL fault), never crashes.
set -u
sim_bin=$1 rt_bin=$2
dir=$(mktemp -d)
name=/hrp2-sim-test-$$
trap 'kill -9 $sim_pid 2>/dev/null; rm -f /dev/shm${name}; rm -rf "$dir"' EXIT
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
echo "PASS"
