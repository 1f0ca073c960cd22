#!/usr/bin/python3
"""Side view of a sand pile from `malt-sim repose` (its output folder):
every grain on the saucer as (signed x from the axis, z), the fitted surface
grains as (±rho, z_top), and the fitted lines z = a - tan(phi) |rho|.

usage: plot_pile.py RUN_DIR [OUT.png]     (default RUN_DIR/pile.png)
Reads RUN_DIR/result.json and RUN_DIR/pile.csv. Uses Debian's python3-matplotlib.
"""
import csv
import json
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    run = sys.argv[1]
    out = sys.argv[2] if len(sys.argv) == 3 else run + "/pile.png"
    with open(run + "/result.json") as fh:
        res = json.load(fh)
    xs, zs = [], []
    with open(run + "/pile.csv", newline="") as fh:
        for row in csv.DictReader(fh):
            xs.append(float(row["x_m"]) * 1e3)
            zs.append(float(row["z_m"]) * 1e3)
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.scatter(xs, zs, s=4, c="0.7", label="grains on the saucer")
    rho = [r * 1e3 for r in res["surface"]["rho_m"]]
    ztop = [z * 1e3 for z in res["surface"]["z_top_m"]]
    ax.scatter(rho, ztop, s=10, c="tab:blue", label="surface grains (fitted)")
    ax.scatter([-r for r in rho], ztop, s=10, c="tab:blue")
    phi = res["phi_deg"]
    fit = res["fit"]
    if phi is not None:
        a = res["intercept_m"] * 1e3
        t = math.tan(math.radians(phi))
        for sign in (1, -1):
            r0, r1 = fit["fit_from_m"] * 1e3, fit["fit_to_m"] * 1e3
            ax.plot([sign * r0, sign * r1], [a - t * r0, a - t * r1], "r-")
    saucer = res["scale"]["saucer_radius_m"] * 1e3
    h = res["scale"]["saucer_height_m"] * 1e3
    ax.plot([-saucer, saucer], [h, h], "k-", lw=2, label="saucer")
    title = "%s: phi = %s deg" % (res["run_id"], "%.1f" % phi if phi is not None else "none")
    ax.set_title(title + " (%s, rms %.2f mm)" % (res["status"], (res["rms_residual_m"] or 0) * 1e3))
    ax.set_xlabel("x from the axis [mm]")
    ax.set_ylabel("z [mm]")
    ax.set_aspect("equal")
    ax.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print("wrote", out)


if __name__ == "__main__":
    main()
