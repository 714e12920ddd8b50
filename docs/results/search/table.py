#!/usr/bin/env python3
"""The tables of docs/results/search.md from a search sweep's runs.csv.

usage: table.py OUT_DIR   (a sweep's output directory: runs.csv and runs/<id>.json)
Per world group (the set a generated world came from, or the shipped world) and arm: victims
found, runs with every victim found, the median steps to all victims (a run that never found
them all counts as longer than any that did; "never" when that is the median), and that median
as a fraction of frontier-search's and frontier-features'. Then the searcher's feature
classifier, its judgements pooled per group.
"""
import csv
import glob
import json
import os
import re
import sys

ARMS = ["searcher", "searcher-blind", "frontier", "frontier-search", "frontier-features", "rl-cue"]
INF = float("inf")


def group_of(world):
    m = re.match(r"(.*)_(\d+)$", world)
    return m.group(1) if m and m.group(1).startswith("search") else world


def median(values):
    v = sorted(values)
    n = len(v)
    if n == 0:
        return None
    return v[n // 2] if n % 2 else (v[n // 2 - 1] + v[n // 2]) / 2


def cell(x):
    if x is None:
        return ""
    return "never" if x == INF else f"{x:g}"


def main(out):
    rows = [r for r in csv.DictReader(open(os.path.join(out, "runs.csv"))) if r["status"] == "ok"]
    groups = []
    for r in rows:
        g = group_of(r["world"])
        if g not in groups:
            groups.append(g)
    print("| worlds | arm | runs | victims found | all found | steps to all victims, median |"
          " ÷ frontier-search | ÷ frontier-features |")
    print("|---|---|---|---|---|---|---|---|")
    for g in groups:
        med = {}
        stats = {}
        for arm in ARMS:
            rs = [r for r in rows if r["arm"] == arm and group_of(r["world"]) == g]
            if not rs:
                continue
            steps = [int(r["steps_to_all_victims"]) if r["steps_to_all_victims"] else INF for r in rs]
            found = sum(int(r["victims_found"]) for r in rs)
            total = sum(int(r["victims"]) for r in rs)
            done = sum(1 for s in steps if s != INF)
            med[arm] = median(steps)
            stats[arm] = (len(rs), found, total, done)
        for arm in ARMS:
            if arm not in stats:
                continue
            n, found, total, done = stats[arm]
            m = med[arm]

            def ratio(base):
                b = med.get(base)
                if m is None or b is None or m == INF or b == INF:
                    return ""
                return f"{m / b:.2f}"

            print(f"| {g} | {arm} | {n} | {found}/{total} ({100 * found / total:.0f} %) | {done}/{n} |"
                  f" {cell(m)} | {ratio('frontier-search')} | {ratio('frontier-features')} |")
    print()
    print("| worlds | arm | features judged | precision | recall |")
    print("|---|---|---|---|---|")
    counts = {}
    for f in glob.glob(os.path.join(out, "runs", "*.json")):
        j = json.load(open(f))
        res = j.get("result") or {}
        fc = res.get("feature_classifier")
        if j.get("status") != "ok" or not fc:
            continue
        key = (group_of(res["world"]), res["arm"])
        c = counts.setdefault(key, [0, 0, 0, 0])
        for i, k in enumerate(["true_positives", "false_positives", "false_negatives",
                               "true_negatives"]):
            c[i] += fc[k]
    for g in groups:
        for arm in ["searcher", "searcher-blind"]:
            if (g, arm) not in counts:
                continue
            tp, fp, fn, tn = counts[(g, arm)]
            prec = f"{tp / (tp + fp):.3f}" if tp + fp else ""
            rec = f"{tp / (tp + fn):.3f}" if tp + fn else ""
            print(f"| {g} | {arm} | {tp + fp + fn + tn} | {prec} | {rec} |")


if __name__ == "__main__":
    main(sys.argv[1])
