#!/usr/bin/env bash
# The paper's identification (§III) on a simulated robot, before the solver
# plans on it: now one program, `hrp2-sysid flow` (offboard/sysid/flow.h:
# the mass standing still on the ankle F/T sensors, then the hanging
# excitation, K1, K2 with friction and latency; OUT_DIR/gains.yaml, judged
# against the plant's truth), and this a thin call of it:
#   RESULT identify plant=.. gains_max_error_pct=.. gains_mean_error_pct=.. mass_error_pct=..
# The plant's keys (PLANT_ARGS, the --hal=sim keys: plant=realistic,seed=3,
# mass_scale=1.1, ...; not scene, log or mode) are kept in OUT_DIR/plant_args:
# a second call with the same keys and an up-to-date gains.yaml reuses it.
# Exit status: 0 done, 2 bad input, 1 identification refused (with the reason).
# usage: identify.sh PLANT_ARGS OUT_DIR --build DIR [--threads N] [--force]
set -euo pipefail
plant=$1; out=$2; shift 2
build=""; args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build=$2; shift 2 ;;
    --threads) args+=(--threads "$2"); shift 2 ;;
    --force) args+=(--force); shift ;;
    *) echo "identify.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
[ -n "$build" ] || { echo "identify.sh: --build DIR is required" >&2; exit 2; }
exec "$build/offboard/sysid/hrp2-sysid" flow --sim "$plant" --out "$out" "${args[@]}"
