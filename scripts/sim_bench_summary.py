#!/usr/bin/env python3
"""The tables of scripts/run_sim_benchmarks.sh, from its raw output in OUT
(out/bench), written into DOC between the markers

    <!-- generated: scripts/sim_bench_summary.py -->
    <!-- end generated -->

(added at the end of DOC if it has none). Summaries only: the raw output
stays in out/bench.

    scripts/sim_bench_summary.py out/bench docs/sim-performance.md
"""
import json
import os
import re
import sys

BEGIN = "<!-- generated: scripts/sim_bench_summary.py -->"
END = "<!-- end generated -->"
SCENES = [("small", "bench/sim_bench_scene.toml"), ("50k", "bench/sim_bench_scene_50k.toml")]
GOALS = {  # issue 20, on the 50k scene, 1 thread [ns per particle-step per core]
    "hertz,damping,tangential": 60.0,
    "hertz,damping,tangential,rolling,twisting": 80.0,
    "hertz,damping,tangential,rolling,twisting,cohesion": 110.0,
}


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def bench_rows(out, key, threads):
    path = os.path.join(out, f"sim_bench_{key}_{threads}.json")
    if not os.path.exists(path):
        return None, {}
    data = json.loads(read(path))
    return data, {r["effects"]: r for r in data["rows"]}


def liggghts(out, key):
    """{ranks: {phase: (steps, loop_s, ns)}} from run_liggghts_bench.sh's output."""
    path = os.path.join(out, f"liggghts_{key}.txt")
    if not os.path.exists(path):
        return {}
    runs, ranks = {}, None
    for line in read(path).splitlines():
        m = re.match(r"np=(\d+) ", line)
        if m:
            ranks = int(m.group(1))
            runs[ranks] = {}
            continue
        m = re.match(r"\s+(settle|relax|penetrate|all)\s+(\d+)\s+([\d.]+)\s+([\d.]+)", line)
        if m and ranks is not None:
            runs[ranks][m.group(1)] = (int(m.group(2)), float(m.group(3)), float(m.group(4)))
    return runs


def whole_run(out, key):
    """(steps, wall_s, user_s, max_rss_kb) of our whole run, or None."""
    text_path = os.path.join(out, f"whole_{key}.txt")
    time_path = os.path.join(out, f"whole_{key}_time.txt")
    if not (os.path.exists(text_path) and os.path.exists(time_path)):
        return None
    m = re.search(r"(\d+) steps in ([\d.]+) s wall", read(text_path))
    t = dict(re.findall(r"(\w+) ([\d.]+)", read(time_path)))
    if not m or "wall_s" not in t:
        return None
    return int(m.group(1)), float(t["wall_s"]), float(t.get("user_s", "nan")), float(t.get("max_rss_kb", "nan"))


def phase_costs(out, key):
    """The whole run's phase_costs.json (malt-sim run writes it), or None."""
    path = os.path.join(out, f"whole_{key}", "phase_costs.json")
    if not os.path.exists(path):
        return None
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def phase_table(costs):
    """Markdown rows: each phase's steps, rebuilds and what the rebuilds cost."""
    lines = ["| phase | steps | rebuilds (steps per rebuild) | wall [s] | of it rebuilds | a rebuild [ns per grain] | "
             "rebuild by stage: sort / search / file / carry / store |",
             "|---|---|---|---|---|---|---|"]
    for p in costs["phases"]:
        r = p["rebuild_seconds"]
        total = r["total"]
        stages = " / ".join(f"{100 * r[k] / total:.0f} %" if total > 0 else "-"
                            for k in ("sort", "search", "file", "carry", "store"))
        per = p.get("steps_per_rebuild")
        lines.append(f"| {p['phase']} | {p['steps']:,} | {p['rebuilds']:,} ({fmt(per, 0)}) | {p['seconds']:.1f} | "
                     f"{100 * p['rebuild_share']:.1f} % | {fmt(p.get('ns_per_grain_per_rebuild'), 0)} | {stages} |")
    return lines


def fmt(v, digits=1):
    return "-" if v is None else f"{v:.{digits}f}"


def scene_section(out, key, scene):
    one_meta, one = bench_rows(out, key, "1thread")
    _, two = bench_rows(out, key, "2threads")
    if one_meta is None:
        return []
    lines = [f"### {scene}: {one_meta['grains']:,} grains, {one_meta['steps']:,} steps a run, "
             f"{one_meta['rounds']} rounds (fastest shown)", "",
             "| effects | 1 thread [ns] | 2 threads [ns per core] | 2 threads / 1 thread (speed) | "
             "entries per grain | issue 20's goal (50k, 1 thread) |",
             "|---|---|---|---|---|---|"]
    for effects, r in one.items():
        t1 = r["ns_per_particle_step_per_core"]
        r2 = two.get(effects)
        t2 = r2["ns_per_particle_step_per_core"] if r2 else None
        speed = 2.0 * t1 / t2 if t2 else None
        goal = GOALS.get(effects)
        goal_txt = "-" if goal is None or key != "50k" else (f"≤ {goal:.0f}: {'met' if t1 <= goal else 'not met'}")
        lines.append(f"| {effects} | {t1:.1f} | {fmt(t2)} | {fmt(speed, 2)}× | "
                     f"{r['neighbour_entries_per_grain']:.1f} | {goal_txt} |")
    lines.append("")
    lines.append(f"Engine memory: at most {one_meta['bytes_per_grain']:.0f} bytes per grain (1 thread).")
    lig = liggghts(out, key)
    hh = one.get("hertz,damping,tangential")
    if lig and hh:
        lines.append("")
        lines.append("| LIGGGHTS 3.8, same scene, same run | penetration [ns per particle-step per core] | "
                     "ours, hertz/history [ns] | LIGGGHTS / ours | whole deck, loop time [s] (steps) |")
        lines.append("|---|---|---|---|---|")
        for ranks in sorted(lig):
            ph = lig[ranks]
            pen = ph.get("penetrate")
            ours = hh["ns_per_particle_step_per_core"] if ranks == 1 else (two.get("hertz,damping,tangential") or {}).get(
                "ns_per_particle_step_per_core")
            ratio = pen[2] / ours if pen and ours else None
            total = ph.get("all")
            lines.append(f"| {ranks} rank{'s' if ranks > 1 else ''} | {fmt(pen[2] if pen else None)} | {fmt(ours)} | "
                         f"{fmt(ratio, 2)}× | {fmt(total[1] if total else None)} ({total[0] if total else '-'}) |")
    elif hh:
        lines.append("")
        lines.append("LIGGGHTS: not run (SKIP_LIGGGHTS=1 or not installed).")
    whole = whole_run(out, key)
    if whole:
        steps, wall, user, rss = whole
        grains = one_meta["grains"]
        line = (f"Whole run of ours (`malt-sim run`, rain, settle, relax, penetrate; 1 thread on CPU 0): "
                f"{wall:.1f} s wall, {user:.1f} s user, {steps:,} steps, peak RSS of the process "
                f"{rss / 1024:.0f} MiB ({rss * 1024 / grains:,.0f} bytes per grain)")
        if lig.get(1, {}).get("all"):
            lsteps, lloop, _ = lig[1]["all"]
            # Per step as well: ours stops settling once settled, LIGGGHTS's
            # deck runs its settle_time_max, so the step counts can differ.
            per_step = (lloop / lsteps) / (wall / steps)
            line += (f"; LIGGGHTS's whole deck on 1 rank: {lloop:.1f} s of loop time over {lsteps:,} steps: "
                     f"{lloop / wall:.2f}× our wall time, {per_step:.2f}× per step")
        lines.append("")
        lines.append(line + ".")
        costs = phase_costs(out, key)
        if costs:
            lines += ["", "The whole run by phase (its phase_costs.json; the rain falls in the settle phase):", ""]
            lines += phase_table(costs)
    lines.append("")
    return lines


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    out, doc = sys.argv[1], sys.argv[2]
    machine = read(os.path.join(out, "machine.txt")).strip().splitlines() if os.path.exists(
        os.path.join(out, "machine.txt")) else []
    body = [BEGIN, "", "Generated by `scripts/run_sim_benchmarks.sh` (raw output in out/bench/):", ""]
    body += [f"- {m}" for m in machine] + [""]
    for key, scene in SCENES:
        body += scene_section(out, key, scene)
    body.append(END)
    text = read(doc)
    block = "\n".join(body)
    if BEGIN in text and END in text:
        text = text[:text.index(BEGIN)] + block + text[text.index(END) + len(END):]
    else:
        text = text.rstrip("\n") + "\n\n" + block + "\n"
    tmp = doc + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(tmp, doc)
    print(f"sim_bench_summary: wrote the tables into {doc}")


if __name__ == "__main__":
    main()
