#!/usr/bin/python3
"""Runs one case with the isph2 command and checks its observables against theory or
reference data. Used by the ctest tests labelled "validation" (long runs, not in CI).

  check_observables.py ISPH2 CASE.toml OUTDIR KIND [--scheme S] [--set k=v ...]

KIND:
  hydrostatic    after the run: |p_bottom - rho g H| <= 2 %, max speed < 1 % sqrt(g H),
                 no particle through a wall
  martin_moyce   surge front Z(T) against reference/dam_break_martin_moyce_n2_surge_front.csv
                 for T <= 3: prints the error at every reference point; passes when every
                 point is within 10 % (the scatter between published inviscid SPH runs)
  taylor_green   velocity error (RMS |v - v_exact| / U) <= 5 % at the end
  rotating_square  kinetic energy within --ke-tolerance (fraction) of its first value and
                 detached surface particles (diagnostics.csv) at most --detached-fraction of
                 the fluid particles at every step: a square whose rows peel off keeps its
                 kinetic energy (the peeled rows fly on at p = 0), so energy alone proves
                 nothing
  still_water    disordered still water (issue 15's acceptance): from diagnostics.csv, the
                 total energy never above its first value by more than 1e-5 of it, and the
                 kinetic energy never above twice its largest value of the first 0.2 s (the
                 disordered surface's short waves may slosh and decay, never grow); and from
                 particles.h5, the water line (the mean over dx-wide columns of the highest
                 fluid particle) within 1 mm of its first value in every frame written
The run itself must finish (exit code 0). Prints its figures; exit code 1 on a miss.
"""
import argparse
import csv
import os
import re
import subprocess
import sys


def read_csv(path):
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    header, data = rows[0], rows[1:]
    return [{k: float(v) for k, v in zip(header, r)} for r in data]


def check_hydrostatic(rows):
    last = rows[-1]
    err = abs(last["p_bottom"] - last["p_bottom_exact"]) / last["p_bottom_exact"]
    print(f"t = {last['time']:.3f} s: p_bottom {last['p_bottom']:.1f} Pa vs rho g H "
          f"{last['p_bottom_exact']:.1f} Pa ({100 * err:.3f} %), max speed "
          f"{last['max_speed']:.3e} m/s (limit {last['speed_limit']:.3e}), through wall "
          f"{int(last['through_wall'])}")
    return err <= 0.02 and last["max_speed"] < last["speed_limit"] and last["through_wall"] == 0


def check_martin_moyce(rows, reference):
    ok = True
    if not os.path.isfile(reference):
        sys.exit(f"check_observables: the Martin & Moyce reference {reference} is missing")
    ref = [r for r in read_csv(reference) if r["T"] <= 3.0]
    print(f"{'T':>6} {'Z ref':>7} {'Z isph2':>8} {'error':>8}")
    for r in ref:
        later = [x for x in rows if x["T"] >= r["T"]]
        if not later:
            print(f"{r['T']:6.2f} {r['Z']:7.2f} {'(run ended)':>8}")
            ok = False
            continue
        z = later[0]["Z"]
        err = (z - r["Z"]) / r["Z"]
        ok = ok and abs(err) <= 0.10
        print(f"{r['T']:6.2f} {r['Z']:7.2f} {z:8.2f} {100 * err:7.1f}%")
    return ok


def check_taylor_green(rows):
    last = rows[-1]
    print(f"t = {last['time']:.3f} s: velocity error {100 * last['velocity_error']:.2f} %, "
          f"kinetic energy {last['kinetic_energy']:.2f} vs exact "
          f"{last['kinetic_energy_exact']:.2f} J/m")
    return last["velocity_error"] <= 0.05


def info_text(isph2, case_as_run):
    """What `isph2 info` prints for the case as run."""
    return subprocess.run([isph2, "info", case_as_run], stdout=subprocess.PIPE, text=True,
                          check=True).stdout


def fluid_particles(isph2, case_as_run):
    """Fluid particles of the case as run, as isph2 info counts them."""
    return int(re.search(r"fluid (\d+),", info_text(isph2, case_as_run)).group(1))


def check_rotating_square(rows, diagnostics, particles, ke_tolerance, detached_fraction):
    ke0 = rows[0]["kinetic_energy"]
    drift = max(abs(r["kinetic_energy"] / ke0 - 1.0) for r in rows)
    worst = max(diagnostics, key=lambda r: r["detached_surface"])
    share = worst["detached_surface"] / particles
    last = rows[-1]
    print(f"t = {last['time']:.3f} s: kinetic energy {last['kinetic_energy']:.4f} J/m "
          f"(first {ke0:.4f}), largest drift {100 * drift:.3f} % (limit {100 * ke_tolerance:g} %); "
          f"detached surface particles at most {int(worst['detached_surface'])} of {particles} "
          f"({100 * share:.2f} %, t = {worst['time']:.3f} s; limit {100 * detached_fraction:g} %)")
    return drift <= ke_tolerance and share <= detached_fraction


def case_dx(isph2, case_as_run):
    """The particle spacing of the case as run, as isph2 info prints it."""
    return float(re.search(r"dx = ([0-9.eE+-]+) m", info_text(isph2, case_as_run)).group(1))


def water_line_drift(particles_h5, dx):
    """Largest |water line - its first value| over the frames and the frame's time; the water
    line is the mean over dx-wide columns of the highest fluid particle."""
    import h5py  # only this check needs it (python3-h5py, scripts/install-deps.sh)
    import numpy as np
    worst, when, first = 0.0, 0.0, None
    with h5py.File(particles_h5, "r") as f:
        for name in sorted((k for k in f if k.startswith("Step#")), key=lambda k: int(k[5:])):
            g = f[name]
            fluid = g["kind"][:] == 0
            x, y = g["x"][:][fluid], g["y"][:][fluid]
            columns = np.floor(x / dx).astype(int)
            line = np.mean([y[columns == c].max() for c in np.unique(columns)])
            first = line if first is None else first
            if abs(line - first) > worst:
                worst, when = abs(line - first), float(g.attrs["TimeValue"])
    return worst, when


def check_still_water(diagnostics, water_line=None):
    te0 = diagnostics[0]["total_energy"]
    worst_te = max(diagnostics, key=lambda r: r["total_energy"])
    early = [r["kinetic_energy"] for r in diagnostics if r["time"] <= 0.2]
    peak = max(early) if early else diagnostics[0]["kinetic_energy"]
    worst_ke = max(diagnostics, key=lambda r: r["kinetic_energy"])
    rise = (worst_te["total_energy"] - te0) / abs(te0)
    last = diagnostics[-1]
    print(f"t = {last['time']:.3f} s: total energy at most {worst_te['total_energy']:.6f} J/m "
          f"(t = {worst_te['time']:.3f} s; first {te0:.6f}, rise {rise:.2e}, limit 1e-5); "
          f"kinetic energy at most {worst_ke['kinetic_energy']:.4g} J/m (t = "
          f"{worst_ke['time']:.3f} s) against twice the first 0.2 s peak {2 * peak:.4g}")
    ok = rise <= 1e-5 and worst_ke["kinetic_energy"] <= 2 * peak
    if water_line is not None:
        drift, when = water_line
        print(f"water line at most {1e3 * drift:.2f} mm from its first value (t = {when:.3f} s; "
              f"limit 1 mm)")
        ok = ok and drift <= 1e-3
    return ok


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("isph2")
    p.add_argument("case")
    p.add_argument("out")
    p.add_argument("kind", choices=["hydrostatic", "martin_moyce", "taylor_green",
                                    "rotating_square", "still_water"])
    p.add_argument("--scheme", default="isph2")
    p.add_argument("--set", action="append", default=[])
    p.add_argument("--until", help="simulated end time (isph2 run --until)")
    p.add_argument("--ke-tolerance", type=float, default=0.01)
    p.add_argument("--detached-fraction", type=float, default=0.02)
    p.add_argument("--reference", default=os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "..", "data", "reference",
        "dam_break_martin_moyce_n2_surge_front.csv"))
    a = p.parse_args()
    cmd = [a.isph2, "run", a.case, "--scheme", a.scheme, "--out", a.out]
    for s in a.set:
        cmd += ["--set", s]
    if a.until:
        cmd += ["--until", a.until]
    print(" ".join(cmd), flush=True)
    run = subprocess.run(cmd)
    rows = read_csv(os.path.join(a.out, "observables.csv"))
    if a.kind == "still_water":
        ok = check_still_water(
            read_csv(os.path.join(a.out, "diagnostics.csv")),
            water_line_drift(os.path.join(a.out, "particles.h5"),
                             case_dx(a.isph2, os.path.join(a.out, "case.toml"))))
    elif a.kind == "hydrostatic":
        ok = check_hydrostatic(rows)
    elif a.kind == "martin_moyce":
        ok = check_martin_moyce(rows, a.reference)
    elif a.kind == "taylor_green":
        ok = check_taylor_green(rows)
    else:
        ok = check_rotating_square(rows, read_csv(os.path.join(a.out, "diagnostics.csv")),
                                   fluid_particles(a.isph2, os.path.join(a.out, "case.toml")),
                                   a.ke_tolerance, a.detached_fraction)
    if run.returncode != 0:
        print(f"the run ended with exit code {run.returncode}")
    return 0 if ok and run.returncode == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
