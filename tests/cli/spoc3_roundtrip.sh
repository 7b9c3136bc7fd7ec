#!/usr/bin/env bash
# spoc3_roundtrip.sh EVMC EVAL DIR OUTDIR: plans the SpOC-3 problem in DIR with `evmc plan --spoc3`,
# then replays the exported decision vector with the independent evaluator (tools/spoc3_eval.py)
# and requires no skipped command and every cube placed. Exit 77 (skipped) without the data.
set -u
evmc="$1"; eval="$2"; dir="$3"; out="$4"
[ -f "$dir/initial.csv" ] || { echo "no SpOC-3 data in $dir"; exit 77; }
mkdir -p "$out"
"$evmc" plan --spoc3 "$dir" --time 20 --out "$out/plan.json" --chromosome "$out/chromosome.txt" || exit 1
n=$(tail -n +2 "$dir/initial.csv" | grep -c .)
result=$(python3 "$eval" "$dir" "$out/chromosome.txt") || exit 1
echo "$result"
echo "$result" | grep -Eq "skipped 0, placed $n of $n$"
