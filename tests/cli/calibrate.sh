#!/usr/bin/env bash
# calibrate.sh SAR DIR: `sar calibrate detector` on a small grid — the CSV parses back, has one
# row per (level, motion, distance, angle), detects near head-on tags in still clean frames and
# fewer in a fast turn at level high; the geometric backend then draws on it (detection.rate_table)
# in an evaluation at that level.
set -eu
sar=$1; dir=$2
rm -rf "$dir"
"$sar" calibrate detector --levels clean,high --distances 1,3 --angles 0,60 --trials 6 --seed 5 \
  --out "$dir" 2> "$dir.stderr" || { cat "$dir.stderr"; exit 1; }
csv=$dir/detector_rates.csv
for f in detector_rates.csv detector_rates_clean.png detector_rates_high.png; do
  [ -s "$dir/$f" ] || { echo "missing $dir/$f"; exit 1; }
done
rows=$(tail -n +2 "$csv" | wc -l)
[ "$rows" = 24 ] || { echo "$csv has $rows rows, expected 2 x 3 x 2 x 2 = 24"; exit 1; }
grep -q '^clean,still,1,0,0.5,6,6,1$' "$csv" || { cat "$csv"; exit 1; }
# A turn at 1 rad/s with high's 33 ms exposure smears 3 m tags beyond decoding.
awk -F, '$1 == "high" && $2 == "turn" && $3 == 3 && $4 == 0 { if ($7 >= 6) { print "turn: " $0; bad = 1 } ; seen = 1 }
         END { if (!seen) { print "no high turn row"; bad = 1 } ; exit bad }' "$csv"
cfg=$dir/high.yaml
printf 'kinect:\n  rgb:\n    level: high\ndetection:\n  rate_table: %s\n' "$csv" > "$cfg"
"$sar" eval --policy random --sensors geometric --config "$cfg" --max-steps 20 --seed 3 \
  --out "$dir/eval.csv" > /dev/null 2> "$dir.eval.stderr" || { cat "$dir.eval.stderr"; exit 1; }
[ -s "$dir/eval.csv" ] || { echo "no eval csv"; exit 1; }
echo ok
