#!/usr/bin/python3
"""Log-log F_p against depth, DEM and model, per run (like the paper's Fig. 2).

usage: plot_validation.py curves.csv out.png   (curves.csv from `malt validate`)
"""
import csv
import os
import sys
from collections import OrderedDict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    runs = OrderedDict()
    with open(argv[1], newline="") as fh:
        for row in csv.DictReader(fh):
            r = runs.setdefault(row["run_id"], {"z": [], "dem": [], "unmod": [], "mod": []})
            r["z"].append(float(row["depth_m"]) * 1e3)
            r["dem"].append(float(row["force_dem_N"]))
            r["unmod"].append(float(row["force_unmodified_N"]))
            r["mod"].append(float(row["force_modified_N"]))
    if not runs:
        print("plot_validation: no curves in " + argv[1], file=sys.stderr)
        return 1
    fig, ax = plt.subplots(figsize=(7.5, 5.5))
    cmap = plt.get_cmap("tab20")
    for i, (run_id, r) in enumerate(runs.items()):
        c = cmap(i % 20)
        ax.loglog(r["z"], [max(f, 1e-9) for f in r["dem"]], ".", ms=3, color=c, label=run_id if len(runs) <= 12 else None)
        ax.loglog(r["z"], r["mod"], "-", lw=1, color=c)
        ax.loglog(r["z"], r["unmod"], ":", lw=1, color=c)
    ax.set_xlabel("depth z_p [mm]")
    ax.set_ylabel("F_p [N]")
    ax.set_title("DEM (dots), modified model (solid), unmodified (dotted)")
    ax.grid(True, which="both", alpha=0.3)
    if len(runs) <= 12:
        ax.legend(fontsize=6)
    fig.tight_layout()
    tmp = argv[2] + ".tmp.png"
    fig.savefig(tmp, dpi=120)
    os.replace(tmp, argv[2])
    print("wrote " + argv[2])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
