#!/usr/bin/env bash
# generalise.sh SAR DIR: a short `sar experiment generalise` end to end — the set's worlds are
# generated, every arm is evaluated in each held-out world and in the two shipped ones, and the
# CSVs and the figure come out with one row per (arm, seed, world); frontier is its own yardstick.
set -eu
sar=$1; dir=$2
rm -rf "$dir"
"$sar" experiment generalise --set small --seeds 2 --first-seed 31 --worlds 1 --train-steps 40 \
  --max-steps 60 --budget 30 --jobs 2 --config "$(dirname "$0")/../../assets/config/world_mix.yaml" \
  --out "$dir" > "$dir.stdout" 2> "$dir.stderr" || { cat "$dir.stderr"; exit 1; }
for f in runs.csv summary.csv exploration_small.png worlds/small_2000.yaml; do
  [ -s "$dir/$f" ] || { echo "missing $dir/$f"; exit 1; }
done
head -1 "$dir/runs.csv" | grep -q '^set,arm,seed,world,kind,train_steps,steps,steps_to_explore,frontier_steps_to_explore,steps_to_all_pairs,coverage,budget,coverage_at_budget,frontier_coverage_at_budget,coverage_fraction_of_frontier,pairs_found,valid_pairs,bumped_steps,physics_resets$' ||
  { echo "runs.csv header:"; head -1 "$dir/runs.csv"; exit 1; }
# 4 arms x 2 seeds x (1 held-out + 2 shipped worlds).
rows=$(tail -n +2 "$dir/runs.csv" | wc -l)
[ "$rows" = 24 ] || { echo "runs.csv has $rows rows, expected 24"; exit 1; }
for arm in rl-paper rl-mix random frontier; do
  for world in small_2000 paper_room two_rooms; do
    n=$(awk -F, -v a=$arm -v w=$world '$2 == a && $4 == w' "$dir/runs.csv" | wc -l)
    [ "$n" = 2 ] || { echo "$arm in $world: $n rows"; exit 1; }
  done
done
# Training steps as asked for the two rl arms, none for the baselines; frontier is 1 of itself.
awk -F, 'NR > 1 {
  want = ($2 ~ /^rl-/) ? 40 : 0
  if ($6 != want) { print "train_steps " $6 " for " $2; bad = 1 }
  if ($12 != 30) { print "budget " $12; bad = 1 }
  if ($2 == "frontier" && $15 != "1.0000") { print "frontier fraction " $15; bad = 1 }
  if ($11 < 0 || $11 > 1) { print "coverage " $11; bad = 1 }
} END { exit bad }' "$dir/runs.csv"
grep -q '^small,held-out,rl-mix,2,' "$dir/summary.csv" || { cat "$dir/summary.csv"; exit 1; }
grep -q '^small,shipped,frontier,4,' "$dir/summary.csv" || { cat "$dir/summary.csv"; exit 1; }
grep -q 'held-out  rl-mix' "$dir.stdout" || { cat "$dir.stdout"; exit 1; }
echo ok
