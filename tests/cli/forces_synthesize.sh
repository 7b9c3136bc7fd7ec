#!/usr/bin/env bash
# forces_synthesize.sh EVMC WORK: `evmc forces synthesize` writes each row's sigma_N, the standard
# deviation its noise was drawn with, sqrt((noise F)^2 + floor^2): at zero current (F = 0) the floor
# itself; `forces calibrate` then weighs the rows by it. Without an absolute floor a zero force would
# state a zero uncertainty, so the column is left out and the fit is unweighted.
set -u
evmc=$1 work=$2
rm -rf "$work"; mkdir -p "$work"
fail() { echo "forces_synthesize.sh: $*" >&2; exit 1; }
run() { "$evmc" "$@" >"$work/out.txt" 2>&1 || { cat "$work/out.txt"; fail "evmc $* exited $?"; }; }

csv=$work/synthetic.csv
run forces synthesize --seed 3 --noise 0.05 --floor 1e-4 --out "$csv"
grep -q "^# SYNTHETIC DATA" "$csv" || fail "no SYNTHETIC label"
header=$(grep -v '^#' "$csv" | head -1)
[ "$header" = "current_A,gap_mm,force_N,trial,sigma_N" ] || fail "header is '$header'"
[ "$(grep -v '^#' "$csv" | tail -n +2 | wc -l)" -eq 325 ] || fail "not 5 x 65 rows"
# Every row: sigma = sqrt((0.05 F_model)^2 + 1e-4^2) >= 1e-4, the zero-current rows exactly 1e-4.
grep -v '^#' "$csv" | tail -n +2 | awk -F, '
  $5 < 1e-4 * (1 - 1e-6) { print "sigma below the floor: " $0; bad = 1 }
  $1 == 0 && $5 != 0.0001 { print "zero current, sigma not the floor: " $0; bad = 1 }
  $1 == 1.2 && $2 == 0.5 && ($5 < 0.05 * 0.05 || $5 > 0.05 * 0.2) { print "sigma at 1.2 A, 0.5 mm not 5 % of 0.05-0.2 N: " $0; bad = 1 }
  END { exit bad }' || fail "sigma_N column wrong"
run forces calibrate "$csv" --degree 2 --out "$work/fit.json"
cat "$work/out.txt"
grep -q "Weighted least squares: each row by 1 / sigma_N^2" "$work/out.txt" || fail "the fit is not weighted"
grep -q '"weighted": true' "$work/fit.json" || fail "fit.json does not say weighted"

run forces synthesize --floor 0 --out "$work/no-floor.csv"
[ "$(grep -v '^#' "$work/no-floor.csv" | head -1)" = "current_A,gap_mm,force_N,trial" ] || fail "--floor 0 still writes sigma_N"
run forces calibrate "$work/no-floor.csv" --degree 2 --out "$work/fit0.json"
grep -q "Weighted least squares" "$work/out.txt" && fail "--floor 0: the fit is weighted"
grep -q '"weighted": false' "$work/fit0.json" || fail "fit0.json does not say unweighted"
echo "forces_synthesize.sh: ok"
