#!/usr/bin/env bash
# calibrate_physics.sh SAR DIR: `sar calibrate physics` on a tiny budget writes one CSV row per
# setting, for each integrator asked for; a setting equal to the reference has no error and the
# reference's bumps, the sequences do press bumpers (they run into walls), and another
# integrator really is another integrator (its trajectory differs from RK3's).
set -eu
sar=$1; dir=$2
rm -rf "$dir"
"$sar" calibrate physics --sequences 2 --actions 40 --accuracies 1e-3,1e-6 --integrators rk3,euler2 \
  --out "$dir" > "$dir.stdout" 2> "$dir.stderr" || { cat "$dir.stderr"; exit 1; }
csv=$dir/physics_accuracy.csv
[ "$(tail -n +2 "$csv" | wc -l)" = 4 ] || { cat "$csv"; echo "not 4 rows"; exit 1; }
# integrator,accuracy,max_step,ms_per_action,speed_vs_default,pos med,pos max,yaw med,yaw max,
# mismatches,reference_bumps,diverged,sequences_within,sequences,qualifies
awk -F, 'NR > 1 && $1 == "rk3" && $2 == 1e-06 {
  if ($7 != 0 || $9 != 0 || $10 != 0 || $15 != 1 || $13 != $14) { print "the reference setting differs from itself: " $0; bad = 1 }
  if ($11 < 1) { print "no action pressed a bumper: " $0; bad = 1 }
  seen = 1
} NR > 1 && $1 == "rk3" && $2 == 0.001 { if ($5 != "1.00") { print "the default is not speed 1: " $0; bad = 1 } }
NR > 1 && $1 == "euler2" && $2 == 0.001 { if ($7 == 0) { print "euler2 drives exactly as the reference: " $0; bad = 1 } euler = 1 }
END { if (!seen) { print "no reference row"; bad = 1 } if (!euler) { print "no euler2 row"; bad = 1 } exit bad }' "$csv"
grep -q '^fastest setting within 1 cm and 1 deg after 40 actions' "$dir.stdout" || { cat "$dir.stdout"; exit 1; }
echo ok
