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
"$sar" eval --policy rl --load "$dir/a.ckpt" --max-steps 20 --sensors geometric --seed 4 --json 2>/dev/null | grep '"steps": 20' >/dev/null
"$sar" train --policy tabular --steps 20 --sensors geometric --save "$dir/t.ckpt" 2>/dev/null
"$sar" eval --policy tabular --load "$dir/t.ckpt" --max-steps 10 --sensors geometric 2>/dev/null | grep '^tabular' >/dev/null
"$sar" train --steps 4 --seed 3 --frames "$dir/frames" --every 2 2>/dev/null
test -s "$dir/frames/step_000002_rgb.png" && test -s "$dir/frames/step_000004_depth.png"
test "$(ls "$dir/frames" | wc -l)" -eq 4
ls "$dir" | grep -q '\.tmp\.' && { echo "temporary files left behind"; exit 1; }
echo ok
