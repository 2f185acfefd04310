#!/usr/bin/python3
"""The trade between accuracy and cost of each scheme choice (issue 7), one command:

    /usr/bin/python3 bench/trade_study.py [--quick] [--only PART ...] [--bin PATH]
        [--bench-operators PATH] [--out DIR] [--results DIR] [--jobs N] [--list]

Parts: operators (build/bench/isph2_bench_operators --table: operator errors on particles
perturbed by +-0.25 dx, per kernel and h/dx), taylor_green (velocity error against the
analytic vortex), hydrostatic (bottom-pressure error against rho g H), dam_break (surge-front
error against Martin & Moyce 1952), solitary (crest retention; presets only, a shortened
coarse flume). Each variant is a preset (isph2 or conventional) plus --set overrides, run
at three or more resolutions with `isph2 run` (OMP_NUM_THREADS=1, nice -n 5, one run at a
time unless --jobs).

Cost: the CPU time of the time steps, one thread: the child's CPU time (user + sys, from
wait4) times the share of its wall time spent in steps (diagnostics.csv s_total), so case
set-up and output do not count. With one thread that is the wall time the steps would take
on an idle core; on a shared machine the wall time is inflated by the load (measured: 5-8x
at load 10 on 2 cores), so the curves and ratios use CPU time (the wall figures are in the
CSV: wall_s for the process, wall_per_sim_s for the steps).
Output writing is kept out of the measurement: one particle frame at the end, no periodic
checkpoints ([output] interval = 100 s, checkpoint_interval = 0).

Writes RESULTS/trade_study.csv (one row per run, failures included with the time and check
that stopped them), RESULTS/trade_study.md (the tables), RESULTS/operators.csv and
RESULTS/*.png (error against cost, one curve per variant across resolutions). The full study
(177 runs) took 22 min with --jobs 2 on the 2-core machine at load 16-22, for 8.2 min of CPU
time (on an idle machine it would take about 5 min); --quick (coarse resolutions, 5
variants, short runs) about a minute; its results go to OUT/quick unless --results is given.
"""
import argparse
import concurrent.futures
import csv
import math
import os
import re
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import trade_plots  # noqa: E402  (next to this script)

MM_REFERENCE = os.path.join(ROOT, "data", "reference",
                            "dam_break_martin_moyce_n2_surge_front.csv")

# name: (preset, [--set overrides], what it changes). Each is one choice against a preset.
VARIANTS = {
    "isph2": ("isph2", [], "I-SPH(2) preset"),
    "conventional": ("conventional", [], "conventional ISPH preset"),
    "isph2+ppe_morris": ("isph2", ['scheme.ppe_laplacian="morris"'],
                         "I-SPH(2) with the Morris PPE Laplacian"),
    "conv+ppe_sph2": ("conventional", ['scheme.ppe_laplacian="sph2"'],
                      "conventional with the SPH(2) PPE Laplacian"),
    "isph2+grad_symmetric": ("isph2", ['scheme.pressure_gradient="symmetric"'],
                             "I-SPH(2) with the symmetric pressure gradient"),
    "isph2+grad_sph2": ("isph2", ['scheme.gradient_kernel="sph2"'],
                        "I-SPH(2) with the SPH(2) gradient in the corrector"),
    "isph2+grad_standard": ("isph2", ['scheme.gradient_kernel="standard"'],
                            "I-SPH(2) with the standard kernel gradient in the corrector"),
    "isph2+div_standard": ("isph2", ['scheme.divergence="standard"'],
                           "I-SPH(2) with the standard divergence everywhere"),
    "isph2+div_corrected": ("isph2", ['scheme.divergence="corrected"'],
                            "I-SPH(2) with the corrected divergence everywhere"),
    "isph2+no_shift": ("isph2", ["scheme.shifting.enabled=false"], "I-SPH(2) without shifting"),
    # The default biharmonic noise damping (since 2026-12-22) left out: the paper's scheme.
    "isph2+no_damping": ("isph2", ["scheme.noise_damping=0"],
                         "I-SPH(2) without the noise damping (the paper's scheme)"),
    "conv+no_shift": ("conventional", ["scheme.shifting.enabled=false"],
                      "conventional without shifting"),
    "isph2+ilut": ("isph2", ['solver.type="bicgstab_ilut"'], "BiCGSTAB + ILUT (fill 10, 1e-4)"),
    "isph2+umfpack": ("isph2", ['solver.type="umfpack"'], "UMFPACK direct solve"),
    "isph2+tol1e-6": ("isph2", ["solver.tolerance=1e-6"], "PPE tolerance 1e-6 (default 1e-8)"),
    "isph2+tol1e-4": ("isph2", ["solver.tolerance=1e-4"], "PPE tolerance 1e-4 (default 1e-8)"),
    "isph2+cubic": ("isph2", ['resolution.kernel="cubic_spline"'], "cubic spline kernel"),
    "isph2+quintic": ("isph2", ['resolution.kernel="quintic_spline"'], "quintic spline kernel"),
    "isph2+h1.6": ("isph2", ["resolution.h_over_dx=1.6"], "h/dx = 1.6 (default 1.3)"),
    # The solitary wave's conventional runs at the case's 2e-3 s stop (README: conventional
    # needs 1e-3 s at dx = 1 cm); the smaller step is the price it pays.
    "conv+dt1e-3": ("conventional", ["time.dt=1e-3"], "conventional with dt = 1e-3 s"),
}

ALL_CHOICES = list(VARIANTS)
# Hydrostatic: the case runs without shifting, so the shifting variants are not choices there.
HYDRO_CHOICES = [v for v in ALL_CHOICES if "shift" not in v]

# part: case file, --until, resolutions (dx), variants, extra --set, quick settings.
PROBLEMS = {
    "taylor_green": {
        "case": "cases/taylor_green.toml", "until": 0.3,
        "dx": [0.05, 0.03125, 0.02], "variants": ALL_CHOICES,
        # The presets one step coarser / finer, so that equal costs overlap.
        "extra_dx": {"isph2": [0.0625], "conventional": [0.015625]},
        "quick": {"dx": [0.1, 0.05], "until": 0.1},
        "what": "Taylor-Green vortex, Re 100, dt 2e-3 s, to t = 0.3 s: RMS velocity error / U"},
    "hydrostatic": {
        "case": "cases/hydrostatic.toml", "until": 0.3,
        "dx": [0.025, 1 / 60, 0.0125], "variants": HYDRO_CHOICES,
        "extra_dx": {"conventional": [0.01]},
        "quick": {"dx": [0.05, 0.025], "until": 0.1},
        "what": "still water 0.3 m deep, dt 1e-3 s, to t = 0.3 s: |p_bottom / (rho g H) - 1|"},
    "dam_break": {
        "case": "cases/dam_break_mm2.toml", "until": None,
        "dx": [0.02, 0.2 / 15, 0.01], "variants": [
            "isph2", "conventional", "isph2+ppe_morris", "conv+ppe_sph2",
            "isph2+grad_symmetric", "isph2+grad_sph2", "isph2+div_standard",
            "isph2+grad_standard", "isph2+div_corrected", "isph2+no_shift", "conv+no_shift",
            "isph2+no_damping",
            "isph2+ilut", "isph2+umfpack", "isph2+tol1e-6", "isph2+tol1e-4", "isph2+cubic",
            "isph2+quintic", "isph2+h1.6"],
        # The presets also at the finest resolution, for finer conventional vs coarser I-SPH(2).
        "extra_dx": {"isph2": [0.005], "conventional": [0.2 / 30, 0.005]},
        "quick": {"dx": [0.04, 0.02], "until": 0.15},
        "what": "Martin & Moyce a = 0.2 m column, dt 5e-4 s, to T = 3.5: RMS relative surge-"
                "front error at the reference points (T = 0.41 .. 3.33)"},
    "solitary": {
        "case": "cases/solitary_wave.toml", "until": 3.6,
        "dx": [0.04, 0.2 / 7, 0.02], "variants": ["isph2", "conventional", "conv+dt1e-3",
                                                         "isph2+no_damping"],
        # Diagnostics every step: the gauges' peaks are sampled every step and steps counted.
        "set": ["time.dt=2e-3", "output.diagnostics_interval=0.0", "geometry.tank.width=4.0",
                "geometry.fluid=[{origin=[0.0,0.0],size=[4.0,0.2]}]",
                "gauges.elevation=[1.0,2.0,3.0]", "gauges.velocity=[[2.0,0.1]]"],
        "quick": {"dx": [0.04], "until": 3.6},
        "what": "solitary wave H/h = 0.2 on a shortened 4 m flume, dt 2e-3 s (conv+dt1e-3: "
                "1e-3 s), to t = 3.6 s: "
                "crest heights at the gauges x = 1, 2, 3 m against theory (H), and the "
                "retention max eta(3 m) / max eta(1 m) (theory 1)"},
}
QUICK_VARIANTS = ["isph2", "conventional", "isph2+ppe_morris", "isph2+grad_sph2",
                  "isph2+tol1e-4"]


def args_for(problem, variant, dx, quick):
    p = PROBLEMS[problem]
    preset, sets, _ = VARIANTS[variant]
    until = p["quick"]["until"] if quick else p["until"]
    args = ["--scheme", preset, "--set", f"resolution.dx={dx!r}"]
    for s in p.get("set", []) + sets:
        args += ["--set", s]
    if until is not None:
        args += ["--until", repr(until)]
    # Output kept out of the cost: one frame at the end, no periodic checkpoints.
    args += ["--set", "output.interval=100.0", "--set", "output.checkpoint_interval=0.0"]
    return args


def run_list(parts, quick):
    runs = []
    for problem in parts:
        p = PROBLEMS[problem]
        variants = [v for v in p["variants"] if v in QUICK_VARIANTS] if quick else p["variants"]
        for v in variants:
            dxs = p["quick"]["dx"] if quick else p["dx"] + p.get("extra_dx", {}).get(v, [])
            runs += [(problem, v, dx) for dx in dxs]
    return runs


def load_average():
    return os.getloadavg()[0]


def run_one(isph2, out_root, problem, variant, dx, quick):
    out = os.path.join(out_root, problem, f"{variant}_dx{dx:.5g}")
    command = [isph2, "run", os.path.join(ROOT, PROBLEMS[problem]["case"]),
               *args_for(problem, variant, dx, quick), "--out", out]
    env = dict(os.environ, OMP_NUM_THREADS="1")
    load0 = load_average()
    start = time.monotonic()
    proc = subprocess.Popen(["nice", "-n", "5", *command], stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True, env=env)
    log = proc.stdout.read()
    _, status, usage = os.wait4(proc.pid, 0)
    proc.returncode = os.waitstatus_to_exitcode(status)
    wall = time.monotonic() - start
    failure = re.search(r"numerical failure \((.+?)\) at step (\d+), t = ([0-9.eE+-]+) s", log)
    r = {"problem": problem, "variant": variant, "dx": dx, "out": out, "exit": proc.returncode,
         "wall_s": wall, "cpu_s": usage.ru_utime + usage.ru_stime, "load": (load0 +
                                                                             load_average()) / 2,
         "check": failure.group(1) if failure else "", "command": " ".join(command)}
    if proc.returncode not in (0, 3):
        r["check"] = "exit %d: %s" % (proc.returncode, " / ".join(log.strip().splitlines()[-2:]))
    r.update(step_profile(out))
    r["particles"] = particle_count(isph2, out)
    r.update(MEASURES[problem](out))
    steps = max(r.get("steps", 0), 1)
    sim = r.get("t_reached", 0.0)
    # CPU time of the steps alone: the process's CPU time times the share of its wall time
    # spent in steps (diagnostics.csv s_total), so set-up and output do not count.
    r["step_cpu_s"] = r["cpu_s"] * min(r["step_s"] / wall, 1.0) if wall > 0 else math.nan
    r["cpu_per_sim_s"] = r["step_cpu_s"] / sim if sim > 0 else math.nan
    r["wall_per_sim_s"] = r["step_s"] / sim if sim > 0 else math.nan
    r["ms_per_step"] = 1e3 * r["step_cpu_s"] / steps
    r["ns_per_particle_step"] = 1e9 * r["step_cpu_s"] / (steps * max(r["particles"], 1))
    status = "ok" if r["exit"] == 0 else f"FAILED at t = {sim:.4g} s ({r['check']})"
    print(f"trade_study: {problem} {variant} dx {dx:.5g}: {status}, cpu {r['cpu_s']:.1f} s, "
          f"wall {wall:.1f} s, error {r.get('error', math.nan):.3e}", flush=True)
    return r


def read_csv(path):
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]


def step_profile(out):
    rows = read_csv(os.path.join(out, "diagnostics.csv"))
    if not rows:
        return {"steps": 0, "t_reached": 0.0, "step_s": 0.0, "solve_share": math.nan}
    total = sum(r["s_total"] for r in rows)
    return {"steps": len(rows), "t_reached": rows[-1]["time"], "step_s": total,
            "solve_share": sum(r["s_solve"] for r in rows) / total if total > 0 else math.nan,
            "ppe_iterations": sum(r["ppe_iterations"] for r in rows) / len(rows)}


def particle_count(isph2, out):
    path = os.path.join(out, "case.toml")
    if not os.path.exists(path):
        return 0
    info = subprocess.run([isph2, "info", path], stdout=subprocess.PIPE, text=True)
    m = re.search(r"total (\d+)", info.stdout)
    return int(m.group(1)) if m else 0


def measure_taylor_green(out):
    rows = read_csv(os.path.join(out, "observables.csv"))
    if not rows:
        return {"error": math.nan}
    last = rows[-1]
    return {"error": last["velocity_error"],
            "error2": last["kinetic_energy"] / last["kinetic_energy_exact"] - 1.0}


def measure_hydrostatic(out):
    rows = read_csv(os.path.join(out, "observables.csv"))
    if not rows:
        return {"error": math.nan}
    last = rows[-1]
    return {"error": abs(last["p_bottom"] / last["p_bottom_exact"] - 1.0),
            "error2": last["max_speed"] / last["speed_limit"] * 0.01}  # max speed / sqrt(gH)


def mm_reference():
    if not os.path.isfile(MM_REFERENCE):
        sys.exit(f"trade_study: the Martin & Moyce reference {MM_REFERENCE} is missing "
                 "(data/reference/README.md)")
    with open(MM_REFERENCE) as f:
        lines = [ln for ln in f if not ln.startswith("#")]
    return [(float(r["T"]), float(r["Z"])) for r in csv.DictReader(lines)]


def measure_dam_break(out):
    """RMS and max relative front error at the reference points the run reached."""
    rows = read_csv(os.path.join(out, "observables.csv"))
    if len(rows) < 2:
        return {"error": math.nan}
    T = [r["T"] for r in rows]
    Z = [r["Z"] for r in rows]
    errors = []
    for t_ref, z_ref in mm_reference():
        if t_ref > T[-1]:
            break
        k = next(i for i in range(1, len(T)) if T[i] >= t_ref)
        z = Z[k - 1] + (Z[k] - Z[k - 1]) * (t_ref - T[k - 1]) / (T[k] - T[k - 1])
        errors.append((t_ref, (z - z_ref) / z_ref))
    if not errors:
        return {"error": math.nan, "points": 0}
    # The early points (T < 2) also measure the experiment's release of the column, which a
    # simulation from rest does not model; the late points measure the front's speed.
    late = [e for t, e in errors if t >= 2.0]
    rms = lambda es: math.sqrt(sum(e * e for e in es) / len(es)) if es else math.nan  # noqa
    return {"error": rms([e for _, e in errors]), "error2": rms(late), "points": len(errors)}


def measure_solitary(out):
    """Crest heights at the gauges against theory (which keeps the height H at every gauge):
    error = RMS over the gauges of max eta / max eta_theory - 1; retention = crest height at
    the last gauge over that at the first (theory 1)."""
    rows = read_csv(os.path.join(out, "observables.csv"))
    if not rows:
        return {"error": math.nan}
    gauges = sorted((float(k[5:]), k) for k in rows[0] if re.fullmatch(r"eta_x[0-9.]+", k))
    peaks = [max(r[k] for r in rows) for _, k in gauges]
    theory = [max(r[k.replace("eta_", "eta_theory_")] for r in rows) for _, k in gauges]
    ratios = [p / t - 1.0 for p, t in zip(peaks, theory)]
    retention = peaks[-1] / peaks[0] if peaks[0] > 0 else math.nan
    return {"error": math.sqrt(sum(e * e for e in ratios) / len(ratios)),
            "error2": retention / (theory[-1] / theory[0]), "retention": retention,
            "gauge_peaks": " ".join(f"{p / t:.3f}" for p, t in zip(peaks, theory))}


MEASURES = {"taylor_green": measure_taylor_green, "hydrostatic": measure_hydrostatic,
            "dam_break": measure_dam_break, "solitary": measure_solitary}
ERROR_NAMES = {"taylor_green": ("RMS velocity error / U at the end", "KE / KE_exact - 1"),
               "hydrostatic": ("|p_bottom / rho g H - 1| at the end", "max speed / sqrt(g H)"),
               "dam_break": ("RMS relative front error", "RMS relative front error, T >= 2"),
               "solitary": ("RMS crest height error at the gauges",
                            "retention H(3 m) / H(1 m)")}


def run_operators(bench, quick):
    command = [bench, "--table", "50" if quick else "200"]
    print("trade_study: " + " ".join(command), flush=True)
    proc = subprocess.run(command, stdout=subprocess.PIPE, text=True, check=True,
                          env=dict(os.environ, OMP_NUM_THREADS="1"))
    return list(csv.DictReader(proc.stdout.splitlines()))


COLUMNS = ["problem", "variant", "dx", "out", "particles", "exit", "t_reached", "check", "steps",
           "cpu_s", "step_cpu_s", "wall_s", "step_s", "load", "cpu_per_sim_s", "wall_per_sim_s", "ms_per_step",
           "ns_per_particle_step", "solve_share", "ppe_iterations", "error", "error2", "points",
           "retention", "gauge_peaks", "command"]


def write_runs_csv(path, results):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, COLUMNS, extrasaction="ignore")
        w.writeheader()
        for r in results:
            w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in r.items()})


def fmt(x, spec=".3g"):
    return "-" if x is None or (isinstance(x, float) and math.isnan(x)) else format(x, spec)


def markdown(results, operators, quick, header):
    lines = [f"# Trade study results{' (--quick)' if quick else ''}", "", header, ""]
    if operators:
        lines += operator_table(operators)
    for problem in PROBLEMS:
        rs = [r for r in results if r["problem"] == problem]
        if not rs:
            continue
        e1, e2 = ERROR_NAMES[problem]
        until = PROBLEMS[problem]["quick"]["until"] if quick else PROBLEMS[problem]["until"]
        lines += [f"## {problem}", "", PROBLEMS[problem]["what"] + "." +
                  (f" (--quick: to t = {until} s.)" if quick else ""), "",
                  f"| variant | dx | particles | outcome | CPU s per sim. s | wall s per sim. s | "
                  f"ms/step | ns/particle-step | solve % | {e1} | {e2} |", "|" + "---|" * 11]
        for r in rs:
            outcome = "ok" if r["exit"] == 0 else (
                f"**failed** at t = {fmt(r['t_reached'], '.3g')} s ({r['check']})")
            lines.append(
                f"| {r['variant']} | {r['dx']:.4g} | {r['particles']} | {outcome} | "
                f"{fmt(r['cpu_per_sim_s'])} | {fmt(r['wall_per_sim_s'])} | "
                f"{fmt(r['ms_per_step'])} | {fmt(r['ns_per_particle_step'], '.0f')} | "
                f"{fmt(100 * r.get('solve_share', math.nan), '.0f')} | {fmt(r.get('error'))} | "
                f"{fmt(r.get('error2'))} |")
        lines.append("")
    lines += summary_tables(results)
    lines += ["Variants:", ""] + [f"- `{k}`: {v[2]} (`--scheme {v[0]}`"
                                  + "".join(f" --set {s}" for s in v[1]) + ")"
                                  for k, v in VARIANTS.items()]
    return "\n".join(lines) + "\n"


def geometric_mean(xs):
    xs = [x for x in xs if x > 0 and math.isfinite(x)]
    return math.exp(sum(math.log(x) for x in xs) / len(xs)) if xs else math.nan


def ok(r):
    return r is not None and r["exit"] == 0 and r.get("error", math.nan) > 0 and \
        math.isfinite(r.get("error", math.nan)) and math.isfinite(r["cpu_per_sim_s"])


def summary_tables(results):
    """Each choice against its preset, per problem: CPU cost ratio and error ratio
    (geometric means over the resolutions where both ran to the end), then the presets at
    equal cost."""
    by = {(r["problem"], r["variant"], round(r["dx"], 8)): r for r in results}
    problems = [p for p in PROBLEMS if any(r["problem"] == p for r in results)]
    lines = ["## Each choice against its preset", "",
             "cost = CPU time of the steps relative to the preset at the same dx, error = error "
             "relative to the preset's (both geometric means over the resolutions where both "
             "reached the end; below 1 is cheaper / more accurate); (fails at dx ...) "
             "lists the resolutions where the variant stopped (exit 3).", "",
             "| variant | " + " | ".join(f"{p} cost | {p} error" for p in problems) + " |",
             "|" + "---|" * (1 + 2 * len(problems))]
    for v, (preset, _, _) in VARIANTS.items():
        if v in ("isph2", "conventional"):
            continue
        cells, any_run = [], False
        for p in problems:
            mine = [r for r in results if r["problem"] == p and r["variant"] == v]
            any_run |= bool(mine)
            pairs = [(r, by.get((p, preset, round(r["dx"], 8)))) for r in mine]
            pairs = [(r, b) for r, b in pairs if ok(r) and ok(b)]
            fails = [f"{r['dx']:.3g}" for r in mine if r["exit"] != 0]
            cost = geometric_mean([r["cpu_per_sim_s"] / b["cpu_per_sim_s"] for r, b in pairs])
            err = geometric_mean([r["error"] / b["error"] for r, b in pairs])
            note = f" (fails at dx {', '.join(fails)})" if fails else ""
            cells += ["-", "-"] if not mine else [fmt(cost, ".2f"), fmt(err, ".3g") + note]
        if any_run:
            lines.append(f"| {v} (vs {preset}) | " + " | ".join(cells) + " |")
    lines += ["", "## The presets at equal cost", "",
              "For each I-SPH(2) run: the conventional error at the same CPU cost, interpolated "
              "log-log between the conventional runs (extrapolation is not done: `-` where the "
              "I-SPH(2) cost is outside the conventional range).", "",
              "| problem | against | I-SPH(2) dx | CPU s per sim. s | I-SPH(2) error | "
              "conventional error at that cost | conventional / I-SPH(2) |",
              "|---|---|---|---|---|---|---|"]
    for p in problems:
        for base in ("conventional", "conv+dt1e-3"):
            conv = sorted((r["cpu_per_sim_s"], r["error"]) for r in results
                          if r["problem"] == p and r["variant"] == base and ok(r))
            if not conv:
                continue
            for r in sorted((r for r in results if r["problem"] == p and r["variant"] == "isph2"
                             and ok(r)), key=lambda r: -r["dx"]):
                c = interpolate_loglog(conv, r["cpu_per_sim_s"])
                lines.append(f"| {p} | {base} | {r['dx']:.4g} | {fmt(r['cpu_per_sim_s'])} | "
                             f"{fmt(r['error'])} | {fmt(c)} | {fmt(c / r['error'], '.2f')} |")
    return lines + [""]


def interpolate_loglog(points, x):
    for (x0, y0), (x1, y1) in zip(points, points[1:]):
        if x0 <= x <= x1 and x1 > x0:
            f = math.log(x / x0) / math.log(x1 / x0)
            return math.exp(math.log(y0) + f * (math.log(y1) - math.log(y0)))
    return math.nan


def read_results(path):
    """The runs of an earlier study (trade_study.csv), for --report-only."""
    with open(path) as f:
        rows = list(csv.DictReader(f))
    numeric = {"problem", "variant", "check", "command", "gauge_peaks", "out"}
    out = []
    for row in rows:
        r = {}
        for k, v in row.items():
            if k in numeric:
                r[k] = v
            elif v == "":
                r[k] = math.nan
            else:
                r[k] = float(v)
        r["exit"] = int(r["exit"])
        r["particles"] = int(r["particles"])
        if not r.get("out"):  # older CSVs: the run directory is the command's --out
            r["out"] = r["command"].split(" --out ")[-1]
        out.append(r)
    return out


def operator_table(rows):
    ops = ["grad_standard", "grad_corrected", "grad_sph2", "grad_symmetric", "lap_morris",
           "lap_sph2", "lap_sph2_stencil", "div_standard", "div_corrected"]
    lines = ["## operators", "",
             "f = sin(2 pi x) cos(2 pi y) (and a divergent vector field) on particles perturbed "
             "by +-0.25 dx; relative RMS error on [0.25, 0.75]^2 / cost in ns per particle "
             "(1 thread; geometry = pairs + L_i, M = the SPH(2) 3x3 systems).", "",
             "| kernel | h/dx | particles | pairs | geometry ns | M ns | " +
             " | ".join(ops) + " |", "|" + "---|" * (6 + len(ops))]
    keys = sorted({(r["kernel"], r["h_over_dx"], int(r["n"])) for r in rows},
                  key=lambda k: (k[0], float(k[1]), k[2]))
    for key in keys:
        sel = {r["operator"]: r for r in rows if (r["kernel"], r["h_over_dx"], int(r["n"])) == key}
        lines.append(f"| {key[0]} | {key[1]} | {sel['search']['particles']} | "
                     f"{float(sel['search']['pairs_per_particle']):.1f} | "
                     f"{float(sel['geometry_L']['ns_per_particle']):.0f} | "
                     f"{float(sel['geometry_M']['ns_per_particle']):.0f} | " + " | ".join(
                         f"{float(sel[o]['rel_rms_error']):.2e} / "
                         f"{float(sel[o]['ns_per_particle']):.0f}" for o in ops) + " |")
    return lines + [""]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="coarse, short, few variants (minutes)")
    ap.add_argument("--only", nargs="+", choices=["operators", *PROBLEMS], help="parts to run")
    ap.add_argument("--variants", nargs="+", choices=list(VARIANTS), help="restrict variants")
    ap.add_argument("--bin", default=os.path.join(ROOT, "build", "bin", "isph2"))
    ap.add_argument("--bench-operators",
                    default=os.path.join(ROOT, "build", "bench", "isph2_bench_operators"))
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "trade_study"))
    ap.add_argument("--results", help="where the tables and plots go (default bench/results, "
                                      "or OUT/quick with --quick)")
    ap.add_argument("--jobs", type=int, default=1, help="runs at once (default 1)")
    ap.add_argument("--list", action="store_true", help="list the runs and exit")
    ap.add_argument("--report-only", action="store_true",
                    help="no runs: tables and plots again from RESULTS/trade_study.csv and "
                         "operators.csv")
    ap.add_argument("--smoke", action="store_true",
                    help="the ctest smoke test: --quick with every run cut to t = 0.05 s")
    a = ap.parse_args()
    if a.smoke:
        a.quick = True
        for p in PROBLEMS.values():
            p["quick"]["until"] = 0.05
    parts = a.only or ["operators", *PROBLEMS]
    runs = run_list([p for p in parts if p in PROBLEMS], a.quick)
    if a.variants:
        runs = [r for r in runs if r[1] in a.variants]
    if a.list:
        for problem, v, dx in runs:
            print(f"{problem} {v} dx={dx:.5g}: {' '.join(args_for(problem, v, dx, a.quick))}")
        return 0
    for exe in [a.bin] + ([a.bench_operators] if "operators" in parts else []):
        if not os.access(exe, os.X_OK):
            sys.exit(f"trade_study: {exe} not found; build first (sh scripts/build.sh)")
    results_dir = a.results or (os.path.join(a.out, "quick") if a.quick
                                else os.path.join(ROOT, "bench", "results"))
    os.makedirs(results_dir, exist_ok=True)
    if a.report_only:
        return report_only(results_dir, a.quick)
    started = time.monotonic()
    header = (f"Measured {time.strftime('%Y-%m-%d %H:%M')} on {os.cpu_count()} cores, "
              f"load average at the start {load_average():.1f}; {a.jobs} run(s) at a time, "
              f"OMP_NUM_THREADS=1. Command: `bench/trade_study.py "
              f"{' '.join(sys.argv[1:])}`.")
    operators = run_operators(a.bench_operators, a.quick) if "operators" in parts else []
    if operators:
        with open(os.path.join(results_dir, "operators.csv"), "w", newline="") as f:
            w = csv.DictWriter(f, list(operators[0]))
            w.writeheader()
            w.writerows(operators)
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        results = list(pool.map(lambda r: run_one(a.bin, a.out, *r, a.quick), runs))
    header += (f" Study wall time {(time.monotonic() - started) / 60:.1f} min, load average at "
               f"the end {load_average():.1f}.")
    if results:
        write_runs_csv(os.path.join(results_dir, "trade_study.csv"), results)
        trade_plots.plot_all(results, results_dir, ERROR_NAMES, PROBLEMS)
    text = markdown(results, operators, a.quick, header)
    with open(os.path.join(results_dir, "trade_study.md"), "w") as f:
        f.write(text)
    print(text)
    return check_harness(results, operators, results_dir)


def report_only(results_dir, quick):
    """Tables and plots again from the CSV; where a run's directory still exists its error
    measures are computed again from its observables.csv (the costs are the CSV's)."""
    results = read_results(os.path.join(results_dir, "trade_study.csv"))
    for r in results:
        if os.path.exists(os.path.join(r["out"], "observables.csv")):
            r.update(MEASURES[r["problem"]](r["out"]))
    write_runs_csv(os.path.join(results_dir, "trade_study.csv"), results)
    op_path = os.path.join(results_dir, "operators.csv")
    operators = list(csv.DictReader(open(op_path))) if os.path.exists(op_path) else []
    md = os.path.join(results_dir, "trade_study.md")
    # Keep the measured header (date, load, command, duration) of the study itself.
    header = open(md).read().split("\n")[2] if os.path.exists(md) else ""
    note = " Tables redrawn with --report-only (errors from the runs' observables.csv)."
    header += "" if header.endswith(note) else note
    trade_plots.plot_all(results, results_dir, ERROR_NAMES, PROBLEMS)
    text = markdown(results, operators, quick, header)
    with open(md, "w") as f:
        f.write(text)
    print(text)
    return 0


def check_harness(results, operators, results_dir):
    """Exit 1 if the study itself went wrong: a run that was not a result (exit other than 0
    or 3: bad input, crash), an operator table without finite errors, a missing plot. A
    numerical failure (exit 3) is a result and is kept in the tables."""
    bad = [r for r in results if r["exit"] not in (0, 3)]
    for r in bad:
        print(f"trade_study: ERROR {r['problem']} {r['variant']} dx {r['dx']:.5g}: {r['check']}",
              file=sys.stderr)
    if operators and not all(math.isfinite(float(o["rel_rms_error"])) for o in operators):
        print("trade_study: ERROR non-finite operator error", file=sys.stderr)
        bad.append(None)
    for p in {r["problem"] for r in results}:
        if not os.path.exists(os.path.join(results_dir, f"{p}.png")):
            print(f"trade_study: ERROR {p}.png was not written", file=sys.stderr)
            bad.append(None)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
