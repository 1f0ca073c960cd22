#!/usr/bin/python3
"""Log-log plot of F_p(z) from `malt predict --csv` files (like the paper's Fig. 2).

usage: plot_force.py OUT.png IN.csv [IN.csv ...]
Uses Debian's python3-matplotlib (hence /usr/bin/python3, not a pyenv python).
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    title, z, f, fric, coh = "", [], [], [], []
    with open(path, newline="") as fh:
        for line in fh:
            if line.startswith("#"):
                title = line[1:].strip()
                continue
            if line.startswith("depth_m"):
                break
        for row in csv.reader(fh):
            if float(row[0]) <= 0:
                continue
            z.append(float(row[0]) * 1e3)
            f.append(float(row[1]))
            fric.append(float(row[2]))
            coh.append(float(row[3]))
    return title, z, f, fric, coh


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    out, inputs = argv[1], argv[2:]
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    for path in inputs:
        title, z, f, fric, coh = read(path)
        label = title.split(",")[0]
        line, = ax.loglog(z, f, lw=2, label=f"F_p {label}")
        if any(c > 0 for c in coh):
            ax.loglog(z, fric, ls="--", color=line.get_color(), lw=1, label="friction term")
            ax.loglog(z, coh, ls=":", color=line.get_color(), lw=1, label="cohesion term")
    ax.set_xlabel("depth z_p [mm]")
    ax.set_ylabel("F_p [N]")
    ax.set_title("Extended MALT, Eq. 4 (malt predict)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out + ".tmp.png", dpi=120)
    import os
    os.replace(out + ".tmp.png", out)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
