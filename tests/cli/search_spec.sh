#!/usr/bin/env bash
# search_spec.sh SAR DIR: the targeted-search experiment end to end, on a small geometric spec
# cut from assets/experiments/search.yaml (two tuning worlds of search_small, short training):
#  1. every arm of the shipped spec runs and runs.csv has the search columns: steps to all
#     victims, victims found of victims, steps after the last victim, victims missed by stopping
#     early, and the searcher's feature classifier (blank for the arms without one);
#  2. the oracle heuristic and the exhaustive search find every victim; each learning arm trains
#     once for its two evaluation worlds (DIR/agents holds one agent per arm), and a run that
#     loads the stored agent gives what it gives when it trains it; run again, the sweep runs
#     nothing and writes the same runs.csv;
#  3. with episode.victims unknown the runs end by the policies' own stop, and what stopping
#     early missed is counted.
set -eu
sar=$1; dir=$2
here=$(cd "$(dirname "$0")" && pwd)
assets=$here/../../assets
rm -rf "$dir"; mkdir -p "$dir"; dir=$(cd "$dir" && pwd)
fail() { echo "FAIL: $*"; exit 1; }

# The shipped spec, cut down: train 300 steps in two training worlds, evaluate two tuning worlds.
awk -v assets="$assets" '
  /^config:/ { print "config: " assets "/config/paper.yaml"; next }
  /^max_steps:/ { print "max_steps: 700"; next }
  /^worlds:/ { print; print "  - {generate: search_small, seeds: [3004, 3005]}"; skip = 1; next }
  skip && /^  -/ { next }
  { skip = 0; gsub(/train_steps: [0-9]+/, "train_steps: 300");
    gsub(/seeds: \[1000, 1015\]/, "seeds: [1000, 1001]"); print }' \
  "$assets/experiments/search.yaml" > "$dir/search.yaml"
"$sar" experiment run "$dir/search.yaml" --out "$dir/out" --jobs 2 > "$dir/run.log" 2>&1 ||
  { cat "$dir/run.log"; fail "the search spec"; }
runs=$dir/out/runs.csv
head -1 "$runs" | grep -q "steps_to_all_victims,victims_found,victims,steps_after_last_victim,victims_missed_by_stopping,feature_precision,feature_recall" ||
  fail "runs.csv lacks the search columns: $(head -1 "$runs")"
for arm in searcher searcher-blind frontier frontier-search frontier-features rl-cue; do
  [ "$(grep -c "^[0-9a-f]*,$arm," "$runs")" = 2 ] || fail "arm $arm: not 2 runs"
done
col() { awk -F, -v want="$1" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == want) c = i; next } { print $2 "," $c }' "$runs"; }
col feature_precision | awk -F, '$1 == "searcher" && $2 == "" { bad = 1 } $1 == "frontier" && $2 != "" { bad = 1 }
  END { exit bad }' || fail "the feature classifier is the searcher's only"
paste -d, <(col victims_found) <(col victims | cut -d, -f2) |
  awk -F, '($1 == "frontier-features" || $1 == "frontier-search") && $2 != $3 { bad = 1 } END { exit bad }' ||
  fail "an exhaustive arm missed a victim: $(cat "$runs")"
[ "$(ls "$dir/out/agents/"*.ckpt | wc -l)" = 3 ] || fail "not one stored agent per learning arm: $(ls "$dir/out/agents")"
# The searcher evaluated alone in the second world trains its own agent: the same row.
awk '/^worlds:/ { print; print "  - {generate: search_small, seeds: [3005, 3005]}"; skip = 1; next }
     skip && /^  -/ { next } { skip = 0; print }' "$dir/search.yaml" > "$dir/alone.yaml"
"$sar" experiment run "$dir/alone.yaml" --out "$dir/alone" --jobs 2 > "$dir/alone.log" 2>&1 ||
  { cat "$dir/alone.log"; fail "the one-world spec"; }
for arm in searcher searcher-blind rl-cue; do
  a=$(grep "^[0-9a-f]*,$arm,.*,search_small_3005," "$runs" | cut -d, -f2-)
  b=$(grep "^[0-9a-f]*,$arm,.*,search_small_3005," "$dir/alone/runs.csv" | cut -d, -f2-)
  [ -n "$a" ] && [ "$a" = "$b" ] || fail "$arm: a stored agent gave another result: $a / $b"
done
cp "$runs" "$dir/runs_first.csv"
"$sar" experiment run "$dir/search.yaml" --out "$dir/out" --jobs 2 > "$dir/again.log" 2>&1 || fail "run again"
grep -q "2 arms\|12 already in" "$dir/again.log" || grep -q ", 0 to run" "$dir/again.log" ||
  fail "the second sweep ran again: $(cat "$dir/again.log")"
cmp -s "$runs" "$dir/runs_first.csv" || fail "runs.csv changed when nothing ran"

# 3. Unknown number of victims: the oracle stops when nothing is left to search.
sed -e 's/^name: search/name: search_unknown/' "$dir/search.yaml" |
  awk '/^arms:/ { print; print "  - {name: frontier-features, policy: frontier-features, overrides: {episode.victims: unknown}}"; skip = 1; next }
       skip && /^  [-{ ]/ { next } { skip = 0; print }' > "$dir/unknown.yaml"
"$sar" experiment run "$dir/unknown.yaml" --out "$dir/unknown" --jobs 2 > "$dir/unknown.log" 2>&1 ||
  { cat "$dir/unknown.log"; fail "the unknown-victims spec"; }
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) at[$i] = i; next }
  { if ($at["steps"] == $at["steps_to_all_victims"]) bad = 1 }
  END { exit bad }' "$dir/unknown/runs.csv" ||
  fail "with victims unknown, a run ended as the last victim was found: $(cat "$dir/unknown/runs.csv")"
echo ok
