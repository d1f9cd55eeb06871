#!/usr/bin/env python3
"""Per-fold tables and cross-validated choices from grabcut3d_eval's cases.csv files.

usage: cross_validate.py [--baseline METHOD] [--choose M1,M2,...] [--prompt box] CASES.csv...

Folds by the scene's category (docs/evaluation.md, "Cross-validation"):
  osd learnN: boxes-a (0-8), boxes-b (9-16), stacked (17-24), occluded (25-32), cylindric (33-44);
  osd testN: test (reported apart, never used to choose);
  psb model N: the category (N - 1) // 20 of the Princeton benchmark, grouped in 5 folds;
  synthetic seedN: the seed.
Prints, for each method, its mean IoU per fold (and overall), the number of cases below 0.6,
and with --baseline the difference per fold: an idea pays when it is ahead in every fold.
With --choose, leave-one-fold-out selection among the listed methods: for each fold the method
with the best mean IoU on the other folds is scored on the held-out fold.
With --prompt jitter, the mean |IoU(jitter) - IoU(box)| per fold (the jitter's stability).
"""
import argparse
import csv
import re
import statistics
import sys
from collections import defaultdict


def fold_of(scene, split):
    m = re.fullmatch(r"learn(\d+)", scene)
    if m:
        n = int(m.group(1))
        if n <= 8:
            return "boxes-a"
        if n <= 16:
            return "boxes-b"
        if n <= 24:
            return "stacked"
        if n <= 32:
            return "occluded"
        return "cylindric"
    m = re.fullmatch(r"(\d+)", scene)
    if m:  # a PSB model: its category, folded into 5 groups of categories
        return "psb-fold%d" % (((int(m.group(1)) - 1) // 20) % 5)
    if re.fullmatch(r"test\d+", scene) or split == "test":
        return "test"
    return scene


FOLD_ORDER = ["boxes-a", "boxes-b", "stacked", "occluded", "cylindric"]


def read_rows(paths):
    rows = []
    for path in paths:
        with open(path, newline="") as f:
            for r in csv.DictReader(f):
                r["iou"] = float(r["iou"])
                r["fold"] = fold_of(r["scene"], r["split"])
                rows.append(r)
    return rows


def folds_in(rows):
    present = sorted({r["fold"] for r in rows})
    ordered = [f for f in FOLD_ORDER if f in present]
    return ordered + [f for f in present if f not in ordered]


def table(rows, prompt):
    """{method: {fold: [iou...]}} for the given prompt (jitter: any jitterN)."""
    by = defaultdict(lambda: defaultdict(list))
    for r in rows:
        if prompt == "jitter" and r["prompt"].startswith("jitter") or r["prompt"] == prompt:
            by[r["method"]][r["fold"]].append(r["iou"])
    return by


def jitter_deltas(rows):
    box = {(r["method"], r["scene"], r["object"]): r["iou"] for r in rows if r["prompt"] == "box"}
    by = defaultdict(lambda: defaultdict(list))
    for r in rows:
        key = (r["method"], r["scene"], r["object"])
        if r["prompt"].startswith("jitter") and key in box:
            by[r["method"]][r["fold"]].append(abs(r["iou"] - box[key]))
    return by


def mean(values):
    return sum(values) / len(values) if values else float("nan")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("cases", nargs="+")
    parser.add_argument("--baseline")
    parser.add_argument("--choose")
    parser.add_argument("--prompt", default="box")
    args = parser.parse_args()
    rows = read_rows(args.cases)
    if not rows:
        sys.exit("cross_validate: no rows in " + ", ".join(args.cases))
    folds = folds_in(rows)
    learn_folds = [f for f in folds if f != "test"]
    by = jitter_deltas(rows) if args.prompt == "jitter" else table(rows, args.prompt)
    what = "mean |dIoU| of the jitters" if args.prompt == "jitter" else "mean IoU"
    print("%s per fold (prompt %s; cases below 0.6 in brackets)\n" % (what, args.prompt))
    print("| method | " + " | ".join(folds) + " | learn | learn median |")
    print("|---" * (len(folds) + 3) + "|")
    for method in sorted(by):
        cells = []
        for f in folds:
            v = by[method].get(f, [])
            low = sum(1 for x in v if x < 0.6) if args.prompt != "jitter" else 0
            cells.append("%.3f" % mean(v) + (" (%d)" % low if low else "") if v else "–")
        learn = [x for f in learn_folds for x in by[method].get(f, [])]
        median = statistics.median(learn) if learn else float("nan")
        print("| %s | %s | %.3f | %.3f |" % (method, " | ".join(cells), mean(learn), median))
    if args.baseline:
        if args.baseline not in by:
            sys.exit("cross_validate: no method " + args.baseline)
        print("\nagainst %s, per learn fold (+: ahead; an idea pays when ahead in every fold)\n"
              % args.baseline)
        sign = -1 if args.prompt == "jitter" else 1
        for method in sorted(by):
            if method == args.baseline:
                continue
            diffs = [sign * (mean(by[method].get(f, [])) - mean(by[args.baseline].get(f, [])))
                     for f in learn_folds]
            every = all(d > 0 for d in diffs)
            never_worse = all(d >= -0.0005 for d in diffs)
            print("- %s: %s %s" % (method, " ".join("%+.3f" % d for d in diffs),
                                   "PAYS IN EVERY FOLD" if every else
                                   ("never worse" if never_worse else "")))
    if args.choose:
        candidates = args.choose.split(",")
        missing = [c for c in candidates if c not in by]
        if missing:
            sys.exit("cross_validate: no method " + ", ".join(missing))
        print("\nleave-one-fold-out choice among %s\n" % ", ".join(candidates))
        held_out = []
        for f in learn_folds:
            others = [g for g in learn_folds if g != f]

            def score(c):
                s = mean([x for g in others for x in by[c].get(g, [])])
                return -s if args.prompt == "jitter" else s

            best = max(candidates, key=score)
            v = by[best].get(f, [])
            held_out += v
            print("- fold %s: chose %s, held-out mean %.3f" % (f, best, mean(v)))
        print("- cross-validated mean %.3f, median %.3f, below 0.6: %d of %d"
              % (mean(held_out), statistics.median(held_out),
                 sum(1 for x in held_out if x < 0.6), len(held_out)))


if __name__ == "__main__":
    main()
