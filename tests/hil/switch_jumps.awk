# switch_jumps.awk — control discontinuities at policy switches (paper Fig. 3, 4).
# Reads a hrp2-rt tick log; for each tracking tick, the largest change of
# the commanded position over the joints in JOINTS (e.g. "0-11"), split into
# ticks where the policy switched (plan_seq changed) and all other ticks.
# Prints: switches mean_switch_mrad max_switch_mrad mean_other_mrad p99_other_mrad
# usage: awk -F, -v joints=0-11 -v skip_s=1.0 -f switch_jumps.awk rt.csv
BEGIN { split(joints, jr, "-"); j0 = jr[1] + 0; j1 = (jr[2] == "" ? j0 : jr[2] + 0) }
NR == 1 {
  for (i = 1; i <= NF; i++) c[$i] = i
  for (j = j0; j <= j1; j++) { if (!(("cmd" j) in c)) { print "switch_jumps: no column cmd" j > "/dev/stderr"; exit 2 } }
  if (!("plan_seq" in c) || !("mode" in c) || !("t_s" in c)) { print "switch_jumps: not a hrp2-rt log" > "/dev/stderr"; exit 2 }
  next
}
{
  t = $c["t_s"] + 0
  if (t0 == "") t0 = t
  ok = ($c["mode"] == "tracking") && have && prev_mode == "tracking" && t - t0 >= skip_s
  if (ok) {
    d = 0
    for (j = j0; j <= j1; j++) { x = $c["cmd" j] - prev[j]; if (x < 0) x = -x; if (x > d) d = x }
    if ($c["plan_seq"] != prev_seq) { ns++; ss += d; if (d > ms) ms = d }
    else { no++; so += d; other[no] = d }
  }
  for (j = j0; j <= j1; j++) prev[j] = $c["cmd" j]
  prev_seq = $c["plan_seq"]; prev_mode = $c["mode"]; have = 1
}
END {
  if (no > 0) { n = asort_(other, no); p99 = other[int(0.99 * (no - 1)) + 1] } else p99 = 0
  printf "%d %.3f %.3f %.3f %.3f\n", ns, (ns ? 1000 * ss / ns : 0), 1000 * ms, (no ? 1000 * so / no : 0), 1000 * p99
}
# insertion-free sort for mawk (no asort): simple heap sort of a[1..n]
function asort_(a, n,   i, end, tmp) {
  for (i = int(n / 2); i >= 1; i--) sift(a, i, n)
  for (end = n; end > 1; end--) { tmp = a[1]; a[1] = a[end]; a[end] = tmp; sift(a, 1, end - 1) }
  return n
}
function sift(a, i, n,   c2, tmp) {
  while (2 * i <= n) {
    c2 = 2 * i
    if (c2 < n && a[c2 + 1] > a[c2]) c2++
    if (a[i] >= a[c2]) return
    tmp = a[i]; a[i] = a[c2]; a[c2] = tmp; i = c2
  }
}
