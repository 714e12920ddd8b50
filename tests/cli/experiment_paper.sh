#!/usr/bin/env bash
# sar experiment paper runs end to end on two seeds (geometric, short evaluations) and writes
# every file it promises, with one row per run.
set -euo pipefail
sar=$1; dir=$2
rm -rf "$dir"; mkdir -p "$(dirname "$dir")"
"$sar" experiment paper --seeds 2 --sensors geometric --max-steps 120 --jobs 2 --out "$dir" > "$dir.stdout" 2> "$dir.stderr"
for f in runs.csv summary.csv exploration.png victims.png costmap_rl-250.png costmap_rl-500.png \
         costmap_rl-1000.png costmap_random.png costmap_frontier.png; do
  test -s "$dir/$f" || { echo "missing $f"; exit 1; }
done
test "$(wc -l < "$dir/runs.csv")" -eq 11 || { echo "runs.csv: want 10 runs"; cat "$dir/runs.csv"; exit 1; }
test "$(wc -l < "$dir/summary.csv")" -eq 6 || { echo "summary.csv: want 5 arms"; exit 1; }
head -1 "$dir/runs.csv" | grep -q '^arm,seed,train_steps,sensors,learning_during_eval,steps,steps_to_explore,steps_to_victims,coverage,victims,valid_pairs,bumped_steps,physics_resets$'
# Every arm ran both seeds; the frontier agent explored the room inside 120 steps.
for arm in rl-250 rl-500 rl-1000 random frontier; do
  test "$(grep -c "^$arm," "$dir/runs.csv")" -eq 2 || { echo "arm $arm: want 2 runs"; exit 1; }
done
awk -F, '$1=="frontier" && $7=="" {bad=1} END {exit bad}' "$dir/runs.csv" || { echo "frontier did not finish exploring"; exit 1; }
grep -q '^frontier ' "$dir.stdout" || { echo "no summary table on stdout"; cat "$dir.stdout"; exit 1; }
ls "$dir" | grep -q '\.tmp\.' && { echo "temporary files left behind"; exit 1; }
echo ok
