#!/usr/bin/env bash
# sar experiment paper runs end to end on two seeds (geometric, short evaluations) and writes
# every file it promises, with one row per run.
set -euo pipefail
sar=$1; dir=$2
rm -rf "$dir"; mkdir -p "$(dirname "$dir")"
"$sar" experiment paper --seeds 2 --sensors geometric --max-steps 120 --jobs 2 --out "$dir" > "$dir.stdout" 2> "$dir.stderr"
for f in runs.csv summary.csv exploration.png victims.png costmap_rl-250.png costmap_rl-500.png \
         costmap_rl-1000.png costmap_random.png costmap_frontier.png costmap_rl-1000-blind.png; do
  test -s "$dir/$f" || { echo "missing $f"; exit 1; }
done
test "$(wc -l < "$dir/runs.csv")" -eq 13 || { echo "runs.csv: want 12 runs"; cat "$dir/runs.csv"; exit 1; }
test "$(wc -l < "$dir/summary.csv")" -eq 7 || { echo "summary.csv: want 6 arms"; exit 1; }
head -1 "$dir/runs.csv" | grep -q '^arm,seed,train_steps,sensors,learning_during_eval,steps,steps_to_explore,steps_to_all_pairs,coverage,pairs_found,valid_pairs,victims_confirmed,sightings,precision,recall,first_seen,confirmed_at,bumped_steps,physics_resets$'
head -1 "$dir/summary.csv" | grep -q '^arm,runs,explore_success_rate,explore_q1,explore_median,explore_q3,all_pairs_success_rate,all_pairs_q1,all_pairs_median,all_pairs_q3,all_pairs_by_half_explore,coverage_median,pairs_found_median,victims_confirmed_median,sightings,precision,recall,physics_resets$'
# One rule for every arm: pairs_found is the number of valid pairs with a first sighting; only
# the learners (rl arms) report the classifier.
awk -F, 'NR > 1 { n = 0; k = split($16, p, ";"); for (i = 1; i <= k; i++) if (p[i] !~ /:-$/) n++;
                  if (n != $10) { print "pairs_found " $10 " but " n " first sightings: " $0; bad = 1 }
                  if (($1 ~ /^rl-/) != ($12 != "")) { print "classifier columns: " $0; bad = 1 } }
         END { exit bad }' "$dir/runs.csv"
# Every arm ran both seeds; the frontier agent explored the room inside 120 steps.
for arm in rl-250 rl-500 rl-1000 random frontier rl-1000-blind; do
  test "$(grep -c "^$arm," "$dir/runs.csv")" -eq 2 || { echo "arm $arm: want 2 runs"; exit 1; }
done
awk -F, '$1=="frontier" && $7=="" {bad=1} END {exit bad}' "$dir/runs.csv" || { echo "frontier did not finish exploring"; exit 1; }
grep -q '^frontier ' "$dir.stdout" || { echo "no summary table on stdout"; cat "$dir.stdout"; exit 1; }
ls "$dir" | grep -q '\.tmp\.' && { echo "temporary files left behind"; exit 1; }
echo ok
