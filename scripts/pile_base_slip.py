#!/usr/bin/python3
"""Whether a sand pile from `malt-sim repose` kept its base: the grains that
touch the saucer at the end of the relaxation (centre less than 1.1 radii
above it, within its radius), how many are still on the saucer at the end of
the lift and at the end, and how far those slid sideways; and how many of the
grains on the saucer at the end touch it.

usage: pile_base_slip.py RUN_DIR
Reads RUN_DIR/result.json (saucer height and radius) and the VTK frames
frame_*_{rained,relaxed,lifted,final}.vtk (positions, radii, stable ids).
The saucer's axis is taken as the mean x, y of the rained grains (the rain
column is centred on it). Standard library only.
"""
import glob
import json
import math
import sys


def read_vtk(path):
    """{stable id: ((x, y, z), radius)} from one of malt-sim's ASCII frames."""
    lines = open(path).read().split("\n")
    at = next(k for k, l in enumerate(lines) if l.startswith("POINTS"))
    n = int(lines[at].split()[1])
    x = [tuple(map(float, lines[at + 1 + k].split())) for k in range(n)]
    at = next(k for k, l in enumerate(lines) if l.startswith("SCALARS radius")) + 2  # after LOOKUP_TABLE
    r = [float(lines[at + k]) for k in range(n)]
    at = next(k for k, l in enumerate(lines) if l.startswith("id 1"))
    ids = [int(lines[at + 1 + k]) for k in range(n)]
    return {ids[k]: (x[k], r[k]) for k in range(n)}


def frame(run, label):
    found = sorted(glob.glob(f"{run}/frame_*_{label}.vtk"))
    if not found:
        sys.exit(f"{run}: no frame_*_{label}.vtk")
    return read_vtk(found[-1])


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    run = sys.argv[1]
    res = json.load(open(run + "/result.json"))
    z_s, radius = res["fit"]["z_floor_m"], res["scale"]["saucer_radius_m"]
    rained = frame(run, "rained")
    cx = sum(p[0][0] for p in rained.values()) / len(rained)
    cy = sum(p[0][1] for p in rained.values()) / len(rained)

    def on_saucer(x):
        return x[2] > z_s and math.hypot(x[0] - cx, x[1] - cy) <= radius

    def touching(x, r):
        return on_saucer(x) and x[2] - z_s < 1.1 * r

    relaxed = frame(run, "relaxed")
    base = [g for g, (x, r) in relaxed.items() if touching(x, r)]
    print(f"{run}: saucer at z = {z_s * 1e3:.2f} mm, radius {radius * 1e3:.1f} mm, axis ({cx * 1e3:.2f}, {cy * 1e3:.2f}) mm")
    print(f"  relaxed: {len(base)} grains touch the saucer")
    for label in ("lifted", "final"):
        later = frame(run, label)
        kept = [g for g in base if on_saucer(later[g][0])]
        slid = sorted(math.hypot(later[g][0][0] - relaxed[g][0][0], later[g][0][1] - relaxed[g][0][1]) for g in kept)
        on = [g for g, (x, r) in later.items() if on_saucer(x)]
        touch = sum(touching(*later[g]) for g in on)
        text = f"  {label}: {len(kept)} of them still on the saucer"
        if slid:
            text += f", slid sideways median {slid[len(slid) // 2] * 1e3:.1f} mm, max {slid[-1] * 1e3:.1f} mm"
        print(text + f"; {len(on)} grains on the saucer, {touch} of them touching it")


if __name__ == "__main__":
    main()
