#!/usr/bin/env python3
"""The projection's one-step stability table (docs/projection_stability.md): `isph2 analyse`
on frozen configurations of the paper's cases, for the paper's projection and the
alternatives, one row each: spectral radius of the velocity map v* -> v^{n+1}, where its
leading mode lives, the divergence it leaves, and how much it changes a uniform flow and a
rigid rotation (both must pass unchanged where there are no walls).

    /usr/bin/python3 bench/projection_stability.py [--quick | --step] [--out FILE.md]

--quick: the coarse configurations only (a few minutes). --step: instead, the full step
linearised and the surface's restoring matrix (`isph2 analyse --step-modes --surface-stiffness`)
on the 2.5 cm still-water tank, lattice and disordered, for each variant (two minutes).
Build first (scripts/build.sh).
"""
import argparse
import os
import re
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ISPH2 = os.path.join(ROOT, "build", "bin", "isph2")
# Every variant is the paper's scheme plus its own change: without the noise damping that the
# isph2 preset applies by default since 2026-12-22 (a variant may set it again).
PAPER = ["--set", "scheme.noise_damping=0"]

VARIANTS = {
    "paper (I-SPH(2))": [],
    "conventional": ["--scheme", "conventional"],
    "corrected divergence everywhere": ["--set", "scheme.divergence=corrected"],
    "adjoint divergence": ["--set", "scheme.divergence=adjoint"],
    "adjoint, difference form": ["--set", "scheme.divergence=adjoint_difference"],
    "composite, corrected kernel": ["--set", "scheme.ppe_laplacian=composite",
                                    "--set", "solver.type=cholmod"],
    "composite, compatible kernel": ["--set", "scheme.ppe_laplacian=composite",
                                     "--set", "scheme.gradient_kernel=compatible",
                                     "--set", "solver.type=cholmod"],
}

QUICK = [
    ("still water, disorder 0.25 dx", "cases/hydrostatic.toml",
     ["--set", "initial.disorder=0.25"], 0.0),
    ("still water, lattice", "cases/hydrostatic.toml", [], 0.0),
    ("rotating square 2 cm, t = 0", "cases/rotating_square.toml",
     ["--set", "resolution.dx=0.02"], 0.0),
    ("rotating square 2 cm, disorder 0.25 dx", "cases/rotating_square.toml",
     ["--set", "resolution.dx=0.02", "--set", "initial.disorder=0.25"], 0.0),
]
FULL = QUICK + [
    ("rotating square 2 cm, t = 1.0 s", "cases/rotating_square.toml",
     ["--set", "resolution.dx=0.02", "--set", "time.dt=1e-3"], 1.0),
    ("rotating square 2 cm, t = 1.3 s", "cases/rotating_square.toml",
     ["--set", "resolution.dx=0.02", "--set", "time.dt=1e-3"], 1.3),
    ("dam break 2 cm at the impact, t = 0.35 s", "cases/dam_break_mm2.toml",
     ["--set", "resolution.dx=0.02"], 0.35),
    ("rotating square 5 mm, t = 0", "cases/rotating_square.toml", [], 0.0),
]


def analyse(case, extra, at, variant):
    cmd = [ISPH2, "analyse", os.path.join(ROOT, case), "--modes", "1", "--at", str(at)]
    cmd += PAPER + extra + variant
    env = dict(os.environ, OMP_WAIT_POLICY=os.environ.get("OMP_WAIT_POLICY", "passive"))
    start = time.time()
    run = subprocess.run(cmd, capture_output=True, text=True, env=env)
    seconds = time.time() - start
    out = run.stdout + run.stderr
    if run.returncode != 0:
        last = out.strip().splitlines()[-1] if out.strip() else "exit %d" % run.returncode
        return {"error": last.replace("isph2: error: ", ""), "seconds": seconds}
    row = {"seconds": seconds}
    m = re.search(r"spectral radius ([0-9.]+).*?: (\d+)", out)
    row["radius"], row["above"] = float(m.group(1)), int(m.group(2))
    m = re.search(r"divergence left \|D P v\| / \|D v\| = ([0-9.]+)", out)
    row["div_left"] = float(m.group(1))
    m = re.search(r"uniform flow changed by ([0-9.e+-]+), rigid rotation by ([0-9.e+-]+)", out)
    row["uniform"], row["rotation"] = float(m.group(1)), float(m.group(2))
    m = re.search(r"surface (\d+) %, det L band (\d+) %, near wall (\d+) %, interior (\d+) %", out)
    row["where"] = "surface %s, band %s, wall %s, interior %s %%" % m.groups() if m else ""
    return row


# The full-step table: direct solvers (finite differences of 1e-8), the 2.5 cm tank.
STEP_VARIANTS = {
    "paper (I-SPH(2))": ["--set", "solver.type=umfpack"],
    "paper + shifting": ["--set", "solver.type=umfpack", "--set", "scheme.shifting.enabled=true"],
    "paper, alpha 0.01": ["--set", "solver.type=umfpack", "--set", "scheme.alpha=0.01"],
    "paper, alpha 0.1": ["--set", "solver.type=umfpack", "--set", "scheme.alpha=0.1"],
    "paper, alpha 0.1, near_surface_det 0.99": ["--set", "solver.type=umfpack", "--set",
                                                "scheme.alpha=0.1", "--set",
                                                "scheme.near_surface_det=0.99"],
    "adjoint divergence": ["--set", "solver.type=umfpack", "--set", "scheme.divergence=adjoint"],
    "composite, corrected kernel": VARIANTS["composite, corrected kernel"],
    "composite, compatible kernel": VARIANTS["composite, compatible kernel"],
    "conventional": ["--set", "solver.type=umfpack", "--scheme", "conventional"],
}
STEP_CONFIGS = [
    ("tank 2.5 cm, lattice", ["--set", "resolution.dx=0.025"]),
    ("tank 2.5 cm, disorder 0.25 dx", ["--set", "resolution.dx=0.025", "--set",
                                       "initial.disorder=0.25"]),
]


def step_row(extra, variant):
    cmd = [ISPH2, "analyse", os.path.join(ROOT, "cases/hydrostatic.toml"), "--at", "0.002",
           "--modes", "1", "--step-modes", "1", "--surface-stiffness"] + PAPER + extra + variant
    env = dict(os.environ, OMP_WAIT_POLICY=os.environ.get("OMP_WAIT_POLICY", "passive"))
    start = time.time()
    run = subprocess.run(cmd, capture_output=True, text=True, env=env)
    out = run.stdout + run.stderr
    row = {"seconds": time.time() - start}
    if run.returncode != 0:
        row["error"] = out.strip().splitlines()[-1] if out.strip() else "exit %d" % run.returncode
        return row
    row["radius"] = float(re.search(r"spectral radius ([0-9.]+)", out).group(1))
    m = re.search(r"full step .*?\n  mode 1: .*?\|lambda\| = ([0-9.]+)\); .*?surface (\d+) %.*?"
                  r"interior (\d+) %", out, re.S)
    row["step"], row["where"] = float(m.group(1)), "surface %s, interior %s %%" % m.group(2, 3)
    m = re.search(r"largest real part first: (-?[0-9.]+(?:e[-+]?[0-9]+)?)", out)
    row["stiffness"] = float(m.group(1)) if m else float("nan")
    return row


def step_table():
    lines = ["| configuration | projection | full step, largest abs(lambda) | its mode | "
             "surface stiffness, largest [1/s^2] | frozen P radius | s |",
             "|---|---|---|---|---|---|---|"]
    for label, extra in STEP_CONFIGS:
        for name, variant in STEP_VARIANTS.items():
            r = step_row(extra, variant)
            if "error" in r:
                line = "| %s | %s | %s | | | | %.0f |" % (label, name, r["error"], r["seconds"])
            else:
                line = "| %s | %s | %.6f | %s | %.4g | %.6f | %.0f |" % (
                    label, name, r["step"], r["where"], r["stiffness"], r["radius"],
                    r["seconds"])
            print(line, flush=True)
            lines.append(line)
    return lines


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--quick", action="store_true", help="coarse configurations only")
    parser.add_argument("--step", action="store_true",
                        help="the full-step and surface-stiffness table instead")
    parser.add_argument("--out", help="write the Markdown table to this file")
    args = parser.parse_args()
    if not os.path.exists(ISPH2):
        sys.exit("projection_stability.py: %s not found: build first (sh scripts/build.sh)" % ISPH2)
    if args.step:
        lines = step_table()
        if args.out:
            with open(args.out, "w") as f:
                f.write("\n".join(lines) + "\n")
        return
    lines = ["| configuration | projection | spectral radius | leading mode | divergence left | "
             "uniform flow changed | rotation changed | s |", "|---|---|---|---|---|---|---|---|"]
    for label, case, extra, at in (QUICK if args.quick else FULL):
        for name, variant in VARIANTS.items():
            r = analyse(case, extra, at, variant)
            if "error" in r:
                line = "| %s | %s | %s | | | | | %.0f |" % (label, name, r["error"], r["seconds"])
            else:
                line = "| %s | %s | %.6f | %s | %.4f | %.2e | %.2e | %.0f |" % (
                    label, name, r["radius"], r["where"], r["div_left"], r["uniform"],
                    r["rotation"], r["seconds"])
            print(line, flush=True)
            lines.append(line)
    if args.out:
        with open(args.out, "w") as f:
            f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
