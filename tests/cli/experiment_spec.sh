#!/usr/bin/env bash
# experiment_spec.sh SAR DIR: `sar experiment run SPEC` end to end, on a small geometric spec.
#  1. The shipped paper spec (geometric, 1 seed, a short evaluation) gives `sar experiment
#     paper`'s numbers run for run; arms with train_worlds give `sar experiment generalise`'s.
#  2. A sweep writes runs.csv, the summaries, timing.csv and a figure per condition; run again,
#     it runs nothing and writes the same outputs.
#  3. An added seed runs only its runs; an arm's edited override only that arm's.
#  4. Killed with kill -9 part-way, then run again, it ends with the outputs of an unbroken sweep.
#  5. A spec naming a malformed world is refused before any run (exit 2). A run that fails as it
#     runs is recorded with its error and the others go on; the exit status is 1 and the tables
#     are .partial; fixed, the next run computes only the failed runs.
#  6. A run whose process is killed (as a crash ends it) is one failed run; retried, it completes
#     the outputs of an unbroken sweep.
#  7. Arm and condition names with commas and quotes are quoted in every table.
set -eu
sar=$1; dir=$2
here=$(cd "$(dirname "$0")" && pwd)
assets=$here/../../assets
rm -rf "$dir"; mkdir -p "$dir"; dir=$(cd "$dir" && pwd)
fail() { echo "FAIL: $*"; exit 1; }
outputs="runs.csv summary.csv summary_by_world.csv exploration_clean.png victims_misses.png"
same() {  # same A B: the outputs of two sweeps are equal (timing.csv aside)
  for f in $outputs; do cmp -s "$1/$f" "$2/$f" || fail "$f differs between $1 and $2"; done
}
planned() {  # planned LOG: "K already in ..., N to run"
  sed -n 's/.*; \([0-9]*\) already in .*, \([0-9]*\) to run .*/\1 \2/p' "$1"
}

# 1. The paper's spec against sar experiment paper.
sed -e 's/^sensors: rendered/sensors: geometric/' -e 's/^seeds: .*/seeds: {first: 3, count: 1}/' \
    -e 's/^max_steps: 1000/max_steps: 120/' -e "s|\.\./|$assets/|" \
    "$assets/experiments/paper.yaml" > "$dir/paper.yaml"
"$sar" experiment run "$dir/paper.yaml" --out "$dir/paper_spec" --jobs 2 > /dev/null 2> "$dir/paper_spec.log" ||
  { cat "$dir/paper_spec.log"; fail "the paper spec"; }
"$sar" experiment paper --sensors geometric --seeds 1 --first-seed 3 --max-steps 120 --jobs 2 \
  --out "$dir/paper_cmd" > /dev/null 2>&1 || fail "sar experiment paper"
pick() {  # pick KEY COLUMNS CSV: per row arm, KEY and COLUMNS (comma-separated names), sorted
  awk -F, -v key="$1" -v want="$2" 'NR == 1 { n = split(want, w, ","); for (i = 1; i <= NF; i++) at[$i] = i; next }
    { line = $at["arm"] "," $at[key]; for (k = 1; k <= n; k++) line = line "," $at[w[k]]; print line }' "$3" | sort
}
cols=steps,steps_to_explore,steps_to_all_pairs,coverage,pairs_found,valid_pairs,victims_confirmed,precision,recall,bumped_steps,physics_resets
diff <(pick seed "$cols" "$dir/paper_spec/runs.csv") <(pick seed "$cols" "$dir/paper_cmd/runs.csv") ||
  fail "the paper spec's runs differ from sar experiment paper's"
[ "$(pick seed "$cols" "$dir/paper_spec/runs.csv" | wc -l)" = 6 ] || fail "the paper spec has no 6 runs"

# 1b. Arms that train elsewhere than they are judged, against sar experiment generalise.
sed -e 's/^train_seeds: .*/train_seeds: [1000, 1001]/' -e 's/^test_seeds: .*/test_seeds: [2000]/' \
    -e 's/^name: small/name: tiny/' "$assets/worlds/sets/small.yaml" > "$dir/tiny.yaml"
cat > "$dir/generalise.yaml" <<EOF
name: gen
config: $assets/config/paper.yaml
sensors: geometric
seeds: [7]
max_steps: 150
arms:
  - {name: rl-paper, policy: rl, train_steps: 120, train_worlds: [$assets/worlds/paper_room.yaml]}
  - {name: rl-mix, policy: rl, train_steps: 120,
     train_worlds: [{generate: tiny.yaml, seeds: [1000, 1001]}]}
  - {name: random, policy: random}
  - {name: frontier, policy: frontier}
worlds:
  - {generate: tiny.yaml, seeds: [2000, 2000]}
  - $assets/worlds/paper_room.yaml
  - $assets/worlds/two_rooms.yaml
EOF
"$sar" experiment run "$dir/generalise.yaml" --out "$dir/gen_spec" --jobs 2 > /dev/null 2> "$dir/gen_spec.log" ||
  { cat "$dir/gen_spec.log"; fail "the generalise spec"; }
"$sar" experiment generalise --set "$dir/tiny.yaml" --seeds 1 --first-seed 7 --train-steps 120 \
  --max-steps 150 --jobs 2 --out "$dir/gen_cmd" > /dev/null 2>&1 || fail "sar experiment generalise"
cols=steps,steps_to_explore,steps_to_all_pairs,coverage,pairs_found,valid_pairs,bumped_steps,physics_resets
diff <(pick world "$cols" "$dir/gen_spec/runs.csv") <(pick world "$cols" "$dir/gen_cmd/runs.csv") ||
  fail "the generalise spec's runs differ from sar experiment generalise's"
[ "$(pick world "$cols" "$dir/gen_spec/runs.csv" | wc -l)" = 12 ] || fail "the generalise spec has no 12 runs"

# 2. A sweep, and the same sweep again.
cat > "$dir/spec.yaml" <<EOF
name: small
config: $assets/config/paper.yaml
sensors: geometric
seeds: {first: 311, count: 2}
max_steps: 100
arms:
  - {name: rl-60, policy: rl, train_steps: 60}
  - {name: random, policy: random}
  - {name: frontier, policy: frontier}
worlds:
  - $assets/worlds/paper_room.yaml
  - {generate: small, seeds: [2003, 2003]}
conditions:
  - {name: clean}
  - {name: misses, overrides: {detection.miss_rate: 0.5}}
EOF
"$sar" experiment run "$dir/spec.yaml" --out "$dir/a" --jobs 2 > "$dir/a.stdout" 2> "$dir/a.log" ||
  { cat "$dir/a.log"; fail "the sweep"; }
for f in $outputs timing.csv exploration_misses.png victims_clean.png spec.yaml; do
  [ -s "$dir/a/$f" ] || fail "missing $dir/a/$f"
done
[ "$(tail -n +2 "$dir/a/runs.csv" | wc -l)" = 24 ] || fail "runs.csv has no 24 rows"
[ "$(ls "$dir/a/runs" | wc -l)" = 24 ] || fail "not one result per run in runs/"
[ "$(ls "$dir/a/logs" | wc -l)" = 24 ] || fail "not one log per run in logs/"
awk -F, 'NR > 1 && ($9 != "ok" || $10 > 100 || $15 > $16) { print; bad = 1 } END { exit bad }' \
  "$dir/a/runs.csv" || fail "a run is not ok or out of bounds"
grep -q '^rl-60,misses,4,0,' "$dir/a/summary.csv" || { cat "$dir/a/summary.csv"; fail "summary.csv"; }
grep -q '^frontier,clean,small_2003,2,0,' "$dir/a/summary_by_world.csv" ||
  { cat "$dir/a/summary_by_world.csv"; fail "summary_by_world.csv"; }
[ "$(planned "$dir/a.log")" = "0 24" ] || { cat "$dir/a.log"; fail "the first sweep's plan"; }
cp -r "$dir/a" "$dir/a_first"
"$sar" experiment run "$dir/spec.yaml" --out "$dir/a" > /dev/null 2> "$dir/again.log" || fail "again"
[ "$(planned "$dir/again.log")" = "24 0" ] || { cat "$dir/again.log"; fail "a finished sweep ran again"; }
same "$dir/a_first" "$dir/a"

# 3. Edits: one more seed runs 12 runs; an override of frontier's reruns frontier's 8.
sed 's/count: 2/count: 3/' "$dir/spec.yaml" > "$dir/more.yaml"
"$sar" experiment run "$dir/more.yaml" --out "$dir/a" > /dev/null 2> "$dir/more.log" || fail "more"
[ "$(planned "$dir/more.log")" = "24 12" ] || { cat "$dir/more.log"; fail "an added seed"; }
sed 's/{name: frontier, policy: frontier}/{name: frontier, policy: frontier, overrides: {frontier.lookahead: 1.5}}/' \
  "$dir/more.yaml" > "$dir/edited.yaml"
"$sar" experiment run "$dir/edited.yaml" --out "$dir/a" > /dev/null 2> "$dir/edited.log" || fail "edited"
[ "$(planned "$dir/edited.log")" = "24 12" ] || { cat "$dir/edited.log"; fail "an edited arm"; }

# 4. kill -9 part-way through, then the same command again.
setsid "$sar" experiment run "$dir/spec.yaml" --out "$dir/b" --jobs 2 > /dev/null 2>&1 &
pid=$!
for _ in $(seq 1 600); do
  [ "$(ls "$dir/b/runs" 2> /dev/null | wc -l)" -ge 6 ] && break
  sleep 0.05
done
kill -9 -- -"$pid" 2> /dev/null || fail "the sweep ended before it could be killed"
wait "$pid" 2> /dev/null || true
done_before=$(ls "$dir/b/runs" | wc -l)
[ "$done_before" -lt 24 ] || fail "the sweep was killed too late to tell"
[ ! -e "$dir/b/runs.csv" ] || fail "a killed sweep wrote runs.csv"
"$sar" experiment run "$dir/spec.yaml" --out "$dir/b" --jobs 2 > /dev/null 2> "$dir/b.log" ||
  { cat "$dir/b.log"; fail "the resumed sweep"; }
resumed=$(planned "$dir/b.log")
[ "${resumed% *}" -ge 1 ] || fail "the resumed sweep kept nothing ($resumed)"
[ "$(( ${resumed% *} + ${resumed#* } ))" = 24 ] || fail "the resumed sweep's plan: $resumed"
same "$dir/a_first" "$dir/b"

# 5. A spec naming a malformed world is refused before any run starts: one line, exit 2.
cp "$assets/worlds/two_rooms.yaml" "$dir/broken.yaml"
echo "walls: not a list" >> "$dir/broken.yaml"
sed "s|  - {generate: small, seeds: \[2003, 2003\]}|  - $dir/broken.yaml|" "$dir/spec.yaml" > "$dir/broken_spec.yaml"
set +e
"$sar" experiment run "$dir/broken_spec.yaml" --out "$dir/c" --jobs 2 > /dev/null 2> "$dir/c.log"
status=$?
set -e
[ "$status" = 2 ] || { cat "$dir/c.log"; fail "a spec naming a malformed world exited with $status"; }
[ "$(wc -l < "$dir/c.log")" = 1 ] && grep -q "^error: $dir/broken_spec.yaml:[0-9]*: worlds\[1\]: $dir/broken.yaml:[0-9]*: " "$dir/c.log" ||
  { cat "$dir/c.log"; fail "the malformed world's message"; }
[ ! -e "$dir/c" ] || fail "a refused spec started its sweep"
# A run that fails as it runs (an arm whose network diverges) is recorded with its error and the
# others go on; the exit status is 1 and the tables are written as .partial; fixed, the next run
# computes only the failed runs.
sed 's/{name: rl-60, policy: rl, train_steps: 60}/{name: rl-60, policy: rl, train_steps: 60, overrides: {learning.alpha_nn: 1e308}}/' \
  "$dir/spec.yaml" > "$dir/diverging.yaml"
set +e
"$sar" experiment run "$dir/diverging.yaml" --out "$dir/c" --jobs 2 > /dev/null 2> "$dir/c.log"
status=$?
set -e
[ "$status" = 1 ] || { cat "$dir/c.log"; fail "a sweep with failed runs exited with $status"; }
grep -q "^error: 8 of 24 runs failed .*; nothing was replaced: what the run wrote is in $dir/c/\*.partial$" "$dir/c.log" ||
  { cat "$dir/c.log"; fail "the failure message"; }
[ ! -e "$dir/c/runs.csv" ] || fail "a sweep with failed runs wrote runs.csv"
[ "$(grep -c '^[0-9a-f]*,rl-60,.*,failed,' "$dir/c/runs.csv.partial")" = 8 ] || fail "the diverging arm's runs are not failed"
[ "$(grep -c ',ok,' "$dir/c/runs.csv.partial")" = 16 ] || fail "the other runs did not go on"
grep ',failed,' "$dir/c/runs.csv.partial" | head -1 | grep -q 'diverged' || fail "no error in runs.csv.partial"
"$sar" experiment run "$dir/spec.yaml" --out "$dir/c" --jobs 2 > /dev/null 2> "$dir/c2.log" ||
  { cat "$dir/c2.log"; fail "the fixed sweep"; }
[ "$(planned "$dir/c2.log")" = "16 8" ] || { cat "$dir/c2.log"; fail "the fixed sweep's plan"; }
same "$dir/a_first" "$dir/c"

# 6. A run's process killed (as a crash would end it): one failed run, the rest go on.
"$sar" experiment run "$dir/spec.yaml" --out "$dir/d" --jobs 2 > /dev/null 2> "$dir/d.log" &
sweep=$!
victim=""
for _ in $(seq 1 400); do
  victim=$(pgrep -f "experiment run-one $dir/spec.yaml" | head -1)
  [ -n "$victim" ] && break
  sleep 0.02
done
[ -n "$victim" ] || fail "no run's process to kill"
kill -9 "$victim"
set +e
wait "$sweep"
status=$?
set -e
[ "$status" = 1 ] || { cat "$dir/d.log"; fail "a sweep with a killed run exited with $status"; }
[ "$(grep -c ',failed,.*killed by signal 9' "$dir/d/runs.csv.partial")" = 1 ] ||
  { grep failed "$dir/d/runs.csv.partial"; fail "the killed run is not the one failed run"; }
"$sar" experiment run "$dir/spec.yaml" --out "$dir/d" --jobs 2 > /dev/null 2> "$dir/d2.log" ||
  { cat "$dir/d2.log"; fail "the retried sweep"; }
[ "$(planned "$dir/d2.log")" = "23 1" ] || { cat "$dir/d2.log"; fail "the retry's plan"; }
same "$dir/a_first" "$dir/d"

# 7. Names with commas and quotes are quoted as RFC 4180 says: every table reads back with its
# header's columns, and the names come back whole.
cat > "$dir/names.yaml" <<EOF
name: names
config: $assets/config/paper.yaml
sensors: geometric
seeds: [311]
max_steps: 20
arms:
  - {name: 'frontier, "fast"', policy: frontier}
worlds:
  - $assets/worlds/paper_room.yaml
conditions:
  - {name: 'clean, no faults'}
EOF
"$sar" experiment run "$dir/names.yaml" --out "$dir/n" > /dev/null 2> "$dir/n.log" ||
  { cat "$dir/n.log"; fail "the sweep with commas in its names"; }
python3 - "$dir/n" <<'PY' || fail "a table with commas in its names does not read back"
import csv, sys
for name in ["runs.csv", "summary.csv", "summary_by_world.csv", "timing.csv"]:
    rows = list(csv.reader(open(sys.argv[1] + "/" + name, newline="")))
    assert len(rows) == 2, (name, rows)
    assert len(rows[1]) == len(rows[0]), (name, rows)
    row = dict(zip(rows[0], rows[1]))
    assert row["arm"] == 'frontier, "fast"' and row["condition"] == "clean, no faults", (name, row)
PY
echo ok
