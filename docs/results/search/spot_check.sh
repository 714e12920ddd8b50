#!/usr/bin/env bash
# The rendered spot check of docs/results/search.md: the searcher (a checkpoint trained by
# assets/experiments/search.yaml, DIR/agents/<id>.ckpt), frontier-search and frontier-features
# evaluated with `sar eval` in a few held-out worlds, once with each sensor backend (same seed,
# same checkpoint), so that only the sensing differs.
#   docs/results/search/spot_check.sh SAR SEARCHER_CKPT OUT_CSV [SET:SEED ...]
set -euo pipefail
if [ $# -lt 3 ]; then
  echo "usage: $0 SAR SEARCHER_CKPT OUT_CSV [SET:SEED ...]" >&2
  exit 2
fi
sar=$1 ckpt=$2 out=$3
shift 3
worlds=("$@")
[ ${#worlds[@]} -gt 0 ] || worlds=(search_small:2000 search_small:2001 search_small:2002
                                  search_medium:2000 search_medium:2001)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "world,arm,sensors,steps,victims_found,victims,steps_to_all_victims,coverage" > "$tmp/out.csv"
for w in "${worlds[@]}"; do
  set_name=${w%%:*} seed=${w##*:}
  "$sar" world generate --set "$set_name" --seed "$seed" --out "$tmp/world.yaml" > /dev/null
  for arm in searcher frontier-search frontier-features; do
    load=()
    [ "$arm" = searcher ] && load=(--load "$ckpt")
    for sensors in geometric rendered; do
      "$sar" eval --world "$tmp/world.yaml" --sensors "$sensors" --policy "$arm" "${load[@]}" \
        --max-steps 4000 --json 2> /dev/null > "$tmp/run.json"
      python3 - "$tmp/run.json" "${set_name}_$seed" "$arm" "$sensors" >> "$tmp/out.csv" <<'EOF'
import json, sys
d = json.load(open(sys.argv[1]))
at = d["steps_to_all_pairs"]
print(",".join([sys.argv[2], sys.argv[3], sys.argv[4], str(d["steps"]), str(d["pairs_found"]),
                str(d["valid_pairs"]), "" if at is None else str(at), "%.4f" % d["coverage"]]))
EOF
    done
  done
done
mv "$tmp/out.csv" "$out"
echo "wrote $out"
