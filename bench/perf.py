#!/usr/bin/python3
"""Where the time goes (issue 7), one command: per-phase profile of a step, output cost,
cost growth with particle count, two-thread speed-up, I-SPH(2) against conventional,
the 5 mm dam break to t = 3 s, and memory per particle.

    /usr/bin/python3 bench/perf.py [--bin build/bin/isph2] [--out out/perf]
        [--only profile,output,scaling,threads,memory,solvers,dam3s] [--steps 200]
        [--square-steps 100] [--dam-variants ilu_fixed,amg_fixed,ilu_adaptive,amg_adaptive]
        [--solvers bicgstab_ilu0,bicgstab_ilu0@1e-10,bicgstab_amg:1,bicgstab_amg,gmres_amg]
        [--solver-dx 0.02,0.01,0.005] [--threads-set KEY=VALUE ...]
        [--repeats 2] [--compare OLD_BIN [--compare-steps 100]]
        [--results bench/results/perf.md]

Runs build/bin/isph2 (build first: sh scripts/build.sh), prints every figure and writes
bench/results/perf.md. All runs use OMP_NUM_THREADS=1 and nice -n 5, except the thread
runs. Timings are wall-clock (diagnostics.csv's s_* columns) and inflated by other work on
the machine: the load average is printed with each section, and ratios are measured within
one section, runs interleaved. --compare OLD_BIN adds a lever section: the same cases with
OLD_BIN and --bin, interleaved, their ms/step and whether the diagnostics agree bitwise.
A solver spec of the solvers section may end in +zero (every solve from x = 0:
solver.warm_start = false); --threads-set passes --set KEY=VALUE to the thread runs.
About 20-40 min on this 2-core machine, depending on load.
"""
import argparse
import csv
import math
import os
import re
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DAM = os.path.join(ROOT, "cases", "dam_break.toml")
SQUARE = os.path.join(ROOT, "cases", "rotating_square.toml")
SOLITARY = os.path.join(ROOT, "cases", "solitary_wave.toml")
DAM_MM2 = os.path.join(ROOT, "cases", "dam_break_mm2.toml")
PHASES = ["s_neighbours", "s_geometry", "s_predict", "s_surface", "s_assemble", "s_solve",
          "s_correct", "s_shift", "s_diagnostics"]
# Targets of issue 7.
TARGET_EXPONENT, TARGET_SPEEDUP, TARGET_RATIO, TARGET_SOLVE, TARGET_DAM_S, TARGET_KB = (
    1.15, 1.6, 2.5, 0.5, 300.0, 4.0)

REPORT = []  # lines of perf.md, printed as they come


def say(line=""):
    print(line, flush=True)
    REPORT.append(line)


def load():
    return "load average %.2f %.2f %.2f (2 cores)" % os.getloadavg()


def run(binary, case, out, args=(), threads=1, dt_steps=None):
    """One isph2 run; wall and CPU seconds and peak RSS of the child, its diagnostics."""
    command = ["nice", "-n", "5", binary, "run", case, "--out", out, *args]
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    start = time.monotonic()
    proc = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env=env,
                            text=True)
    log = proc.stdout.read()
    _, status, usage = os.wait4(proc.pid, 0)
    proc.returncode = os.waitstatus_to_exitcode(status)
    wall = time.monotonic() - start
    if proc.returncode != 0:
        sys.exit(f"perf: {' '.join(command)} exited {proc.returncode}:\n{log[-2000:]}")
    m = re.search(r"(\d+) particles", log)
    r = {"wall": wall, "cpu": usage.ru_utime + usage.ru_stime, "rss_kb": usage.ru_maxrss,
         "particles": int(m.group(1)) if m else 0, "out": out}
    r.update(diagnostics(out))
    return r


def diagnostics(out):
    with open(os.path.join(out, "diagnostics.csv")) as f:
        rows = list(csv.DictReader(f))
    n = max(len(rows), 1)
    d = {"steps": len(rows), "rows": rows,
         "iterations": sum(float(r["ppe_iterations"]) for r in rows) / n,
         "ms": 1e3 * sum(float(r["s_total"]) for r in rows) / n}
    for p in PHASES:
        d[p] = 1e3 * sum(float(r[p]) for r in rows) / n
    return d


def steps_args(dt, steps):
    return ["--until", repr(dt * steps)]


def phase_table(results):
    """Markdown rows: ms per step and share of each phase."""
    say("| run | particles | steps | ms/step | " + " | ".join(p[2:] for p in PHASES) +
        " | PPE iterations |")
    say("|" + "---|" * (5 + len(PHASES)))
    for name, r in results:
        cells = " | ".join(f"{r[p]:.1f} ({100 * r[p] / r['ms']:.0f}%)" for p in PHASES)
        say(f"| {name} | {r['particles']} | {r['steps']} | {r['ms']:.1f} | {cells} | "
            f"{r['iterations']:.0f} |")


def section_profile(a):
    say(f"## Profile of a step (dx 5 mm, OMP_NUM_THREADS=1; {load()})")
    say()
    runs = []
    for label, case, dt, steps in (("dam break", DAM, 5e-4, a.steps),
                                   ("rotating square", SQUARE, 1e-4, a.square_steps)):
        for scheme in ("isph2", "conventional"):
            r = run(a.bin, case, os.path.join(a.out, f"profile_{label[:3]}_{scheme}"),
                    ["--scheme", scheme, *steps_args(dt, steps)])
            runs.append((f"{label}, {scheme}", r))
    phase_table(runs)
    say()
    say("ms per phase and share of the step (mean over the steps; PPE assembly includes the "
        "divergence source; output is not a phase of the step, see below).")
    say()
    for label in ("dam break", "rotating square"):
        i = dict(runs)[f"{label}, isph2"]
        c = dict(runs)[f"{label}, conventional"]
        ratio = i["ms"] / c["ms"]
        say(f"- {label}: I-SPH(2) step / conventional step = {i['ms']:.1f} / {c['ms']:.1f} ms "
            f"= {ratio:.2f} (target <= {TARGET_RATIO}: {'met' if ratio <= TARGET_RATIO else 'MISSED'})")
        for scheme, r in (("isph2", i), ("conventional", c)):
            share = r["s_solve"] / r["ms"]
            say(f"- {label}, {scheme}: PPE solve {100 * share:.0f}% of the step (target <= 50%: "
                f"{'met' if share <= TARGET_SOLVE else 'MISSED'})")
    say(f"- load after: {load()}")
    say()


def section_output(a):
    say(f"## Output cost (dam break dx 5 mm, I-SPH(2), 100 steps; {load()})")
    say()
    base = ["--scheme", "isph2", *steps_args(5e-4, 100), "--set", "output.checkpoint_interval=0"]
    none, every = [], []
    for k in range(a.repeats):
        none.append(run(a.bin, DAM, os.path.join(a.out, f"out_none{k}"),
                        base + ["--set", "output.interval=1000"]))
        every.append(run(a.bin, DAM, os.path.join(a.out, f"out_every{k}"),
                         base + ["--set", "output.interval=5e-4"]))
    frames = 100
    wall = min(r["wall"] for r in every) - min(r["wall"] for r in none)
    cpu = min(r["cpu"] for r in every) - min(r["cpu"] for r in none)
    per_frame_wall, per_frame_cpu = 1e3 * wall / frames, 1e3 * cpu / frames
    step_ms = min(r["ms"] for r in none)
    say(f"Output is not timed as a phase (particles.h5 frames, checkpoints and the CSV rows are "
        f"written by the run loop, outside the step). Measured as the difference of a run "
        f"writing a frame every step and one writing none (best of {a.repeats}):")
    say()
    say(f"- one particle frame ({every[0]['particles']} particles): {per_frame_wall:.1f} ms wall, "
        f"{per_frame_cpu:.1f} ms CPU; a step is {step_ms:.1f} ms")
    say(f"- at the case's interval (0.05 s = 100 steps) a frame costs "
        f"{per_frame_wall / 100:.2f} ms per step = {100 * per_frame_wall / 100 / step_ms:.1f}% of "
        f"a step; a checkpoint (every 0.1 s) is about one frame more")
    say()
    return per_frame_wall


def fit_exponent(ns, ts):
    xs, ys = [math.log(n) for n in ns], [math.log(t) for t in ts]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)


def section_scaling(a):
    say(f"## Cost growth with particle count (dam break, I-SPH(2), {a.steps} steps, "
        f"OMP_NUM_THREADS=1; {load()})")
    say()
    runs = []
    for dx in (0.02, 0.01, 0.005):
        r = run(a.bin, DAM, os.path.join(a.out, f"scaling_{dx}"),
                ["--scheme", "isph2", "--set", f"resolution.dx={dx}", *steps_args(5e-4, a.steps)])
        runs.append((f"dx {dx}", r))
    phase_table(runs)
    say()
    ns = [r["particles"] for _, r in runs]
    e = fit_exponent(ns, [r["ms"] for _, r in runs])
    e_rest = fit_exponent(ns, [r["ms"] - r["s_solve"] for _, r in runs])
    e_solve = fit_exponent(ns, [r["s_solve"] for _, r in runs])
    e_it = fit_exponent(ns, [r["iterations"] for _, r in runs])
    cpu = [1e3 * r["cpu"] / r["steps"] for _, r in runs]
    e_cpu = fit_exponent(ns, cpu)
    say(f"- fitted exponent of time per step vs particle count: {e:.2f} wall (target <= "
        f"{TARGET_EXPONENT}: {'met' if e <= TARGET_EXPONENT else 'MISSED'}); from the CPU time "
        f"of the whole run, which time-slicing by other work does not inflate: {e_cpu:.2f} "
        f"({', '.join(f'{c:.1f}' for c in cpu)} CPU ms per step, set-up included)")
    say(f"- without the PPE solve: {e_rest:.2f}; the solve alone: {e_solve:.2f}, its iteration "
        f"count grows as N^{e_it:.2f}")
    say(f"- load after: {load()}")
    say()


def section_threads(a, per_frame_ms):
    extra = "".join(f", --set {kv}" for kv in a.threads_set)
    say(f"## Two-thread speed-up (dam break dx 5 mm, I-SPH(2), {a.steps} steps{extra}, "
        f"interleaved; {load()})")
    say()
    res = {1: [], 2: []}
    for k in range(a.repeats):
        for t in (1, 2):
            before = os.getloadavg()[0]
            r = run(a.bin, DAM, os.path.join(a.out, f"threads{t}_{k}"),
                    ["--scheme", "isph2", *steps_args(5e-4, a.steps),
                     *[x for kv in a.threads_set for x in ("--set", kv)]], threads=t)
            r["load"] = before
            res[t].append(r)
            say(f"- OMP_NUM_THREADS={t}, repeat {k + 1}: {r['ms']:.1f} ms/step "
                f"(1-min load before {before:.2f})")
    best = {t: min(res[t], key=lambda r: r["ms"]) for t in res}
    speedup = best[1]["ms"] / best[2]["ms"]
    say()
    say(f"- whole step: {best[1]['ms']:.1f} / {best[2]['ms']:.1f} ms = {speedup:.2f}x (best of "
        f"{a.repeats}; target >= {TARGET_SPEEDUP}: {'met' if speedup >= TARGET_SPEEDUP else 'MISSED'})")
    say("- per phase (1 thread / 2 threads): " + ", ".join(
        f"{p[2:]} {best[1][p] / best[2][p]:.2f}" for p in PHASES if best[2][p] > 0.05))
    say("- on a machine shared with other sessions two threads rarely get two cores: the lead "
        "re-runs this section on a quiet machine (`--only threads`).")
    steps = 6000
    t3 = (best[2]["ms"] * steps + per_frame_ms * (61 + 31)) / 1e3
    say(f"- dam break dx 5 mm to t = 3 s on 2 threads, extrapolated from these "
        f"{a.steps} steps: {best[2]['ms']:.1f} ms/step x {steps} steps + 61 frames and 31 "
        f"checkpoints = {t3:.0f} s (target < {TARGET_DAM_S:.0f} s: "
        f"{'met' if t3 < TARGET_DAM_S else 'MISSED'}); the early steps need fewer PPE "
        f"iterations than the splashing later ones, so the full run is slower than this")
    say(f"- load after: {load()}")
    say()


def section_memory(a):
    say(f"## Memory per particle (solitary wave dx 5 mm, I-SPH(2), 3 steps; {load()})")
    say()
    args = ["--scheme", "isph2", "--until", "3e-4", "--set", "output.checkpoint_interval=0",
            "--set", "output.interval=1000"]
    small = run(a.bin, SOLITARY, os.path.join(a.out, "memory_small"),
                args + ["--set", "resolution.dx=0.04"])
    big = run(a.bin, SOLITARY, os.path.join(a.out, "memory_big"), args)
    per = 1024 * (big["rss_kb"] - small["rss_kb"]) / (big["particles"] - small["particles"])
    say(f"- peak RSS {big['rss_kb'] / 1024:.0f} MB at {big['particles']} particles, "
        f"{small['rss_kb'] / 1024:.0f} MB at {small['particles']} (dx 4 cm, the baseline: "
        f"program, libraries, buffers)")
    say(f"- per particle: {per:.0f} B = {per / 1024:.2f} KB (target <= {TARGET_KB} KB: "
        f"{'met' if per / 1024 <= TARGET_KB else 'MISSED'}); includes the pressure matrix, its "
        f"preconditioner, the solver's vectors and the output buffers")
    if a.compare:
        old_small = run(a.compare, SOLITARY, os.path.join(a.out, "memory_small_old"),
                        args + ["--set", "resolution.dx=0.04"])
        old_big = run(a.compare, SOLITARY, os.path.join(a.out, "memory_big_old"), args)
        old_per = 1024 * (old_big["rss_kb"] - old_small["rss_kb"]) / (
            old_big["particles"] - old_small["particles"])
        say(f"- before ({a.compare}): {old_big['rss_kb'] / 1024:.0f} MB, {old_per:.0f} B per "
            f"particle")
    say(f"- PPE: {big['iterations']:.0f} iterations per step (0: the hydrostatic start already "
        f"solves it from the warm start; the matrix and its ILU(0) factor are built all the "
        f"same, the solver's work vectors maybe not)")
    # The pressure matrix and its preconditioner, counted from the code (src/pressure): per
    # unknown row about k + 1 entries (k neighbours, duplicates of mirrored dummies merged).
    info = subprocess.run([a.bin, "info", SOLITARY], stdout=subprocess.PIPE, text=True).stdout
    m = re.search(r"about (\d+) per particle", info)
    k = int(m.group(1)) if m else 20
    entries = k + 1
    matrix = entries * 12 + 4          # CSR: 8 B value + 4 B column per entry, 4 B row start
    ilu0 = entries * 12 + 4 + 8        # the factor on the same pattern, diagonal positions
    scratch = entries * 12 + 16        # assembly slots (column, value), slot start, count
    vectors = 11 * 8                   # BiCGSTAB's 9 work vectors, b and x
    say(f"- counted from the code, per PPE row (at most one per particle; {k} neighbours): "
        f"matrix {matrix} B + ILU(0) {ilu0} B + assembly scratch {scratch} B + solver vectors "
        f"{vectors} B = {matrix + ilu0 + scratch + vectors} B")
    say()


DAM_VARIANTS = {  # the 5 mm dam break to t = 3 s: the case as shipped and issue 16's options
    "ilu_fixed": [],
    "amg_fixed": ["--set", 'solver.type="bicgstab_amg"'],
    "ilu_adaptive": ["--set", 'time.dt="adaptive"'],
    "amg_adaptive": ["--set", 'solver.type="bicgstab_amg"', "--set", 'time.dt="adaptive"'],
}


def section_dam3s(a):
    """Issue 16: the paper's 5 mm dam break to t = 3 s on 2 threads, whole runs with their
    outputs (61 frames, checkpoints), one variant after the other."""
    names = a.dam_variants.split(",")
    for name in names:
        if name not in DAM_VARIANTS:
            sys.exit(f"perf: --dam-variants: unknown variant {name!r} (known: "
                     f"{', '.join(DAM_VARIANTS)})")
    say(f"## The 5 mm dam break to t = 3 s, OMP_NUM_THREADS=2 ({load()})")
    say()
    say("Whole runs of `cases/dam_break.toml` with its outputs, one after the other; CPU "
        "seconds of the run beside the wall seconds (CPU below 2x wall: the second core was "
        "not there to be had). Issue 16's target: 90 s wall.")
    say()
    say("| variant | steps | wall s | CPU s | load before | ms/step | PPE iterations | "
        "neighbours / geometry / solve / assembly % | KE at t = 3 s |")
    say("|---|---|---|---|---|---|---|---|---|")
    for name in names:
        before = os.getloadavg()[0]
        r = run(a.bin, DAM, os.path.join(a.out, f"dam3s_{name}"),
                ["--scheme", "isph2", *DAM_VARIANTS[name]], threads=2)
        shares = " / ".join(f"{100 * r[p] / r['ms']:.1f}" for p in
                            ("s_neighbours", "s_geometry", "s_solve", "s_assemble"))
        say(f"| {name} | {r['steps']} | {r['wall']:.1f} | {r['cpu']:.1f} | {before:.2f} | "
            f"{r['ms']:.2f} | {r['iterations']:.2f} | {shares} | "
            f"{float(r['rows'][-1]['kinetic_energy']):.5f} |")
    say()
    say(f"- load after: {load()}")
    say()


def last_observable(out, column):
    with open(os.path.join(out, "observables.csv")) as f:
        rows = list(csv.DictReader(f))
    return float(rows[-1][column]) if rows and column in rows[-1] else float("nan")


def solver_args(spec):
    """'gmres_amg:5' -> solver.type gmres_amg, AMG hierarchy rebuilt every 5 steps;
    'bicgstab_ilu0@1e-10' -> tolerance 1e-10 (to show how much the run depends on it);
    'bicgstab_amg+zero' -> every solve from x = 0 instead of the last pressure
    (solver.warm_start = false)."""
    spec, zero, _ = spec.partition("+zero")
    spec, _, tol = spec.partition("@")
    kind, _, k = spec.partition(":")
    args = ["--set", f'solver.type="{kind}"']
    if k:
        args += ["--set", f"solver.amg_setup_interval={int(k)}"]
    if tol:
        args += ["--set", f"solver.tolerance={float(tol)}"]
    if zero:
        args += ["--set", "solver.warm_start=false"]
    return args


def relative(a, b):
    return abs(a - b) / max(abs(b), 1e-300)


def section_solvers(a):
    """Issue 16: PPE solvers against particle count, runs of one case interleaved."""
    specs = a.solvers.split(",")
    say(f"## PPE solvers against particle count (I-SPH(2), OMP_NUM_THREADS=1; {load()})")
    say()
    say("Per case and dx the solvers run one after the other (same load); `:k` rebuilds the "
        "AMG hierarchy every k steps, `@tol` sets solver.tolerance (default 1e-8). "
        "us/(particle step) divides the mean step by all particles (walls and dummies "
        f"included). Results against {specs[0]}: relative difference of the kinetic energy "
        "after 50 steps and at the end, and of the last observable (dam break: front_x, "
        "rotating square: p_centre).")
    say()
    cases = [("dam break mm2", DAM_MM2, 5e-4, a.steps, "front_x"),
             ("rotating square", SQUARE, 1e-4, a.square_steps, "p_centre")]
    for label, case, dt, steps, observable in cases:
        say(f"### {label}, {steps} steps ({load()})")
        say()
        say("| dx | particles | solver | ms/step | us/(particle step) | PPE iterations | "
            f"solve ms | solve share | dKE step 50 | dKE end | d{observable} end |")
        say("|---|---|---|---|---|---|---|---|---|---|---|")
        per = {spec: [] for spec in specs}
        for dx in (float(x) for x in a.solver_dx.split(",")):
            ref = None
            for spec in specs:
                tag = spec.replace(":", "_").replace("@", "_").replace("+", "_")
                out = os.path.join(a.out, f"solvers_{label[:3]}_{dx}_{tag}")
                r = run(a.bin, case, out, ["--scheme", "isph2", "--set", f"resolution.dx={dx}",
                                           "--set", "output.interval=1000", "--set",
                                           "output.checkpoint_interval=0",
                                           *solver_args(spec), *steps_args(dt, steps)])
                ke = [float(row["kinetic_energy"]) for row in r["rows"]]
                r["ke"], r["obs"] = ke, last_observable(out, observable)
                ref = ref or r
                per[spec].append(r)
                early = min(50, len(ke)) - 1
                say(f"| {dx} | {r['particles']} | {spec} | {r['ms']:.2f} | "
                    f"{1e3 * r['ms'] / r['particles']:.2f} | {r['iterations']:.1f} | "
                    f"{r['s_solve']:.2f} | {100 * r['s_solve'] / r['ms']:.0f}% | "
                    f"{relative(ke[early], ref['ke'][early]):.1e} | "
                    f"{relative(ke[-1], ref['ke'][-1]):.1e} | "
                    f"{relative(r['obs'], ref['obs']):.1e} |")
        say()
        for spec in specs:
            rs = per[spec]
            ns = [r["particles"] for r in rs]
            its = [r["iterations"] for r in rs]
            say(f"- {spec}: step ~ N^{fit_exponent(ns, [r['ms'] for r in rs]):.2f}, solve ~ "
                f"N^{fit_exponent(ns, [r['s_solve'] for r in rs]):.2f}, iterations ~ "
                f"N^{fit_exponent(ns, its):.2f} (finest / coarsest {its[-1] / its[0]:.2f}x), "
                f"rest of the step ~ N^{fit_exponent(ns, [r['ms'] - r['s_solve'] for r in rs]):.2f}")
            say("  - per phase, ms/step at each dx and exponent: " + "; ".join(
                f"{p[2:]} " + "/".join(f"{r[p]:.2f}" for r in rs) +
                f" N^{fit_exponent(ns, [max(r[p], 1e-6) for r in rs]):.2f}"
                for p in PHASES if min(r[p] for r in rs) > 0.0))
        say()
    say(f"- load after: {load()}")
    say()


def compare_diagnostics(old, new):
    """'bitwise' or the largest relative difference of the physical diagnostics columns."""
    cols = ["kinetic_energy", "potential_energy", "max_speed", "surface_particles"]
    worst, where = 0.0, ""
    for ro, rn in zip(old["rows"], new["rows"]):
        for c in cols:
            a, b = float(ro[c]), float(rn[c])
            d = abs(a - b) / max(abs(a), 1e-300)
            if d > worst:
                worst, where = d, f"{c} at step {ro['step']}"
    if worst == 0.0 and len(old["rows"]) == len(new["rows"]):
        return "bitwise equal (" + ", ".join(cols) + ")"
    return f"largest relative difference {worst:.2e} ({where})"


def section_compare(a):
    say(f"## Levers: {a.compare} (before) against {a.bin} (after), interleaved; {load()}")
    say()
    say("\"after, diagonal\" is the new binary with the old default solver "
        "(`--set solver.type=\"bicgstab_diagonal\"`): neighbour-list reuse, assembly "
        "straight into the compressed matrix, parallel summation density, reused SPH(2) "
        "storage; \"after\" adds the new default ILU(0) preconditioner. Best of 2.")
    say()
    diagonal = ["--set", 'solver.type="bicgstab_diagonal"']
    dam, square = a.compare_steps, max(a.compare_steps // 5, 5)
    cases = [("dam break dx 5 mm, isph2, 1 thread", DAM,
              ["--scheme", "isph2", *steps_args(5e-4, dam)], 1),
             ("dam break dx 5 mm, conventional, 1 thread", DAM,
              ["--scheme", "conventional", *steps_args(5e-4, dam)], 1),
             ("dam break dx 5 mm, isph2, 2 threads", DAM,
              ["--scheme", "isph2", *steps_args(5e-4, dam // 2)], 2),
             ("rotating square dx 5 mm, isph2, 1 thread", SQUARE,
              ["--scheme", "isph2", *steps_args(1e-4, square)], 1)]
    for name, case, args, threads in cases:
        runs = {"before": [], "after, diagonal": [], "after": []}
        for k in range(2):
            runs["before"].append(run(a.compare, case, os.path.join(a.out, f"cmp_old{k}"), args,
                                      threads))
            runs["after, diagonal"].append(run(a.bin, case, os.path.join(a.out, f"cmp_diag{k}"),
                                               args + diagonal, threads))
            runs["after"].append(run(a.bin, case, os.path.join(a.out, f"cmp_new{k}"), args,
                                     threads))
        best = {k: min(v, key=lambda r: r["ms"]) for k, v in runs.items()}
        say(f"### {name} ({best['before']['particles']} particles, "
            f"{best['before']['steps']} steps)")
        say()
        phase_table(list(best.items()))
        say()
        b = best["before"]["ms"]
        for k in ("after, diagonal", "after"):
            say(f"- {k}: step {b:.1f} -> {best[k]['ms']:.1f} ms ({b / best[k]['ms']:.2f}x), "
                f"peak RSS {best['before']['rss_kb'] / 1024:.0f} -> "
                f"{best[k]['rss_kb'] / 1024:.0f} MB; results against before: "
                f"{compare_diagnostics(runs['before'][0], runs[k][0])}")
        say()
    say(f"- load after: {load()}")
    say()


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--bin", default=os.path.join(ROOT, "build", "bin", "isph2"))
    p.add_argument("--out", default=os.path.join(ROOT, "out", "perf"))
    p.add_argument("--only", default="profile,output,scaling,threads,memory")
    p.add_argument("--steps", type=int, default=200, help="dam-break steps per run")
    p.add_argument("--square-steps", type=int, default=100, help="rotating-square steps")
    p.add_argument("--repeats", type=int, default=2)
    p.add_argument("--compare", help="an older isph2 binary: adds the lever section")
    p.add_argument("--compare-steps", type=int, default=100,
                   help="dam-break steps of the lever runs (rotating square: a fifth)")
    p.add_argument("--solvers", default="bicgstab_ilu0,bicgstab_ilu0@1e-10,bicgstab_amg:1,"
                   "bicgstab_amg,gmres_amg",
                   help="solver.type values of the solvers section; the first is the reference")
    p.add_argument("--solver-dx", default="0.02,0.01,0.005",
                   help="resolution.dx values of the solvers section")
    p.add_argument("--dam-variants", default="ilu_fixed,amg_fixed,ilu_adaptive,amg_adaptive",
                   help="variants of the dam3s section (" + ", ".join(DAM_VARIANTS) + ")")
    p.add_argument("--threads-set", action="append", default=[], metavar="KEY=VALUE",
                   help="--set for the threads section's runs (repeatable), e.g. "
                   "solver.type='\"bicgstab_amg\"'")
    p.add_argument("--results", default=os.path.join(ROOT, "bench", "results", "perf.md"))
    a = p.parse_args()
    if not os.access(a.bin, os.X_OK):
        sys.exit(f"perf: no executable {a.bin} (build first: sh scripts/build.sh)")
    os.makedirs(a.out, exist_ok=True)
    only = set(a.only.split(","))
    say("# Where the time goes (bench/perf.py)")
    say()
    say(f"`{' '.join(['bench/perf.py', *sys.argv[1:]])}`; {os.uname().nodename}, "
        f"{os.cpu_count()} cores; start: {load()}.")
    say()
    per_frame = 0.0
    if "profile" in only:
        section_profile(a)
    if "output" in only:
        per_frame = section_output(a)
    if "scaling" in only:
        section_scaling(a)
    if "threads" in only:
        section_threads(a, per_frame)
    if "memory" in only:
        section_memory(a)
    if "solvers" in only:
        section_solvers(a)
    if "dam3s" in only:
        section_dam3s(a)
    if a.compare:
        section_compare(a)
    os.makedirs(os.path.dirname(a.results), exist_ok=True)
    with open(a.results, "w") as f:
        f.write("\n".join(REPORT) + "\n")
    print(f"perf: wrote {a.results}")


if __name__ == "__main__":
    main()
