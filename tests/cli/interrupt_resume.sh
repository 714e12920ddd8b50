#!/usr/bin/env bash
# A training run killed at any moment leaves its last checkpoint loadable as CKPT.partial, and
# --resume from it takes exactly the steps of the unbroken run (the same CSV rows, the same final
# checkpoint, byte for byte); SIGINT and SIGTERM finish the step, keep the CSV and a final
# checkpoint as NAME.partial beside the user's files (which stay as they were), and exit
# 130 / 143; --resume goes on. The same holds for the searcher in a search world.
set -uo pipefail
sar=$1; dir=$2
rm -rf "$dir"; mkdir -p "$dir"
fail() { echo "FAIL: $*"; exit 1; }
loads() { "$sar" eval --policy rl --load "$1" --max-steps 1 --sensors geometric >/dev/null 2>&1; }

# Checks a resumed run against the unbroken one: the resume said where it starts (in ERR), the
# resumed CSV holds the unbroken CSV's rows from there on, and the final checkpoints are equal.
# Prints the first resumed step.
#   resumed_equals WHAT UNBROKEN_CSV UNBROKEN_CKPT ERR RESUMED_CSV RESUMED_CKPT LAST_STEP
resumed_equals() {
  local what=$1 u_csv=$2 u_ckpt=$3 err=$4 r_csv=$5 r_ckpt=$6 last=$7 first
  first=$(sed -n 's/.*resuming .* at step \([0-9]*\), episode [0-9]*$/\1/p' "$err")
  test -n "$first" || fail "$what: the resume did not say where it starts: $(cat "$err")"
  tail -n +$((first + 1)) "$u_csv" | cmp -s - <(tail -n +2 "$r_csv") ||
    fail "$what: steps $first-$last of the resumed run differ from the unbroken run's"
  cmp -s "$u_ckpt" "$r_ckpt" || fail "$what: the resumed run's final checkpoint differs from the unbroken run's"
  echo "$first"
}

# Waits (up to 60 s) until a file exists.
await() { for _ in $(seq 600); do test -e "$1" && return 0; sleep 0.1; done; fail "$1 never appeared"; }

# The unbroken run the resumed ones must repeat.
steps=1500
"$sar" train --steps $steps --sensors geometric --seed 2 --save "$dir/u.ckpt" --log "$dir/u.csv" 2>/dev/null ||
  fail "the unbroken run failed"

# SIGKILL at several moments after the first checkpoint: the checkpoint must always load, and a
# resume from it must finish the run exactly as the unbroken one did.
for delay in 0 0.3 0.9; do
  rm -f "$dir/k.ckpt" "$dir/k.ckpt.partial"
  "$sar" train --steps $steps --sensors geometric --seed 2 --save "$dir/k.ckpt" --checkpoint-every 7 \
    --log "$dir/k.csv" 2>/dev/null &
  pid=$!
  await "$dir/k.ckpt.partial"
  sleep "$delay"
  kill -KILL "$pid"; wait "$pid" 2>/dev/null
  test -e "$dir/k.ckpt" && fail "a killed run must not write its --save checkpoint"
  test -e "$dir/k.ckpt.partial" || fail "no checkpoint after ${delay} s"
  loads "$dir/k.ckpt.partial" || fail "the checkpoint left by SIGKILL after ${delay} s does not load"
  test -e "$dir/k.csv" && fail "a killed run must not leave a half-written CSV in place"
  "$sar" train --steps $steps --sensors geometric --seed 2 --save "$dir/k.ckpt" --resume "$dir/k.ckpt.partial" \
    --log "$dir/r.csv" 2> "$dir/r.err" || fail "--resume after SIGKILL at ${delay} s failed"
  first=$(resumed_equals "after SIGKILL at ${delay} s" "$dir/u.csv" "$dir/u.ckpt" "$dir/r.err" \
    "$dir/r.csv" "$dir/k.ckpt" $steps) || { echo "$first"; exit 1; }
  test -e "$dir/k.ckpt.partial" && fail "after SIGKILL at ${delay} s: the run that finished left its .partial checkpoint"
  echo "SIGKILL after ${delay} s: resumed at step $first, steps $first-$steps identical to the unbroken run"
done

# The searcher in a generated search world, killed mid-episode: its memory of the episode (the
# features it saw, its goal, the searched area, the planner's obstacles) is in the checkpoint,
# so the resumed run repeats the unbroken one too.
"$sar" world generate --set search_small --seed 3002 --out "$dir/search.yaml" >/dev/null 2>&1 ||
  fail "cannot generate the search world"
search=(--policy searcher --world "$dir/search.yaml" --steps 600 --sensors geometric --seed 4)
"$sar" train "${search[@]}" --save "$dir/su.ckpt" --log "$dir/su.csv" 2>/dev/null ||
  fail "the unbroken searcher run failed"
"$sar" train "${search[@]}" --save "$dir/sk.ckpt" --checkpoint-every 11 --log "$dir/sk.csv" 2>/dev/null &
pid=$!
await "$dir/sk.ckpt.partial"
sleep 0.5
kill -KILL "$pid"; wait "$pid" 2>/dev/null
"$sar" train "${search[@]}" --save "$dir/sk.ckpt" --resume "$dir/sk.ckpt.partial" --log "$dir/sr.csv" \
  2> "$dir/sr.err" || fail "the searcher's --resume failed: $(cat "$dir/sr.err")"
grep -q "^note:" "$dir/sr.err" && fail "the searcher's resume says it differs: $(cat "$dir/sr.err")"
first=$(resumed_equals "the searcher killed" "$dir/su.csv" "$dir/su.ckpt" "$dir/sr.err" \
  "$dir/sr.csv" "$dir/sk.ckpt" 600) || { echo "$first"; exit 1; }
echo "searcher killed and resumed at step $first: steps $first-600 identical to the unbroken run"

# A checkpoint of a run in another world is refused with one line and exit status 2.
other_world="$(dirname "$0")/../../assets/worlds/two_rooms.yaml"
"$sar" train --steps $((steps + 10)) --sensors geometric --seed 2 --world "$other_world" --resume "$dir/u.ckpt" \
  2> "$dir/w.err"; rc=$?
test "$rc" -eq 2 || fail "resuming in another world: exit status $rc, want 2"
test "$(wc -l < "$dir/w.err")" -eq 1 && grep -q "^error: .*u.ckpt: the saved episode does not fit this world and config" "$dir/w.err" ||
  fail "resuming in another world: $(cat "$dir/w.err")"

# SIGINT and SIGTERM: a clean stop that replaces none of the user's files: the CSV and a final
# checkpoint are kept as .partial beside them, then --resume finishes the run.
for sig in INT TERM; do
  want=$([ "$sig" = INT ] && echo 130 || echo 143)
  echo "the user's log" > "$dir/$sig.csv"
  echo "the user's checkpoint" > "$dir/$sig.ckpt"
  "$sar" train --steps 100000 --sensors geometric --seed 3 --save "$dir/$sig.ckpt" --log "$dir/$sig.csv" \
    --checkpoint-every 50 2> "$dir/$sig.err" &
  pid=$!
  await "$dir/$sig.ckpt.partial"
  kill -"$sig" "$pid"; wait "$pid"; rc=$?
  test "$rc" -eq "$want" || fail "SIG$sig: exit status $rc, want $want"
  grep -q "interrupted (SIG$sig) after step [0-9]*; nothing was replaced: what the run wrote is in .*$sig.csv.partial, .*$sig.ckpt.partial; continue with --resume .*$sig.ckpt.partial" "$dir/$sig.err" ||
    fail "SIG$sig: no message: $(tr '\r' '\n' < "$dir/$sig.err" | tail -1)"
  test "$(cat "$dir/$sig.csv")" = "the user's log" || fail "SIG$sig: the user's log was replaced"
  test "$(cat "$dir/$sig.ckpt")" = "the user's checkpoint" || fail "SIG$sig: the user's checkpoint was replaced"
  ls "$dir" | grep -q "^$sig\..*\.tmp\." && fail "SIG$sig: a temporary file was left: $(ls "$dir")"
  step=$(sed -n "s/.*interrupted (SIG$sig) after step \([0-9]*\).*/\1/p" "$dir/$sig.err")
  test "$(($(wc -l < "$dir/$sig.csv.partial") - 1))" -eq "$step" || fail "SIG$sig: the CSV does not hold $step rows"
  test "$(tail -1 "$dir/$sig.csv.partial" | cut -d, -f1)" = "$step" || fail "SIG$sig: the CSV's last row is not step $step"
  loads "$dir/$sig.ckpt.partial" || fail "SIG$sig: the final checkpoint does not load"
  "$sar" train --steps $((step + 20)) --sensors geometric --seed 3 --save "$dir/$sig.ckpt" --resume "$dir/$sig.ckpt.partial" \
    --log "$dir/$sig.resumed.csv" 2> "$dir/$sig.resume.err" || fail "SIG$sig: --resume failed"
  grep -q "resuming .* at step $((step + 1))" "$dir/$sig.resume.err" || fail "SIG$sig: resume did not start at step $((step + 1))"
  test "$(tail -1 "$dir/$sig.resumed.csv" | cut -d, -f1)" = "$((step + 20))" || fail "SIG$sig: resumed run did not finish"
  loads "$dir/$sig.ckpt" || fail "SIG$sig: the resumed run's checkpoint does not load"
done
echo ok
