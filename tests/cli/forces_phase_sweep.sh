#!/usr/bin/env bash
# forces_phase_sweep.sh EVMC WORK: `evmc forces phase-sweep` end to end. Its CSV has the documented
# columns and one row per phase from 0 to 360 degrees; at phase 0 its Ampere force is what
# `forces sweep --method ampere` gives at the same settings and its reference what `forces sweep`
# (the loop method) gives; the 360-degree row repeats the first; the percentages are the quotients;
# at the paper's 10 elements per turn the force moves with the phase, at 160 per turn far less.
set -u
evmc=$1 work=$2
rm -rf "$work"; mkdir -p "$work"
fail() { echo "forces_phase_sweep.sh: $*" >&2; exit 1; }
run() { "$evmc" "$@" >"$work/out.txt" 2>&1 || { cat "$work/out.txt"; fail "evmc $* exited $?"; }; }

for arrangement in edge coaxial; do
  csv=$work/phase-$arrangement.csv
  run forces phase-sweep --arrangement "$arrangement" --gap 0.5 --current 1.2 --steps 4 --out "$csv" --plot "$work/phase-$arrangement.png"
  cat "$work/out.txt"
  grep -q "Loop method (the converged reference)" "$work/out.txt" || fail "no reference line in the output"
  grep -Eq "Over 4 phases: .* of the loop method's force; mean" "$work/out.txt" || fail "no summary line"
  [ -s "$work/phase-$arrangement.png" ] || fail "no plot written"
  [ "$(head -1 "$csv")" = "phase_deg,ampere_N,loops_N,percent_of_loops" ] || fail "$csv: header is '$(head -1 "$csv")'"
  [ "$(cut -d, -f1 "$csv" | tail -n +2 | tr '\n' ' ')" = "0 90 180 270 360 " ] || fail "$csv: phases are $(cut -d, -f1 "$csv" | tr '\n' ' ')"

  run forces sweep --arrangement "$arrangement" --gap 0.5 --current 1.2 --method ampere --elements 8000 --out "$work/ampere.csv"
  run forces sweep --arrangement "$arrangement" --gap 0.5 --current 1.2 --out "$work/loops.csv"
  ampere=$(sed -n 2p "$work/ampere.csv" | cut -d, -f3)
  loops=$(sed -n 2p "$work/loops.csv" | cut -d, -f3)
  awk -F, -v a="$ampere" -v l="$loops" -v arr="$arrangement" '
    function rel(x, y) { return (x > y ? x - y : y - x) / (y > 0 ? y : -y) }
    NR == 1 { next }
    { f[NR - 2] = $2; ref[NR - 2] = $3; pct[NR - 2] = $4 }
    END {
      if (rel(f[0], a) > 1e-9) { print arr ": phase 0 gives " f[0] " N, forces sweep --method ampere " a " N"; exit 1 }
      for (k = 0; k <= 4; ++k) {
        if (rel(ref[k], l) > 1e-9) { print arr ": loops_N " ref[k] " N, forces sweep " l " N"; exit 1 }
        if (rel(pct[k], 100 * f[k] / ref[k]) > 1e-8) { print arr ": percent_of_loops " pct[k] " is not 100 ampere_N / loops_N"; exit 1 }
      }
      if (rel(f[4], f[0]) > 1e-9) { print arr ": 360 degrees gives " f[4] " N, 0 degrees " f[0] " N"; exit 1 }
    }' "$csv" || fail "$csv disagrees (above)"
done

# Side by side at 10 per turn the phase matters (tens of percent, docs/forces.md); at 160 per turn it
# moves the force by under 1 % of the reference.
spread() { awk -F, 'NR > 1 { if (lo == "" || $4 < lo) lo = $4; if (hi == "" || $4 > hi) hi = $4 } END { print hi - lo }' "$1"; }
s10=$(spread "$work/phase-edge.csv")
run forces phase-sweep --per-turn 160 --steps 4 --out "$work/phase-160.csv"
s160=$(spread "$work/phase-160.csv")
echo "spread over phase: $s10 % of the reference at 10 per turn, $s160 % at 160 per turn"
awk -v a="$s10" -v b="$s160" 'BEGIN { exit !(a > 10 && b < 1) }' || fail "spread $s10 % at 10 per turn, $s160 % at 160"
echo "forces_phase_sweep.sh: ok"
