#!/usr/bin/env bash
# noise.sh SAR DIR: a short `sar experiment noise` end to end — one world, one seed, a tiny budget:
# every condition's config is written, every arm is evaluated under every condition, and the
# CSVs and the robustness curves come out with one row per (condition, arm); under the clean
# camera an agent without a classifier makes no false victim report, and false positives make
# some for frontier, which reads every valid pair's ids and trusts them.
set -eu
sar=$1; dir=$2
here=$(dirname "$0")
rm -rf "$dir"
"$sar" experiment noise --seeds 1 --first-seed 41 --max-steps 80 --levels clean,high \
  --misclassification 0.3 --misses 0.5 --false-positives 1 --jobs 2 --out "$dir" \
  > "$dir.stdout" 2> "$dir.stderr" || { cat "$dir.stderr"; exit 1; }
for f in runs.csv summary.csv configs/clean.yaml configs/level_high.yaml configs/train.yaml \
         configs/misclassification_0.3.yaml configs/misses_0.5.yaml configs/false_positives_1.yaml \
         robustness_level_pairs.png robustness_misses_false_reports.png \
         robustness_misclassification_classifier.png; do
  [ -s "$dir/$f" ] || { echo "missing $dir/$f"; exit 1; }
done
grep -q 'level: "high"' "$dir/configs/level_high.yaml" || { cat "$dir/configs/level_high.yaml"; exit 1; }
grep -q 'miss_rate: 0.5' "$dir/configs/misses_0.5.yaml" || { cat "$dir/configs/misses_0.5.yaml"; exit 1; }
head -1 "$dir/runs.csv" | grep -q '^axis,value,condition,arm,seed,world,steps,steps_to_explore,steps_to_all_pairs,pairs_found,valid_pairs,victim_reports,false_reports,sightings,precision,recall$' ||
  { echo "runs.csv header:"; head -1 "$dir/runs.csv"; exit 1; }
# 5 conditions x 3 arms x 1 world x 1 seed.
rows=$(tail -n +2 "$dir/runs.csv" | wc -l)
[ "$rows" = 15 ] || { echo "runs.csv has $rows rows, expected 15"; exit 1; }
awk -F, 'NR > 1 {
  if ($7 > 80) { print "steps " $7; bad = 1 }
  if ($10 > $11) { print "found " $10 " of " $11; bad = 1 }
  if ($13 > $12) { print "false reports above reports"; bad = 1 }
  if ($3 == "clean" && $4 != "rl-1000" && $13 != 0) { print $4 " reported falsely, clean"; bad = 1 }
  if ($4 == "rl-1000" && $15 == "" && $14 > 0 && $13 > 0) { print "rl precision missing"; bad = 1 }
  if ($4 != "rl-1000" && $14 != "") { print $4 " has a classifier"; bad = 1 }
  if ($3 == "false_positives_1" && $4 == "frontier") fp = $13
} END { if (fp == 0) { print "frontier made no false report under false positives every frame"; bad = 1 }
        exit bad }' "$dir/runs.csv"
grep -q '^level,3,level_high,frontier,1,' "$dir/summary.csv" || { cat "$dir/summary.csv"; exit 1; }
grep -q 'misses_0.5 *random' "$dir.stdout" || { cat "$dir.stdout"; exit 1; }
echo ok
