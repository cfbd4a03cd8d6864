#!/usr/bin/env bash
# tests/pictures/render.sh — runs hrp2-render with a display: as it is when
# DISPLAY is set, else under `xvfb-run -a` (a private Xvfb; Mesa renders).
#
#   render.sh [hrp2-render options]      e.g. --log rt.csv --out frames --video clip.mp4
#
# The binary: $HRP2_RENDER, else ${BUILD:-build}/offboard/render/hrp2-render
# from the repository root. Exit status: hrp2-render's (0 done, 1 failed, 2
# bad input, 3 no GL context); 3 also when there is no display and no Xvfb.
set -u
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
bin=${HRP2_RENDER:-$root/${BUILD:-build}/offboard/render/hrp2-render}
[ -x "$bin" ] || { echo "render: $bin is not built (cmake --build ${BUILD:-build} --target hrp2-render, or set HRP2_RENDER)" >&2; exit 2; }
if [ -n "${DISPLAY:-}" ]; then
  exec "$bin" "$@"
fi
command -v xvfb-run > /dev/null || {
  echo "render: no DISPLAY and no xvfb-run (Debian package xvfb: toolchain/deps.sh pictures)" >&2; exit 3; }
err=$(mktemp)
trap 'rm -f "$err"' EXIT
# xvfb-run -a picks a free display number, which parallel runs can race
# for: its own failure (the X server did not start) is retried, and after
# three tries means no GL context.
for try in 1 2 3; do
  xvfb-run -a -s "-screen 0 1280x1024x24" "$bin" "$@" 2> "$err"
  rc=$?
  if [ $rc -ne 0 ] && grep -q '^xvfb-run: error' "$err"; then
    [ $try -lt 3 ] && { sleep "0.$((RANDOM % 9 + 1))"; continue; }
    cat "$err" >&2
    exit 3
  fi
  cat "$err" >&2
  exit $rc
done
