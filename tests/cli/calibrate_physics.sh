#!/usr/bin/env bash
# calibrate_physics.sh SAR DIR: `sar calibrate physics` on a tiny budget writes one CSV row per
# setting; a setting equal to the reference has no error and the reference's bumps, and the
# sequences do press bumpers (they run into walls).
set -eu
sar=$1; dir=$2
rm -rf "$dir"
"$sar" calibrate physics --sequences 2 --actions 40 --accuracies 1e-3,1e-6 --out "$dir" \
  > "$dir.stdout" 2> "$dir.stderr" || { cat "$dir.stderr"; exit 1; }
csv=$dir/physics_accuracy.csv
[ "$(tail -n +2 "$csv" | wc -l)" = 2 ] || { cat "$csv"; echo "not 2 rows"; exit 1; }
# accuracy,max_step,ms_per_action,speed_vs_default,pos med,pos max,yaw med,yaw max,mismatches,
# reference_bumps,diverged,sequences_within,sequences,qualifies
awk -F, 'NR > 1 && $1 == 1e-06 {
  if ($6 != 0 || $8 != 0 || $9 != 0 || $14 != 1 || $12 != $13) { print "the reference setting differs from itself: " $0; bad = 1 }
  if ($10 < 1) { print "no action pressed a bumper: " $0; bad = 1 }
  seen = 1
} NR > 1 && $1 == 0.001 { if ($4 != "1.00") { print "the default is not speed 1: " $0; bad = 1 } }
END { if (!seen) { print "no reference row"; bad = 1 } exit bad }' "$csv"
grep -q '^fastest setting within 1 cm and 1 deg after 40 actions' "$dir.stdout" || { cat "$dir.stdout"; exit 1; }
echo ok
