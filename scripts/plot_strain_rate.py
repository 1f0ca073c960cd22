#!/usr/bin/python3
"""The shear strain rate of a DEM run's window, like the paper's Fig. 5.

usage: plot_strain_rate.py [--window N] OUT.png RUN_DIR/strain_rate.json [TITLE]
A colour map of gamma_dot (Eq. 12) in the central xz plane, the intruder's
outline, the threshold's contour and the verdict. Cells without a fit are
left blank. The last window by default (strain_rate.json holds its field);
--window N draws window N from RUN_DIR/strain_rate_NNN.vtk, with the
intruder where it was at that window's end. Uses Debian's
python3-matplotlib (hence /usr/bin/python3).
"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def outline(tool):
    """The tool's section in the xz plane: a wedge of half-angle Theta, then the body [mm]."""
    x0, z0 = tool["tip_x"] * 1e3, tool["tip_z"] * 1e3
    l = tool["base_half_width"] * 1e3
    h = l / math.tan(tool["tip_half_angle"])
    top = tool["height"] * 1e3
    xs = [x0 - l, x0 - l, x0, x0 + l, x0 + l]
    zs = [z0 + top, z0 + h, z0, z0 + h, z0 + top]
    return xs, zs


def vtk_window(path, nx, nz):
    """gamma_dot of one window's legacy VTK file, NaN where no fit (fitted = 0)."""
    arrays, name, values = {}, None, []
    with open(path) as fh:
        for line in fh:
            word = line.split()
            if not word:
                continue
            if word[0] == "SCALARS":
                name, values = word[1], []
                arrays[name] = values
            elif name is not None and word[0] != "LOOKUP_TABLE":
                values.append(float(word[0]))
    if "gamma_dot" not in arrays or "fitted" not in arrays:
        raise ValueError(f"{path}: no gamma_dot or fitted cell data")
    gamma, fitted = np.array(arrays["gamma_dot"]), np.array(arrays["fitted"])
    if gamma.size != nx * nz or fitted.size != nx * nz:
        raise ValueError(f"{path}: {gamma.size} cells, the run's grid has {nx} x {nz}")
    gamma[fitted == 0] = np.nan
    return gamma.reshape(nz, nx)


def load(path, window=None):
    """A run's strain_rate.json, with window's field as gamma (nz x nx, NaN: no
    fit), that window as "shown" and the intruder where it was at its end.
    window None: the last one."""
    with open(path) as fh:
        run = json.load(fh)
    f = run["field"]
    nx, nz = f["nx"], f["nz"]
    last = run["windows"][-1]
    if window is None:
        run["gamma"] = np.array([np.nan if g is None else g for g in f["gamma_dot"]], dtype=float).reshape(nz, nx)
        run["shown"] = last
        return run
    if not 0 <= window < len(run["windows"]):
        raise ValueError(f"{path}: no window {window} (the run has {len(run['windows'])})")
    run["gamma"] = vtk_window(os.path.join(os.path.dirname(path), f"strain_rate_{window:03d}.vtk"), nx, nz)
    # the tip at this window's end: the last window's tip raised by the depth between them
    run["intruder"] = dict(run["intruder"])
    run["intruder"]["tip_z"] += last["depth_to"] - run["windows"][window]["depth_to"]
    run["shown"] = run["windows"][window]
    return run


def draw(fig, ax, run, title):
    """The colour map, the threshold's contour, the intruder and the verdict of run["shown"]."""
    f, gamma, shown = run["field"], run["gamma"], run["shown"]
    nx, nz, cell = f["nx"], f["nz"], f["cell"] * 1e3
    x_edges = f["x_min"] * 1e3 + cell * np.arange(nx + 1)
    z_edges = f["z_min"] * 1e3 + cell * np.arange(nz + 1)
    mesh = ax.pcolormesh(x_edges, z_edges, np.ma.masked_invalid(gamma), cmap="jet", shading="flat",
                         vmin=0, vmax=max(2.0 * f["threshold"], np.nanmax(gamma) if np.isfinite(gamma).any() else 1))
    fig.colorbar(mesh, ax=ax, label=r"$\dot\gamma$ [1/s] (Eq. 12)")
    xc = 0.5 * (x_edges[1:] + x_edges[:-1])
    zc = 0.5 * (z_edges[1:] + z_edges[:-1])
    if np.isfinite(gamma).any():
        ax.contour(xc, zc, np.nan_to_num(gamma, nan=0.0), levels=[f["threshold"]], colors="white", linewidths=1.0)
    xs, zs = outline(run["intruder"])
    ax.fill(xs, zs, color="lightgrey", edgecolor="black", linewidth=1.2, zorder=3)
    ax.axhline(run["surface_height"] * 1e3, color="black", linestyle=":", linewidth=0.8)
    mode = {0: "general failure", 1: "punching", -1: "no verdict"}[shown["failure_mode"]]
    reach = shown["surface_reach"]
    reach_text = "never meets the surface" if reach <= -1 else f"meets the surface {reach:.2f} widths beyond the edge"
    ax.set_title(f"{title}\ndepth {shown['depth_from'] * 1e3:.1f}-{shown['depth_to'] * 1e3:.1f} mm: {mode}\n"
                 f"(high region {reach_text})", fontsize=9)
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("z [mm]")
    ax.set_aspect("equal")


def main(argv):
    window = None
    if len(argv) > 2 and argv[1] == "--window":
        window, argv = int(argv[2]), argv[:1] + argv[3:]
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    out, path = argv[1], argv[2]
    try:
        run = load(path, window)
    except (OSError, ValueError, KeyError) as e:
        print(f"plot_strain_rate: {e}", file=sys.stderr)
        return 2
    fig, ax = plt.subplots(figsize=(6.4, 5.2))
    draw(fig, ax, run, argv[3] if len(argv) > 3 else run["run_id"])
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
