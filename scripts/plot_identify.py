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
    z, phi, dphi, coh, dcoh = [], [], [], [], []
    with open(argv[1], newline="") as fh:
        for row in csv.DictReader(fh):
            if row["mode"] == "none" or int(row["flags"]) & 1:  # no estimate, or not enough range yet
                continue
            z.append(float(row["depth_m"]) * 1e3)
            phi.append(float(row["phi_deg"]))
            dphi.append(float(row["phi_sigma_deg"]))
            coh.append(float(row["cohesion_Pa"]))
            dcoh.append(float(row["cohesion_sigma_Pa"]))
    if not z:
        print("plot_identify: no trusted estimate in " + argv[1], file=sys.stderr)
        return 1
    fig, (a1, a2) = plt.subplots(2, 1, sharex=True, figsize=(7, 6))
    a1.plot(z, phi, color="C0")
    a1.fill_between(z, [p - d for p, d in zip(phi, dphi)], [p + d for p, d in zip(phi, dphi)], color="C0", alpha=0.25)
    a1.set_ylabel("phi [deg]")
    a2.plot(z, coh, color="C1")
    a2.fill_between(z, [c - d for c, d in zip(coh, dcoh)], [c + d for c, d in zip(coh, dcoh)], color="C1", alpha=0.25)
    a2.set_ylabel("C' [Pa]")
    a2.set_xlabel("depth [mm]")
    a1.set_ylim(max(0.0, min(phi) - 2), max(phi) + 2)
    fig.suptitle("malt identify: estimate and 1-sigma band (from " + argv[1].split("/")[-1] + ")")
    fig.tight_layout()
    fig.savefig(argv[2], dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
