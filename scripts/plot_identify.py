#!/usr/bin/python3
"""The identifier's track: phi and C' (with 1-sigma bands) against depth.

Usage: scripts/plot_identify.py TRACK.csv OUT.png
TRACK.csv is what `malt identify FILE --track TRACK.csv` writes.
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    runs = {}  # run -> (z, phi, dphi, coh, dcoh); one line per run of a DEM log
    with open(argv[1], newline="") as fh:
        for row in csv.DictReader(fh):
            if row["mode"] == "none" or int(row["flags"]) & 1:  # no estimate, or not enough range yet
                continue
            r = runs.setdefault(row.get("run", ""), ([], [], [], [], []))
            r[0].append(float(row["depth_m"]) * 1e3)
            r[1].append(float(row["phi_deg"]))
            r[2].append(float(row["phi_sigma_deg"]))
            r[3].append(float(row["cohesion_Pa"]))
            r[4].append(float(row["cohesion_sigma_Pa"]))
    if not runs:
        print("plot_identify: no trusted estimate in " + argv[1], file=sys.stderr)
        return 1
    fig, (a1, a2) = plt.subplots(2, 1, sharex=True, figsize=(7, 6))
    lo, hi = 90.0, 0.0
    c_lo, c_hi = 0.0, 0.0  # the estimates' range: a degenerate fit's band must not flatten the rest
    for i, (name, (z, phi, dphi, coh, dcoh)) in enumerate(sorted(runs.items())):
        c = "C%d" % (i % 10)
        label = name.split("/")[-1] if len(runs) > 1 else None
        a1.plot(z, phi, color=c, label=label)
        a1.fill_between(z, [p - d for p, d in zip(phi, dphi)], [p + d for p, d in zip(phi, dphi)], color=c, alpha=0.25)
        a2.plot(z, coh, color=c)
        a2.fill_between(z, [v - d for v, d in zip(coh, dcoh)], [v + d for v, d in zip(coh, dcoh)], color=c, alpha=0.25)
        lo, hi = min(lo, min(phi)), max(hi, max(phi))
        c_lo, c_hi = min(c_lo, min(coh)), max(c_hi, max(coh))
    if len(runs) > 1:
        a1.legend(fontsize=7)
    a1.set_ylabel("phi [deg]")
    a2.set_ylabel("C' [Pa]")
    a2.set_xlabel("depth [mm]")
    a1.set_ylim(max(0.0, lo - 2), hi + 2)
    pad = 0.15 * (c_hi - c_lo) if c_hi > c_lo else 10.0
    a2.set_ylim(c_lo - pad, c_hi + pad)
    fig.suptitle("malt identify: estimate and 1-sigma band (from " + argv[1].split("/")[-1] + ")")
    fig.tight_layout()
    fig.savefig(argv[2], dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
