#!/usr/bin/python3
"""Our engine and LIGGGHTS on the same beds (issue 16, part 4; docs/liggghts.md).

For each seed, our engine rains, settles and relaxes one dry Hertz + history
bed (`malt-sim prepare`); then the same cone penetrates that bed twice, once
in each engine (`malt-sim run --bed`, `malt-sim run --engine liggghts --bed`:
LIGGGHTS reads the grains with read_data). Both runs start from the same
positions, radii and velocities; LIGGGHTS's contacts start without
tangential history (read_data carries none). With `whole`, one seed also
runs the whole scene in each engine (rain, settle, relax, penetrate), for
the speed of a whole run side by side.

  scripts/liggghts_cross_check.py run [SEED ...]   prepare and penetrate (seeds 1 2 3 by default)
  scripts/liggghts_cross_check.py whole [SEED]     the whole scene in both engines (seed 1)
  scripts/liggghts_cross_check.py summary [--check]  OUT/summary.md and summary.json; --check: exit 1
                                                  unless the engines differ by no more than seeds do

The scene is the accuracy sweep's base scale (scripts/sim_accuracy_sweep.py:
cone Theta = 30 deg, R = 5 mm, 10 mean grains across, box 3 diameters,
floor 1 diameter below the buried tip, E = 1e7 Pa, dt = 0.3 T_R, type C's
mu_gg = 0.8), with rolling off: Hertz, damping and tangential history only,
which LIGGGHTS 3.8 has as we do. Environment: OUT (default
out/liggghts_cross), SIM, MALT (the binaries), RANKS (LIGGGHTS's, default 1;
our engine gets as many threads), SCENE (a scene file to use instead of the
base scale, made dry Hertz + history the same way: the test's tiny bed). Resumable: a finished step (its
done.json) is kept. Each process's wall and CPU time come from /usr/bin/time.

Differences are the accuracy sweep's metric: the RMS over depth of F - F_ref
over the RMS of F_ref, at F_ref's sample depths in [0.3 h, h] (h: the tip's
height; with SCENE, its target depth). Between engines F_ref is ours on the
same bed; between seeds each pair of seeds in one engine, both ways. The bar
(--check): the engines' mean difference is at most the smaller of the two
engines' mean seed-to-seed differences.
"""
import csv
import itertools
import json
import os
import re
import statistics
import subprocess
import sys
import time
import tomllib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sim_accuracy_sweep as sweep  # noqa: E402  (the base scale, the cost parser, the metric's helpers)

ROOT = sweep.ROOT
OUT = os.environ.get("OUT", os.path.join(ROOT, "out", "liggghts_cross"))
SIM, MALT = sweep.SIM, sweep.MALT
RANKS = int(os.environ.get("RANKS", "1"))
BASE_SCENE = os.environ.get("SCENE", "")
ENGINES = ("malt-sim", "liggghts")


def dry_hertz(text):
    """The scene with Hertz, damping and tangential history only (its own [effects] replaced)."""
    text = re.sub(r"(?ms)^\[effects\].*?(?=^\[)", "", text)
    text = re.sub(r"(?m)^rolling_shape = .*$", "rolling_shape = 0", text)
    effects = ("[effects]   # what LIGGGHTS 3.8 has as we do: no Eq. 2, no Eq. 3\n"
               "damping = true\ntangential = true\nrolling = false\ntwisting = false\ncohesion = false\n\n")
    return text.replace("[grains]\n", effects + "[grains]\n", 1)


def put(key, value, text):
    new, n = re.subn(rf"(?m)^{key}\s*=.*$", f"{key} = {value}", text)
    if n != 1:
        raise RuntimeError(f"{BASE_SCENE}: no single '{key} =' line")
    return new


def scene_text(seed):
    if BASE_SCENE:
        text = open(BASE_SCENE).read()
        text = put("seed", seed, text)
        text = put("name", f'"xcheck-seed{seed}"', text)
        if not re.search(r"(?m)^\[output\]", text):
            text += "\n[output]\ndirectory = \"\"\n"
        if not re.search(r"(?m)^directory\s*=", text):
            text = text.replace("[output]\n", '[output]\ndirectory = ""\n', 1)
    else:
        text = sweep.scene_text(f"seed{seed}", dict(sweep.BASE, seed=seed))
        text = text.replace('name = "acc-seed', 'name = "xcheck-seed')
    text = put("directory", f'"{os.path.join(OUT, f"seed{seed}", "bed")}"', text)
    return dry_hertz(text)


def target_depth():
    """The window's h: the scene's target depth (the base scale's is the tip's height)."""
    if not BASE_SCENE:
        return sweep.geometry(sweep.BASE)["h"]
    with open(BASE_SCENE, "rb") as f:
        return float(tomllib.load(f)["penetration"]["target_depth"])


def timed(cmd, timing):
    """Runs cmd under /usr/bin/time -v: (returncode, stdout, stderr, cost)."""
    proc = subprocess.run(["nice", "-n", "10", "/usr/bin/time", "-v", "-o", timing] + cmd,
                          capture_output=True, text=True)
    cost = sweep.process_cost(timing, proc.returncode)
    os.remove(timing)
    return proc, cost


def validate(run_dir):
    """k and R^2 of Eq. 10 per model variant, from malt validate."""
    val = subprocess.run([MALT, "validate", "--log", os.path.join(run_dir, "run.lcm"), "--out",
                          os.path.join(run_dir, "validation")], capture_output=True, text=True)
    if val.returncode != 0:
        raise RuntimeError(f"malt validate {run_dir}: exit {val.returncode}: {val.stderr[-500:]}")
    with open(os.path.join(run_dir, "validation", "validation.csv")) as f:
        return {r["variant"]: dict(k=float(r["k"]), r_squared=float(r["r_squared"])) for r in csv.DictReader(f)}


def step(name, d, cmd, after=None):
    """One resumable process: d/done.json holds its cost (and what `after` adds)."""
    done_path = os.path.join(d, "done.json")
    if os.path.exists(done_path):
        print(f"== {name}: done", flush=True)
        return sweep.load_json(done_path, {})
    print(f"== {name} ({time.strftime('%H:%M:%S')})", flush=True)
    os.makedirs(os.path.dirname(d), exist_ok=True)
    proc, cost = timed(cmd, d + ".time")
    if proc.returncode != 0:
        raise RuntimeError(f"{name}: exit {proc.returncode}:\n{proc.stdout[-1000:]}{proc.stderr[-2000:]}")
    done = dict(cost=cost, stdout=proc.stdout.strip().splitlines()[-3:])
    if after:
        done.update(after(d))
    sweep.write_atomic(done_path, json.dumps(done, indent=1))
    print(f"   {name}: {cost['wall_s']:.0f} s wall, {cost['user_s']:.0f} s CPU", flush=True)
    return done


def liggghts_args():
    args = ["--engine", "liggghts", "--ranks", str(RANKS), "--mpirun-arg=--oversubscribe"]
    if os.geteuid() == 0:  # Open MPI refuses root without it
        args.append("--mpirun-arg=--allow-run-as-root")
    return args


def run_seed(seed):
    base = os.path.join(OUT, f"seed{seed}")
    os.makedirs(base, exist_ok=True)
    scene = os.path.join(base, "scene.toml")
    sweep.write_atomic(scene, scene_text(seed))
    bed = os.path.join(base, "bed")
    step(f"seed {seed}: prepare (ours)", bed, [SIM, "prepare", scene, "--out", bed, "--threads", str(RANKS), "--quiet"])
    bed_bin = os.path.join(bed, "bed.bin")
    ours = os.path.join(base, "malt-sim")
    step(f"seed {seed}: penetrate (ours)", ours,
         [SIM, "run", scene, "--bed", bed_bin, "--out", ours, "--threads", str(RANKS), "--quiet"],
         lambda d: dict(k=validate(d)))
    theirs = os.path.join(base, "liggghts")
    step(f"seed {seed}: penetrate (LIGGGHTS)", theirs,
         [SIM, "run", scene, "--bed", bed_bin, "--out", theirs, "--quiet"] + liggghts_args(),
         lambda d: dict(k=validate(d)))


def run_whole(seed):
    base = os.path.join(OUT, f"whole-seed{seed}")
    os.makedirs(base, exist_ok=True)
    scene = os.path.join(base, "scene.toml")
    sweep.write_atomic(scene, scene_text(seed))
    for engine in ENGINES:
        d = os.path.join(base, engine)
        extra = liggghts_args() if engine == "liggghts" else ["--threads", str(RANKS)]
        step(f"whole seed {seed}: {engine}", d, [SIM, "run", scene, "--out", d, "--quiet"] + extra,
             lambda d: dict(k=validate(d)))


rms_difference = sweep.rms_difference  # the sweep's metric, one run folder against another


def mean_std(values):
    if not values:
        return float("nan"), float("nan")
    return statistics.mean(values), (statistics.stdev(values) if len(values) > 1 else float("nan"))


def summary(check=False):
    h = target_depth()
    seeds = sorted(int(n[4:]) for n in os.listdir(OUT) if re.fullmatch(r"seed\d+", n) and all(
        os.path.exists(os.path.join(OUT, n, e, "done.json")) for e in ENGINES))
    rows, engine_diff = [], []
    for s in seeds:
        d = {e: os.path.join(OUT, f"seed{s}", e) for e in ENGINES}
        done = {e: sweep.load_json(os.path.join(d[e], "done.json"), {}) for e in ENGINES}
        diff = rms_difference(d["liggghts"], d["malt-sim"], h)
        engine_diff.append(diff)
        rows.append(dict(seed=s, rms_difference=diff, **{f"k_{e}": done[e]["k"]["modified"]["k"] for e in ENGINES},
                         **{f"wall_{e}": done[e]["cost"]["wall_s"] for e in ENGINES},
                         **{f"cpu_{e}": done[e]["cost"]["user_s"] for e in ENGINES},
                         prepare_wall=sweep.load_json(os.path.join(OUT, f"seed{s}", "bed", "done.json"), {})
                         .get("cost", {}).get("wall_s")))
    seed_diff = {e: [rms_difference(os.path.join(OUT, f"seed{a}", e), os.path.join(OUT, f"seed{b}", e), h)
                     for a, b in itertools.permutations(seeds, 2)] for e in ENGINES}
    result = dict(h=h, seeds=seeds, rows=rows, engine_difference=mean_std(engine_diff),
                  seed_difference={e: mean_std(v) for e, v in seed_diff.items()},
                  k={e: mean_std([r[f"k_{e}"] for r in rows]) for e in ENGINES})
    whole = {}
    for e in ENGINES:
        p = os.path.join(OUT, "whole-seed1", e, "done.json")
        if os.path.exists(p):
            j = sweep.load_json(p, {})
            whole[e] = dict(wall_s=j["cost"]["wall_s"], cpu_s=j["cost"]["user_s"], k=j["k"]["modified"]["k"])
    result["whole_seed1"] = whole
    sweep.write_atomic(os.path.join(OUT, "summary.json"), json.dumps(result, indent=1))

    lines = [f"Same-bed cross-check, {len(seeds)} seeds, RMS differences over [0.3 h, h], h = {h * 1e3:.2f} mm, "
             f"{RANKS} thread/rank each", "",
             "| seed | RMS diff LIGGGHTS vs ours | k ours | k LIGGGHTS | penetration wall ours [s] | "
             "penetration wall LIGGGHTS [s] | LIGGGHTS / ours | prepare (ours) [s] |",
             "|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        lines.append(f"| {r['seed']} | {r['rms_difference']:.3f} | {r['k_malt-sim']:.3f} | {r['k_liggghts']:.3f} | "
                     f"{r['wall_malt-sim']:.1f} | {r['wall_liggghts']:.1f} | "
                     f"{r['wall_liggghts'] / r['wall_malt-sim']:.2f} | {r['prepare_wall'] or float('nan'):.0f} |")
    m, sd = result["engine_difference"]
    lines += ["", f"- engines, same bed: RMS difference {m:.3f} ± {sd:.3f} (mean ± std over seeds)"]
    for e in ENGINES:
        m, sd = result["seed_difference"][e]
        km, ks = result["k"][e]
        lines.append(f"- seeds, {e}: RMS difference {m:.3f} ± {sd:.3f} over {len(seed_diff[e])} ordered pairs; "
                     f"k {km:.3f} ± {ks:.3f}")
    if whole:
        lines.append("- whole run, seed 1: " + "; ".join(
            f"{e} {w['wall_s']:.0f} s wall, {w['cpu_s']:.0f} s CPU, k {w['k']:.3f}" for e, w in whole.items()))
    engines_mean = result["engine_difference"][0]
    seeds_mean = min(result["seed_difference"][e][0] for e in ENGINES)
    ok = len(seeds) >= 2 and engines_mean <= seeds_mean
    lines.append(f"- the bar, engines <= seeds: {engines_mean:.3f} against {seeds_mean:.3f}: "
                 + ("met" if ok else "NOT met"))
    text = "\n".join(lines) + "\n"
    sweep.write_atomic(os.path.join(OUT, "summary.md"), text)
    print(text, end="")
    if check and not ok:
        sys.exit("liggghts_cross_check: the engines differ by more than seeds do (or fewer than 2 seeds)")


def main():
    cmd = sys.argv[1] if len(sys.argv) > 1 else "run"
    try:
        if cmd == "run":
            for s in [int(a) for a in sys.argv[2:]] or [1, 2, 3]:
                run_seed(s)
        elif cmd == "whole":
            run_whole(int(sys.argv[2]) if len(sys.argv) > 2 else 1)
        elif cmd == "summary":
            summary(check="--check" in sys.argv[2:])
        else:
            sys.exit(__doc__)
    except RuntimeError as e:
        sys.exit(f"liggghts_cross_check: {e}")


if __name__ == "__main__":
    main()
