#!/usr/bin/env python3
"""Table 1 from the sand piles under DIR (scripts/run_repose_table.sh):
phi per type, mean +- sample std over seeds, against the paper's."""
import json
import re
import pathlib
import statistics
import sys



def paper_phi():
    """Table 1's phi per type [deg], from scripts/paper_table1.sh."""
    text = (pathlib.Path(__file__).parent / "paper_table1.sh").read_text()
    line = re.search(r"declare -A phi=\((.*)\)", text).group(1)
    return {t: float(v) for t, v in re.findall(r"\[(\w)\]=([0-9.]+)", line)}



def cpu_seconds(time_file):
    """user + sys from /usr/bin/time's default output (summed over resumes)."""
    total = 0.0
    if not time_file.exists():
        return None
    for line in time_file.read_text().splitlines():
        parts = line.split()
        if len(parts) >= 2 and parts[0].endswith("user") and parts[1].endswith("system"):
            total += float(parts[0][:-4]) + float(parts[1][:-6])
    return total or None


def main(root):
    root = pathlib.Path(root)
    paper = paper_phi()
    rows = {}
    for result in sorted(root.glob("*/result.json")):
        r = json.loads(result.read_text())
        rows.setdefault(r["bed_type"], []).append((r, cpu_seconds(result.parent.with_suffix(".time"))))
    print("| type | paper φ [°] | φ per seed [°] | mean ± std [°] | mean − paper [°] | within ±2° | "
          "fit RMS [mm] | grains kept | CPU per pile [s] |")
    print("|---|---|---|---|---|---|---|---|---|")
    for t in sorted(rows):
        runs = sorted(rows[t], key=lambda x: x[0]["seed"])
        phis = [r["phi_deg"] for r, _ in runs]
        mean = statistics.mean(phis)
        std = statistics.stdev(phis) if len(phis) > 1 else float("nan")
        per_seed = ", ".join(f"{p:.1f} (s{r['seed']})" for p, (r, _) in zip(phis, runs))
        rms = statistics.mean(r["rms_residual_m"] for r, _ in runs) * 1e3
        kept = ", ".join(str(r["grains_on_saucer"]) for r, _ in runs)
        cpus = [c for _, c in runs if c]
        cpu = f"{statistics.mean(cpus):.0f}" if cpus else "–"
        d = mean - paper[t]
        ok = "yes" if abs(d) <= 2 and len(phis) >= 3 else ("no" if len(phis) >= 3 else f"({len(phis)} seed{'s' if len(phis) > 1 else ''})")
        print(f"| {t} | {paper[t]} | {per_seed} | {mean:.1f} ± {std:.1f} | {d:+.1f} | {ok} | {rms:.2f} | {kept} | {cpu} |")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "out/repose_table")
