#!/usr/bin/python3
"""Replay plots: force against time and against depth, recorded and predicted.

usage: plot_replay.py pairs.csv out.png [title]   (pairs.csv from `malt replay`)

Left: F_p against recorded time (predicted by the replayed node, and the
recording: load cell or DEM); flagged forces (status bits set) are marked.
Right: the same against depth.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(argv):
    if len(argv) not in (3, 4):
        print(__doc__, file=sys.stderr)
        return 2
    t, z, rec, pred, flagged = [], [], [], [], []
    with open(argv[1], newline="") as fh:
        for row in csv.DictReader(fh):
            t.append(float(row["time_s"]))
            z.append(float(row["depth_m"]) * 1e3)
            rec.append(float(row["recorded_N"]))
            pred.append(float(row["predicted_N"]))
            flagged.append(int(row["status"]) != 0)
    if not t:
        print("plot_replay: no answered DEPTH frames in " + argv[1], file=sys.stderr)
        return 1
    t0 = t[0]
    t = [x - t0 for x in t]
    has_rec = [r >= 0 for r in rec]
    fig, (ax_t, ax_z) = plt.subplots(1, 2, figsize=(11, 4.2))
    for ax, x, label in ((ax_t, t, "time since the first answer [s]"), (ax_z, z, "depth z [mm]")):
        ax.plot(x, pred, "-", color="C0", lw=1.4, label="predicted (node FORCE)")
        xr = [a for a, h in zip(x, has_rec) if h]
        yr = [r for r, h in zip(rec, has_rec) if h]
        if xr:
            ax.plot(xr, yr, ".", color="C1", ms=3, label="recorded")
        xf = [a for a, f in zip(x, flagged) if f]
        yf = [p for p, f in zip(pred, flagged) if f]
        if xf:
            ax.plot(xf, yf, "x", color="C3", ms=6, label="flagged FORCE")
        ax.set_xlabel(label)
        ax.set_ylabel("F_p [N]")
        ax.grid(True, alpha=0.3)
    ax_t.legend(loc="upper left", fontsize=8)
    fig.suptitle(argv[3] if len(argv) == 4 else os.path.basename(os.path.dirname(os.path.abspath(argv[1]))))
    fig.tight_layout()
    tmp = argv[2] + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, argv[2])  # atomic: a reader never sees a half-written plot
    print("plot_replay: wrote " + argv[2])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
