#!/usr/bin/env bash
# A training run killed at any moment leaves its last checkpoint loadable; SIGINT and SIGTERM
# finish the step, write a final checkpoint and the CSV, and exit 130 / 143; --resume goes on.
set -uo pipefail
sar=$1; dir=$2
rm -rf "$dir"; mkdir -p "$dir"
fail() { echo "FAIL: $*"; exit 1; }
loads() { "$sar" eval --policy rl --load "$1" --max-steps 1 --sensors geometric >/dev/null 2>&1; }

# Waits (up to 60 s) until a file exists.
await() { for _ in $(seq 600); do test -e "$1" && return 0; sleep 0.1; done; fail "$1 never appeared"; }

# SIGKILL at several moments after the first checkpoint: the checkpoint must always load.
for delay in 0 0.3 0.9; do
  rm -f "$dir/k.ckpt"
  "$sar" train --steps 100000 --sensors geometric --seed 2 --save "$dir/k.ckpt" --checkpoint-every 7 \
    --log "$dir/k.csv" 2>/dev/null &
  pid=$!
  await "$dir/k.ckpt"
  sleep "$delay"
  kill -KILL "$pid"; wait "$pid" 2>/dev/null
  test -e "$dir/k.ckpt" || fail "no checkpoint after ${delay} s"
  loads "$dir/k.ckpt" || fail "the checkpoint left by SIGKILL after ${delay} s does not load"
  test -e "$dir/k.csv" && fail "a killed run must not leave a half-written CSV in place"
done

# SIGINT and SIGTERM: a clean stop with a final checkpoint, then --resume finishes the run.
for sig in INT TERM; do
  want=$([ "$sig" = INT ] && echo 130 || echo 143)
  "$sar" train --steps 100000 --sensors geometric --seed 3 --save "$dir/$sig.ckpt" --log "$dir/$sig.csv" \
    --checkpoint-every 50 2> "$dir/$sig.err" &
  pid=$!
  await "$dir/$sig.ckpt"
  kill -"$sig" "$pid"; wait "$pid"; rc=$?
  test "$rc" -eq "$want" || fail "SIG$sig: exit status $rc, want $want"
  grep -q "interrupted (SIG$sig) after step [0-9]*, checkpoint saved" "$dir/$sig.err" || fail "SIG$sig: no message"
  step=$(sed -n "s/.*interrupted (SIG$sig) after step \([0-9]*\).*/\1/p" "$dir/$sig.err")
  test "$(($(wc -l < "$dir/$sig.csv") - 1))" -eq "$step" || fail "SIG$sig: the CSV does not hold $step rows"
  test "$(tail -1 "$dir/$sig.csv" | cut -d, -f1)" = "$step" || fail "SIG$sig: the CSV's last row is not step $step"
  loads "$dir/$sig.ckpt" || fail "SIG$sig: the final checkpoint does not load"
  "$sar" train --steps $((step + 20)) --sensors geometric --seed 3 --save "$dir/$sig.ckpt" --resume "$dir/$sig.ckpt" \
    --log "$dir/$sig.resumed.csv" 2> "$dir/$sig.resume.err" || fail "SIG$sig: --resume failed"
  grep -q "resuming .* at step $((step + 1))" "$dir/$sig.resume.err" || fail "SIG$sig: resume did not start at step $((step + 1))"
  test "$(tail -1 "$dir/$sig.resumed.csv" | cut -d, -f1)" = "$((step + 20))" || fail "SIG$sig: resumed run did not finish"
done
echo ok
