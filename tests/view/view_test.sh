#!/usr/bin/env bash
# tests/view/view_test.sh CASE BUILD_DIR — hrp2-view in a window of its
# own X server (xvfb-run -a: a free display number, so parallel agents and
# tests never share one), against hrp2-view-probe (a standing robot, a
# solver's status naming a target, the solver's own target reader) or a
# real lockstep run (hrp2-launch), over DDS on a domain of its own. One ctest per CASE:
#   window           the window opens; a screenshot (ffmpeg x11grab, the X
#                    server's pixels) shows the robot: robot-coloured pixels
#                    in the middle of the picture where the same view before
#                    any robot state has none, and the target marker; the
#                    viewer ends with its RESULT view line
#   drag             a synthetic mouse drag (xdotool) from the marker 60 px
#                    down: the probe's solver reader receives a Target whose
#                    position moved down, in the camera's plane (no sideways
#                    move), and the marker is drawn there
#   killed_lockstep  the upper-body scenario in lockstep (3 s) twice: alone,
#                    and with hrp2-view watching (it must have seen states
#                    and plans) and then SIGKILLed mid-run; the RESULT lines
#                    and the logs (rt.csv, gt.csv, mpc.csv without the
#                    wall-clock columns: timings, and when a policy arrived)
#                    are identical bit for bit
# The viewer runs with Mesa's llvmpipe on one thread (LP_NUM_THREADS=1), so
# it takes at most one of this machine's cores from the solver.
# Uses DDS: run it in your own network namespace. Exit 77 (skipped) only
# when no X server or GL context can be made at all.
set -u
case_name=$1 build=$2
here=$(cd "$(dirname "$0")" && pwd)
if [ -z "${HRP2_VIEW_TEST_INNER:-}" ]; then
  command -v xvfb-run > /dev/null || { echo "SKIPPED: *** xvfb-run (package xvfb) is missing: hrp2-view is NOT tested ***"; exit 77; }
  HRP2_VIEW_TEST_INNER=1 exec xvfb-run -a -s "-screen 0 800x600x24" bash "$0" "$@"
fi
for tool in xdotool ffmpeg; do
  command -v $tool > /dev/null || { echo "FAIL: $tool not found (toolchain/packages/view.txt)"; exit 1; }
done
view=$build/offboard/view/hrp2-view
probe=$build/tests/view/hrp2-view-probe
pixels=$build/tests/view/hrp2-view-pixels
dir=$(mktemp -d)
pids=()
# HRP2_VIEW_TEST_KEEP=DIR keeps the screenshots and logs there.
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2> /dev/null; done
  wait 2> /dev/null
  [ -n "${HRP2_VIEW_TEST_KEEP:-}" ] && mkdir -p "$HRP2_VIEW_TEST_KEEP" && cp -r "$dir"/. "$HRP2_VIEW_TEST_KEEP"/
  rm -rf "$dir"
}
trap cleanup EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
pass() { echo "ok: $*"; }
field() { echo "$1" | tr ' ' '\n' | awk -F= -v k="$2" '$1 == k { print $2 }'; }
gt() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a > b) }'; }
# The target of the tests: in front of the robot's right shoulder, clear of
# the overlay and of the robot in the front view.
tx=0.30 ty=-0.45 tz=0.75

start_view() {  # start_view DOMAIN LOG: the viewer, its window found
  LP_NUM_THREADS=1 "$view" --link="dds:domain=$1,config=loopback" --width 640 --height 480 --msaa 0 --max-fps 20 --status-every 0.5 \
    > "$2" 2>&1 &
  vpid=$!
  pids+=($vpid)
  for _ in $(seq 200); do
    grep -q "RESULT view\|hrp2-view: cannot\|hrp2-view: MuJoCo" "$2" && break
    wid=$(xdotool search --name '^hrp2-view$' 2> /dev/null | head -1)
    [ -n "$wid" ] && break
    sleep 0.1
  done
  if [ -z "${wid:-}" ]; then
    if grep -q "cannot open a window\|cannot initialise GLFW" "$2"; then
      echo "SKIPPED: *** no window can be opened here ($(head -1 "$2")): hrp2-view is NOT tested ***"; exit 77
    fi
    echo "FAIL: no hrp2-view window: $(cat "$2")"; exit 1
  fi
  eval "$(xdotool getwindowgeometry --shell "$wid")"  # X Y WIDTH HEIGHT
}
wait_for() {  # wait_for FILE PATTERN SECONDS
  for _ in $(seq $(( $3 * 10 ))); do grep -q -- "$2" "$1" && return 0; sleep 0.1; done
  return 1
}
states_seen() { tail -1 "$1" | sed -n 's/.* \([0-9]*\) states.*/\1/p'; }
wait_states() {  # wait_states LOG N SECONDS: the viewer's status says > N states
  for _ in $(seq $(( $3 * 10 ))); do
    n=$(states_seen "$1"); [ -n "$n" ] && [ "$n" -gt "$2" ] && return 0; sleep 0.1
  done
  return 1
}
shot() {  # shot FILE: the window's pixels as the X server has them
  ffmpeg -loglevel error -y -f x11grab -draw_mouse 0 -video_size "${WIDTH}x${HEIGHT}" -i "$DISPLAY+$X,$Y" -frames:v 1 "$1"
}
# The middle of the picture (the robot stands there in the front view).
box() { echo "$((WIDTH * 3 / 10)) $((HEIGHT / 10)) $((WIDTH * 7 / 10)) $((HEIGHT * 9 / 10))"; }

case "$case_name" in
window)
  start_view 170 "$dir/view.txt"
  pass "window $wid opened, ${WIDTH}x${HEIGHT} at ($X, $Y)"
  wait_for "$dir/view.txt" "0 states" 20 || fail "no status line from the viewer"
  sleep 1
  shot "$dir/empty.png" || fail "no screenshot"
  "$probe" --link="dds:domain=170,config=loopback" --seconds 60 --target "right_hand=$tx,$ty,$tz" > "$dir/probe.txt" 2>&1 &
  pids+=($!)
  wait_states "$dir/view.txt" 20 30 || fail "the viewer saw no robot state: $(tail -2 "$dir/view.txt")"
  sleep 1.5
  shot "$dir/robot.png" || fail "no screenshot"
  e=$("$pixels" stats "$dir/empty.png" $(box)) && r=$("$pixels" stats "$dir/robot.png" $(box)) || { fail "cannot measure the screenshots"; }
  echo "  before the state: $e"
  echo "  with the robot:   $r"
  gt "$(field "$r" robot)" 0.04 && pass "robot-coloured pixels in the middle: $(field "$r" robot)" \
    || fail "too few robot-coloured pixels in the middle ($(field "$r" robot))"
  gt 0.005 "$(field "$e" robot)" && pass "none before the first state: $(field "$e" robot)" \
    || fail "robot-coloured pixels before any state ($(field "$e" robot)): the check does not see the robot"
  d=$("$pixels" diff "$dir/empty.png" "$dir/robot.png" $(box))
  gt "$(field "$d" differing)" 0.05 && pass "the robot changed the middle of the picture: $d" || fail "the pictures are alike: $d"
  m=$("$pixels" stats "$dir/robot.png" 0 0 "$WIDTH" "$HEIGHT")
  gt "$(field "$m" marker_n)" 30 && pass "the target marker shows: $(field "$m" marker_n) px at ($(field "$m" marker_x), $(field "$m" marker_y))" \
    || fail "no target marker in the picture ($m)"
  m0=$("$pixels" stats "$dir/empty.png" 0 0 "$WIDTH" "$HEIGHT")
  gt 10 "$(field "$m0" marker_n)" && pass "no marker before the solver named a target" || fail "a marker before any target ($m0)"
  kill -TERM "$vpid"; wait "$vpid"
  res=$(grep '^RESULT view' "$dir/view.txt")
  [ -n "$res" ] && gt "$(field "$res" frames)" 5 && gt "$(field "$res" states)" 20 && pass "$res" || fail "no RESULT view line with frames and states: $(tail -2 "$dir/view.txt")"
  ;;
drag)
  "$probe" --link="dds:domain=171,config=loopback" --seconds 90 --target "right_hand=$tx,$ty,$tz" > "$dir/probe.txt" 2>&1 &
  pids+=($!)
  start_view 171 "$dir/view.txt"
  wait_states "$dir/view.txt" 20 30 || fail "the viewer saw no robot state"
  sleep 1.5
  shot "$dir/before.png"
  m=$("$pixels" stats "$dir/before.png" 0 0 "$WIDTH" "$HEIGHT")
  cx=$(field "$m" marker_x); cy=$(field "$m" marker_y)
  gt "$(field "$m" marker_n)" 30 || { fail "no marker to drag ($m)"; exit 1; }
  x0=$(awk -v a="$cx" 'BEGIN { printf "%d", a }'); y0=$(awk -v a="$cy" 'BEGIN { printf "%d", a }')
  echo "  marker at ($x0, $y0)"
  xdotool mousemove --window "$wid" "$x0" "$y0"; sleep 0.3
  xdotool mousedown 1; sleep 0.3
  for i in $(seq 1 6); do xdotool mousemove --window "$wid" "$x0" $((y0 + 10 * i)); sleep 0.1; done
  sleep 0.3
  xdotool mouseup 1
  wait_for "$dir/probe.txt" "PROBE target right_hand" 20 || fail "the solver's reader received no target"
  sleep 1
  last=$(grep "PROBE target right_hand" "$dir/probe.txt" | tail -1)
  n=$(grep -c "PROBE target right_hand" "$dir/probe.txt")
  echo "  $n target messages; last: $last"
  read -r nx ny nz <<< "$(echo "$last" | awk '{ print $4, $5, $6 }')"
  dx=$(awk -v a="$nx" -v b="$tx" 'BEGIN { print a - b }'); dy=$(awk -v a="$ny" -v b="$ty" 'BEGIN { print a - b }')
  dz=$(awk -v a="$nz" -v b="$tz" 'BEGIN { print a - b }')
  gt -0.05 "$dz" && pass "the target moved down: dz=$dz" || fail "the target did not move down: dx=$dx dy=$dy dz=$dz"
  # In the camera's plane: the camera's right (-0.34, 0.94, 0) in the front view is unchanged.
  side=$(awk -v x="$dx" -v y="$dy" 'BEGIN { print -0.342 * x + 0.940 * y }')
  awk -v s="$side" 'BEGIN { exit !(s < 0.01 && s > -0.01) }' && pass "not sideways: $side m along the camera's right" \
    || fail "the target moved sideways: $side m along the camera's right (dx=$dx dy=$dy)"
  sleep 1
  shot "$dir/after.png"
  m2=$("$pixels" stats "$dir/after.png" 0 0 "$WIDTH" "$HEIGHT")
  gt "$(field "$m2" marker_y)" $((y0 + 30)) && gt "$(field "$m2" marker_n)" 30 && pass "the marker is drawn where it was dragged: y $y0 -> $(field "$m2" marker_y)" \
    || fail "the marker is not drawn at the new place ($m2)"
  grep -q "targets sent" "$dir/view.txt" && pass "$(tail -1 "$dir/view.txt")"
  ;;
killed_lockstep)
  # A lockstep run repeats bit for bit unless the robot declares the solver
  # lost (its DDS deadline, 300 ms of wall time, is a liveness check that a
  # loaded 2-core machine can miss): give it 5 s here, and say so if it tripped.
  run() {
    "$build/offboard/launch/hrp2-launch" run upper_body --clock lockstep --out "$1" --domain "$2" --duration 3 --report-only \
      --link deadline_ms=5000 > "$1.txt" 2>&1
  }
  run "$dir/alone" 172 || { fail "the run without a viewer failed: $(tail -3 "$dir/alone.txt")"; }
  start_view 173 "$dir/view.txt"
  run "$dir/watched" 173 &
  rpid=$!
  pids+=($rpid)
  for _ in $(seq 600); do
    p=$(tail -1 "$dir/view.txt" | sed -n 's/.* \([0-9]*\) plans.*/\1/p')
    [ -n "$p" ] && [ "$p" -gt 5 ] && break
    kill -0 $rpid 2> /dev/null || break
    sleep 0.1
  done
  if kill -0 "$vpid" 2> /dev/null; then
    kill -KILL "$vpid"
    pass "hrp2-view killed mid-run: $(tail -1 "$dir/view.txt")"
  else
    fail "the viewer was not running mid-run"
  fi
  p=$(tail -1 "$dir/view.txt" | sed -n 's/.* \([0-9]*\) plans.*/\1/p')
  [ -n "$p" ] && [ "$p" -gt 5 ] && pass "it had watched $p plans" || fail "the viewer saw no plans before it was killed: $(tail -1 "$dir/view.txt")"
  wait $rpid || fail "the watched run failed: $(tail -3 "$dir/watched.txt")"
  for r in alone watched; do
    grep -qE "^RTSUMMARY .* trips_peer_lost=0( |$)" "$dir/$r/rt.txt" ||
      fail "the $r run's robot lost the solver: $(grep -o 'last_trip=[^ ]*' "$dir/$r/rt.txt")"
  done
  a=$(grep '^RESULT' "$dir/alone.txt"); b=$(grep '^RESULT' "$dir/watched.txt")
  echo "  alone:   $a"
  echo "  watched: $b"
  [ -n "$a" ] && [ "$a" = "$b" ] && pass "the RESULT lines are identical" || fail "the RESULT lines differ"
  # The logs without the columns that time this machine (wall clock), and
  # rt.csv's plan_seq, plan_tick, plan_age_ms: which policy the receiver
  # holds newest, set when it arrives in the race between the two processes
  # (one that arrives before its t_apply is spliced in and changes no
  # command; a third process on the CPUs shifts that race).
  strip() {
    awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) keep[i] = $i !~ /^(compute_us|plan_seq|plan_tick|plan_age_ms|solve_ms|shift_ms|derivatives_ms|backward_ms|linesearch_ms|predict_ms|cycle_ms)$/ }
      { s = ""; for (i = 1; i <= NF; i++) if (keep[i]) s = s "," $i; print s }' "$1"
  }
  for f in rt.csv gt.csv mpc.csv; do
    if cmp -s <(strip "$dir/alone/$f") <(strip "$dir/watched/$f"); then pass "$f identical ($(wc -l < "$dir/alone/$f") rows)"
    else fail "$f differs: $(diff <(strip "$dir/alone/$f") <(strip "$dir/watched/$f") | head -3)"; fi
  done
  ;;
*) echo "view_test: unknown case '$case_name'"; exit 2 ;;
esac

if [ $fails -ne 0 ]; then echo "view_test $case_name: $fails check(s) failed"; exit 1; fi
echo "view_test $case_name: all checks passed"
