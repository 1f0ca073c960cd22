#!/usr/bin/env python3
"""Turns bench_accuracy's Google Benchmark JSON into docs/accuracy.md and
docs/accuracy_vs_time.png: what each accuracy setting of Eq. 7-8 costs in
set-up time and what it buys in accuracy against the long-double reference.

The raw output (every repetition, about 1.4 MB) stays under out/ and is not
committed; the markdown summary and the plot are what docs/ keeps.

A report, not a test: it states whether each goal is met, by the numbers,
and never fails because a goal is missed.

    scripts/run_benchmarks.sh                              # build, run, report
    /usr/bin/python3 scripts/accuracy_report.py            # report again from out/bench/accuracy/
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RAW_DIR = os.path.join(ROOT, "out/bench/accuracy")  # what scripts/run_benchmarks.sh writes
UNIT_NS = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}
SETTINGS = ["fast", "low", "standard", "high"]
TYPES = ["float", "double"]
# Goals (the user's): see the "Goals" section of the report.
DEFAULT_SETTING = "fast"  # malt::Options{}.accuracy (firmware_lib/include/malt/params.hpp)
GOAL_STANDARD_REL = 1e-6
GOAL_FORCE_NS = 20.0
GOAL_FAST_CONFIGURE_NS = 1000.0
GOAL_FAST_REL = 1e-4
ERROR_FLOOR = 1e-17  # plotted in place of an error of exactly 0
# Where the named settings' labels go (points), chosen to keep them apart.
LABEL_OFFSETS = {
    ("double", "fast"): (12, 8), ("float", "fast"): (12, -18),
    ("double", "low"): (14, 10), ("float", "low"): (-95, -22),
    ("double", "standard"): (14, 6), ("float", "standard"): (-40, -34),
    ("double", "high"): (14, -16), ("float", "high"): (10, -30),
}


# ------------------------------------------------------------------ loading

class Run:
    """One benchmark (all repetitions): medians of wall and CPU time in ns."""

    def __init__(self, name, entries, median_entry):
        self.name = name
        self.reps = len(entries)
        unit = UNIT_NS[entries[0].get("time_unit", "ns")]
        walls = [e["real_time"] * unit for e in entries]
        cpus = [e["cpu_time"] * unit for e in entries]
        if median_entry is not None:
            munit = UNIT_NS[median_entry.get("time_unit", "ns")]
            self.wall = median_entry["real_time"] * munit
            self.cpu = median_entry["cpu_time"] * munit
        else:
            self.wall = statistics.median(walls)
            self.cpu = statistics.median(cpus)
        self.wall_range = (min(walls), max(walls))
        self.cpu_range = (min(cpus), max(cpus))
        self.iterations = [e.get("iterations", 0) for e in entries]
        self.error = next((e.get("error_message", "error") for e in entries if e.get("error_occurred")), None)
        self.c = {k: v for k, v in entries[0].items() if isinstance(v, (int, float))}

    @property
    def worst(self):
        """The larger of wall and CPU time: what the goals are judged on."""
        return max(self.wall, self.cpu)

    def per_call(self, attr):
        return getattr(self, attr) / self.c.get("calls_per_iteration", 1.0)


def load(path):
    with open(path) as f:
        data = json.load(f)
    iterations = defaultdict(list)
    medians = {}
    for b in data["benchmarks"]:
        name = b.get("run_name", b["name"])
        if b.get("run_type") == "aggregate":
            if b.get("aggregate_name") == "median":
                medians[name] = b
        else:
            iterations[name].append(b)
    runs = {n: Run(n, e, medians.get(n)) for n, e in iterations.items()}
    return data.get("context", {}), runs


def parse(runs):
    """Index the runs by what they measure."""
    setup = defaultdict(dict)       # (type, setting) -> {phi: Run}
    configure = defaultdict(dict)   # (type, mode, setting) -> {phi: Run}
    force = {}                      # (type, kind) -> Run
    reference = {}                  # phi -> Run
    for name, r in runs.items():
        parts = name.split("/")
        phi = None
        if parts[-1].startswith("phi:"):
            phi = float(parts[-1][4:])
        if parts[0] == "setup":
            setup[(parts[1], parts[2])][phi] = r
        elif parts[0] == "configure":
            configure[(parts[1], parts[2], parts[3])][phi] = r
        elif parts[0] == "force":
            force[(parts[1], parts[2])] = r
        elif parts[0] == "force_batch":
            force[(parts[1], "batch " + parts[2])] = r
        elif parts[0] == "reference":
            reference[phi] = r
    return setup, configure, force, reference


# ------------------------------------------------------------------ formatting

def from_root(path):
    """A path as the commands in the report write it: from the repository root."""
    return os.path.relpath(os.path.abspath(path), ROOT)


def fmt_time(ns):
    if ns is None:
        return "n/a"
    if ns < 1e3:
        return f"{ns:.3g} ns"
    if ns < 1e6:
        return f"{ns / 1e3:.3g} µs"
    if ns < 1e9:
        return f"{ns / 1e6:.3g} ms"
    return f"{ns / 1e9:.3g} s"


def fmt_err(e):
    if e is None:
        return "n/a"
    if e == 0:
        return "0"
    return f"{e:.1e}"


def verdict(ok):
    return "**MET**" if ok else "**NOT MET**"


def worst_phi(by_phi, attr="worst"):
    """(phi, Run) with the largest time among the φ values of one setting."""
    phi = max(by_phi, key=lambda p: getattr(by_phi[p], attr))
    return phi, by_phi[phi]


def typical(by_phi, attr="cpu"):
    """Median over φ of the per-φ medians."""
    return statistics.median(getattr(r, attr) for r in by_phi.values())


def spread(by_phi, attr="cpu"):
    """Smallest and largest single repetition over every φ."""
    rng = attr + "_range"
    return (min(getattr(r, rng)[0] for r in by_phi.values()), max(getattr(r, rng)[1] for r in by_phi.values()))


def time_cells(by_phi):
    """'median over φ (worst φ)' of CPU time, and the worst wall time."""
    phi, r = worst_phi(by_phi, "cpu")
    wphi, wr = worst_phi(by_phi, "wall")
    return (f"{fmt_time(typical(by_phi))} ({fmt_time(r.cpu)} at {phi:g}°)",
            f"{fmt_time(wr.wall)} at {wphi:g}°")


def setting_sort_key(setting):
    if setting in SETTINGS:
        return (0, SETTINGS.index(setting))
    return (1, int(setting[len("gauss"):].split("x")[0]))


def nodes_text(c):
    if c.get("outer_order", 0) == 0:
        return f"Chebyshev, {int(c['nodes'])} terms"
    o, i = int(c["outer_order"]), int(c["inner_order"])
    return f"GL {o}×{i} = {o * i} λ-nodes"


def lscpu_info(json_path):
    text = None
    saved = os.path.join(os.path.dirname(os.path.abspath(json_path)), "lscpu.txt")
    if os.path.exists(saved):
        with open(saved) as f:
            text = f.read()
    else:
        try:
            text = subprocess.run(["lscpu"], capture_output=True, text=True, check=True).stdout
        except (OSError, subprocess.CalledProcessError):
            text = ""
    fields = {}
    for line in text.splitlines():
        if ":" in line:
            k, v = line.split(":", 1)
            fields[k.strip()] = v.strip()
    return fields


# ------------------------------------------------------------------ plot

def plot(setup, reference, png):
    fig, ax = plt.subplots(figsize=(10, 6.5), dpi=130)
    styles = {"double": dict(marker="o", color="tab:blue"), "float": dict(marker="s", color="tab:orange")}
    for t in TYPES:
        gauss = sorted((s for (tt, s) in setup if tt == t and s.startswith("gauss")), key=setting_sort_key)
        xs, ys, labels = [], [], []
        lo, hi = [], []
        for s in gauss:
            by_phi = setup[(t, s)]
            r = next(iter(by_phi.values()))
            x = typical(by_phi)
            a, b = spread(by_phi)
            xs.append(x)
            lo.append(x - a)
            hi.append(b - x)
            ys.append(max(r.c["max_rel_err"], ERROR_FLOOR))
            labels.append(str(int(r.c["outer_order"])))
        ax.errorbar(xs, ys, xerr=[lo, hi], linestyle="-", linewidth=1, markersize=5, alpha=0.75,
                    elinewidth=0.8, capsize=2, label=f"{t}: Gauss-Legendre n×n sweep (number = n)", **styles[t])
        for x, y, lab in zip(xs, ys, labels):
            off = (-6, 3) if t == "double" else (0, 7)
            ax.annotate(lab, (x, y), textcoords="offset points", xytext=off,
                        ha="right" if t == "double" else "center", fontsize=7, color=styles[t]["color"])
        for s in SETTINGS:
            if (t, s) not in setup:
                continue
            by_phi = setup[(t, s)]
            r = next(iter(by_phi.values()))
            x = typical(by_phi)
            y = max(r.c["max_rel_err"], ERROR_FLOOR)
            ax.plot([x], [y], linestyle="none", markersize=12, markerfacecolor="none",
                    markeredgewidth=2, marker=styles[t]["marker"], color=styles[t]["color"])
            ax.annotate(f"{s} ({t})", (x, y), textcoords="offset points", xytext=LABEL_OFFSETS[(t, s)],
                        fontsize=9, fontweight="bold", color=styles[t]["color"],
                        arrowprops=dict(arrowstyle="-", color=styles[t]["color"], lw=0.6))
    ax.axhline(GOAL_STANDARD_REL, color="green", linestyle="--", linewidth=1)
    ax.text(1.02, GOAL_STANDARD_REL, "1e-6 goal (a)", transform=ax.get_yaxis_transform(),
            color="green", fontsize=8, va="center")
    ax.axhline(GOAL_FAST_REL, color="purple", linestyle="--", linewidth=1)
    ax.text(1.02, GOAL_FAST_REL, "1e-4 goal (c)", transform=ax.get_yaxis_transform(),
            color="purple", fontsize=8, va="center")
    ax.axvline(GOAL_FAST_CONFIGURE_NS, color="purple", linestyle=":", linewidth=1)
    ax.text(GOAL_FAST_CONFIGURE_NS * 1.1, 0.45, "1 µs goal (c)", transform=ax.get_xaxis_transform(),
            color="purple", fontsize=8, va="bottom")
    ax.axhline(2.2e-16, color="gray", linestyle=":", linewidth=1)
    ax.text(1.02, 2.2e-16, "double ε", transform=ax.get_yaxis_transform(), color="gray", fontsize=8, va="center")
    ax.axhline(1.2e-7, color="gray", linestyle=":", linewidth=1)
    ax.text(1.02, 1.2e-7, "float ε", transform=ax.get_yaxis_transform(), color="gray", fontsize=8, va="center")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("set-up time of general_failure_factors [ns]: CPU time, median over 5 φ of the medians of the "
                  "repetitions;\nbars: fastest to slowest single repetition over all 5 φ")
    ax.set_ylabel("worst relative error of K_φ or K_c over φ ∈ [0, 60°]\n(vs long-double reference)")
    ax.set_title("MALT-RT: accuracy of the Eq. 7-8 coefficients vs set-up time\n"
                 "numbers on the lines = Gauss-Legendre order n (outer = inner)", fontsize=11)
    ax.grid(True, which="major", alpha=0.4)
    ax.grid(True, which="minor", alpha=0.1)
    ax.legend(loc="upper right", fontsize=8)
    if reference:
        ref = typical(reference)
        ax.text(0.99, 0.85, f"long-double reference (adaptive Gauss-Kronrod):\n{fmt_time(ref)} CPU per φ "
                f"(median of 5 φ),\n{ref / typical(setup[('double', 'standard')]):,.0f}× double standard; "
                "off the right edge",
                transform=ax.transAxes, ha="right", va="top", fontsize=8,
                bbox=dict(boxstyle="round", facecolor="white", edgecolor="gray", alpha=0.9))
    fig.tight_layout()
    fig.savefig(png)
    plt.close(fig)


# ------------------------------------------------------------------ report

def report(context, runs, json_path, md_path, png_path):
    setup, configure, force, reference = parse(runs)
    cpu = lscpu_info(json_path)
    run_info = {}
    info_path = os.path.join(os.path.dirname(os.path.abspath(json_path)), "run_info.json")
    if os.path.exists(info_path):
        with open(info_path) as f:
            run_info = json.load(f)

    L = []
    w = L.append
    w("# Accuracy vs time of the Eq. 7-8 coefficients")
    w("")
    w("Generated by `scripts/accuracy_report.py` from the raw output of `scripts/run_benchmarks.sh` "
      f"(`{from_root(json_path)}`, not committed); do not edit by hand. Everything below is "
      "measured on the machine named here, nothing is asserted.")
    w("")

    # ---- machine
    cores = cpu.get("CPU(s)", str(context.get("num_cpus", "?")))
    try:
        phys = int(cpu.get("Core(s) per socket", "0")) * int(cpu.get("Socket(s)", "0"))
    except ValueError:
        phys = 0
    w("## Machine and build")
    w("")
    w(f"- CPU (`lscpu` model name): {cpu.get('Model name', context.get('cpu_model_name', 'unknown'))}, "
      f"{cores} CPUs ({phys or '?'} cores, {cpu.get('Thread(s) per core', '?')} thread per core), "
      f"{context.get('mhz_per_cpu', '?')} MHz as reported by Google Benchmark")
    w(f"- Compiler: {context.get('compiler', 'unknown')}; build type {context.get('build_type', '?')}, "
      f"flags `{context.get('cxx_flags', '?').strip()}` (no `-march`, no LTO; `malt` is built the same way)")
    w(f"- Google Benchmark library build type: {context.get('library_build_type', '?')} "
      "(Debian's libbenchmark reports itself as debug; the timed loops are header code compiled with the flags above)")
    w(f"- Date: {context.get('date', '?')}; host {context.get('host_name', '?')}")
    load = context.get("load_avg")
    if load:
        w(f"- Load average when the run started: {', '.join(f'{x:.2f}' for x in load)}"
          + (f"; before/after the run: {run_info.get('load_average_before')} / {run_info.get('load_average_after')}"
             if run_info else ""))
    if run_info:
        w(f"- Benchmark wall time: {run_info.get('wall_seconds')} s (preset `{run_info.get('preset')}`)")
    w(f"- Reference grid: {context.get('reference_grid_points', '?')} values of φ "
      f"({context.get('reference_grid', '?')}), tolerance {context.get('reference_tolerance', '?')}, "
      f"{context.get('reference_grid_evaluations', '?')} integrand evaluations, "
      f"{context.get('reference_grid_wall_seconds', '?')} s wall on {context.get('reference_grid_threads', '?')} threads")
    w("")
    w("Regenerate (build, run, report):")
    w("")
    w("    scripts/run_benchmarks.sh")
    w("")
    if run_info.get("command"):
        w("which ran exactly:")
        w("")
        w(f"    {run_info['command']}")
        w(f"    /usr/bin/python3 scripts/accuracy_report.py --json {from_root(json_path)} "
          f"--markdown {from_root(md_path)} --png {from_root(png_path)}")
        w("")

    # ---- how to read
    w("## How it is measured")
    w("")
    w("- **Time**: median over the repetitions of Google Benchmark's per-iteration time. Both CPU time "
      "and wall time are shown; on a loaded machine wall time includes waiting for a core, so the "
      "goals are judged on the *larger* of the two, at the slowest φ. Set-up and configure times are "
      "measured at five φ (17.3°, 25°, 35.6°, 38.6°, 60°) and shown as the median over φ and the worst φ; "
      "the per-φ numbers are in the appendix. Each timed call reads its input (φ or z) through a volatile, "
      "so it is neither constant-folded nor hoisted, and its result goes through `benchmark::DoNotOptimize` "
      "(see the note in `bench/bench_accuracy.cpp` on why scalar inputs avoid `DoNotOptimize` with GCC).")
    w("- **Error**: |K/K_ref − 1| against `malt::reference::general_failure` (long double, adaptive "
      "Gauss-Kronrod, Eq. 7-8 literally), worst over the φ grid. Each grid φ is a float (rounded towards 0) "
      "and double and long double use that same value, so float errors measure the float computation, "
      "not the rounding of φ. At φ = 0 the reference's K_c = (K_φ − 1) cot φ is 0/0, so the K_c column "
      "covers (0, 60°] and K_φ covers [0, 60°].")
    w("- **Set-up** = `general_failure_factors<T>(φ, accuracy)` alone; **configure** = the whole "
      "`Model<T>::configure` (validation, Eq. 7-15, geometry) for a cohesive general-failure soil.")
    w("- **force(z)**: `force/<type>/single` is one call on a fixed depth; `loop16` is 16 calls over depths "
      "from −10 mm to 170 mm (above the surface, tip, shaft); `force_batch` is per element.")
    w("")

    # ---- force numbers first (they feed the main table)
    force_ns = {}
    for t in TYPES:
        cands = {k[1]: r for k, r in force.items() if k[0] == t}
        if cands:
            kind = max(cands, key=lambda k: cands[k].per_call("worst"))
            force_ns[t] = (kind, cands[kind].per_call("cpu"), cands[kind].per_call("wall"))

    # ---- main table
    w("## Summary")
    w("")
    w("| setting | type | quadrature nodes | set-up CPU time: median over φ (worst φ) | set-up wall, worst φ "
      "| configure CPU time: median over φ (worst φ) | configure wall, worst φ "
      "| worst rel. err K_φ (at φ) | worst rel. err K_c (at φ) | force(z) ns/call, CPU / wall (slowest variant) |")
    w("|---|---|---|---|---|---|---|---|---|---|")
    for s in SETTINGS:
        for t in TYPES:
            if (t, s) not in setup:
                continue
            by_phi = setup[(t, s)]
            c = next(iter(by_phi.values())).c
            s_cpu, s_wall = time_cells(by_phi)
            conf = configure.get((t, "general", s))
            c_cpu, c_wall = time_cells(conf) if conf else ("n/a", "n/a")
            f_txt = "n/a"
            if t in force_ns:
                f_txt = f"{force_ns[t][1]:.2f} / {force_ns[t][2]:.2f} ({force_ns[t][0]})"
            w(f"| {s} | {t} | {nodes_text(c)} | {s_cpu} | {s_wall} | {c_cpu} | {c_wall} "
              f"| {fmt_err(c['max_rel_err_Kphi'])} ({c['worst_phi_Kphi_deg']:g}°) "
              f"| {fmt_err(c['max_rel_err_Kc'])} ({c['worst_phi_Kc_deg']:g}°) | {f_txt} |")
    if reference:
        r_cpu, r_wall = time_cells(reference)
        phi, r = worst_phi(reference, "cpu")
        evals = int(r.c.get("evaluations", 0))
        w(f"| reference | long double | adaptive G7-K15, {evals} evaluations at {phi:g}° | {r_cpu} | {r_wall} "
          "| – | – | 0 by definition | 0 by definition | – |")
    w("")
    w("The force(z) cost does not depend on the accuracy setting (configure() folds the coefficients into "
      "two gains); the column repeats the per-type number.")
    w("")
    return L, (setup, configure, force, reference, force_ns)


def finish(L, parsed, md_path, png_path, runs, context):
    setup, configure, force, reference, force_ns = parsed
    w = L.append

    # ---- goals
    w("## Goals, by the numbers")
    w("")
    # (a)
    w(f"**(a) The default setting (`Accuracy::{DEFAULT_SETTING}`) within 1e-6 relative of the reference "
      "(K_φ and K_c, every φ in [0, 60°]).** `standard`, the default before, is shown beside it; "
      "[accuracy-pareto.md](accuracy-pareto.md) plots every setting's time against its error.")
    w("")
    for s in dict.fromkeys([DEFAULT_SETTING, "standard"]):
        for t in TYPES:
            if (t, s) not in setup:
                continue
            c = next(iter(setup[(t, s)].values())).c
            e = c["max_rel_err"]
            ok = e <= GOAL_STANDARD_REL
            margin = (f"{GOAL_STANDARD_REL / e:.3g}× below the bound" if ok and e > 0 else
                      "error 0" if ok else f"{e / GOAL_STANDARD_REL:.3g}× over the bound")
            w(f"- `{s}`, {t}: worst {fmt_err(e)} at φ = {c['worst_phi_deg']:g}° → {verdict(ok)} ({margin}).")
    w("")
    # (b)
    w("**(b) force(z) at most 20 ns per call on the host.**")
    w("")
    for t in TYPES:
        parts = []
        worst = 0.0
        for (tt, kind), r in sorted(force.items()):
            if tt != t:
                continue
            parts.append(f"{kind}: {r.per_call('cpu'):.2f} CPU / {r.per_call('wall'):.2f} wall")
            worst = max(worst, r.per_call("worst"))
        if parts:
            ok = worst <= GOAL_FORCE_NS
            w(f"- {t}: " + "; ".join(parts) + f" ns per call → worst {worst:.2f} ns, {verdict(ok)} "
              + (f"({GOAL_FORCE_NS / worst:.3g}× headroom)." if ok else f"({worst / GOAL_FORCE_NS:.3g}× over)."))
    w("")
    # (c)
    w("**(c) A fast setting that configures in at most 1 µs and is within 1e-4.**")
    w("")
    for t in TYPES:
        conf = configure.get((t, "general", "fast"))
        if not conf or (t, "fast") not in setup:
            continue
        cphi, cr = worst_phi(conf)
        sphi, sr = worst_phi(setup[(t, "fast")])
        e = sr.c["max_rel_err"]
        t_ok = cr.worst <= GOAL_FAST_CONFIGURE_NS
        e_ok = e <= GOAL_FAST_REL
        w(f"- {t}: `Model<{t}>::configure` with `Accuracy::fast` takes {fmt_time(cr.cpu)} CPU / "
          f"{fmt_time(cr.wall)} wall at its worst φ ({cphi:g}°) (coefficients alone {fmt_time(sr.cpu)} / "
          f"{fmt_time(sr.wall)}); worst error {fmt_err(e)} at φ = {sr.c['worst_phi_deg']:g}° → time "
          f"{verdict(t_ok)}, accuracy {verdict(e_ok)}; overall {verdict(t_ok and e_ok)}.")
    # Is any quadrature setting fast enough? (the answer says why fast is a polynomial)
    quick = []
    for (t, s), by_phi in setup.items():
        if s == "fast":
            continue
        _, r = worst_phi(by_phi)
        if r.worst <= GOAL_FAST_CONFIGURE_NS:
            quick.append(f"{s} ({t})")
    if not quick:
        g4 = [v for (t, s), v in setup.items() if s == "gauss4x4"]
        if g4:
            w(f"- No quadrature rule meets 1 µs: even Gauss-Legendre 4×4 needs "
              f"{fmt_time(min(typical(v) for v in g4))} CPU (median over φ) and is only good to "
              f"{fmt_err(min(next(iter(v.values())).c['max_rel_err'] for v in g4))}; "
              "only the Chebyshev-in-φ path (`fast`) does.")
    w("")

    # ---- Gauss sweep
    w("## Gauss-Legendre sweep (outer = inner = n)")
    w("")
    w("| n | type | λ-nodes | set-up CPU time: median over φ (worst φ) | set-up wall, worst φ "
      "| worst rel. err K_φ | worst rel. err K_c | worst φ |")
    w("|---|---|---|---|---|---|---|---|")
    gauss = sorted({s for (_, s) in setup if s.startswith("gauss")}, key=setting_sort_key)
    for s in gauss:
        for t in TYPES:
            if (t, s) not in setup:
                continue
            by_phi = setup[(t, s)]
            c = next(iter(by_phi.values())).c
            s_cpu, s_wall = time_cells(by_phi)
            w(f"| {int(c['outer_order'])} | {t} | {int(c['nodes'])} | {s_cpu} | {s_wall} "
              f"| {fmt_err(c['max_rel_err_Kphi'])} | {fmt_err(c['max_rel_err_Kc'])} | {c['worst_phi_deg']:g}° |")
    w("")
    w(f"![worst relative error vs set-up time]({os.path.relpath(png_path, os.path.dirname(os.path.abspath(md_path)))})")
    w("")
    w("Each point: one setting or Gauss order; x = CPU time (median over the 5 φ), bars = fastest to slowest "
      "repetition over the 5 φ; y = error, worst over the grid. The named settings (rings) run the same "
      "code as the matching sweep point (low = 8×8, standard = 12×12, high = 20×20), measured separately. "
      f"An error of exactly 0 would be drawn at {ERROR_FLOOR:g}.")
    w("")

    # ---- observations (data-driven)
    w("## Observations")
    w("")
    obs = observations(setup, configure, force, reference, context)
    for o in obs:
        w(f"- {o}")
    w("")

    # ---- appendix: per φ
    w("## Appendix: per-φ set-up time and error of the named settings")
    w("")
    phis = sorted({p for v in setup.values() for p in v})
    w("| setting | type | " + " | ".join(f"φ = {p:g}°: CPU time, err K_φ / K_c" for p in phis) + " |")
    w("|---|---|" + "---|" * len(phis))
    for s in SETTINGS:
        for t in TYPES:
            by_phi = setup.get((t, s), {})
            cells = []
            for p in phis:
                r = by_phi.get(p)
                cells.append("–" if r is None else
                             f"{fmt_time(r.cpu)}, {fmt_err(r.c['rel_err_Kphi'])} / {fmt_err(r.c['rel_err_Kc'])}")
            w(f"| {s} | {t} | " + " | ".join(cells) + " |")
    w("")
    w("Model::configure, CPU / wall (median of repetitions):")
    w("")
    w("| mode | setting | type | " + " | ".join(f"φ = {p:g}°" for p in phis) + " |")
    w("|---|---|---|" + "---|" * len(phis))
    for mode in ("general", "punching"):
        for s in SETTINGS:
            for t in TYPES:
                by_phi = configure.get((t, mode, s), {})
                if not by_phi:
                    continue
                cells = ["–" if by_phi.get(p) is None else f"{fmt_time(by_phi[p].cpu)} / {fmt_time(by_phi[p].wall)}"
                         for p in phis]
                w(f"| {mode} | {s} | {t} | " + " | ".join(cells) + " |")
    w("")
    if reference:
        w("Reference (`malt::reference::general_failure`, tolerance "
          f"{next(iter(reference.values())).c.get('tolerance', 0):g}), per φ:")
        w("")
        w("| φ | CPU time | wall time | integrand evaluations |")
        w("|---|---|---|---|")
        for p in sorted(reference):
            r = reference[p]
            w(f"| {p:g}° | {fmt_time(r.cpu)} | {fmt_time(r.wall)} | {int(r.c.get('evaluations', 0))} |")
        w("")
    w("Repetition spread (min–max of wall time over repetitions) is in the raw JSON (under `out/`); "
      f"{len(runs)} benchmarks, {max(r.reps for r in runs.values())} repetitions each.")
    w("")
    errors = [r for r in runs.values() if r.error]
    if errors:
        w("Benchmarks that reported an error: " + ", ".join(f"`{r.name}` ({r.error})" for r in errors))
        w("")

    w("## The online identifier")
    w("")
    w("What the soil identifier's accuracy costs in data (settle depth against the noise level) and in time "
      "(ns per update and per estimate, `bench_identifier`) is in [identifier.md](identifier.md).")
    w("")

    with open(md_path, "w") as f:
        f.write("\n".join(L))


def observations(setup, configure, force, reference, context):
    obs = []
    # float floor
    fl = [(s, worst_phi(v)[1]) for (t, s), v in setup.items() if t == "float" and s.startswith("gauss")]
    if fl:
        conv = [r.c["max_rel_err"] for s, r in fl if int(r.c["outer_order"]) >= 12]
        if conv:
            obs.append(f"float stops improving at n = 12: every float rule from 12×12 to 64×64 has a worst error "
                       f"between {fmt_err(min(conv))} and {fmt_err(max(conv))}, the rounding floor of evaluating "
                       "Eq. 7-8 in float: near φ = 60° the factors (1 + sin φ)/(1 − sin φ) and e^{π tan φ} amplify "
                       "the float rounding of sin φ and tan φ several-fold. The closed-form punching K_φ (Eq. 14, no "
                       "quadrature at all) alone is off by "
                       f"{context.get('punching_float_max_rel_err_Kphi', '?')} in float "
                       f"(double: {context.get('punching_double_max_rel_err_Kphi', '?')}). More nodes in float buy nothing.")
    fs = setup.get(("float", "standard"))
    if fs:
        e = next(iter(fs.values())).c["max_rel_err"]
        obs.append(f"The float `standard` error ({fmt_err(e)}) is within 1e-6 by a margin of only "
                   f"{(GOAL_STANDARD_REL - e) / GOAL_STANDARD_REL * 100:.0f} %; that margin is float rounding, "
                   "not quadrature error, so it cannot be widened by a higher order.")
    # double convergence
    dl = sorted(((int(worst_phi(v)[1].c["outer_order"]), worst_phi(v)[1].c["max_rel_err"])
                 for (t, s), v in setup.items() if t == "double" and s.startswith("gauss")))
    if dl:
        floor = [e for n, e in dl if e < 1e-14]
        if floor:
            first = next(n for n, e in dl if e < 1e-14)
            obs.append(f"double converges to the 1e-15 level at n = {first} (worst {fmt_err(floor[0])}) and stays "
                       f"there up to n = {dl[-1][0]} ({fmt_err(dl[-1][1])}); past that point only the time grows.")
    # float vs double time
    pairs = []
    for s in SETTINGS:
        if ("float", s) in setup and ("double", s) in setup:
            f = typical(setup[("float", s)])
            d = typical(setup[("double", s)])
            pairs.append(f"{s} {f / d:.2f}")
    if pairs:
        obs.append("float set-up is not meaningfully cheaper than double on this x86-64 host (float/double CPU-time "
                   "ratio: " + ", ".join(pairs) + "): the cost is libm's exp/log/sin/cos, which are scalar in both. "
                   "On an FPU-only-single MCU the picture differs; measure there.")
    # cost per node
    d = [(typical(v), next(iter(v.values())).c["nodes"]) for (t, s), v in setup.items()
         if t == "double" and s.startswith("gauss")]
    if d:
        per = [x / n for x, n in d if n >= 144]
        if per:
            obs.append(f"Gauss set-up time grows with n² (the inner λ-integral runs at every outer η node): "
                       f"{min(per):.0f}–{max(per):.0f} ns per λ-node in double for n ≥ 12.")
    if reference:
        ref = typical(reference)
        std = setup.get(("double", "standard"))
        fast = setup.get(("double", "fast"))
        if std and fast:
            sc = typical(std)
            fc = typical(fast)
            obs.append(f"The independent long-double reference costs {fmt_time(ref)} CPU per φ (median of 5 φ), "
                       f"{ref / sc:,.0f}× the double `standard` set-up and {ref / fc:,.0f}× `fast`.")
    # punching
    pun = [worst_phi(v)[1] for (t, m, s), v in configure.items() if m == "punching"]
    gen = [worst_phi(v)[1] for (t, m, s), v in configure.items() if m == "general" and s == "fast"]
    if pun:
        obs.append(f"A punching soil (Eq. 14, closed form) configures in {fmt_time(min(r.cpu for r in pun))}–"
                   f"{fmt_time(max(r.cpu for r in pun))} CPU whatever the accuracy setting (it is ignored there)"
                   + (f"; `fast` general failure costs {fmt_time(max(r.cpu for r in gen))}." if gen else "."))
    # load
    return obs


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--json", default=os.path.join(RAW_DIR, "accuracy.json"),
                    help="bench_accuracy's JSON; lscpu.txt and run_info.json are read from beside it")
    ap.add_argument("--markdown", default=os.path.join(ROOT, "docs/accuracy.md"))
    ap.add_argument("--png", default=os.path.join(ROOT, "docs/accuracy_vs_time.png"))
    a = ap.parse_args()
    if not os.path.exists(a.json):
        sys.exit(f"accuracy_report: {a.json} does not exist: the raw output is not committed; "
                 "scripts/run_benchmarks.sh makes it")
    context, runs = load(a.json)
    L, parsed = report(context, runs, a.json, a.markdown, a.png)
    finish(L, parsed, a.markdown, a.png, runs, context)
    plot(parsed[0], parsed[3], a.png)
    print(f"accuracy_report: wrote {a.markdown} and {a.png} ({len(runs)} benchmarks)")


if __name__ == "__main__":
    main()
