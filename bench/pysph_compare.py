#!/usr/bin/python3
"""isph2 against PySPH (Debian's python3-pysph) on the same dam break, in one run: the
Martin & Moyce column (cases/dam_break_mm2.toml: a = 0.2 m wide, 0.4 m high, tank 1.6 m x
0.6 m, dx = 1 cm, water, t = 0.35 s = T 3.5), with isph2's two presets and PySPH's wcsph,
sisph and iisph schemes.

    /usr/bin/python3 bench/pysph_compare.py [--setup mm|pysph] [--dx 0.01] [--tf 0.35]
        [--threads 1] [--only isph2 conventional wcsph sisph iisph] [--out out/pysph_compare]
        [--bin ISPH2] [--isph2-set KEY=VALUE ...]

--setup pysph runs PySPH's own dam_break_2d geometry instead (pysph/examples/dam_break_2d.py:
a 1 m x 2 m column in a 4 m x 4 m tank, four wall layers built by its get_2d_tank and
get_2d_block, nu = 0; defaults dx = 0.015, tf = 0.7 s). Its column is also n^2 = 2, so the
same Martin & Moyce comparison applies with a = 1 m. isph2 gets the same column and tank
through --set (its own wall layers: ceil(support / dx) of them, 3 at h = 1.3 dx). The PySPH
particles get h = 1.3 dx and m = rho dx^2 for the dx asked: the example as shipped gives its
particles the h and m of its default dx = 0.03 whatever --dx says, which at dx = 0.015 makes
the summation density about 4 rho0 and iisph blow up in its first step. This mode's table
adds CPU seconds (isph2: the command's; PySPH: its time loop's), the load average at each
run's start and the front at the end (and from when it is at the far wall, where it stops
measuring the surge), and a table of isph2's phase times (diagnostics.csv's s_* columns).
A PySPH run whose fastest particle passes the sound speed c0 is ended there and reported as
stopped (its adaptive dt would otherwise shrink without end).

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
G, RHO = 9.81, 1000.0
# Column width a, height, tank and viscosity of each geometry; dx and tf are the defaults.
SETUPS = {
    # as in cases/dam_break_mm2.toml
    "mm": dict(a=0.2, height=0.4, tank=(1.6, 0.6), nu=1.0e-6, dx=0.01, tf=0.35),
    # as in pysph/examples/dam_break_2d.py (its nu = 0); dx and tf of issue 16's comparison
    "pysph": dict(a=1.0, height=2.0, tank=(4.0, 4.0), nu=0.0, dx=0.015, tf=0.7),
}
ISPH2_SCHEMES = ("isph2", "conventional")
PYSPH_SCHEMES = ("wcsph", "sisph", "iisph")


# ---------------------------------------------------------------- the PySPH application
def pysph_app(scheme, dx, tf, out, setup="mm"):
    """Builds and runs the PySPH application in this process; returns its figures."""
    from pysph.base.kernels import QuinticSpline, WendlandQuintic
    from pysph.base.utils import get_particle_array
    from pysph.solver.application import Application
    from pysph.sph.iisph import IISPHScheme
    from pysph.sph.integrator import PECIntegrator
    from pysph.sph.isph.sisph import SISPHScheme
    from pysph.sph.scheme import SchemeChooser, WCSPHScheme

    geo = SETUPS[setup]
    nu = geo["nu"]
    hdx = 1.3
    h = hdx * dx
    vref = np.sqrt(2 * G * geo["height"])
    c0 = 10.0 * vref
    layers = 4  # covers the quintic kernels' support of 3 h = 3.9 dx
    # Where the wall's face is: half a spacing inside the innermost wall layer. Our lattice
    # puts that layer at -dx/2 (face at 0); get_2d_tank puts it at 0 (face at dx/2). The
    # front is measured from the face, as isph2's is from its wall at x = 0.
    face = 0.0 if setup == "mm" else 0.5 * dx

    class MartinMoyce(Application):
        def initialize(self):
            self.front = []  # (t, front x) after every step
            self.stopped = None
            self.cpu = []  # process CPU time at the first step's start and each step's end

        def pre_step(self, solver):
            if not self.cpu:
                self.cpu.append(time.process_time())

        def create_scheme(self):
            return SchemeChooser(
                default=scheme,
                wcsph=WCSPHScheme(["fluid"], ["boundary"], dim=2, rho0=RHO, c0=c0, h0=h,
                                  hdx=hdx, gy=-G, alpha=0.1, beta=0.0, gamma=7.0,
                                  hg_correction=True, update_h=True),
                sisph=SISPHScheme(["fluid"], ["boundary"], dim=2, nu=nu, c0=c0, rho0=RHO,
                                  alpha=0.05, gy=-G, pref=RHO * c0 ** 2,
                                  internal_flow=False, hg_correction=True, gtvf=True,
                                  symmetric=True),
                iisph=IISPHScheme(["fluid"], ["boundary"], dim=2, nu=nu, rho0=RHO, gy=-G))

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
            if setup == "mm":
                xf, yf = grid(0, round(geo["a"] / dx), 0, round(geo["height"] / dx), dx)
                xw, yw = wall_layers(dx, layers, geo["tank"])
            else:
                xf, yf, xw, yw = pysph_example_geometry(dx, layers, geo)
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
            low = fluid.y - face < 3.0 * dx
            x = fluid.x[low].max() - face + 0.5 * dx if low.any() else 0.0
            self.front.append((solver.t, x))
            self.cpu[1:] = [time.process_time()]
            # A particle faster than the sound speed means the run has blown up (its
            # adaptive dt then shrinks without end: iisph here reached 1e4 m/s and 2.6e-7 s
            # steps at t = 0.32 s); end it, as isph2's CFL check would, instead of waiting.
            speed = np.sqrt(fluid.u ** 2 + fluid.v ** 2).max()
            if not speed < c0 and self.stopped is None:
                self.stopped = f"stopped: speed {speed:.3g} m/s > c0 at t = {solver.t:.4f} s"
                solver.tf = solver.t

    app = MartinMoyce(fname=f"mm2_{scheme}", output_dir=out)
    app.run(["--scheme", scheme, "--disable-output", "-q", "--tf", str(tf)])
    with open(app.info_filename) as f:
        info = json.load(f)
    fluid, wall = app.particles[0], app.particles[1]
    return {"fluid": int(fluid.get_number_of_particles()),
            "wall": int(wall.get_number_of_particles()),
            "steps": int(app.solver.count), "wall_s": float(info["cpu_time"]),
            "t_end": float(app.solver.t), "front": app.front,
            "cpu_s": app.cpu[-1] - app.cpu[0],
            **({"stopped": app.stopped} if app.stopped else {})}


def grid(i0, i1, j0, j1, dx):
    i, j = np.meshgrid(np.arange(i0, i1), np.arange(j0, j1), indexing="ij")
    return ((i + 0.5) * dx).ravel(), ((j + 0.5) * dx).ravel()


def wall_layers(dx, layers, tank):
    """Particles of a square lattice outside the tank, `layers` deep, open at the top."""
    nx, ny = round(tank[0] / dx), round(tank[1] / dx)
    x, y = grid(-layers, nx + layers, -layers, ny, dx)
    outside = (x < 0) | (x > tank[0]) | (y < 0)
    return x[outside], y[outside]


def pysph_example_geometry(dx, layers, geo):
    """Fluid and wall particles exactly as dam_break_2d.py's create_particles builds them
    (without --staggered-grid): the wall layers of get_2d_tank, on a lattice from -3 dx
    whose inner layers are x = 0, y = 0 and the first x >= 4 (4.005 at dx = 0.015), and a
    block of int(a / dx) + 1 by int(H / dx) + 1 particles spanning [0, a] x [0, H] (so
    spaced a little wider than dx), moved by dx off the wall and the floor."""
    from pysph.tools.geometry import get_2d_block, get_2d_tank
    width, height = geo["tank"]
    xw, yw = get_2d_tank(dx=dx, length=width, height=height, base_center=[width / 2, 0],
                         num_layers=layers)
    xf, yf = get_2d_block(dx=dx, length=geo["a"], height=geo["height"],
                          center=[geo["a"] / 2, geo["height"] / 2])
    return xf + dx, yf + dx, xw, yw


# ---------------------------------------------------------------------------- the runs
def run_pysph(scheme, a):
    if subprocess.run([sys.executable, "-c", "import pysph"], capture_output=True).returncode:
        return {"name": f"PySPH {scheme}", "failed": "PySPH is not installed (Debian: "
                "apt-get install python3-pysph; it is not in scripts/install-deps.sh)"}
    out = os.path.join(a.out, scheme)
    os.makedirs(out, exist_ok=True)
    result = os.path.join(out, "result.json")
    cmd = [sys.executable, os.path.abspath(__file__), "--child", scheme, "--dx", str(a.dx),
           "--tf", str(a.tf), "--out", a.out, "--setup", a.setup]
    load = os.getloadavg()[0]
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
    if "stopped" in r:
        r["note"] = r.pop("stopped") + "; " + r["note"]
    r["load"] = load
    return r


def child(a):
    """Runs one PySPH scheme (in its own process: PySPH compiles and caches per scheme)."""
    out = os.path.join(a.out, a.child)
    r = pysph_app(a.child, a.dx, a.tf, out, a.setup)
    with open(os.path.join(out, "result.json"), "w") as f:
        json.dump(r, f)


def geometry_sets(a):
    """--set arguments that give cases/dam_break_mm2.toml the setup's column and tank, then
    the user's --isph2-set overrides."""
    sets = []
    if a.setup != "mm":
        geo = SETUPS[a.setup]
        sets += [f"geometry.tank.width={geo['tank'][0]}",
                 f"geometry.tank.height={geo['tank'][1]}",
                 f"geometry.fluid=[{{origin=[0.0,0.0],size=[{geo['a']},{geo['height']}]}}]"]
    sets += a.isph2_set
    return [arg for kv in sets for arg in ("--set", kv)]


def run_isph2(scheme, a):
    out = os.path.join(a.out, scheme)
    cmd = [a.bin, "run", os.path.join(ROOT, "cases", "dam_break_mm2.toml"), "--scheme",
           scheme, "--set", f"resolution.dx={a.dx}", "--set", f"time.end={a.tf}",
           "--set", "output.interval=0.05", *geometry_sets(a), "--out", out]
    load = os.getloadavg()[0]
    start, cpu = time.time(), children_cpu()
    proc = subprocess.run(cmd, env=thread_env(a.threads), capture_output=True, text=True)
    wall, cpu = time.time() - start, children_cpu() - cpu
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "log.txt"), "w") as f:
        f.write(" ".join(cmd) + "\n" + proc.stdout + proc.stderr)
    if proc.returncode not in (0, 3):
        return {"name": f"isph2 {scheme}", "failed": f"exit {proc.returncode}: "
                f"{proc.stderr.strip()[-300:]}"}
    obs = read_csv(os.path.join(out, "observables.csv"))
    diag = read_csv(os.path.join(out, "diagnostics.csv"))
    counts = particle_counts(a.bin, cmd[2], a.dx, geometry_sets(a))
    r = {"name": f"isph2 {scheme}", "fluid": counts["fluid"], "wall": counts["wall"],
         "steps": int(diag[-1]["step"]), "wall_s": wall, "t_end": obs[-1]["time"],
         "front": [(o["time"], o["front_x"]) for o in obs], "load": load, "cpu_s": cpu,
         "phases": {k[2:]: sum(d[k] for d in diag) for k in diag[0] if k.startswith("s_")},
         "ppe_iterations": float(np.mean([d["ppe_iterations"] for d in diag]))}
    if proc.returncode == 3:
        # The line that says why, not the one after it that says where the last state is.
        lines = proc.stderr.strip().splitlines()
        why = [l for l in lines if "numerical failure" in l] or lines[-1:]
        r["note"] = "stopped: " + why[0][:200]
    return r


def particle_counts(isph2, case, dx, sets=()):
    """Fluid and wall(+dummy) particle counts from `isph2 info`."""
    text = subprocess.run([isph2, "info", case, "--set", f"resolution.dx={dx}", *sets],
                          capture_output=True, text=True, check=True).stdout
    counts = {"fluid": 0, "wall": 0}
    for kind, n in re.findall(r"\b(fluid|wall|dummy) (\d+)", text):
        counts["fluid" if kind == "fluid" else "wall"] += int(n)
    return counts


def children_cpu():
    """User + system CPU seconds of this process's finished children."""
    t = os.times()
    return t.children_user + t.children_system


def thread_env(threads):
    env = dict(os.environ)
    env["OMP_NUM_THREADS"] = str(threads)
    return env


def read_csv(path):
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    return [{k: float(v) for k, v in zip(rows[0], r)} for r in rows[1:]]


# ------------------------------------------------------------------------ the summary
def front_errors(front, reference, a_column):
    """Relative front error at each reference T <= 3 (None after the run's end)."""
    t = np.array([p[0] for p in front])
    x = np.array([p[1] for p in front])
    scale = np.sqrt(2 * G / a_column)
    errors = []
    for ref in reference:
        t_ref = ref["T"] / scale
        if len(t) == 0 or t_ref > t[-1]:
            errors.append(None)
            continue
        z = np.interp(t_ref, t, x) / a_column
        errors.append((z - ref["Z"]) / ref["Z"])
    return errors


def summary(results, reference, a):
    # The default setup keeps its table as it was; the other adds CPU, load and end front.
    wide = a.setup != "mm"
    geo = SETUPS[a.setup]
    options = (f" --setup {a.setup}" if wide else "") + "".join(
        f" --isph2-set {kv}" for kv in a.isph2_set)
    title = ("the Martin & Moyce dam break" if not wide else
             f"PySPH's dam_break_2d ({geo['a']:g} m x {geo['height']:g} m column, "
             f"{geo['tank'][0]:g} m x {geo['tank'][1]:g} m tank)")
    header = ["run", "fluid", "wall", "steps", "reached t", "wall s", "particle-steps/s"]
    header += ["CPU s", "load", "front at end m (Z)"] if wide else []
    header += ["mean abs front error", "note"]
    lines = [f"# isph2 and PySPH on {title} (dx = {a.dx} m, "
             f"t = {a.tf} s, {a.threads} thread(s))", "",
             f"Command: `/usr/bin/python3 bench/pysph_compare.py{options} --dx {a.dx} "
             f"--tf {a.tf} --threads {a.threads}`; load at the start: "
             f"{a.load_start:.1f}.", "",
             "| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    detail = ["", "Front error per reference point (Z ref; error in %):", "",
              "| T | Z ref | " + " | ".join(r["name"] for r in results) + " |",
              "|---|---|" + "---|" * len(results)]
    errors = {}
    for r in results:
        if "failed" in r:
            lines.append(f"| {r['name']} |" + " |" * (len(header) - 2) +
                         f" failed: {r['failed']} |")
            errors[r["name"]] = [None] * len(reference)
            continue
        e = front_errors(r["front"], reference, geo["a"])
        errors[r["name"]] = e
        known = [abs(v) for v in e if v is not None]
        mean = f"{100 * np.mean(known):.1f} % ({len(known)}/{len(e)} points)" if known else "-"
        rate = r["fluid"] * r["steps"] / r["wall_s"]
        cells = [r["name"], r["fluid"], r["wall"], r["steps"], f"{r['t_end']:.4f}",
                 f"{r['wall_s']:.1f}", f"{rate:.3g}"]
        if wide:
            x_end = r["front"][-1][1]
            end = f"{x_end:.3f} ({x_end / geo['a']:.3f})"
            # Once the surge is at the far wall the front measures the wall, not the surge.
            at_wall = [t for t, x in r["front"] if x >= geo["tank"][0] - a.dx]
            if at_wall:
                end += f", at the far wall from T = {at_wall[0] * np.sqrt(2 * G / geo['a']):.2f}"
            cells += [f"{r['cpu_s']:.1f}", f"{r['load']:.1f}", end]
        cells += [mean, r.get("note", "")]
        lines.append("| " + " | ".join(str(c) for c in cells) + " |")
    for k, ref in enumerate(reference):
        cells = [("-" if errors[r["name"]][k] is None else f"{100 * errors[r['name']][k]:+.1f}")
                 for r in results]
        detail.append(f"| {ref['T']:.2f} | {ref['Z']:.2f} | " + " | ".join(cells) + " |")
    return "\n".join(lines + detail + (phase_table(results) if wide else [])) + "\n"


def phase_table(results):
    """Where isph2's time goes: each phase's share of the step time (diagnostics.csv's s_*
    columns summed over the steps) and the mean PPE iterations per step."""
    runs = [r for r in results if "phases" in r]
    if not runs:
        return []
    names = [k for k in runs[0]["phases"] if k != "total"]
    lines = ["", "isph2's step time by phase (diagnostics.csv's s_* columns summed over the "
             "run, % of s_total; s_total against the command's wall time):", "",
             "| run | PPE iterations/step | " + " | ".join(names) + " | s_total s | wall s |",
             "|---|---|" + "---|" * (len(names) + 2)]
    for r in runs:
        total = r["phases"]["total"]
        shares = [f"{100 * r['phases'][k] / total:.1f}" for k in names]
        lines.append(f"| {r['name']} | {r['ppe_iterations']:.1f} | " + " | ".join(shares) +
                     f" | {total:.1f} | {r['wall_s']:.1f} |")
    return lines


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--setup", choices=sorted(SETUPS), default="mm",
                   help="mm: the Martin & Moyce column of cases/dam_break_mm2.toml; pysph: "
                   "the geometry of PySPH's dam_break_2d example")
    p.add_argument("--dx", type=float, help="default 0.01 (mm), 0.015 (pysph)")
    p.add_argument("--tf", type=float, help="default 0.35 (mm), 0.7 (pysph)")
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--only", nargs="+", choices=ISPH2_SCHEMES + PYSPH_SCHEMES,
                   default=list(ISPH2_SCHEMES + PYSPH_SCHEMES))
    p.add_argument("--out", default=os.path.join(ROOT, "out", "pysph_compare"))
    p.add_argument("--bin", default=os.path.join(ROOT, "build", "bin", "isph2"))
    p.add_argument("--reference", default=REFERENCE)
    p.add_argument("--isph2-set", action="append", default=[], metavar="KEY=VALUE",
                   help="one more --set for the isph2 runs (repeatable), e.g. time.dt=adaptive")
    p.add_argument("--child", choices=PYSPH_SCHEMES, help=argparse.SUPPRESS)
    a = p.parse_args()
    a.out = os.path.abspath(a.out)
    a.dx = SETUPS[a.setup]["dx"] if a.dx is None else a.dx
    a.tf = SETUPS[a.setup]["tf"] if a.tf is None else a.tf
    if a.child:
        return child(a)
    if any(n in ISPH2_SCHEMES for n in a.only) and not os.access(a.bin, os.X_OK):
        sys.exit(f"pysph_compare: {a.bin} not found; build first (sh scripts/build.sh)")
    if not os.path.isfile(a.reference):
        sys.exit(f"pysph_compare: the Martin & Moyce reference {a.reference} is missing "
                 "(data/reference/README.md)")
    reference = [r for r in read_csv(a.reference) if r["T"] <= 3.0]
    results = []
    a.load_start = os.getloadavg()[0]  # before the runs add to it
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
