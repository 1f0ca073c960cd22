#!/usr/bin/python3
"""What the simulator's accuracy costs in time (issue 15, part 1).

One condition (CONDITION: C-dry-cone30, the default, is the paper's type C,
dry, cone Theta = 30 deg, mu_og = 0.3, general failure by Table 7;
B-cohesive-tp45 is type B, cohesive, TP Theta = 45 deg, punching) is run at a base scale and then with one factor
changed at a time: box width / intruder diameter, intruder diameter / mean
grain diameter, floor depth below the buried tip, Young's modulus (time step
scaled with its Rayleigh time), and the time step as a fraction of the
Rayleigh time. The base scale is run with several seeds.

  scripts/sim_accuracy_sweep.py run [POINT ...]   run the points (all, in cost order, by default)
  scripts/sim_accuracy_sweep.py summary          write OUT/summary.md, summary.csv, accuracy_vs_time.png
  scripts/sim_accuracy_sweep.py list             the points and their grain counts

Resumable: a point with OUT/NAME/done.json is kept, an interrupted one
resumes from its checkpoint; each process's wall time and peak memory
(/usr/bin/time) are added to OUT/NAME/cost.json. Runs use one thread under
`nice -n 19`, so a share of the machine is left for other work.
Environment: CONDITION, OUT (default out/sim_accuracy for C-dry-cone30,
out/sim_accuracy_CONDITION otherwise), SIM, MALT (the binaries).

Error against the most resolved run of a factor's axis: the RMS over depth
of F - F_ref divided by the RMS of F_ref, at the reference's sample depths
in [0.3 h, h] (h: the tip's height), with F interpolated linearly in depth;
and the change of k (Eq. 10). Not the RMS of the pointwise ratio: at 0.3 h
a sample holds a few grains' worth of force, and two seeds of the same scene
differ there by a factor of two, which would swamp the deeper samples.
"""
import csv
import json
import math
import os
import re
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# The conditions the sweep can vary (issue 15: one dry, one cohesive): Table 1's
# mu_gg, chi, phi and C (1000 Pa x mu_gg when cohesive), Table 7's mode, and the
# intruder, whose half width l (the cone's R) stays fixed while the grains
# change size. A TP has l_c = 2 l (Table 2).
CONDITIONS = {
    "C-dry-cone30": dict(type="C", mu=0.8, chi=0.6, phi=35.6, cohesion=0.0, failure_mode=0,
                         shape="cone", theta=30.0, half_width=5e-3),
    "B-cohesive-tp45": dict(type="B", mu=0.2, chi=0.2, phi=25.0, cohesion=200.0, failure_mode=1,
                            shape="triangular_prism", theta=45.0, half_width=5e-3),
}
CONDITION = os.environ.get("CONDITION", "C-dry-cone30")
if CONDITION not in CONDITIONS:
    sys.exit(f"CONDITION={CONDITION}: one of {', '.join(CONDITIONS)}")
COND = CONDITIONS[CONDITION]
OUT = os.environ.get("OUT", os.path.join(ROOT, "out", "sim_accuracy" if CONDITION == "C-dry-cone30"
                                         else "sim_accuracy_" + CONDITION))
SIM = os.environ.get("SIM", os.path.join(ROOT, "build", "ci", "sim", "malt-sim"))
MALT = os.environ.get("MALT", os.path.join(ROOT, "build", "ci", "estimator", "malt"))

MEAN_D3_PAPER = (1.7**3 + 2 * 2.0**3 + 2.3**3) / 4 * 1e-9  # <d^3> of 1.7/2.0/2.3 mm in 1:2:1 [m^3]
MEAN_D_PAPER = 2.0e-3
R_MIN_PAPER = 0.85e-3
POISSON, DENSITY = 0.25, 2500.0

BASE = dict(box=3.0, grains_across=10.0, floor=1.0, modulus=1e7, dt_fraction=0.3, seed=1)
CONE_R = COND["half_width"]  # the intruder's half width [m] at every point: the grains change size instead
THETA_DEG = COND["theta"]


def rayleigh_time(modulus, r_min):
    """sim/engine/contact_law.hpp: T_R = pi r sqrt(rho/G) / (0.1631 nu + 0.8766)."""
    g = modulus / (2 * (1 + POISSON))
    return math.pi * r_min * math.sqrt(DENSITY / g) / (0.1631 * POISSON + 0.8766)


def points():
    """(name, axis, params) in the order they are run: cheapest first."""
    out = [("base-s1", "base", dict(BASE))]
    def vary(axis, key, values):
        for v in values:
            p = dict(BASE, **{key: v})
            out.append((f"{axis}-{v:g}", axis, p))
    vary("grains", "grains_across", [6])
    vary("box", "box", [2])
    for s in (2, 3):
        out.append((f"base-s{s}", "base", dict(BASE, seed=s)))
    vary("floor", "floor", [0.5, 2])
    vary("dt", "dt_fraction", [0.55, 0.15])
    vary("box", "box", [4])
    vary("modulus", "modulus", [1e8])
    vary("grains", "grains_across", [15])
    vary("box", "box", [6])
    vary("modulus", "modulus", [1e9])
    vary("grains", "grains_across", [20])
    # A cost saver (penetration.freeze_beyond): every value penetrates one
    # bed prepared at the base scale (OUT/freeze-bed), so the axis's cost is
    # the penetration's alone and its error is the freezing's alone;
    # freeze-0 (nothing frozen) is its reference.
    for v in (0, 1.25, 1.0, 0.75):
        out.append((f"freeze-{v:g}", "freeze", dict(BASE, freeze=v)))
    return out


def geometry(p):
    scale = 2 * CONE_R / p["grains_across"] / MEAN_D_PAPER
    width = 2 * CONE_R
    h = CONE_R / math.tan(math.radians(THETA_DEG))   # the tip's height: buried at z = h
    box = p["box"] * width
    bed_height = h + p["floor"] * width
    grain_volume = math.pi / 6 * MEAN_D3_PAPER * scale**3
    particles = int(round(0.6 * box * box * bed_height / grain_volume))   # psi = 0.6, as the paper's beds
    dt = p["dt_fraction"] * rayleigh_time(p["modulus"], R_MIN_PAPER * scale)
    return dict(scale=scale, h=h, box=box, bed_height=bed_height, particles=particles, dt=dt)


def scene_text(name, p):
    g = geometry(p)
    freeze_line = f"freeze_beyond = {p['freeze']:g}\n" if p.get("freeze") else ""
    prism_line = f"prism_length = {2 * CONE_R:g}\n" if COND["shape"] == "triangular_prism" else ""
    cohesion_lines = f"cohesion = {COND['cohesion']:g}\n[effects]\ncohesion = true\n" if COND["cohesion"] > 0 else ""
    return f"""# generated by scripts/sim_accuracy_sweep.py: {json.dumps(p)}
[scene]
name = "acc-{name}"
seed = {p["seed"]}
bed_type = "{COND["type"]}"
repose_angle_deg = {COND["phi"]:g}
failure_mode = {COND["failure_mode"]}
threads = 1
[material]
youngs_modulus = {p["modulus"]:g}
poisson_ratio = {POISSON}
restitution = 0.9
density = {DENSITY:g}
[grains]
friction = {COND["mu"]:g}
rolling_shape = {COND["chi"]:g}
{cohesion_lines}[bed]
size_x = {g["box"]:.6g}
size_y = {g["box"]:.6g}
particles = {g["particles"]}
diameter_scale = {g["scale"]:.6g}
[engine]
timestep = {g["dt"]:.4g}
[preparation]
settle_speed = 0.01
relax_time = 0.02
[intruder]
shape = "{COND["shape"]}"
tip_half_angle_deg = {THETA_DEG:g}
base_half_width = {CONE_R:g}
{prism_line}body_length = {CONE_R:g}
interface_friction = 0.3
[penetration]
velocity = 0.05
start_gap = {0.5e-3 * g["scale"]:.4g}
target_depth = {g["h"]:.6g}
sample_dz = {g["h"] / 20:.4g}
{freeze_line}[output]
directory = "{os.path.join(OUT, name)}"
checkpoint_every_s = 60
"""


def write_atomic(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def load_json(path, default):
    try:
        with open(path) as f:
            return json.load(f)
    except FileNotFoundError:
        return default


def process_cost(timing, exit_code):
    """Wall, CPU and peak memory of one process from /usr/bin/time -v's file."""
    t = open(timing).read() if os.path.exists(timing) else ""
    wall = re.search(r"Elapsed \(wall clock\) time.*: (?:(\d+):)?(\d+):([\d.]+)", t)
    rss = re.search(r"Maximum resident set size \(kbytes\): (\d+)", t)
    user = re.search(r"User time \(seconds\): ([\d.]+)", t)
    signal = re.search(r"Command terminated by signal (\d+)", t)
    if exit_code is None:
        exit_code = -int(signal.group(1)) if signal else None
    wall_s = (int(wall.group(1) or 0) * 3600 + int(wall.group(2)) * 60 + float(wall.group(3))) if wall else None
    return dict(exit=exit_code, wall_s=wall_s, user_s=float(user.group(1)) if user else None,
                max_rss_kib=int(rss.group(1)) if rss else None)


def run_point(name, p):
    d = os.path.join(OUT, name)
    if os.path.exists(os.path.join(d, "done.json")):
        print(f"== {name}: done", flush=True)
        return True
    os.makedirs(OUT, exist_ok=True)
    scene = os.path.join(OUT, name + ".toml")
    write_atomic(scene, scene_text(name, p))
    ckpt = os.path.join(d, "checkpoint.bin")
    args = ["run", "--resume", ckpt] if os.path.exists(ckpt) else ["run", scene]
    bed_steps = 0
    if "freeze" in p:
        bed, bed_steps = freeze_bed()
        if bed is None:
            return False
        if args[1] != "--resume":
            args += ["--bed", bed]
    print(f"== {name} ({time.strftime('%H:%M:%S')}, {geometry(p)['particles']} grains)", flush=True)
    timing = os.path.join(OUT, name + ".time")
    os.makedirs(d, exist_ok=True)
    cost_path = os.path.join(d, "cost.json")
    cost = load_json(cost_path, {"processes": []})
    if os.path.exists(timing):  # a process whose sweep died before it could record it
        cost["processes"].append(process_cost(timing, None))
        write_atomic(cost_path, json.dumps(cost, indent=1))
        os.remove(timing)
    cmd = ["nice", "-n", "19", "/usr/bin/time", "-v", "-o", timing, SIM] + args + ["--threads", "1", "--quiet"]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    cost["processes"].append(process_cost(timing, proc.returncode))
    write_atomic(cost_path, json.dumps(cost, indent=1))
    if os.path.exists(timing):
        os.remove(timing)
    if proc.returncode != 0:
        print(f"   {name} exited {proc.returncode}:\n{proc.stderr[-2000:]}", flush=True)
        return False
    m = re.search(r"run \S+: (\d+) grains, packing ([\d.]+) \((\w+|NOT settled)\), surface at ([\d.]+) mm, "
                  r"(\d+) samples to ([\d.]+) mm, (\d+) steps", proc.stdout)
    val = subprocess.run([MALT, "validate", "--log", os.path.join(d, "run.lcm"), "--out", os.path.join(d, "validation")],
                         capture_output=True, text=True)
    if val.returncode != 0:
        print(f"   {name}: malt validate exited {val.returncode}:\n{val.stderr[-1000:]}", flush=True)
        return False
    k = {}
    with open(os.path.join(d, "validation", "validation.csv")) as f:
        for row in csv.DictReader(f):
            k[row["variant"]] = dict(k=float(row["k"]), r_squared=float(row["r_squared"]))
    done = dict(point=name, params=p, geometry=geometry(p), grains=int(m.group(1)), packing=float(m.group(2)),
                settled=m.group(3) == "settled", steps=int(m.group(7)), k=k,
                wall_s=sum(x["wall_s"] or 0 for x in cost["processes"]),
                cpu_s=sum(x["user_s"] or 0 for x in cost["processes"]),
                max_rss_kib=max(x["max_rss_kib"] or 0 for x in cost["processes"]))
    done["steps"] -= bed_steps  # a point on a prepared bed: the penetration's steps only
    done["particle_steps"] = done["grains"] * done["steps"]
    write_atomic(os.path.join(d, "done.json"), json.dumps(done, indent=1))
    print(f"   {name}: {done['grains']} grains, packing {done['packing']:.3f}, {done['steps']} steps, "
          f"{done['wall_s']:.0f} s, k {k['modified']['k']:.3f}", flush=True)
    return True


def freeze_bed():
    """The base scale's bed that the freeze axis penetrates (prepared once): its path and steps."""
    d = os.path.join(OUT, "freeze-bed")
    info = load_json(os.path.join(d, "bed.json"), None)
    if info:
        return info["bed"], info["steps"]
    os.makedirs(d, exist_ok=True)
    scene = os.path.join(OUT, "freeze-bed.toml")
    write_atomic(scene, scene_text("freeze-bed", dict(BASE)))
    print(f"== freeze-bed ({time.strftime('%H:%M:%S')})", flush=True)
    proc = subprocess.run(["nice", "-n", "19", SIM, "prepare", scene, "--out", d, "--threads", "1", "--quiet"],
                          capture_output=True, text=True)
    m = re.search(r"ready: .*, (\d+) steps; wrote (\S+)", proc.stdout)
    if proc.returncode != 0 or not m:
        print(f"   freeze-bed: malt-sim prepare exited {proc.returncode}:\n{proc.stderr[-2000:]}", flush=True)
        return None, 0
    info = dict(bed=m.group(2), steps=int(m.group(1)))
    write_atomic(os.path.join(d, "bed.json"), json.dumps(info, indent=1))
    return info["bed"], info["steps"]


def point_cost(name):
    """Wall and CPU (user) seconds over every process of a point, resumes included."""
    cost = load_json(os.path.join(OUT, name, "cost.json"), {"processes": []})["processes"]
    return dict(wall_s=sum(x["wall_s"] or 0 for x in cost), cpu_s=sum(x["user_s"] or 0 for x in cost))


def run_samples(run_dir):
    """(depth, F_z) of a run folder's samples.csv."""
    z, f = [], []
    with open(os.path.join(run_dir, "samples.csv")) as fh:
        for row in csv.DictReader(fh):
            z.append(float(row["depth_m"]))
            f.append(float(row["force_z_N"]))
    return z, f


def interp(z, f, x):
    for i in range(1, len(z)):
        if z[i] >= x:
            a = (x - z[i - 1]) / (z[i] - z[i - 1])
            return f[i - 1] + a * (f[i] - f[i - 1])
    return f[-1] if abs(x - z[-1]) < 1e-12 else None


def rms_difference(run_dir, ref_dir, h):
    """The metric (module docstring) of one run folder against another."""
    zr, fr = run_samples(ref_dir)
    z, f = run_samples(run_dir)
    diff2 = ref2 = 0.0
    for x, y in zip(zr, fr):
        if 0.3 * h - 1e-12 <= x <= h + 1e-12:
            v = interp(z, f, x)
            if v is not None:
                diff2 += (v - y) ** 2
                ref2 += y * y
    return math.sqrt(diff2 / ref2) if ref2 > 0 else float("nan")


def rms_error(name, ref):
    h = load_json(os.path.join(OUT, ref, "done.json"), {})["geometry"]["h"]
    return rms_difference(os.path.join(OUT, name), os.path.join(OUT, ref), h)


AXES = {"box": "box", "grains": "grains_across", "floor": "floor", "modulus": "modulus", "dt": "dt_fraction",
        "freeze": "freeze"}
# The most resolved end of each axis: widest box, most grains across, deepest floor, stiffest, smallest step,
# nothing frozen.
RESOLVED = {"box": max, "grains": max, "floor": max, "modulus": max, "dt": min, "freeze": min}
# Axes whose points penetrate a prepared bed: base-s1 (a whole run) is not one of their points.
ON_A_BED = {"freeze"}


def summary():
    done = {}
    for name, axis, p in points():
        d = load_json(os.path.join(OUT, name, "done.json"), None)
        if d:
            done[name] = (axis, p, d)
    if not done:
        sys.exit("summary: no point has run yet")
    base_seeds = [d for n, (a, p, d) in done.items() if a == "base"]
    ks = [d["k"]["modified"]["k"] for d in base_seeds]
    mean_k = sum(ks) / len(ks) if ks else float("nan")
    std_k = math.sqrt(sum((x - mean_k) ** 2 for x in ks) / (len(ks) - 1)) if len(ks) > 1 else float("nan")
    seed_rms = [rms_error(n, "base-s1") for n, (a, p, d) in done.items() if a == "base" and n != "base-s1"]
    rows = []
    for axis, key in AXES.items():
        members = [(n, p, d) for n, (a, p, d) in done.items() if a == axis]
        if axis not in ON_A_BED:
            if "base-s1" not in done:
                continue  # the base is every other axis's middle point
            members.append(("base-s1",) + done["base-s1"][1:])
        if not members:
            continue
        ref = RESOLVED[axis](members, key=lambda m: m[1][key])
        for n, p, d in sorted(members, key=lambda m: m[1][key]):
            rows.append(dict(axis=axis, value=p[key], point=n, reference=ref[0], grains=d["grains"],
                             steps=d["steps"], particle_steps=d["particle_steps"], **point_cost(n),
                             max_rss_mib=d["max_rss_kib"] / 1024, packing=d["packing"], settled=d["settled"],
                             k=d["k"]["modified"]["k"], r2=d["k"]["modified"]["r_squared"],
                             k_unmodified=d["k"]["unmodified"]["k"],
                             rms=rms_error(n, ref[0]) if n != ref[0] else 0.0,
                             dk=d["k"]["modified"]["k"] - ref[2]["k"]["modified"]["k"]))
    with open(os.path.join(OUT, "summary.csv.tmp"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    os.replace(os.path.join(OUT, "summary.csv.tmp"), os.path.join(OUT, "summary.csv"))
    lines = ["| axis | value | grains | steps | particle-steps | wall [s] | CPU [s] | peak RSS [MiB] | packing | k (modified) | R² | RMS error vs most resolved | Δk vs most resolved |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        ref_mark = " (ref)" if r["point"] == r["reference"] else ""
        lines.append(f"| {r['axis']} | {r['value']:g}{ref_mark} | {r['grains']} | {r['steps']} | {r['particle_steps']:.3g} | "
                     f"{r['wall_s']:.0f} | {r['cpu_s']:.0f} | {r['max_rss_mib']:.0f} | {r['packing']:.3f}{'' if r['settled'] else ' NOT settled'} | "
                     f"{r['k']:.3f} | {r['r2']:.3f} | {100 * r['rms']:.1f} % | {r['dk']:+.3f} |")
    seeds = (f"Base scale over {len(ks)} seeds: k (modified) = {mean_k:.3f} ± {std_k:.3f} (sample std); "
             f"F_p(z) RMS difference of seeds 2.. from seed 1: "
             + ", ".join(f"{100 * e:.1f} %" for e in seed_rms))
    write_atomic(os.path.join(OUT, "summary.md"), "\n".join(lines) + "\n\n" + seeds + "\n")
    print("\n".join(lines) + "\n\n" + seeds)
    plot(rows, seed_rms, std_k)


def plot(rows, seed_rms, seed_k_std):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib missing: no plot (apt-get install python3-matplotlib)")
        return
    # Cost as particle-steps: wall times here were taken on a shared machine.
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
    markers = dict(box="s", grains="o", floor="^", modulus="D", dt="v", freeze="x")
    for ax, what, label in ((axes[0], "dk", "|Δk| vs most resolved of its axis"),
                            (axes[1], "rms", "RMS error of F_p(z) vs most resolved [%]")):
        for axis in AXES:
            pts = [r for r in rows if r["axis"] == axis and r["point"] != r["reference"]]
            if not pts:
                continue
            y = [abs(r["dk"]) if what == "dk" else 100 * r["rms"] for r in pts]
            ax.scatter([r["particle_steps"] for r in pts], y, marker=markers[axis], label=axis)
            for r, v in zip(pts, y):
                ax.annotate(f"{r['value']:g}", (r["particle_steps"], v), fontsize=7, xytext=(3, 3),
                            textcoords="offset points")
        if what == "dk" and seed_k_std == seed_k_std:
            ax.axhline(seed_k_std, color="grey", ls="--", lw=0.8, label="seed std of k (base)")
        if what == "rms" and seed_rms:
            ax.axhline(100 * max(seed_rms), color="grey", ls="--", lw=0.8, label="seed-to-seed (base)")
        ax.set_xscale("log")
        ax.set_xlabel("cost of the run [particle-steps]")
        ax.set_ylabel(label)
        ax.legend(fontsize=8)
    fig.suptitle(f"{CONDITION}: the simulator's accuracy against its cost (one factor at a time)")
    fig.tight_layout()
    fig.savefig(os.path.join(OUT, "accuracy_vs_time.png"), dpi=120)


def main():
    cmd = sys.argv[1] if len(sys.argv) > 1 else "run"
    if cmd == "list":
        for name, axis, p in points():
            g = geometry(p)
            print(f"{name:14s} {g['particles']:8d} grains  dt {g['dt']:.3g} s  scale {g['scale']:.3f}")
    elif cmd == "run":
        want = set(sys.argv[2:])
        failed = [n for n, a, p in points() if (not want or n in want) and not run_point(n, p)]
        if failed:
            sys.exit(f"failed: {' '.join(failed)}")
    elif cmd == "summary":
        summary()
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main()
