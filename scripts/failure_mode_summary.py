#!/usr/bin/python3
"""The failure modes measured by scripts/run_failure_modes.sh, one row per
(type, cohesion): each seed's verdict and surface reach, the reach's mean
and spread over seeds, its range with the threshold halved and doubled, the
paper's mode (Sec. 3.2: types A and B punching, C and D general); then the
same at complete burial of the tip (z = h = l / tan Θ), the window that ends
there: the paper runs every intruder "until the intruder is completely
buried" (Sec. 2.1.3) and shows Fig. 5 "at the final penetration state".

usage: failure_mode_summary.py OUT_DIR   (prints a Markdown table)
"""
import glob
import json
import math
import os
import re
import statistics
import sys

PAPER = {"A": "punching", "B": "punching", "C": "general", "D": "general"}
MODE = {0: "general", 1: "punching", -1: "none"}


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    rows = {}
    slabs = set()
    for path in sorted(glob.glob(os.path.join(argv[1], "tp45-*", "strain_rate.json"))):
        m = re.match(r"tp45-([A-D])-(dry|cohesive)-seed(\d+)$", os.path.basename(os.path.dirname(path)))
        if not m:
            continue
        with open(path) as fh:
            run = json.load(fh)
        last = run["windows"][-1]
        # A run that blew up keeps the windows it finished (malt-sim leaves
        # failed_state.bin beside them): named, and kept out of the spread.
        blew_up = os.path.exists(os.path.join(os.path.dirname(path), "failed_state.bin"))
        tool = run["intruder"]
        h = tool["base_half_width"] / math.tan(tool["tip_half_angle"])
        burial = [w for w in run["windows"] if abs(w["depth_to"] - h) < 0.25 * run["rule"]["window_depth"]]
        rows.setdefault((m.group(1), m.group(2)), []).append(
            (int(m.group(3)), run["measured_failure_mode"], last, blew_up, burial[0] if burial else None))
        slabs.add(run["rule"]["half_thickness"])
    # The slab's half thickness decides how many grains a cell averages, and
    # so how noisy a verdict is (docs/simulator.md, "The slab's thickness").
    print("Slab half thickness: " + ", ".join(f"{s * 1e3:g} mm" for s in sorted(slabs)))
    print()
    print("| type | bed | paper | measured (per seed) | surface reach [widths], mean ± std | "
          "with threshold ×0.5 / ×2 |")
    print("|---|---|---|---|---|---|")
    for (t, c), runs in sorted(rows.items()):
        whole = [r for r in runs if not r[3]] or runs
        reach = [r[2]["surface_reach"] for r in whole]
        spread = f"{statistics.mean(reach):.2f} ± {statistics.stdev(reach):.2f}" if len(reach) > 1 else f"{reach[0]:.2f}"
        if len(whole) < len(runs):
            spread += f" (the {len(whole)} runs that finished)"
        elif any(r[3] for r in runs):
            spread += " (every run blew up)"
        half = ", ".join(f"{r[2]['surface_reach_half_threshold']:.2f}" for r in runs)
        double = ", ".join(f"{r[2]['surface_reach_double_threshold']:.2f}" for r in runs)
        modes = ", ".join(
            f"{MODE[r[1]]} {r[2]['surface_reach']:.2f} (seed {r[0]}" + (f", blew up: windows to {r[2]['depth_to'] * 1e3:.1f} mm)" if r[3] else ")")
            for r in runs)
        print(f"| {t} | {c} | {PAPER[t]} | {modes} | {spread} | {half} / {double} |")
    print()
    print("At complete burial of the tip (the window ending at z = h):")
    print()
    print("| type | bed | paper | measured (per seed) | surface reach [widths], mean ± std | "
          "with threshold ×0.5 / ×2 |")
    print("|---|---|---|---|---|---|")
    for (t, c), runs in sorted(rows.items()):
        at = [r for r in runs if r[4] is not None]
        if not at:
            print(f"| {t} | {c} | {PAPER[t]} | no window ends at z = h | | |")
            continue
        reach = [r[4]["surface_reach"] for r in at]
        spread = f"{statistics.mean(reach):.2f} ± {statistics.stdev(reach):.2f}" if len(reach) > 1 else f"{reach[0]:.2f}"
        modes = ", ".join(f"{MODE[r[4]['failure_mode']]} {r[4]['surface_reach']:.2f} (seed {r[0]})" for r in at)
        half = ", ".join(f"{r[4]['surface_reach_half_threshold']:.2f}" for r in at)
        double = ", ".join(f"{r[4]['surface_reach_double_threshold']:.2f}" for r in at)
        print(f"| {t} | {c} | {PAPER[t]} | {modes} | {spread} | {half} / {double} |")
    print()
    print("Surface reach: how far beyond the intruder's edge, in its widths, the high-strain-rate region "
          "meets the free surface (-1: never); general failure from 0.5 (sim/analysis/failure_mode.hpp).")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
