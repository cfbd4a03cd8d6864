# tests/hil/targets.sh — target schedules for the HIL scripts (sourced).
#
# circle NAME T0 T1 CX CY CZ R STEP [PERIOD_S=6]: points t,name,x,y,z on a
#   circle in the y-z plane, from its lowest-y point, counter-clockwise.
# target_args FILE ARRAY: fills the bash array ARRAY with hrp2-mpc's
#   `--target T:NAME=x,y,z` arguments for every row of the t,name,x,y,z FILE.
circle() {
  awk -v n="$1" -v t0="$2" -v t1="$3" -v cx="$4" -v cy="$5" -v cz="$6" -v r="$7" -v dt="$8" -v period="${9:-6}" 'BEGIN {
    pi = atan2(0, -1); w = 2 * pi / period
    for (t = t0; t <= t1 + 1e-9; t += dt) {
      a = w * (t - t0)
      printf "%.2f,%s,%.4f,%.4f,%.4f\n", t, n, cx, cy - r * cos(a), cz + r * sin(a)
    }
  }'
}

target_args() {
  local -n _out=$2
  _out=()
  local t n x y z
  while IFS=, read -r t n x y z; do _out+=("--target" "$t:$n=$x,$y,$z"); done < <(tail -n +2 "$1")
}
