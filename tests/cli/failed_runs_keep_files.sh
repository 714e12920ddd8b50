#!/usr/bin/env bash
# failed_runs_keep_files.sh SAR DIR: an output replaces the user's file only when the run that
# writes it succeeds. For every output flag of every subcommand (--out, --log, --save, --frames,
# --screenshot, an experiment's --out), a run that fails part-way or is interrupted leaves the
# user's file as it was, keeps what it wrote beside it as NAME.partial (frames in DIR.partial/),
# names that in its last line, and leaves no temporary file.
set -uo pipefail
sar=$1; dir=$2
rm -rf "$dir"; mkdir -p "$dir"
fail() { echo "FAIL: $*"; exit 1; }
here=$(cd "$(dirname "$0")" && pwd)
assets="$here/../../assets"

# A config whose network diverges at once (step 1) and one that diverges later (step 12 with
# seed 1): failures in the middle of a run, not bad input.
printf 'learning:\n  alpha_nn: 1e308\n' > "$dir/diverge_now.yaml"
printf 'learning:\n  alpha_nn: 10\n' > "$dir/diverge_later.yaml"
# A config under which exploration never completes, so a run goes on until it is stopped.
printf 'episode:\n  coverage_complete: 1.0\n' > "$dir/endless.yaml"

# mine FILE...: puts the user's own content in each file.
mine() { for f in "$@"; do echo "the user's $(basename "$f")" > "$f"; done; }
# untouched FILE...: each still holds the user's content.
untouched() {
  for f in "$@"; do
    test "$(cat "$f" 2>/dev/null)" = "the user's $(basename "$f")" || fail "$f was replaced or removed"
  done
}
# no_temporaries DIR: no *.tmp.<pid> left anywhere under DIR.
no_temporaries() {
  local left
  left=$(find "$1" -name '*.tmp.*')
  test -z "$left" || fail "temporary files left: $left"
}
# last_line FILE: the last line of a log (progress bars use \r).
last_line() { tr '\r' '\n' < "$1" | grep -v '^$' | tail -1; }
# await FILE: waits up to 60 s for FILE to exist.
await() { for _ in $(seq 600); do test -e "$1" && return 0; sleep 0.1; done; fail "$1 never appeared"; }

# --- train --log --save: a failure at step 1 and one at step 12 after periodic checkpoints.
mine "$dir/t.csv" "$dir/t.ckpt"
"$sar" train --steps 50 --seed 1 --sensors geometric --config "$dir/diverge_now.yaml" \
  --log "$dir/t.csv" --save "$dir/t.ckpt" 2> "$dir/t.err"; rc=$?
test "$rc" -eq 1 || fail "train diverging at step 1: exit status $rc"
untouched "$dir/t.csv" "$dir/t.ckpt"
test "$(wc -l < "$dir/t.csv.partial")" -eq 1 || fail "the log's .partial should hold the header only"
last_line "$dir/t.err" | grep -q "^error: step 1: .*; nothing was replaced: what the run wrote is in $dir/t.csv.partial$" ||
  fail "train: $(last_line "$dir/t.err")"
test -e "$dir/t.ckpt.partial" && fail "no checkpoint was due, yet one was kept"

mine "$dir/t.csv" "$dir/t.ckpt"
"$sar" train --steps 50 --seed 1 --sensors geometric --config "$dir/diverge_later.yaml" \
  --log "$dir/t.csv" --save "$dir/t.ckpt" --checkpoint-every 5 2> "$dir/t.err"; rc=$?
test "$rc" -eq 1 || fail "train diverging later: exit status $rc"
untouched "$dir/t.csv" "$dir/t.ckpt"
step=$(last_line "$dir/t.err" | sed -n 's/^error: step \([0-9]*\): .*/\1/p')
test -n "$step" && test "$step" -gt 5 || fail "the run was meant to fail after a checkpoint: $(last_line "$dir/t.err")"
test "$(tail -1 "$dir/t.csv.partial" | cut -d, -f1)" = "$((step - 1))" || fail "the log's .partial does not end at step $((step - 1))"
last_line "$dir/t.err" | grep -q "nothing was replaced: what the run wrote is in $dir/t.csv.partial, $dir/t.ckpt.partial$" ||
  fail "train: $(last_line "$dir/t.err")"
"$sar" eval --policy rl --load "$dir/t.ckpt.partial" --max-steps 1 --sensors geometric > /dev/null 2>&1 ||
  fail "the last periodic checkpoint does not load"
no_temporaries "$dir"

# --- train --frames: a rendered run that fails at its 12th step keeps its frames apart.
mkdir -p "$dir/frames"
mine "$dir/frames/step_000001_rgb.png" "$dir/frames/notes.txt"
"$sar" train --steps 50 --seed 1 --sensors rendered --config "$dir/diverge_later.yaml" \
  --frames "$dir/frames" --every 1 2> "$dir/f.err"; rc=$?
test "$rc" -eq 1 || fail "train --frames: exit status $rc: $(last_line "$dir/f.err")"
untouched "$dir/frames/step_000001_rgb.png" "$dir/frames/notes.txt"
test "$(ls "$dir/frames" | wc -l)" -eq 2 || fail "frames of the failed run reached $dir/frames: $(ls "$dir/frames")"
test -s "$dir/frames.partial/step_000001_rgb.png" || fail "the failed run's frames were not kept in $dir/frames.partial"
last_line "$dir/f.err" | grep -q "nothing was replaced: what the run wrote is in $dir/frames.partial/$" ||
  fail "train --frames: $(last_line "$dir/f.err")"
# ... and one that succeeds puts its frames in place and removes the staging directory.
rm -rf "$dir/frames.partial"
"$sar" train --steps 2 --seed 1 --sensors rendered --frames "$dir/frames" --every 1 2> /dev/null ||
  fail "train --frames failed"
test "$(head -c 4 "$dir/frames/step_000001_rgb.png" | tail -c 3)" = "PNG" ||
  fail "a run that succeeded did not replace its frame"
test -s "$dir/frames/step_000002_depth.png" || fail "no frame 2"
untouched "$dir/frames/notes.txt"
test -e "$dir/frames.partial" && fail "the staging directory of a run that succeeded is left"
no_temporaries "$dir"

# --- eval --out: a failure at step 1, and SIGINT / SIGTERM in the middle of an episode.
mine "$dir/e.csv"
"$sar" eval --policy rl --max-steps 30 --seed 1 --sensors geometric --config "$dir/diverge_now.yaml" \
  --out "$dir/e.csv" 2> "$dir/e.err"; rc=$?
test "$rc" -eq 1 || fail "eval diverging: exit status $rc"
untouched "$dir/e.csv"
test -s "$dir/e.csv.partial" || fail "eval kept nothing of its rows"
last_line "$dir/e.err" | grep -q "nothing was replaced: what the run wrote is in $dir/e.csv.partial$" ||
  fail "eval: $(last_line "$dir/e.err")"
for sig in INT TERM; do
  want=$([ "$sig" = INT ] && echo 130 || echo 143)
  mine "$dir/e.csv"; rm -f "$dir/e.csv.partial"
  "$sar" eval --policy random --max-steps 1000000 --seed 1 --sensors geometric \
    --config "$dir/endless.yaml" --out "$dir/e.csv" 2> "$dir/e.err" &
  pid=$!
  sleep 1
  kill -"$sig" "$pid"; wait "$pid"; rc=$?
  test "$rc" -eq "$want" || fail "eval SIG$sig: exit status $rc"
  untouched "$dir/e.csv"
  last_line "$dir/e.err" | grep -q "^interrupted (SIG$sig) after step [0-9]*; nothing was replaced: what the run wrote is in $dir/e.csv.partial$" ||
    fail "eval SIG$sig: $(last_line "$dir/e.err")"
  rows=$(sed -n "s/^interrupted (SIG$sig) after step \([0-9]*\).*/\1/p" <(last_line "$dir/e.err"))
  test "$(($(wc -l < "$dir/e.csv.partial") - 1))" -eq "$rows" || fail "eval SIG$sig: the .partial does not hold $rows rows"
  no_temporaries "$dir"
done

# --- render --out: a bad pose fails before drawing, a signal while drawing leaves no temporary.
mine "$dir/r.png"
"$sar" render --pose 0,0,0 --out "$dir/r.png" 2> /dev/null && fail "a pose inside the box rendered"
untouched "$dir/r.png"
"$sar" render --view overview --width 4096 --height 4096 --out "$dir/r.png" 2> "$dir/r.err" &
pid=$!
sleep 0.3
kill -TERM "$pid"; wait "$pid"; rc=$?
if [ "$rc" -eq 0 ]; then
  test "$(head -c 4 "$dir/r.png" | tail -c 3)" = "PNG" || fail "render finished but wrote no PNG"
else
  test "$rc" -eq 143 || fail "render SIGTERM: exit status $rc"
  untouched "$dir/r.png"
  grep -q "^interrupted (SIGTERM)$" "$dir/r.err" || fail "render SIGTERM: $(cat "$dir/r.err")"
fi
no_temporaries "$dir"

# --- demo --out: SIGTERM while it draws leaves the earlier demo's frames and keeps its own.
mkdir -p "$dir/demo/frames"
mine "$dir/demo/frames/000_rgb.png"
"$sar" demo --out "$dir/demo" --frames 200 2> "$dir/d.err" &
pid=$!
await "$dir/demo/frames.partial/000_overview.png"
kill -TERM "$pid"; wait "$pid"; rc=$?
test "$rc" -eq 143 || fail "demo SIGTERM: exit status $rc"
untouched "$dir/demo/frames/000_rgb.png"
test "$(ls "$dir/demo/frames")" = "000_rgb.png" || fail "the interrupted demo's frames reached its directory"
grep -q "^interrupted (SIGTERM); nothing was replaced: what the run wrote is in $dir/demo/frames.partial$" "$dir/d.err" ||
  fail "demo SIGTERM: $(last_line "$dir/d.err")"
no_temporaries "$dir"

# --- gui --headless --screenshot: a run that fails leaves the old screenshot.
mine "$dir/g.png"
env -u DISPLAY "$sar" gui --headless --steps 5 --sensors geometric --config "$dir/diverge_now.yaml" \
  --screenshot "$dir/g.png" 2> "$dir/g.err"; rc=$?
test "$rc" -eq 1 || fail "gui diverging: exit status $rc: $(last_line "$dir/g.err")"
untouched "$dir/g.png"
no_temporaries "$dir"

# --- world generate --out: parameters that cannot make a world leave the old file.
mine "$dir/w.yaml"
"$sar" world generate --seed 1 --size 6x6 --rooms 20 --out "$dir/w.yaml" 2> /dev/null &&
  fail "20 rooms in 6x6 m generated"
untouched "$dir/w.yaml"

# --- experiment run --out: runs that fail leave the tables of the sweep before them.
cat > "$dir/spec.yaml" <<EOF
name: keep
config: $assets/config/paper.yaml
sensors: geometric
seeds: [1]
max_steps: 20
arms:
  - {name: frontier, policy: frontier}
  - {name: rl-5, policy: rl, train_steps: 5, overrides: {learning.alpha_nn: 1e308}}
worlds:
  - $assets/worlds/paper_room.yaml
EOF
mkdir -p "$dir/sweep"
mine "$dir/sweep/runs.csv" "$dir/sweep/summary.csv" "$dir/sweep/spec.yaml"
"$sar" experiment run "$dir/spec.yaml" --out "$dir/sweep" --jobs 1 > /dev/null 2> "$dir/s.err"; rc=$?
test "$rc" -eq 1 || fail "experiment run with a failing arm: exit status $rc: $(last_line "$dir/s.err")"
untouched "$dir/sweep/runs.csv" "$dir/sweep/summary.csv" "$dir/sweep/spec.yaml"
grep -q "^frontier,.*,ok," <(cut -d, -f2- "$dir/sweep/runs.csv.partial") || fail "runs.csv.partial lacks the run that succeeded"
grep -q ",failed," "$dir/sweep/runs.csv.partial" || fail "runs.csv.partial lacks the failed run"
test -s "$dir/sweep/spec.yaml.partial" || fail "the sweep's spec was not kept beside its tables"
last_line "$dir/s.err" | grep -q "^error: 1 of 2 runs failed .*; nothing was replaced: what the run wrote is in $dir/sweep/\*.partial$" ||
  fail "experiment run: $(last_line "$dir/s.err")"
no_temporaries "$dir"

# --- experiment paper --out: failed workers write no tables over the earlier ones.
mkdir -p "$dir/paper"
mine "$dir/paper/runs.csv" "$dir/paper/summary.csv"
"$sar" experiment paper --seeds 1 --sensors geometric --max-steps 10 --jobs 2 \
  --config "$dir/diverge_now.yaml" --out "$dir/paper" > /dev/null 2> "$dir/p.err"; rc=$?
test "$rc" -eq 1 || fail "experiment paper diverging: exit status $rc: $(last_line "$dir/p.err")"
untouched "$dir/paper/runs.csv" "$dir/paper/summary.csv"
no_temporaries "$dir"

# --- experiment generalise / noise --out: the same for the other presets.
for preset in generalise noise; do
  mkdir -p "$dir/$preset"
  mine "$dir/$preset/runs.csv" "$dir/$preset/summary.csv"
  if [ "$preset" = generalise ]; then
    args=(--set small --worlds 1 --seeds 1 --train-steps 20 --max-steps 10)
  else
    args=(--seeds 1 --levels clean --max-steps 10)
  fi
  "$sar" experiment "$preset" "${args[@]}" --jobs 2 --config "$dir/diverge_now.yaml" \
    --out "$dir/$preset" > /dev/null 2> "$dir/$preset.err"; rc=$?
  test "$rc" -eq 1 || fail "experiment $preset diverging: exit status $rc: $(last_line "$dir/$preset.err")"
  untouched "$dir/$preset/runs.csv" "$dir/$preset/summary.csv"
  no_temporaries "$dir"
done

# --- calibrate physics|detector --out: SIGTERM in the middle leaves the old table.
for what in "physics physics_accuracy.csv --sequences 50" "detector detector_rates.csv --trials 1000"; do
  read -r kind table flag count <<< "$what"
  mkdir -p "$dir/cal_$kind"
  mine "$dir/cal_$kind/$table"
  "$sar" calibrate "$kind" --out "$dir/cal_$kind" "$flag" "$count" 2> "$dir/cal_$kind.err" &
  pid=$!
  sleep 1.5
  kill -TERM "$pid"; wait "$pid"; rc=$?
  test "$rc" -eq 143 || fail "calibrate $kind SIGTERM: exit status $rc"
  untouched "$dir/cal_$kind/$table"
  no_temporaries "$dir"
done
echo ok
