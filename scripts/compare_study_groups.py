#!/usr/bin/env python3
"""The groups two study reports share, side by side (issue 15, docs/study.md).

    scripts/compare_study_groups.py REPORT_A REPORT_B [--label-a A] [--label-b B]

REPORT_A and REPORT_B are folders written by `malt validate --study-report`
(their groups.csv). Prints a Markdown table of k for each group both hold,
for the unmodified and the modified model, and |k - 1| over those groups
(mean ± sample std), e.g. the same groups at two Young's moduli.
"""
import argparse
import csv
import os
import statistics
import sys


def groups(report):
    path = os.path.join(report, "groups.csv")
    try:
        with open(path, newline="") as f:
            return {(r["group"], r["variant"]): float(r["k"]) for r in csv.DictReader(f)}
    except (OSError, KeyError, ValueError) as e:
        sys.exit(f"{path}: {e}")


def spread(values):
    if not values:
        return "-"
    std = statistics.stdev(values) if len(values) > 1 else float("nan")
    return f"{statistics.mean(values):.3f} ± {std:.3f}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("report_a")
    ap.add_argument("report_b")
    ap.add_argument("--label-a", default="A")
    ap.add_argument("--label-b", default="B")
    args = ap.parse_args()
    a, b = groups(args.report_a), groups(args.report_b)
    names = sorted({g for g, _ in a} & {g for g, _ in b})
    if not names:
        sys.exit("the two reports share no group")
    la, lb = args.label_a, args.label_b
    print(f"| group | unmodified k, {la} | {lb} | modified k, {la} | {lb} |")
    print("|---|---:|---:|---:|---:|")
    for g in names:
        cells = [f"{d.get((g, v), float('nan')):.3f}" for v in ("unmodified", "modified") for d in (a, b)]
        print(f"| {g} | " + " | ".join(cells) + " |")
    print()
    for v in ("unmodified", "modified"):
        ea = [abs(a[(g, v)] - 1) for g in names if (g, v) in a]
        eb = [abs(b[(g, v)] - 1) for g in names if (g, v) in b]
        print(f"|k - 1| over the {len(names)} groups, {v}: {la} {spread(ea)}, {lb} {spread(eb)}")


if __name__ == "__main__":
    main()
