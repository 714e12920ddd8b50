#!/usr/bin/env bash
# sar train writes a checkpoint and a CSV; --resume continues it; sar eval loads it.
set -euo pipefail
sar=$1; dir=$2
rm -rf "$dir"; mkdir -p "$dir"
"$sar" train --steps 30 --sensors geometric --seed 3 --save "$dir/a.ckpt" --log "$dir/a.csv" --checkpoint-every 10 2>/dev/null
test -s "$dir/a.ckpt"
test "$(wc -l < "$dir/a.csv")" -eq 31
head -1 "$dir/a.csv" | grep -q '^step,episode,action,tau,r_collision,r_exploration,r_victim,reward,q,victim_output,coverage,pairs_found,pairs_in_view,x,y,yaw,bump_left,bump_front,bump_right,frames$'
"$sar" train --steps 50 --sensors geometric --seed 3 --save "$dir/a.ckpt" --resume "$dir/a.ckpt" --log "$dir/b.csv" 2>&1 | grep 'resuming .* at step 31' >/dev/null
test "$(tail -1 "$dir/b.csv" | cut -d, -f1)" = 50
"$sar" eval --policy rl --load "$dir/a.ckpt" --max-steps 20 --sensors geometric --seed 4 --json > "$dir/rl.json" 2>/dev/null
grep -q '"steps": 20' "$dir/rl.json"
# Victims by one rule: pairs found for every agent; the classifier only for the RL agent.
for key in '"pairs_found": ' '"steps_to_all_pairs": ' '"victims_confirmed": [0-9]' '"recall": ' '"first_seen": ' '"confirmed_at": '; do
  grep -q "$key" "$dir/rl.json" || { echo "eval --json of rl lacks $key"; cat "$dir/rl.json"; exit 1; }
done
"$sar" eval --policy frontier --max-steps 20 --sensors geometric --json > "$dir/frontier.json" 2>/dev/null
grep -q '"classifier": null' "$dir/frontier.json" && grep -q '"victims_confirmed": null' "$dir/frontier.json" && grep -q '"pairs_found": ' "$dir/frontier.json" \
  || { echo "frontier: want pairs_found and no classifier"; cat "$dir/frontier.json"; exit 1; }
"$sar" train --policy tabular --steps 20 --sensors geometric --save "$dir/t.ckpt" 2>/dev/null
"$sar" eval --policy tabular --load "$dir/t.ckpt" --max-steps 10 --sensors geometric 2>/dev/null | grep '^tabular' >/dev/null
"$sar" train --steps 4 --seed 3 --frames "$dir/frames" --every 2 2>/dev/null
test -s "$dir/frames/step_000002_rgb.png" && test -s "$dir/frames/step_000004_depth.png"
test "$(ls "$dir/frames" | wc -l)" -eq 4
ls "$dir" | grep -q '\.tmp\.' && { echo "temporary files left behind"; exit 1; }
echo ok
