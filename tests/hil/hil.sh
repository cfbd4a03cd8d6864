#!/usr/bin/env bash
# make hil: the paper's three experiments, each in lockstep (exact) and on
# the wall clock (real time on this machine), with their figures. Prints a
# RESULT scenario line per run and exits non-zero if any run failed its
# criteria. usage: hil.sh BUILD_DIR OUT_DIR [lockstep|wallclock|both]
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$1; out=$2; which=${3:-both}
modes="lockstep wallclock"
[ "$which" = both ] || modes=$which
mkdir -p "$out"
fails=0
results=()
for s in upper_body whole_body multi_contact; do
  for m in $modes; do
    dir="$out/${s}_$m"
    echo "=== $s ($m) -> $dir"
    bash "$here/run_scenario.sh" "$s" "$m" "$dir" --build "$build" | tee "$dir.txt"
    rc=${PIPESTATUS[0]}
    [ "$rc" -eq 0 ] || fails=$((fails + 1))
    results+=("$(grep '^RESULT scenario' "$dir.txt" || echo "RESULT scenario name=$s mode=$m failed_to_run=1")")
    if [ -f "$dir/rt.csv" ] && [ -f "$dir/mpc.csv" ]; then
      bash "$here/../pictures/figures.sh" "$dir/rt.csv" "$dir/mpc.csv" "$dir/figures" --title "$s ($m)" > /dev/null 2>&1 ||
        echo "  (figures failed for $s $m)"
    fi
  done
done
echo
echo "HIL summary ($(nproc) cores; figures in $out/*/figures):"
printf '%s\n' "${results[@]}"
[ $fails -eq 0 ]
