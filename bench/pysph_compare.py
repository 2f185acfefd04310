#!/usr/bin/python3
"""isph2 against PySPH (Debian's python3-pysph) on the same dam break, in one run: the
Martin & Moyce column (cases/dam_break_mm2.toml: a = 0.2 m wide, 0.4 m high, tank 1.6 m x
0.6 m, dx = 1 cm, water, t = 0.35 s = T 3.5), with isph2's two presets and PySPH's wcsph,
sisph and iisph schemes.

    /usr/bin/python3 bench/pysph_compare.py [--dx 0.01] [--tf 0.35] [--threads 1]
        [--only isph2 conventional wcsph sisph iisph] [--out out/pysph_compare] [--bin ISPH2]

Prints and writes OUT/summary.md: particles (fluid + wall), steps, wall time of the time
loop (PySPH: its solve(), without the one-off compilation of its kernels; isph2: the whole
command), particle-steps per second (fluid particles x steps / wall time) and the surge
front error against the reference at every point T <= 3 (and their mean absolute value).
The surge front is measured the same way for both codes (src/solver/observables.cpp): the
largest x + dx/2 of the fluid particles below y = 3 dx, sampled every step and interpolated
linearly in time at the reference points.

The PySPH runs follow the settings of PySPH's own 2D dam-break example
(pysph/examples/dam_break_2d.py): h = 1.3 dx, c0 = 10 sqrt(2 g H), wcsph with the Wendland
quintic kernel, adaptive dt and artificial viscosity alpha = 0.1; sisph and iisph with the
quintic spline, dt = 0.125 h / sqrt(2 g H) and 1.25 h / c0 (adaptive) as there, including
that example's dx/4 shift of the iisph fluid away from the wall. Walls: four layers of
particles outside the tank, open at the top, like isph2's wall layers. Each run uses
--threads OpenMP threads (both codes; default 1, so the machine's load matters less).
"""
import argparse
import csv
import json
import os
import re
import subprocess
import sys
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
REFERENCE = os.path.join(ROOT, "data", "reference", "dam_break_martin_moyce_n2_surge_front.csv")
A, H_COLUMN, TANK_W, TANK_H = 0.2, 0.4, 1.6, 0.6  # as in cases/dam_break_mm2.toml
G, RHO, NU = 9.81, 1000.0, 1.0e-6
ISPH2_SCHEMES = ("isph2", "conventional")
PYSPH_SCHEMES = ("wcsph", "sisph", "iisph")


# ---------------------------------------------------------------- the PySPH application
def pysph_app(scheme, dx, tf, out):
    """Builds and runs the PySPH application in this process; returns its figures."""
    from pysph.base.kernels import QuinticSpline, WendlandQuintic
    from pysph.base.utils import get_particle_array
    from pysph.solver.application import Application
    from pysph.sph.iisph import IISPHScheme
    from pysph.sph.integrator import PECIntegrator
    from pysph.sph.isph.sisph import SISPHScheme
    from pysph.sph.scheme import SchemeChooser, WCSPHScheme

    hdx = 1.3
    h = hdx * dx
    vref = np.sqrt(2 * G * H_COLUMN)
    c0 = 10.0 * vref
    layers = 4  # covers the quintic kernels' support of 3 h = 3.9 dx

    class MartinMoyce(Application):
        def initialize(self):
            self.front = []  # (t, front x) after every step

        def create_scheme(self):
            return SchemeChooser(
                default=scheme,
                wcsph=WCSPHScheme(["fluid"], ["boundary"], dim=2, rho0=RHO, c0=c0, h0=h,
                                  hdx=hdx, gy=-G, alpha=0.1, beta=0.0, gamma=7.0,
                                  hg_correction=True, update_h=True),
                sisph=SISPHScheme(["fluid"], ["boundary"], dim=2, nu=NU, c0=c0, rho0=RHO,
                                  alpha=0.05, gy=-G, pref=RHO * c0 ** 2,
                                  internal_flow=False, hg_correction=True, gtvf=True,
                                  symmetric=True),
                iisph=IISPHScheme(["fluid"], ["boundary"], dim=2, nu=NU, rho0=RHO, gy=-G))

        def configure_scheme(self):
            if scheme == "wcsph":
                self.scheme.configure(h0=h, hdx=hdx)
                self.scheme.configure_solver(
                    kernel=WendlandQuintic(dim=2), integrator_cls=PECIntegrator,
                    adaptive_timestep=True, n_damp=50, fixed_h=False,
                    dt=0.125 * h / c0, tf=tf, pfreq=10 ** 9)
            elif scheme == "sisph":
                self.scheme.configure_solver(kernel=QuinticSpline(dim=2),
                                             dt=0.125 * h / vref, tf=tf,
                                             adaptive_timestep=False, pfreq=10 ** 9)
            else:
                self.scheme.configure_solver(kernel=QuinticSpline(dim=2),
                                             dt=0.125 * 10 * h / c0, tf=tf,
                                             adaptive_timestep=True, pfreq=10 ** 9)

        def create_particles(self):
            xf, yf = grid(0, round(A / dx), 0, round(H_COLUMN / dx), dx)
            xw, yw = wall_layers(dx, layers)
            fluid = get_particle_array(name="fluid", x=xf, y=yf, h=h, m=RHO * dx * dx,
                                       rho=RHO)
            boundary = get_particle_array(name="boundary", x=xw, y=yw, h=h,
                                          m=RHO * dx * dx, rho=RHO)
            self.scheme.setup_properties([fluid, boundary])
            if scheme == "iisph":
                fluid.x += dx / 4  # as in PySPH's example: keeps the fluid off the wall
            return [fluid, boundary]

        def post_step(self, solver):
            fluid = self.particles[0]
            low = fluid.y < 3.0 * dx
            x = fluid.x[low].max() + 0.5 * dx if low.any() else 0.0
            self.front.append((solver.t, x))

    app = MartinMoyce(fname=f"mm2_{scheme}", output_dir=out)
    app.run(["--scheme", scheme, "--disable-output", "-q", "--tf", str(tf)])
    with open(app.info_filename) as f:
        info = json.load(f)
    fluid, wall = app.particles[0], app.particles[1]
    return {"fluid": int(fluid.get_number_of_particles()),
            "wall": int(wall.get_number_of_particles()),
            "steps": int(app.solver.count), "wall_s": float(info["cpu_time"]),
            "t_end": float(app.solver.t), "front": app.front}


def grid(i0, i1, j0, j1, dx):
    i, j = np.meshgrid(np.arange(i0, i1), np.arange(j0, j1), indexing="ij")
    return ((i + 0.5) * dx).ravel(), ((j + 0.5) * dx).ravel()


def wall_layers(dx, layers):
    """Particles of a square lattice outside the tank, `layers` deep, open at the top."""
    nx, ny = round(TANK_W / dx), round(TANK_H / dx)
    x, y = grid(-layers, nx + layers, -layers, ny, dx)
    outside = (x < 0) | (x > TANK_W) | (y < 0)
    return x[outside], y[outside]


# ---------------------------------------------------------------------------- the runs
def run_pysph(scheme, a):
    if subprocess.run([sys.executable, "-c", "import pysph"], capture_output=True).returncode:
        return {"name": f"PySPH {scheme}", "failed": "PySPH is not installed (Debian: "
                "apt-get install python3-pysph; it is not in scripts/install-deps.sh)"}
    out = os.path.join(a.out, scheme)
    os.makedirs(out, exist_ok=True)
    result = os.path.join(out, "result.json")
    cmd = [sys.executable, os.path.abspath(__file__), "--child", scheme, "--dx", str(a.dx),
           "--tf", str(a.tf), "--out", a.out]
    start = time.time()
    proc = subprocess.run(cmd, env=thread_env(a.threads), capture_output=True, text=True)
    total = time.time() - start
    with open(os.path.join(out, "log.txt"), "w") as f:
        f.write(proc.stdout + proc.stderr)
    if proc.returncode != 0:
        return {"name": f"PySPH {scheme}", "failed": f"exit {proc.returncode}, see "
                f"{os.path.join(out, 'log.txt')}"}
    with open(result) as f:
        r = json.load(f)
    r["name"] = f"PySPH {scheme}"
    r["note"] = f"{total - r['wall_s']:.0f} s setup and compilation not counted"
    return r


def child(a):
    """Runs one PySPH scheme (in its own process: PySPH compiles and caches per scheme)."""
    out = os.path.join(a.out, a.child)
    r = pysph_app(a.child, a.dx, a.tf, out)
    with open(os.path.join(out, "result.json"), "w") as f:
        json.dump(r, f)


def run_isph2(scheme, a):
    out = os.path.join(a.out, scheme)
    cmd = [a.bin, "run", os.path.join(ROOT, "cases", "dam_break_mm2.toml"), "--scheme",
           scheme, "--set", f"resolution.dx={a.dx}", "--set", f"time.end={a.tf}",
           "--set", "output.interval=0.05", "--out", out]
    start = time.time()
    proc = subprocess.run(cmd, env=thread_env(a.threads), capture_output=True, text=True)
    wall = time.time() - start
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "log.txt"), "w") as f:
        f.write(" ".join(cmd) + "\n" + proc.stdout + proc.stderr)
    if proc.returncode not in (0, 3):
        return {"name": f"isph2 {scheme}", "failed": f"exit {proc.returncode}: "
                f"{proc.stderr.strip()[-300:]}"}
    obs = read_csv(os.path.join(out, "observables.csv"))
    diag = read_csv(os.path.join(out, "diagnostics.csv"))
    counts = particle_counts(a.bin, cmd[2], a.dx)
    r = {"name": f"isph2 {scheme}", "fluid": counts["fluid"], "wall": counts["wall"],
         "steps": int(diag[-1]["step"]), "wall_s": wall, "t_end": obs[-1]["time"],
         "front": [(o["time"], o["front_x"]) for o in obs]}
    if proc.returncode == 3:
        r["note"] = "stopped: " + proc.stderr.strip().splitlines()[-1][:200]
    return r


def particle_counts(isph2, case, dx):
    """Fluid and wall(+dummy) particle counts from `isph2 info`."""
    text = subprocess.run([isph2, "info", case, "--set", f"resolution.dx={dx}"],
                          capture_output=True, text=True, check=True).stdout
    counts = {"fluid": 0, "wall": 0}
    for kind, n in re.findall(r"\b(fluid|wall|dummy) (\d+)", text):
        counts["fluid" if kind == "fluid" else "wall"] += int(n)
    return counts


def thread_env(threads):
    env = dict(os.environ)
    env["OMP_NUM_THREADS"] = str(threads)
    return env


def read_csv(path):
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    return [{k: float(v) for k, v in zip(rows[0], r)} for r in rows[1:]]


# ------------------------------------------------------------------------ the summary
def front_errors(front, reference):
    """Relative front error at each reference T <= 3 (None after the run's end)."""
    t = np.array([p[0] for p in front])
    x = np.array([p[1] for p in front])
    scale = np.sqrt(2 * G / A)
    errors = []
    for ref in reference:
        t_ref = ref["T"] / scale
        if len(t) == 0 or t_ref > t[-1]:
            errors.append(None)
            continue
        z = np.interp(t_ref, t, x) / A
        errors.append((z - ref["Z"]) / ref["Z"])
    return errors


def summary(results, reference, a):
    lines = [f"# isph2 and PySPH on the Martin & Moyce dam break (dx = {a.dx} m, "
             f"t = {a.tf} s, {a.threads} thread(s))", "",
             f"Command: `/usr/bin/python3 bench/pysph_compare.py --dx {a.dx} --tf {a.tf} "
             f"--threads {a.threads}`; load at the start: {os.getloadavg()[0]:.1f}.", "",
             "| run | fluid | wall | steps | reached t | wall s | particle-steps/s | "
             "mean abs front error | note |", "|---|---|---|---|---|---|---|---|---|"]
    detail = ["", "Front error per reference point (Z ref; error in %):", "",
              "| T | Z ref | " + " | ".join(r["name"] for r in results) + " |",
              "|---|---|" + "---|" * len(results)]
    errors = {}
    for r in results:
        if "failed" in r:
            lines.append(f"| {r['name']} | | | | | | | | failed: {r['failed']} |")
            errors[r["name"]] = [None] * len(reference)
            continue
        e = front_errors(r["front"], reference)
        errors[r["name"]] = e
        known = [abs(v) for v in e if v is not None]
        mean = f"{100 * np.mean(known):.1f} % ({len(known)}/{len(e)} points)" if known else "-"
        rate = r["fluid"] * r["steps"] / r["wall_s"]
        lines.append(f"| {r['name']} | {r['fluid']} | {r['wall']} | {r['steps']} | "
                     f"{r['t_end']:.4f} | {r['wall_s']:.1f} | {rate:.3g} | {mean} | "
                     f"{r.get('note', '')} |")
    for k, ref in enumerate(reference):
        cells = [("-" if errors[r["name"]][k] is None else f"{100 * errors[r['name']][k]:+.1f}")
                 for r in results]
        detail.append(f"| {ref['T']:.2f} | {ref['Z']:.2f} | " + " | ".join(cells) + " |")
    return "\n".join(lines + detail) + "\n"


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--dx", type=float, default=0.01)
    p.add_argument("--tf", type=float, default=0.35)
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--only", nargs="+", choices=ISPH2_SCHEMES + PYSPH_SCHEMES,
                   default=list(ISPH2_SCHEMES + PYSPH_SCHEMES))
    p.add_argument("--out", default=os.path.join(ROOT, "out", "pysph_compare"))
    p.add_argument("--bin", default=os.path.join(ROOT, "build", "bin", "isph2"))
    p.add_argument("--reference", default=REFERENCE)
    p.add_argument("--child", choices=PYSPH_SCHEMES, help=argparse.SUPPRESS)
    a = p.parse_args()
    a.out = os.path.abspath(a.out)
    if a.child:
        return child(a)
    if any(n in ISPH2_SCHEMES for n in a.only) and not os.access(a.bin, os.X_OK):
        sys.exit(f"pysph_compare: {a.bin} not found; build first (sh scripts/build.sh)")
    if not os.path.isfile(a.reference):
        sys.exit(f"pysph_compare: the Martin & Moyce reference {a.reference} is missing "
                 "(data/reference/README.md)")
    reference = [r for r in read_csv(a.reference) if r["T"] <= 3.0]
    results = []
    for name in a.only:
        print(f"running {name} ...", flush=True)
        r = run_isph2(name, a) if name in ISPH2_SCHEMES else run_pysph(name, a)
        print(f"  {r.get('failed') or str(round(r['wall_s'], 1)) + ' s'}", flush=True)
        results.append(r)
    text = summary(results, reference, a)
    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.out, "summary.md"), "w") as f:
        f.write(text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
