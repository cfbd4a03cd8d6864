#!/usr/bin/env bash
# tests/pictures/render_test.sh CASE HRP2_RENDER IMAGE_STATS — hrp2-render on
# a short generated log (make_synthetic_logs.sh: half-sitting, arms on
# sines), through render.sh (xvfb-run when DISPLAY is unset), one ctest per
# CASE:
#   frames     4 frames at 2 fps, 320x240, with hand targets: each is a PNG
#              of that size and not uniform (luma spread, colours); the
#              first and last differ (the logged motion drives the pose);
#              the markers show (the same instant without --targets differs)
#   video      --video: an H.264 file ffprobe reads with the frame count
#   bad_input  missing file, missing column, bad target name: exit 2 and one
#              line naming the file and what is wrong
# Exit 77 (ctest: skipped) with a loud message only when no GL context can
# be made at all (hrp2-render exit 3).
set -u
case_name=$1 render_bin=$2 stats=$3
here=$(cd "$(dirname "$0")" && pwd)
export HRP2_RENDER=$render_bin
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
pass() { echo "ok: $*"; }
bash "$here/make_synthetic_logs.sh" "$dir" --seconds 2 --jump 0 || { echo "FAIL: cannot make the logs"; exit 1; }

render() {  # render ARGS...: runs render.sh, skips the test when there is no GL
  bash "$here/render.sh" "$@"
  local rc=$?
  if [ $rc -eq 3 ]; then
    echo "SKIPPED: *** no GL context can be made on this machine (hrp2-render exit 3): the renderer is NOT tested ***"
    exit 77
  fi
  return $rc
}
field() { echo "$1" | tr ' ' '\n' | awk -F= -v k="$2" '$1 == k { print $2 }'; }

case "$case_name" in
frames)
  out=$dir/frames
  render --log "$dir/rt.csv" --out "$out" --fps 2 --from 0 --to 1.5 --width 320 --height 240 \
    --targets "$dir/targets.csv" --scene table || fail "hrp2-render exited $?"
  n=$(ls "$out"/frame_*.png 2> /dev/null | wc -l)
  [ "$n" = 4 ] && pass "4 frames" || fail "$n frames, 4 expected"
  for f in "$out"/frame_*.png; do
    [ -e "$f" ] || continue
    s=$("$stats" "$f") || { fail "$f is not a PNG"; continue; }
    echo "  $(basename "$f"): $s"
    [ "$(field "$s" width)x$(field "$s" height)" = 320x240 ] || fail "$f is not 320x240"
    awk -v v="$(field "$s" luma_stddev)" 'BEGIN { exit !(v > 10) }' || fail "$f is (nearly) uniform: luma stddev $(field "$s" luma_stddev)"
    awk -v v="$(field "$s" colours)" 'BEGIN { exit !(v > 50) }' || fail "$f has only $(field "$s" colours) colours"
  done
  d=$("$stats" --diff "$out/frame_00000.png" "$out/frame_00003.png") || fail "cannot compare the frames"
  awk -v v="$(field "$d" differing)" 'BEGIN { exit !(v > 0.003) }' && pass "frames 0 and 3 differ: $d" \
    || fail "frames 0 and 3 are the same picture ($d): the log does not move the robot"
  # The target markers: the same instant without --targets looks different.
  render --log "$dir/rt.csv" --out "$dir/plain" --fps 2 --from 0 --to 1.5 --width 320 --height 240 --scene table > /dev/null \
    || fail "hrp2-render without targets exited $?"
  d=$("$stats" --diff "$out/frame_00003.png" "$dir/plain/frame_00003.png") || fail "cannot compare with the plain frame"
  awk -v v="$(field "$d" differing)" 'BEGIN { exit !(v > 0.001) }' && pass "the target markers show: $d" \
    || fail "no target marker in the picture ($d against the same frame without --targets)"
  ;;
video)
  command -v ffprobe > /dev/null || { fail "ffprobe (Debian package ffmpeg) not found"; exit 1; }
  render --log "$dir/rt.csv" --out "$dir/v" --fps 10 --to 1 --width 160 --height 120 --video "$dir/clip.mp4" || fail "hrp2-render --video exited $?"
  info=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=codec_name,width,height,nb_read_frames -of csv=p=0 "$dir/clip.mp4")
  frames=$(ls "$dir"/v/frame_*.png 2> /dev/null | wc -l)
  [ "$info" = "h264,160,120,$frames" ] && [ "$frames" = 10 ] && pass "video: $info (codec,w,h,frames)" || fail "video: '$info', expected h264,160,120,10 ($frames PNG frames)"
  ;;
bad_input)
  expect_error() {  # WHAT PATTERN ARGS...
    local what=$1 pattern=$2
    shift 2
    render "$@" > /dev/null 2> "$dir/err"
    local rc=$? lines
    lines=$(grep -c . "$dir/err")
    if [ $rc -eq 2 ] && [ "$lines" = 1 ] && grep -q -- "$pattern" "$dir/err"; then pass "$what: $(cat "$dir/err")"
    else fail "$what: exit $rc, $lines line(s): $(cat "$dir/err") (wanted exit 2, one line matching '$pattern')"; fi
  }
  expect_error "missing log" "$dir/none.csv: cannot open" --log "$dir/none.csv" --out "$dir/o"
  awk -F, 'BEGIN { OFS = "," } NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "q5") k = i }
    { s = ""; for (i = 1; i <= NF; ++i) if (i != k) s = s (s == "" ? "" : ",") $i; print s }' "$dir/rt.csv" > "$dir/no_q5.csv"
  expect_error "log without q5" "$dir/no_q5.csv: missing column 'q5'" --log "$dir/no_q5.csv" --out "$dir/o"
  head -n 1 "$dir/rt.csv" > "$dir/header.csv"
  expect_error "header-only log" "$dir/header.csv: no data rows" --log "$dir/header.csv" --out "$dir/o"
  printf 't,name,x,y,z\n0,nose,0,0,1\n' > "$dir/bad_targets.csv"
  expect_error "unknown target" "$dir/bad_targets.csv: line 2: unknown target 'nose'" --log "$dir/rt.csv" --out "$dir/o" --targets "$dir/bad_targets.csv"
  printf 't,name,x,z\n0,right_hand,0,1\n' > "$dir/no_y.csv"
  expect_error "targets without y" "$dir/no_y.csv: missing column 'y'" --log "$dir/rt.csv" --out "$dir/o" --targets "$dir/no_y.csv"
  expect_error "empty window" "no rows with t_s in the window" --log "$dir/rt.csv" --out "$dir/o" --from 50
  [ ! -e "$dir/o" ] && pass "nothing written on bad input" || fail "bad input left $dir/o behind"
  ;;
*) echo "render_test: unknown case '$case_name'"; exit 2 ;;
esac

if [ $fails -ne 0 ]; then echo "render_test $case_name: $fails check(s) failed"; exit 1; fi
echo "render_test $case_name: all checks passed"
