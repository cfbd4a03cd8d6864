#!/usr/bin/env bash
# hrp2-rt's command line: bad flags and failing backends exit non-zero with
# one clear line; a lockstep run ends with its summary; SIGTERM stops a
# wall-clock run cleanly with the summary; a replayed policy file is tracked.
# usage: cli_test.sh HRP2_RT HRP2_POLICY  (cross builds: HRP2_EMULATOR=qemu-...)
set -uo pipefail
emu=${HRP2_EMULATOR:-}
rt_bin=$1
tool_bin=$2
rt() { $emu "$rt_bin" "$@"; }
tool() { $emu "$tool_bin" "$@"; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fails=0
expect() {  # expect CODE PATTERN -- args...
  local code=$1 pattern=$2; shift 3
  rt "$@" > "$tmp/out" 2> "$tmp/err"; local rc=$?
  if [ $rc -ne "$code" ]; then echo "FAIL: hrp2-rt $* exited $rc, expected $code"; cat "$tmp/err"; fails=$((fails + 1)); return; fi
  if ! grep -qE -- "$pattern" "$tmp/out" "$tmp/err"; then echo "FAIL: hrp2-rt $*: no '$pattern' in output"; cat "$tmp/out" "$tmp/err"; fails=$((fails + 1)); return; fi
  if [ "$code" -ne 0 ] && [ "$(wc -l < "$tmp/err")" -ne 1 ]; then echo "FAIL: hrp2-rt $*: error is not one line:"; cat "$tmp/err"; fails=$((fails + 1)); fi
  echo "ok: hrp2-rt $* -> $rc"
}
expect 2 "rate.*not in range" -- --rate=5000
expect 2 "--mode must be feedback" -- --mode=pid
expect 2 "hold-after-ms must be below" -- --hold-after-ms=3000 --damp-after-ms=1000
expect 2 "fallback.*not in" -- --fallback=crane
expect 2 "--link-outage '5': no ':'" -- --link-outage=5
expect 2 "DURATION_MS must be" -- --link-outage=5:-3
expect 2 "--policy: unknown link 'bogus'" -- --policy=bogus
expect 2 "unknown argument 'speed'" -- --policy=wave:speed=2
expect 2 "unknown HAL backend 'nosuch'" -- --hal=nosuch
expect 2 "model: argument tau='x' is not a number" -- --hal=model:tau=x
expect 2 "cannot read policy file" -- --policy=file:/nonexistent.pol
printf 'garbage' > "$tmp/bad.pol"
expect 2 "not a policy file" -- --policy=file:"$tmp/bad.pol"
expect 0 "RTSUMMARY ticks=400 .*mode=tracking" -- --clock=lockstep --duration=2 --policy=wave -q
expect 0 "RTSUMMARY ticks=200 .*mode=waiting" -- --clock=lockstep --duration=1 -q
# The estimator's events are in the summary (the first model backend has no IMU: every tick without).
expect 0 "estimator: touchdowns 0, yaw slips 0 .*without IMU 200" -- --clock=lockstep --duration=1 -q
expect 0 "RTSUMMARY ticks=1000 .*mode=tracking" -- --clock=lockstep --duration=5 --policy=wave:rate=10 --rate=200 --mode=reference -q

# A replayed file is tracked, holds once it runs out (exhausted at 1.43 s),
# falls back (hold; damping when asked) when its last policy is 2 s old
# (2.95 s), and loops on request.
tool wave "$tmp/wave.pol" --count 20 --rate 20 > /dev/null || { echo "FAIL: hrp2-policy wave"; fails=$((fails + 1)); }
expect 0 "policies accepted 20, rejected none" -- --clock=lockstep --duration=0.99 --policy=file:"$tmp/wave.pol" -q
expect 0 "RTSUMMARY .*accepted=20 .*mode=hold" -- --clock=lockstep --duration=2.5 --policy=file:"$tmp/wave.pol" -q
expect 0 "RTSUMMARY .*accepted=20 .*mode=fallback .*fallbacks=1 dampings=0 fallback=hold" -- --clock=lockstep --duration=3 --policy=file:"$tmp/wave.pol" -q
expect 0 "RTSUMMARY .*accepted=20 .*mode=damping .*fallbacks=0 dampings=1 fallback=damping" -- --clock=lockstep --duration=3 --policy=file:"$tmp/wave.pol" --fallback=damping -q
expect 0 "RTSUMMARY .*accepted=60 .*mode=tracking" -- --clock=lockstep --duration=2.99 --policy=file:"$tmp/wave.pol",loop -q

# A scripted outage of 600 ms: hold, then a resume by itself (counted); of
# 900 ms: the wave has moved on too far for the held posture, every resume
# is refused (counted) and the fallback takes over at T2.
expect 0 "RTSUMMARY .*mode=tracking resumes=1 resume_refused=0 fallbacks=0" -- --clock=lockstep --duration=3 --policy=wave --link-outage=1:600 -q
expect 0 "RTSUMMARY .*mode=fallback resumes=0 resume_refused=[1-9][0-9]* fallbacks=1" -- --clock=lockstep --duration=3 --policy=wave --link-outage=1:900 -q
expect 0 "resumes=0 .*fallback=hold" -- --clock=lockstep --duration=3 --policy=wave --link-outage=1:600 --no-auto-resume -q

# A congested link: bad settings are one line; half the wave's policies
# lost (counted); a delay in lockstep needs a solver's cadence to carry it.
expect 2 "jitter_ms \(5\) must not exceed delay_ms \(1\)" -- --link-impairment=delay_ms=1,jitter_ms=5
expect 2 "--link-impairment: unknown argument 'lag_ms'" -- --link-impairment=lag_ms=3
expect 2 "argument loss_pct=120 is outside \\[0, 100\\]" -- --link-impairment=loss_pct=120
expect 0 "RTSUMMARY .*impair_lost=[1-9][0-9]* impair_overflow=0 impair_delayed=0 " -- --clock=lockstep --duration=2 --policy=wave --link-impairment=loss_pct=50 -q
expect 2 "delay_ms/jitter_ms in lockstep need a solver link" -- --clock=lockstep --duration=1 --policy=wave --link-impairment=delay_ms=10

# SIGTERM ends a wall-clock run with its summary and exit 0.
$emu "$rt_bin" --policy=wave --no-rt --no-mlock -q > "$tmp/out" 2>&1 &
pid=$!
sleep 1.5
kill -TERM $pid
wait $pid; rc=$?
if [ $rc -ne 0 ] || ! grep -q "RTSUMMARY" "$tmp/out"; then echo "FAIL: SIGTERM: rc=$rc"; cat "$tmp/out"; fails=$((fails + 1)); else echo "ok: SIGTERM -> summary, exit 0"; fi
[ $fails -eq 0 ] || { echo "$fails failure(s)"; exit 1; }
