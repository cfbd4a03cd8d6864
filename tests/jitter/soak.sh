#!/usr/bin/env bash
# make soak: hrp2-rt's RT loop at 1 kHz on the wall clock for 10 minutes
# (model HAL, full 30-joint feedback evaluation, policies arriving at 50 Hz)
# with cyclictest running the same minutes on the other CPU; prints both
# histograms, the RT allocation and page-fault counts, overruns, and
#   RESULT soak seconds=.. rate_hz=1000 ... and the RESULT jitter line.
# usage: soak.sh HRP2_RT [--seconds 600]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
rt_bin=$1; shift
seconds=600
[ "${1:-}" = "--seconds" ] && seconds=$2
echo "soak: ${seconds} s at 1 kHz ($(nproc) cores, $(uname -r))"
out=$(bash "$here/jitter.sh" "$rt_bin" --rates 1000 --seconds "$seconds" --concurrent)
echo "$out"
line=$(grep '^  tick compute' <<< "$out")
allocs=$(sed -n 's/.*RT allocations \([0-9-]*\),.*/\1/p' <<< "$line")
faults=$(sed -n 's/.*page faults after warm-up \([0-9-]*\/[0-9-]*\).*/\1/p' <<< "$line")
overruns=$(sed -n 's/.*overruns \([0-9]*\),.*/\1/p' <<< "$out" | head -n 1)
echo "RESULT soak seconds=$seconds rate_hz=1000 rt_allocations=$allocs rt_page_faults=$faults overruns=$overruns"
[ "$allocs" = "0" ] || { echo "soak: FAILED: $allocs allocations on the RT thread"; exit 1; }
