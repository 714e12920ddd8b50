#!/usr/bin/env bash
# world_generate.sh SAR DIR: `sar world generate` writes the same bytes for the same seed and
# another world for another seed (a search set too), says in its header how to regenerate it,
# and a failing run (bad flags) leaves an existing file untouched.
set -eu
sar=$1; dir=$2
rm -rf "$dir"; mkdir -p "$dir"
"$sar" world generate --set medium --seed 11 --out "$dir/a.yaml" 2>/dev/null
"$sar" world generate --set medium --seed 11 --out "$dir/b.yaml" 2>/dev/null
"$sar" world generate --set medium --seed 12 --out "$dir/c.yaml" 2>/dev/null
cmp "$dir/a.yaml" "$dir/b.yaml" || { echo "seed 11 twice gave different files"; exit 1; }
if cmp -s "$dir/a.yaml" "$dir/c.yaml"; then echo "seeds 11 and 12 gave the same file"; exit 1; fi
grep -q '^# Regenerate with: sar world generate --set medium --seed 11 ' "$dir/a.yaml" ||
  { echo "no regenerate line in the header"; exit 1; }
"$sar" world generate --set search_medium --seed 2003 --out "$dir/s1.yaml" 2>"$dir/s1.err"
"$sar" world generate --set search_medium --seed 2003 --out "$dir/s2.yaml" 2>/dev/null
"$sar" world generate --set search_medium --seed 2004 --out "$dir/s3.yaml" 2>/dev/null
cmp "$dir/s1.yaml" "$dir/s2.yaml" || { echo "search_medium seed 2003 twice differed"; exit 1; }
if cmp -s "$dir/s1.yaml" "$dir/s3.yaml"; then echo "search seeds 2003 and 2004 agree"; exit 1; fi
grep -q '5 victim tags, 10 features)' "$dir/s1.err" || { cat "$dir/s1.err"; exit 1; }
grep -q '^  - {id: 300, .*size: 0.100, z: 0.120}  # victim$' "$dir/s1.yaml" ||
  { echo "no small victim tag 300"; exit 1; }
cp "$dir/a.yaml" "$dir/keep.yaml"
if "$sar" world generate --seed 1 --pairs 3 --valid 4 --out "$dir/a.yaml" 2>/dev/null; then
  echo "--valid 4 --pairs 3 succeeded"; exit 1
fi
cmp "$dir/a.yaml" "$dir/keep.yaml" || { echo "a failed run changed the existing file"; exit 1; }
if ls "$dir" | grep -q '\.tmp\.'; then echo "a temporary file was left behind"; exit 1; fi
echo ok
