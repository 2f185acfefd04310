#!/usr/bin/python3
"""What scheme.projection = "quadratic" (and, with --noise-damping, the quadratic projection
with scheme.noise_damping) costs and changes against the paper's single projection, in one run
of this script (the machine is shared: compare the ratios).

  /usr/bin/python3 bench/quadratic_projection.py          # every run below (about 6 min)
  /usr/bin/python3 bench/quadratic_projection.py --only taylor_green hydrostatic
  /usr/bin/python3 bench/quadratic_projection.py --noise-damping 6   # a third row per case
  /usr/bin/python3 bench/quadratic_projection.py --quartic   # and scheme.projection = quartic
  /usr/bin/python3 bench/quadratic_projection.py --biharmonic 4   # single + biharmonic damping

Each case runs with `--set scheme.projection=single` and then `quadratic`, one process at a
time, `nice`, OMP_NUM_THREADS=1, OMP_WAIT_POLICY=passive. Figures per run:
  cpu s           user + system time of the process (less sensitive to load than wall)
  PPE it/step     mean of diagnostics.csv ppe_iterations (quadratic: both solves)
  reaches         the last time of diagnostics.csv (a numerical failure stops a run early)
  accuracy        Taylor-Green: velocity error at the end (observables.csv); hydrostatic:
                  bottom pressure error against rho g H and the largest speed; rotating
                  square: kinetic energy at the end against the start and the largest count
                  of detached surface particles; disordered still water: the largest
                  kinetic energy over its peak in the first 0.2 s, and the largest total
                  energy less the initial one (issue criteria: <= 2 and <= 0)
Written to out/quadratic_projection/summary.md (the run in the docs:
bench/results/quadratic_projection.md).
"""
import argparse
import csv
import os
import resource
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# name: (case file, extra --set overrides)
RUNS = {
    "taylor_green": ("cases/taylor_green.toml", []),
    "taylor_green_disordered": ("cases/taylor_green.toml", ["initial.disorder=0.25"]),
    "hydrostatic": ("cases/hydrostatic.toml", []),
    "rotating_square_2cm": ("cases/rotating_square.toml",
                            ["resolution.dx=0.02", "time.dt=1e-3"]),
    "still_water_disordered": ("cases/hydrostatic.toml",
                               ["initial.disorder=0.25", "scheme.shifting.enabled=true"]),
}
BUDGET = ["dE_forces", "dE_advection", "dE_pressure", "dE_shift"]


def rows(path):
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]


def accuracy(name, out):
    diag = rows(os.path.join(out, "diagnostics.csv"))
    obs = rows(os.path.join(out, "observables.csv"))
    if not diag:
        return "no diagnostics"
    if name.startswith("taylor_green"):
        return "velocity error %.6f" % obs[-1]["velocity_error"]
    if name == "still_water_disordered":
        first = max(r["kinetic_energy"] for r in diag if r["time"] <= 0.2 + 1e-9)
        te0 = diag[0]["total_energy"] - sum(diag[0][c] for c in BUDGET)
        return "KE max / first peak %.2f, TE max - TE(0) %+.5f J/m" % (
            max(r["kinetic_energy"] for r in diag) / first,
            max(r["total_energy"] for r in diag) - te0)
    if name == "hydrostatic":
        last = obs[-1]
        return "bottom pressure error %.2e, max speed %.2e m/s" % (
            abs(last["p_bottom"] / last["p_bottom_exact"] - 1.0),
            max(r["max_speed"] for r in obs))
    ke0 = diag[0]["kinetic_energy"]
    return "KE end / start - 1 %+.4f %%, detached at most %d" % (
        100.0 * (diag[-1]["kinetic_energy"] / ke0 - 1.0),
        max(int(r["detached_surface"]) for r in diag))


def run(isph2, name, projection, out_root, noise_damping=0.0, form="viscous"):
    case, sets = RUNS[name]
    label = projection + ("_noise%g" % noise_damping if noise_damping > 0 else "")
    label += "_" + form if noise_damping > 0 and form != "viscous" else ""
    out = os.path.join(out_root, name, label)
    args = ["nice", isph2, "run", os.path.join(ROOT, case), "--out", out,
            "--set", "scheme.projection=" + projection,
            "--set", "scheme.noise_damping=%.17g" % noise_damping,
            "--set", "scheme.noise_damping_form=" + form]
    for s in sets:
        args += ["--set", s]
    env = dict(os.environ, OMP_NUM_THREADS="1", OMP_WAIT_POLICY="passive")
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    code = subprocess.run(args, env=env, stdout=subprocess.DEVNULL,
                          stderr=subprocess.DEVNULL).returncode
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    diag = rows(os.path.join(out, "diagnostics.csv"))
    iterations = sum(r["ppe_iterations"] for r in diag) / max(1, len(diag))
    reaches = diag[-1]["time"] if diag else 0.0
    return {"cpu": cpu, "iterations": iterations, "reaches": reaches, "code": code,
            "accuracy": accuracy(name, out)}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--only", nargs="+", choices=sorted(RUNS), default=list(RUNS))
    ap.add_argument("--noise-damping", type=float, default=0.0, metavar="LAMBDA",
                    help="also run the quadratic projection with scheme.noise_damping = LAMBDA")
    ap.add_argument("--biharmonic", type=float, default=0.0, metavar="LAMBDA",
                    help="also run the single projection with the biharmonic noise damping, "
                    "scheme.noise_damping = LAMBDA, scheme.noise_damping_form = biharmonic")
    ap.add_argument("--quartic", action="store_true",
                    help="also run scheme.projection = quartic (three further solves per step)")
    ap.add_argument("--isph2", default=os.path.join(ROOT, "build", "bin", "isph2"))
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "quadratic_projection"))
    a = ap.parse_args()
    if not os.path.exists(a.isph2):
        sys.exit("bench/quadratic_projection.py: no %s (build first: sh scripts/build.sh)"
                 % a.isph2)
    lines = ["| case | projection | cpu s | ratio | PPE it/step | reaches [s] | exit | accuracy |",
             "|---|---|---|---|---|---|---|---|"]
    for name in a.only:
        single = run(a.isph2, name, "single", a.out)
        quadratic = run(a.isph2, name, "quadratic", a.out)
        results = [("single", single), ("quadratic", quadratic)]
        if a.quartic:
            results.append(("quartic", run(a.isph2, name, "quartic", a.out)))
        if a.noise_damping > 0:
            results.append(("quadratic + noise damping %g" % a.noise_damping,
                            run(a.isph2, name, "quadratic", a.out, a.noise_damping)))
        if a.biharmonic > 0:
            results.append(("single + biharmonic noise damping %g" % a.biharmonic,
                            run(a.isph2, name, "single", a.out, a.biharmonic, "biharmonic")))
        for label, r in results:
            line = "| %s | %s | %.1f | %.2f | %.1f | %.3f | %d | %s |" % (
                name, label, r["cpu"], r["cpu"] / single["cpu"], r["iterations"],
                r["reaches"], r["code"], r["accuracy"])
            lines.append(line)
            print(line, flush=True)
    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.out, "summary.md"), "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
