#!/usr/bin/env bash
# experiment_mpi.sh SAR MPIRUN DIR: `mpirun -n 3 sar experiment run SPEC` on one machine
# (--oversubscribe: 3 ranks on 2 cores, shared memory) writes what the single-process sweep of
# the same spec writes (timing.csv aside), with runs done on every rank; with rank 2 killed
# by kill -9 while it runs a run (mpirun --enable-recovery keeps the others going), rank 0
# takes it for dead, gives its run to another rank, and still writes the same outputs; and a
# rank stopped past the timeout and then continued is taken back and stopped at the end.
set -eu
sar=$1; mpirun=$2; dir=$3
here=$(cd "$(dirname "$0")" && pwd)
assets=$here/../../assets
rm -rf "$dir"; mkdir -p "$dir"
fail() { echo "FAIL: $*"; exit 1; }
# Open MPI refuses root without these (CI runs as root); harmless otherwise.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
outputs="runs.csv summary.csv summary_by_world.csv exploration_clean.png victims_faults.png"
same() {
  for f in $outputs; do cmp -s "$1/$f" "$2/$f" || fail "$f differs between $1 and $2"; done
}
cat > "$dir/spec.yaml" <<EOF
name: mpi
config: $assets/config/paper.yaml
sensors: geometric
seeds: {first: 321, count: 2}
max_steps: 120
arms:
  - {name: rl-80, policy: rl, train_steps: 80}
  - {name: random, policy: random}
  - {name: frontier, policy: frontier}
worlds:
  - $assets/worlds/paper_room.yaml
  - {generate: small, seeds: [2005, 2005]}
conditions:
  - {name: clean}
  - {name: faults, overrides: {detection.misclassification_rate: 0.2}}
EOF
"$sar" experiment run "$dir/spec.yaml" --out "$dir/single" --jobs 2 > /dev/null 2> "$dir/single.log" ||
  { cat "$dir/single.log"; fail "the single-process sweep"; }

"$mpirun" --oversubscribe -n 3 "$sar" experiment run "$dir/spec.yaml" --out "$dir/mpi" \
  > "$dir/mpi.stdout" 2> "$dir/mpi.log" || { cat "$dir/mpi.log"; fail "mpirun -n 3"; }
same "$dir/single" "$dir/mpi"
grep -q "24 to run on 3 ranks" "$dir/mpi.log" || { cat "$dir/mpi.log"; fail "not 3 ranks"; }
for rank in 0 1 2; do
  awk -F, -v r=$rank 'NR > 1 && $7 == r { n++ } END { exit !(n > 0) }' "$dir/mpi/timing.csv" ||
    { cat "$dir/mpi/timing.csv"; fail "rank $rank ran nothing"; }
done
[ "$(grep -c '^frontier ' "$dir/mpi.stdout")" = 2 ] || { cat "$dir/mpi.stdout"; fail "one table"; }

# rank_running N: the pid of rank N's process once it runs a run (its child is a sar too).
rank_running() {
  for _ in $(seq 1 400); do
    for p in $(pgrep -x sar); do
      tr '\0' '\n' < "/proc/$p/environ" 2> /dev/null | grep -qx "OMPI_COMM_WORLD_RANK=$1" || continue
      parent=$(ps -o ppid= -p "$p" | tr -d ' ')
      [ "$(cat "/proc/$parent/comm" 2> /dev/null)" = sar ] && continue  # a run, not the rank
      pgrep -P "$p" -x sar > /dev/null && { echo "$p"; return; }
    done
    sleep 0.05
  done
}

# Rank 2 dies while it runs a run.
"$mpirun" --oversubscribe --enable-recovery -n 3 "$sar" experiment run "$dir/spec.yaml" \
  --out "$dir/dead" --rank-timeout 5 > /dev/null 2> "$dir/dead.log" &
launcher=$!
victim=$(rank_running 2)
[ -n "$victim" ] || { kill "$launcher"; fail "rank 2 never ran a run"; }
kill -9 "$victim"
wait "$launcher" || { cat "$dir/dead.log"; fail "the sweep with a dead rank failed"; }
grep -q "warning: rank 2 fell silent" "$dir/dead.log" || { cat "$dir/dead.log"; fail "no warning"; }
same "$dir/single" "$dir/dead"

# Rank 1 stops (SIGSTOP) longer than the timeout, is taken for dead, and comes back: its late
# result is dropped if its run was done elsewhere, and it is still told to stop at the end. Twice
# the seeds, so that the sweep is still running when it comes back.
sed 's/count: 2}/count: 4}/' "$dir/spec.yaml" > "$dir/long.yaml"
"$sar" experiment run "$dir/long.yaml" --out "$dir/long_single" --jobs 2 > /dev/null 2>&1 ||
  fail "the long single-process sweep"
"$mpirun" --oversubscribe --enable-recovery -n 3 "$sar" experiment run "$dir/long.yaml" \
  --out "$dir/slow" --rank-timeout 2 > /dev/null 2> "$dir/slow.log" &
launcher=$!
slow=$(rank_running 1)
[ -n "$slow" ] || { kill "$launcher"; fail "rank 1 never ran a run"; }
kill -STOP "$slow"
sleep 4
kill -CONT "$slow"
wait "$launcher" || { cat "$dir/slow.log"; fail "the sweep with a slow rank failed"; }
grep -q "warning: rank 1 fell silent" "$dir/slow.log" || { cat "$dir/slow.log"; fail "not taken for dead"; }
grep -q "warning: rank 1 is heard from again" "$dir/slow.log" || { cat "$dir/slow.log"; fail "not back"; }
same "$dir/long_single" "$dir/slow"
echo ok
