#!/usr/bin/python3
"""The paper-scale runs of issue 3, one command: each run's outcome (reached its end, or the
step, time and check that stopped it), its observables summary and where the time goes.

    /usr/bin/python3 bench/paper_runs.py [--only NAME ...] [--out out/paper_runs]
        [--set-all section.key=value ...] [--list]

Runs build/bin/isph2 (build first: sh scripts/build.sh) one after another and writes
OUT/summary.md (also printed): per run, the end it reached, wall time, ms per step,
ns per particle-step, and the share of each phase of the step (diagnostics.csv's s_* columns).
Long: the 5 mm dam break takes about 10-20 min per scheme on this 2-core machine, the
rotating square at dx = 0.02 about 5-25 min (depending on load), the 5 mm one with dt 1e-3 s and
shifting about 10 min; the 5 mm rotating squares with the paper's dt 1e-4 s
(--only rotating_square_5mm_isph2 rotating_square_5mm_no_det) 1-2 h each.
"""
import argparse
import csv
import os
import re
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ISPH2 = os.path.join(ROOT, "build", "bin", "isph2")

# name: (case file, extra arguments, what it is)
RUNS = {
    "dam_break_isph2": ("cases/dam_break.toml", ["--scheme", "isph2"],
                        "paper dam break, dx 5 mm, I-SPH(2)"),
    "dam_break_variant": ("cases/dam_break.toml",
                          ["--scheme", "isph2", "--set", 'scheme.surface.method="marrone"',
                           "--set", 'scheme.divergence="corrected"'],
                          "SPH(2) operators without the surface improvements "
                          "(Marrone only, corrected divergence everywhere)"),
    "dam_break_conventional": ("cases/dam_break.toml", ["--scheme", "conventional"],
                               "paper dam break, dx 5 mm, conventional ISPH"),
    "rotating_square_isph2": ("cases/rotating_square.toml",
                              ["--scheme", "isph2", "--set", "resolution.dx=0.02"],
                              "rotating square, dx 2 cm, I-SPH(2)"),
    "rotating_square_no_det": ("cases/rotating_square.toml",
                               ["--scheme", "isph2", "--set", "resolution.dx=0.02",
                                "--set", 'scheme.surface.method="marrone"'],
                               "rotating square, dx 2 cm, without the det L criterion"),
    "rotating_square_conventional": ("cases/rotating_square.toml",
                                     ["--scheme", "conventional", "--set",
                                      "resolution.dx=0.02"],
                                     "rotating square, dx 2 cm, conventional ISPH"),
    "rotating_square_5mm_isph2": ("cases/rotating_square.toml", ["--scheme", "isph2"],
                                  "paper rotating square, dx 5 mm, I-SPH(2) (long)"),
    "rotating_square_5mm_dt1e-3_shifting": ("cases/rotating_square.toml",
                                            ["--scheme", "isph2", "--set", "time.dt=1e-3",
                                             "--set", "scheme.shifting.enabled=true"],
                                            "paper rotating square, dx 5 mm, I-SPH(2) with "
                                            "dt 1e-3 s and shifting (to t = 3 s, ~10 min)"),
    "rotating_square_5mm_no_det": ("cases/rotating_square.toml",
                                   ["--scheme", "isph2", "--set",
                                    'scheme.surface.method="marrone"', "--until", "1.2"],
                                   "paper rotating square, dx 5 mm, without the det L "
                                   "criterion, to t = 1.2 s (long)"),
}
# Not in the default set: 40,000 particles and 10,000-30,000 steps of 1e-4 s, about 1-2 h of
# wall time each on 2 threads (docs/solver_status.md); run them with --only.
LONG = {"rotating_square_5mm_isph2", "rotating_square_5mm_no_det"}
# Shorter runs of the other cases, for the cost per phase of each case and scheme.
for _scheme in ("isph2", "conventional"):
    RUNS[f"hydrostatic_{_scheme}"] = ("cases/hydrostatic.toml",
                                      ["--scheme", _scheme, "--until", "0.2"],
                                      f"hydrostatic tank, dx 1 cm, 0.2 s, {_scheme}")
    RUNS[f"martin_moyce_{_scheme}"] = ("cases/dam_break_mm2.toml", ["--scheme", _scheme],
                                       f"Martin & Moyce column, dx 1 cm, T = 3.5, {_scheme}")
    RUNS[f"taylor_green_{_scheme}"] = ("cases/taylor_green.toml",
                                       ["--scheme", _scheme, "--until", "0.1"],
                                       f"Taylor-Green vortex, case resolution, 0.1 s, {_scheme}")

PHASES = ["s_neighbours", "s_geometry", "s_predict", "s_surface", "s_assemble", "s_solve",
          "s_correct", "s_shift", "s_diagnostics"]


def run_one(name, out_root, extra):
    case, args, what = RUNS[name]
    out = os.path.join(out_root, name)
    command = [ISPH2, "run", os.path.join(ROOT, case), *args, *extra, "--out", out]
    print("paper_runs: " + " ".join(command), flush=True)
    start = time.monotonic()
    proc = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    wall = time.monotonic() - start
    failure = re.search(r"numerical failure \((.+?)\) at step (\d+), t = ([0-9.eE+-]+) s(.*)",
                        proc.stdout)
    return {"name": name, "what": what, "out": out, "code": proc.returncode, "wall": wall,
            "failure": failure.group(0) if failure else None,
            "stopped_at": float(failure.group(3)) if failure else None,
            "log_tail": proc.stdout.strip().splitlines()[-3:]}


def profile(out):
    """Mean seconds per phase and per step, particle count, last time, from diagnostics.csv."""
    path = os.path.join(out, "diagnostics.csv")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return None
    sums = {p: sum(float(r[p]) for r in rows) for p in PHASES}
    total = sum(float(r["s_total"]) for r in rows)
    return {"steps": len(rows), "t_end": float(rows[-1]["time"]), "phase": sums, "total": total,
            "ke0": float(rows[0]["kinetic_energy"]), "ke1": float(rows[-1]["kinetic_energy"]),
            "e0": float(rows[0]["total_energy"]), "e1": float(rows[-1]["total_energy"]),
            # Rows peeled off the surface keep their energy: the energy columns need this one.
            "detached": max(float(r.get("detached_surface", 0)) for r in rows)}


def particle_counts(out):
    """(fluid, total) particles of the case as run, from isph2 info."""
    path = os.path.join(out, "case.toml")
    info = subprocess.run([ISPH2, "info", path], stdout=subprocess.PIPE, text=True)
    m = re.search(r"fluid (\d+),.* total (\d+)", info.stdout)
    return (int(m.group(1)), int(m.group(2))) if m else (0, 0)


def summarise(results):
    lines = ["| run | outcome | steps | wall [s] | ms/step | ns/particle-step | "
             "phases (% of step) | KE end/start | E end/start | most detached (of fluid) |",
             "|" + "---|" * 10]
    for r in results:
        p = profile(r["out"])
        fluid, n = particle_counts(r["out"])
        outcome = "reached the end" if r["code"] == 0 else (
            f"stopped at t = {r['stopped_at']} s ({r['failure'].split('(')[1].split(')')[0]})"
            if r["failure"] else f"exit {r['code']}: {' / '.join(r['log_tail'])}")
        if p:
            ms = 1e3 * p["total"] / p["steps"]
            ns = 1e9 * p["total"] / (p["steps"] * max(n, 1))
            shares = ", ".join(f"{k[2:]} {100 * v / p['total']:.0f}" for k, v in p["phase"].items()
                               if v / p["total"] >= 0.01)
            # A run from rest has no kinetic energy to compare with.
            ke = f"{p['ke1'] / p['ke0']:.4f}" if p["ke0"] > 0 else "(from rest)"
            e = f"{p['e1'] / p['e0']:.4f}" if p["e0"] else "-"
            detached = f"{100 * p['detached'] / max(fluid, 1):.1f} %"
            lines.append(f"| {r['name']} ({n} particles) | {outcome} | {p['steps']} | "
                         f"{r['wall']:.0f} | {ms:.1f} | {ns:.0f} | {shares} | {ke} | {e} | "
                         f"{detached} |")
        else:
            lines.append(f"| {r['name']} | {outcome} | - | {r['wall']:.0f} | - | - | - | - | - "
                         "| - |")
    lines.append("")
    for r in results:
        lines.append(f"- {r['name']}: {r['what']}" + (f"; {r['failure']}" if r["failure"] else ""))
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--only", nargs="*", choices=sorted(RUNS),
                    help="runs to do (default all but the long 5 mm rotating squares)")
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "paper_runs"))
    ap.add_argument("--set-all", action="append", default=[], metavar="SECTION.KEY=VALUE",
                    help="an override added to every run (e.g. time.end=1.0)")
    ap.add_argument("--list", action="store_true", help="list the runs and exit")
    a = ap.parse_args()
    if a.list:
        for k, (case, args, what) in RUNS.items():
            print(f"{k}: {what}\n    {case} {' '.join(args)}")
        return 0
    if not os.access(ISPH2, os.X_OK):
        sys.exit(f"paper_runs: {ISPH2} not found; build first (sh scripts/build.sh)")
    extra = [x for s in a.set_all for x in ("--set", s)]
    os.makedirs(a.out, exist_ok=True)
    names = a.only or [n for n in RUNS if n not in LONG]
    results = [run_one(n, a.out, extra) for n in names]
    text = summarise(results)
    with open(os.path.join(a.out, "summary.md"), "w") as f:
        f.write(text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
