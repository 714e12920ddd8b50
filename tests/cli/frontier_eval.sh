#!/usr/bin/env bash
# sar eval --policy frontier: needs no checkpoint, explores the paper's room to completion in
# geometric mode within the 1000-step budget, writes its per-step CSV and a JSON summary. And
# --policy frontier-search finds every victim tag of a generated search world.
set -euo pipefail
sar=$1; dir=$2
rm -rf "$dir"; mkdir -p "$dir"
"$sar" eval --policy frontier --sensors geometric --max-steps 1000 --seed 1 --out "$dir/f.csv" --json \
  2>"$dir/stderr.txt" >"$dir/summary.json"
grep -q 'warning' "$dir/stderr.txt" && { echo "unexpected warning: $(cat "$dir/stderr.txt")"; exit 1; }
head -1 "$dir/f.csv" | grep -q '^step,episode,action,'
rows=$(($(wc -l < "$dir/f.csv") - 1))
grep -q "\"steps\": $rows," "$dir/summary.json" || { echo "CSV rows $rows vs summary: $(cat "$dir/summary.json")"; exit 1; }
grep -q '"policy": "frontier"' "$dir/summary.json"
grep -q '"learning_during_eval": false' "$dir/summary.json"
grep -Eq '"steps_to_explore": [0-9]+' "$dir/summary.json" || { echo "never explored: $(cat "$dir/summary.json")"; exit 1; }
cut -d, -f3 "$dir/f.csv" | tail -n +2 | grep -Evq '^(F|L15|L30|L60|R15|R30|R60)$' && { echo "an action outside the RL set"; exit 1; }
"$sar" world generate --set search_small --seed 3007 --out "$dir/search.yaml" 2>/dev/null
"$sar" eval --policy frontier-search --world "$dir/search.yaml" --sensors geometric \
  --max-steps 2000 --seed 1 --json 2>/dev/null >"$dir/search.json"
grep -q '"policy": "frontier-search"' "$dir/search.json"
grep -q '"pairs_found": 3,' "$dir/search.json" || { echo "victims missed: $(cat "$dir/search.json")"; exit 1; }
grep -Eq '"steps_to_all_pairs": [0-9]+' "$dir/search.json"
ls "$dir" | grep -q '\.tmp\.' && { echo "temporary files left behind"; exit 1; }
echo ok
