#!/usr/bin/env bash
# tests/sim/hrp2_rt_sim_test.sh HRP2_RT CLOCK SECONDS
#
# hrp2-rt --hal=sim holding half-sitting (no policy: the runtime holds its
# start posture) for SECONDS on CLOCK (lockstep | wall). Passes when hrp2-rt
# exits 0 (it exits 4 after a HAL fault, which a fall raises) and the sim's
# ground-truth log shows the robot up the whole time: one row per control
# period, the waist never below 0.60 m (half-sitting: 0.6487 m), never
# tilted past 5 degrees, never fallen, and the run reaching SECONDS.
set -u
rt_bin=$1 clock=$2 seconds=$3
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
gt=$dir/ground_truth.csv

"$rt_bin" --hal="sim:log=$gt" --clock "$clock" --duration "$seconds" --quiet > "$dir/out.txt" 2>&1
rc=$?
cat "$dir/out.txt"
if [ $rc -ne 0 ]; then echo "FAIL: hrp2-rt exited $rc"; exit 1; fi
grep -q 'RTSUMMARY.*mode=fault' "$dir/out.txt" && { echo "FAIL: the runtime ended in fault mode"; exit 1; }
[ -s "$gt" ] || { echo "FAIL: no ground-truth log"; exit 1; }

awk -F, -v seconds="$seconds" '
  NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
  {
    rows++; t = $col["t"]; z = $col["base_z"]; tilt = $col["tilt_rad"]
    if (rows == 1 || z < zmin) zmin = z
    if (tilt > tmax) tmax = tilt
    if ($col["fell"] == 1) fell = 1
  }
  END {
    printf "ground truth: %d rows, last t %.3f s, min waist height %.4f m, max tilt %.4f rad, fell %d\n",
           rows, t, zmin, tmax, fell
    bad = 0
    if (t < seconds - 0.05) { print "FAIL: the plant stopped at t = " t; bad = 1 }
    if (rows < 0.95 * seconds * 200) { print "FAIL: too few samples"; bad = 1 }
    if (zmin < 0.60) { print "FAIL: the waist went below 0.60 m"; bad = 1 }
    if (tmax > 0.0873) { print "FAIL: tilted beyond 5 degrees"; bad = 1 }
    if (fell) { print "FAIL: the robot fell"; bad = 1 }
    exit bad
  }' "$gt" || exit 1
echo "PASS: the robot stayed up for $seconds s ($clock)"
