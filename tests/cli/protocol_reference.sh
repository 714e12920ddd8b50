#!/usr/bin/env bash
# The episode protocol, end to end, against recorded outputs: fixed-seed training runs (network
# and table, two worlds, with checkpoints along the way), evaluations of every policy and a small
# `experiment paper` must give the recorded CSV rows, JSON summaries and checkpoints byte for byte
# (geometric sensors: bit-identical on any machine with these packages). First recorded before
# the protocol was restructured, so that the restructuring changed nothing; re-recorded only for
# an intended change of behaviour (last: victims by one rule, the pair slots, the geometric tag
# model calibrated on the rendered detector), which the commit that re-records says.
#
# usage: protocol_reference.sh SAR OUT_DIR [--update]   (--update rewrites tests/reference/protocol)
set -euo pipefail
sar=$1
out=$2
ref="$(cd "$(dirname "$0")/.." && pwd)/reference/protocol"
assets="$(cd "$(dirname "$0")/../.." && pwd)/assets"
rm -rf "$out"
mkdir -p "$out"
g=(--sensors geometric)

"$sar" train "${g[@]}" --steps 400 --seed 2 --save "$out/rl.ckpt" --log "$out/train_rl.csv" \
  --checkpoint-every 100 2>/dev/null
"$sar" train "${g[@]}" --policy tabular --steps 90 --seed 4 --save "$out/tabular.ckpt" \
  --log "$out/train_tabular.csv" 2>/dev/null
"$sar" train "${g[@]}" --world "$assets/worlds/two_rooms.yaml" --steps 120 --seed 8 \
  --save "$out/two_rooms.ckpt" --log "$out/train_two_rooms.csv" 2>/dev/null
"$sar" eval "${g[@]}" --policy rl --load "$out/rl.ckpt" --max-steps 120 --seed 5 \
  --out "$out/eval_rl.csv" --json >"$out/eval_rl.json" 2>/dev/null
"$sar" eval "${g[@]}" --policy random --max-steps 80 --seed 6 --out "$out/eval_random.csv" \
  --json >"$out/eval_random.json" 2>/dev/null
"$sar" eval "${g[@]}" --policy frontier --max-steps 200 --seed 7 --out "$out/eval_frontier.csv" \
  --json >"$out/eval_frontier.json" 2>/dev/null
"$sar" eval "${g[@]}" --policy tabular --load "$out/tabular.ckpt" --max-steps 60 --seed 9 \
  --out "$out/eval_tabular.csv" --json >"$out/eval_tabular.json" 2>/dev/null
"$sar" eval "${g[@]}" --world "$assets/worlds/two_rooms.yaml" --policy frontier --max-steps 150 \
  --seed 2 --out "$out/eval_two_rooms_frontier.csv" --json >"$out/eval_two_rooms_frontier.json" \
  2>/dev/null
"$sar" experiment paper "${g[@]}" --seeds 1 --first-seed 11 --max-steps 60 --jobs 2 \
  --out "$out/experiment" >/dev/null 2>&1
cp "$out/experiment/runs.csv" "$out/experiment_runs.csv"
cp "$out/experiment/summary.csv" "$out/experiment_summary.csv"
for f in "$out"/experiment/runs/*.json; do cp "$f" "$out/experiment_$(basename "$f")"; done

files=$(cd "$out" && ls ./*.csv ./*.json ./*.ckpt | sed 's|^\./||' | sort)
if [ "${3:-}" = "--update" ]; then
  rm -rf "$ref"
  mkdir -p "$ref"
  for f in $files; do
    case "$f" in
      *.ckpt) (cd "$out" && sha256sum "$f") >>"$ref/checkpoints.sha256" ;;
      *) cp "$out/$f" "$ref/$f" ;;
    esac
  done
  echo "wrote $ref"
  exit 0
fi

status=0
expected=$( (cd "$ref" && ls ./*.csv ./*.json | sed 's|^\./||'; cut -d' ' -f3 checkpoints.sha256) | sort)
if [ "$files" != "$expected" ]; then
  echo "FAIL: the outputs are not the recorded set:"
  diff <(echo "$expected") <(echo "$files") || true
  status=1
fi
for f in $files; do
  case "$f" in
    *.ckpt) continue ;;
  esac
  if ! cmp -s "$ref/$f" "$out/$f"; then
    echo "FAIL: $f differs from the recorded one; first differing lines:"
    diff "$ref/$f" "$out/$f" | head -6
    status=1
  fi
done
if ! (cd "$out" && sha256sum --quiet -c "$ref/checkpoints.sha256"); then
  echo "FAIL: a checkpoint differs from the recorded one"
  status=1
fi
[ $status = 0 ] && echo "PASS: $(echo "$files" | wc -l) outputs equal the recorded ones byte for byte"
exit $status
