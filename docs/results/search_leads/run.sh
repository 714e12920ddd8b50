#!/usr/bin/env bash
# run.sh SAR OUT: the lead a searcher could exploit in the search sets' held-out worlds. For each
# set and test seed, `sar eval --json` of frontier and frontier-search (geometric, agent seed 1)
# lists, per victim tag near a predictive feature, the first sightings of the feature and of the
# victim; leads.csv gathers them (one row per victim and policy). SETS="..." picks the sets.
set -euo pipefail
sar=$1; out=$2
mkdir -p "$out"
echo "set,seed,policy,victim,feature,feature_seen,victim_seen" > "$out/leads.csv.tmp"
for set in ${SETS:-search_small search_medium search_control_medium}; do
  for seed in $(seq 2000 2019); do
    "$sar" world generate --set "$set" --seed "$seed" --out "$out/world.yaml" 2>/dev/null
    for policy in frontier frontier-search; do
      "$sar" eval --policy "$policy" --world "$out/world.yaml" --sensors geometric --seed 1 \
        --max-steps 4000 --json 2>/dev/null > "$out/eval.json"
      python3 - "$out/eval.json" "$set" "$seed" "$policy" >> "$out/leads.csv.tmp" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
na = lambda v: '' if v is None else str(v)
for l in j['leads']:
    print(','.join([sys.argv[2], sys.argv[3], sys.argv[4], str(l['victim']), str(l['feature']),
                    na(l['feature_seen']), na(l['victim_seen'])]))
PY
    done
  done
done
rm -f "$out/world.yaml" "$out/eval.json"
mv "$out/leads.csv.tmp" "$out/leads.csv"
