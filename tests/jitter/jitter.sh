#!/usr/bin/env bash
# Timing-jitter check: hrp2-rt's real RT loop (model HAL, the 30-joint
# feedback-mode evaluation on the 72-dimensional state, policies arriving at
# 50 Hz) against cyclictest at the same period and SCHED_FIFO priority, in
# this one invocation, at 1 kHz and 200 Hz. Prints both latency histograms'
# summaries, their ratio and the tick compute time, then one
#   RESULT jitter rate_hz=.. rt_p99_us=.. rt_max_us=.. cyclictest_p99_us=.. cyclictest_max_us=.. ratio_p99=..
# line per rate. Never asserts a latency (shared VMs); --smoke (ctest)
# checks only what cannot flake: both ran, the counts add up, zero RT
# allocations and page faults.
#
# With --concurrent both run at the same time, hrp2-rt pinned to CPU 0 and
# cyclictest to CPU 1 (the soak: the same minutes of the same machine).
#
# usage: jitter.sh HRP2_RT [--seconds S] [--smoke] [--rates "1000 200"] [--priority P] [--concurrent]
set -euo pipefail
rt_bin=$1; shift
seconds=10; smoke=0; rates="1000 200"; prio=80; concurrent=0
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds=$2; shift 2 ;;
    --smoke) smoke=1; seconds=1; shift ;;
    --rates) rates=$2; shift 2 ;;
    --priority) prio=$2; shift 2 ;;
    --concurrent) concurrent=1; shift ;;
    *) echo "jitter.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
command -v cyclictest >/dev/null || { echo "jitter.sh: cyclictest not found (package rt-tests; run make deps)" >&2; exit 2; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
# cyclictest at the same SCHED_FIFO priority as hrp2-rt when the system
# allows it; otherwise (no privileges) both run SCHED_OTHER and we say so.
cyc_rt=(-m -p"$prio")
if ! cyclictest "${cyc_rt[@]}" -i1000 -l2 -q > /dev/null 2>&1; then
  echo "jitter.sh: warning: cyclictest cannot use SCHED_FIFO here: both run SCHED_OTHER" >&2
  cyc_rt=()
fi
fails=0
check() { if ! eval "$1"; then echo "jitter smoke: FAILED: $2" >&2; fails=$((fails + 1)); fi; }
field() { sed -n 's/.*[ ]'"$1"'=\([^ ]*\).*/\1/p' "$2" | head -n 1; }

for rate in $rates; do
  period_us=$((1000000 / rate))
  loops=$((seconds * rate))
  rt_pin=(); cyc_pin=()
  if [ $concurrent -eq 1 ]; then rt_pin=(--cpu 0); cyc_pin=(-a 1); fi
  if [ $concurrent -eq 1 ]; then
    cyclictest "${cyc_rt[@]}" -i"$period_us" -l"$loops" -q -h 10000 "${cyc_pin[@]}" > "$tmp/cyc.txt" 2>&1 &
    cyc_pid=$!
  fi
  "$rt_bin" --hal=model --policy=wave:rate=50 --mode=feedback --rate="$rate" --duration="$seconds" \
    --priority="$prio" "${rt_pin[@]}" -q > "$tmp/rt.txt" 2> "$tmp/rt.err" || { cat "$tmp/rt.err" >&2; echo "jitter.sh: hrp2-rt failed" >&2; exit 1; }
  if [ $concurrent -eq 1 ]; then
    wait $cyc_pid || { cat "$tmp/cyc.txt" >&2; echo "jitter.sh: cyclictest failed" >&2; exit 1; }
  else
    cyclictest "${cyc_rt[@]}" -i"$period_us" -l"$loops" -q -h 10000 > "$tmp/cyc.txt" 2>&1 ||
      { cat "$tmp/cyc.txt" >&2; echo "jitter.sh: cyclictest failed" >&2; exit 1; }
  fi
  grep -q 'warning' "$tmp/rt.err" && sed 's/^/  /' "$tmp/rt.err"

  s="$tmp/rt.txt"
  # cyclictest histogram -> p50/p99/p99.9 (bin upper edge in us, like
  # hrp2-rt's). Samples beyond the last bin ("Histogram Overflows") count
  # too, at the run's max latency, as hrp2-rt's overflow bin does.
  read -r c_n c_p50 c_p99 c_p999 < <(awk '
    /^[0-9]+ +[0-9]+$/ { bin = $1 + 0; n = $2 + 0; h[bin] = n; tot += n; if (bin > maxbin) maxbin = bin }
    /^# Histogram Overflows:/ { over = $4 + 0 }
    /^# Max Latencies:/ { mx = $4 + 0 }
    END {
      tot += over
      q[1] = 0.5; q[2] = 0.99; q[3] = 0.999; out = tot
      for (k = 1; k <= 3; k++) {
        rank = int(tot * q[k] + 0.5); if (rank < 1) rank = 1; seen = 0; v = mx
        for (b = 0; b <= maxbin; b++) { seen += h[b]; if (seen >= rank) { v = b + 1; break } }
        out = out " " v
      }
      print out
    }' "$tmp/cyc.txt")
  c_max=$(sed -n 's/^# Max Latencies: *0*\([0-9][0-9]*\).*/\1/p' "$tmp/cyc.txt" | head -n 1)
  c_max=${c_max:-0}
  r_p50=$(field wake_p50_us "$s"); r_p99=$(field wake_p99_us "$s"); r_p999=$(field wake_p999_us "$s")
  r_max=$(field wake_max_us "$s"); t_p50=$(field tick_p50_us "$s"); t_p999=$(field tick_p999_us "$s")
  ticks=$(field ticks "$s"); wake_n=$(field wake_count "$s"); tick_n=$(field tick_count "$s")
  missed=$(field missed "$s"); allocs=$(field allocs "$s"); minflt=$(field minflt "$s"); majflt=$(field majflt "$s")
  overruns=$(field overruns "$s")
  ratio=$(awk -v a="$r_p99" -v b="$c_p99" 'BEGIN { printf "%.2f", (b > 0 ? a / b : 0) }')
  echo "jitter @ ${rate} Hz, ${seconds} s, SCHED_FIFO ${prio}$([ $concurrent -eq 1 ] && echo ", concurrently: hrp2-rt on CPU 0, cyclictest on CPU 1"):"
  echo "  hrp2-rt    wakeup us: p50 $r_p50  p99 $r_p99  p99.9 $r_p999  max $r_max  (ticks $ticks, overruns $overruns, missed $missed)"
  echo "  cyclictest wakeup us: p50 $c_p50  p99 $c_p99  p99.9 $c_p999  max $c_max  (loops $c_n)"
  echo "  tick compute us: p50 $t_p50  p99.9 $t_p999; RT allocations $allocs, page faults after warm-up $minflt/$majflt"
  echo "RESULT jitter rate_hz=$rate rt_p99_us=$r_p99 rt_max_us=$r_max cyclictest_p99_us=$c_p99 cyclictest_max_us=$c_max ratio_p99=$ratio"
  if [ $smoke -eq 1 ]; then
    check '[ "$ticks" -gt 0 ]' "no RT ticks at $rate Hz"
    check '[ "$wake_n" = "$ticks" ] && [ "$tick_n" = "$ticks" ]' "histogram counts ($wake_n, $tick_n) != ticks ($ticks)"
    expect=$((seconds * rate))
    check '[ $((ticks + missed)) -ge $((expect * 9 / 10)) ]' "ticks+missed $((ticks + missed)) far below $expect"
    check '[ "$c_n" -ge $((loops * 9 / 10)) ]' "cyclictest histogram has $c_n samples, expected about $loops"
    check '[ "$allocs" = "0" ]' "RT allocations: $allocs"
    check '[ "$minflt" = "0" ] && [ "$majflt" = "0" ]' "RT page faults after warm-up: $minflt/$majflt"
  fi
done
[ $fails -eq 0 ] || exit 1
