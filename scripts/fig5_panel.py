#!/usr/bin/python3
"""Fig. 5 as the paper shows it: several runs' strain-rate fields side by
side, each at complete burial of the tip (the window that ends at z = h =
l / tan Theta: the paper's "final penetration state", Sec. 2.1.3 and 3.2),
with the verdict of sim/analysis/failure_mode.hpp.

usage: fig5_panel.py OUT.png RUN_DIR [RUN_DIR ...]
Each RUN_DIR holds a run's strain_rate.json and strain_rate_NNN.vtk
(scripts/run_failure_modes.sh). Uses Debian's python3-matplotlib.
"""
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_strain_rate  # noqa: E402


def burial_window(path):
    """The index of the window that ends at z = h, from the run's own intruder and windows."""
    run = plot_strain_rate.load(path)
    tool = run["intruder"]
    h = tool["base_half_width"] / math.tan(tool["tip_half_angle"])
    tolerance = 0.25 * run["rule"]["window_depth"]
    for i, w in enumerate(run["windows"]):
        if abs(w["depth_to"] - h) < tolerance:
            return i
    raise ValueError(f"{path}: no window ends at z = h = {h * 1e3:.2f} mm")


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    dirs = argv[2:]
    cols = min(len(dirs), 3)
    rows = (len(dirs) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(5.6 * cols, 4.6 * rows), squeeze=False)
    for ax in axes.flat[len(dirs):]:
        ax.axis("off")
    for ax, d in zip(axes.flat, dirs):
        path = os.path.join(d, "strain_rate.json")
        try:
            run = plot_strain_rate.load(path, burial_window(path))
        except (OSError, ValueError, KeyError) as e:
            print(f"fig5_panel: {e}", file=sys.stderr)
            return 2
        slab = run["rule"]["half_thickness"] * 1e3
        plot_strain_rate.draw(fig, ax, run, f"{run['run_id']}, slab ±{slab:g} mm")
    fig.tight_layout()
    fig.savefig(argv[1], dpi=90)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
