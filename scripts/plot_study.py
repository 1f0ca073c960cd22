#!/usr/bin/python3
"""A study's F_p against z_p like the paper's Fig. 2 and Fig. 3.

usage: plot_study.py DIR [--model modified|unmodified|both]

Reads DIR/curves.csv (written by `malt validate --study-report DIR`: run_id,
group, seed, theta_deg, z_m, F_DEM_N, F_model_unmodified_N,
F_model_modified_N) and writes DIR/figures/fig_<shape>_mu<mu_og>.png: one
figure per shape and mu_og, one panel per bed type and cohesion (the
paper's panels), log-log, DEM points per tip angle Theta (colour) and the
model's line for each Theta in the same colour (solid: modified, dotted:
unmodified). Seeds of one Theta share a colour.
"""
import csv
import os
import sys
from collections import OrderedDict, defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_curves(path):
    # figure key (shape, mu) -> panel key (type, cohesion) -> theta -> run -> columns
    figs = OrderedDict()
    with open(path, newline="") as fh:
        for row in csv.DictReader(fh):
            shape, mu, cohesion, btype = parse_group(row["group"])
            panel = figs.setdefault((shape, mu), OrderedDict()).setdefault((btype, cohesion), defaultdict(OrderedDict))
            run = panel[float(row["theta_deg"])].setdefault(row["run_id"], {"z": [], "dem": [], "unmod": [], "mod": []})
            run["z"].append(float(row["z_m"]) * 1e3)
            run["dem"].append(float(row["F_DEM_N"]))
            run["unmod"].append(float(row["F_model_unmodified_N"]))
            run["mod"].append(float(row["F_model_modified_N"]))
    return figs


def parse_group(label):
    # "cone mu0.3 dry A" (paper::group_label)
    shape, mu, cohesion, btype = label.split(" ", 3)
    return shape, mu[2:], cohesion, btype


def draw(figs, out_dir, model):
    os.makedirs(out_dir, exist_ok=True)
    written = []
    cmap = plt.get_cmap("viridis")
    for (shape, mu), panels in figs.items():
        keys = sorted(panels, key=lambda k: (k[1] != "dry", k[0]))
        cols = min(4, len(keys))
        rows = (len(keys) + cols - 1) // cols
        fig, axes = plt.subplots(rows, cols, figsize=(3.2 * cols, 2.9 * rows), squeeze=False)
        for ax in axes.flat[len(keys):]:
            ax.set_visible(False)
        for ax, key in zip(axes.flat, keys):
            thetas = sorted(panels[key])
            for i, theta in enumerate(thetas):
                c = cmap(i / max(1, len(thetas) - 1))
                for j, run in enumerate(panels[key][theta].values()):
                    pos = [(z, f) for z, f in zip(run["z"], run["dem"]) if f > 0 and z > 0]
                    if pos:
                        ax.loglog(*zip(*pos), ".", ms=2.5, color=c, label="Θ = %g°" % theta if j == 0 else None)
                    if model in ("modified", "both"):
                        ax.loglog(run["z"], run["mod"], "-", lw=1, color=c)
                    if model in ("unmodified", "both"):
                        ax.loglog(run["z"], run["unmod"], ":", lw=1, color=c)
            ax.set_title("type %s, %s" % key, fontsize=9)
            ax.set_xlabel("z_p [mm]", fontsize=8)
            ax.set_ylabel("F_p [N]", fontsize=8)
            ax.grid(True, which="both", alpha=0.3)
            ax.legend(fontsize=6)
        lines = {"modified": "solid: modified model", "unmodified": "dotted: unmodified model",
                 "both": "solid: modified, dotted: unmodified model"}[model]
        fig.suptitle("%s, μ_og = %s: DEM (points) and %s" % (shape, mu, lines), fontsize=10)
        fig.tight_layout()
        name = os.path.join(out_dir, "fig_%s_mu%s.png" % (shape, mu))
        tmp = name + ".tmp.png"
        fig.savefig(tmp, dpi=110)
        plt.close(fig)
        os.replace(tmp, name)  # atomic, like every file the programs write
        written.append(name)
    return written


def main(argv):
    args = argv[1:]
    model = "both"
    if "--model" in args:
        i = args.index("--model")
        if i + 1 >= len(args) or args[i + 1] not in ("modified", "unmodified", "both"):
            print(__doc__, file=sys.stderr)
            return 2
        model = args[i + 1]
        del args[i:i + 2]
    if len(args) != 1:
        print(__doc__, file=sys.stderr)
        return 2
    curves = os.path.join(args[0], "curves.csv")
    if not os.path.isfile(curves):
        print("plot_study: %s not found (write it with `malt validate --log LOG --study-report %s`)"
              % (curves, args[0]), file=sys.stderr)
        return 1
    figs = read_curves(curves)
    if not figs:
        print("plot_study: no curves in " + curves, file=sys.stderr)
        return 1
    for name in draw(figs, os.path.join(args[0], "figures"), model):
        print("wrote " + name)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
