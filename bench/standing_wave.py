#!/usr/bin/python3
"""The linear standing wave of cases/standing_wave.toml (mode 4, 3.2 mm amplitude, on the lattice) run
with the scheme variants below, one process at a time (`nice`, OMP_NUM_THREADS=1,
OMP_WAIT_POLICY=passive), and what each keeps of the wave and of the surface's particles.

  /usr/bin/python3 bench/standing_wave.py               # all 20 variants (about 9 min of CPU)
  /usr/bin/python3 bench/standing_wave.py --only paper biharmonic --until 2
  /usr/bin/python3 bench/standing_wave.py --list

Figures per run (the wave's linear period T is 0.400 s for mode 4, 0.566 s for mode 2; each run
writes 8 frames a period, output.interval = T / 8, so every 8th frame is at the same phase):
  reaches        last time in diagnostics.csv and the exit code (3: a numerical failure)
  KE kept        the kinetic-energy peak (largest over a half period) at t = 3 T (1.2 s for
                 mode 4) and the last one before the run's end, over the first: the wave's
                 energy kept (inviscid wave: 1; water's viscosity takes 0.25 % per second; a
                 run that breaks up shows its growth)
  period         twice the mean time between kinetic-energy peaks
  (the surface figures need the lattice: on a disordered start they are not rows)
  spacing        mean spacing of the surface particles within 2.5 cm of x = W/2 (an antinode
                 of even modes), at t = 3 T / 8 and at the last frame of the same phase [mm]
                 (the lattice's 10 mm; linear theory keeps it at the first frame's value)
  zig-zag        largest difference of neighbouring spacings of the surface row near the right
                 wall at that frame [mm]: the row pairing up
  lift           mean rise of the initial top row at that frame [um]: the layer expanding
  drift          the top row's largest displacement over the first period, over T [mm/s]: a
                 mean drift, plus the discrete wave's period offset (linear theory: 0)
Written to out/standing_wave/summary.md (the run in the docs: bench/results/standing_wave.md).
"""
import argparse
import csv
import os
import resource
import subprocess
import sys

import h5py
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CASE = "cases/standing_wave.toml"
WIDTH, DEPTH, MODE, G = 0.5, 0.3, 4, 9.81  # the case file's


def linear_period(mode):
    k = mode * np.pi / WIDTH
    return 2 * np.pi / np.sqrt(G * k * np.tanh(k * DEPTH))
BIHARMONIC = ["scheme.noise_damping=4", "scheme.noise_damping_form=biharmonic"]
FLUME = "cases/standing_wave_flume.toml"  # the same wave, periodic in x: no side walls
# the wall rows' extrapolation along the wall with the fluid's gradient, the guard at dx/2
WALLS = ["scheme.wall_extrapolation=fluid_gradient", "scheme.wall_guard_gap=0.5"]
# name: (--scheme preset or None, --set overrides[, case file instead of CASE])
RUNS = {
    "paper": (None, []),
    "paper_dt5e-4": (None, ["time.dt=5e-4"]),
    "paper_dt2e-3": (None, ["time.dt=2e-3"]),
    "paper_half_amplitude": (None, ["initial.speed=0.025"]),
    "paper_mode2": (None, ["initial.mode=2"]),
    "corrected_divergence": (None, ["scheme.divergence=corrected"]),
    "xsph0.05": (None, ["scheme.xsph=0.05"]),  # the paper's rotating-square value
    "shifting": (None, ["scheme.shifting.enabled=true"]),
    "shifting_ref0.1": (None, ["scheme.shifting.enabled=true",
                               "scheme.shifting.reference_speed=0.1"]),
    "quadratic": (None, ["scheme.projection=quadratic"]),
    "biharmonic": (None, BIHARMONIC),
    "biharmonic_shifting": (None, BIHARMONIC + ["scheme.shifting.enabled=true"]),
    "viscous_damping": (None, ["scheme.noise_damping=20", "scheme.noise_damping_form=viscous"]),
    "disordered_shifting": (None, ["initial.disorder=0.25", "scheme.shifting.enabled=true"]),
    "disordered_biharmonic_shifting": (None, ["initial.disorder=0.25"] + BIHARMONIC +
                                       ["scheme.shifting.enabled=true"]),
    "conventional": ("conventional", []),
    "walls_fluid_gradient": (None, WALLS),
    "walls_fluid_gradient_dt5e-4": (None, WALLS + ["time.dt=5e-4"]),
    "flume": (None, [], FLUME),
    "flume_dt5e-4": (None, ["time.dt=5e-4"], FLUME),
}


def spec(name):
    """(preset, sets, case file) of a variant: the paper's scheme (without the noise damping
    that the isph2 preset applies by default since 2026-12-22) plus the variant's own sets."""
    preset, sets, *case = RUNS[name]
    return preset, ["scheme.noise_damping=0"] + sets, case[0] if case else CASE


def diagnostics(out):
    with open(os.path.join(out, "diagnostics.csv")) as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]


def ke_peaks(diag, period):
    """(time, KE) of the largest kinetic energy in each half period."""
    peaks, k = [], 0
    while True:
        window = [r for r in diag if (k - 0.25) * period / 2 <= r["time"] < (k + 0.25) * period / 2]
        if not window:
            return peaks
        best = max(window, key=lambda r: r["kinetic_energy"])
        # a window cut by the run's end is not a peak
        if best is not window[-1] or k == 0:
            peaks.append((best["time"], best["kinetic_energy"]))
        k += 1


def surface_figures(out, width, period):
    """spacing first/last, zig-zag, lift at the last same-phase frame; drift over period 1.
    The run writes 8 frames a period (output.interval = period / 8): frames 3, 11, 19, ...
    are at the phase 3/8 of a period after the start."""
    with h5py.File(os.path.join(out, "particles.h5"), "r") as f:
        frames = sorted(f.keys(), key=lambda s: f[s].attrs["time"])
        times = np.array([f[s].attrs["time"] for s in frames])

        def fluid(s):
            g = f[s]
            keep = g["kind"][:] == 0
            return g["x"][:][keep], g["y"][:][keep]

        x0, y0 = fluid(frames[0])
        top = np.where(y0 > y0.max() - 0.005)[0]  # the top row (the case's dx is 1 cm)
        top = top[np.argsort(x0[top])]
        middle = top[np.abs(x0[top] - width / 2) < 0.025]
        right = top[x0[top] > width - 0.06]
        same = list(range(3, len(frames), 8))
        if not same:
            return None
        xa, _ = fluid(frames[same[0]])
        xb, yb = fluid(frames[same[-1]])
        spacing = (np.diff(xa[middle]).mean() * 1e3, np.diff(xb[middle]).mean() * 1e3)
        zigzag = np.abs(np.diff(np.diff(xb[right]))).max() * 1e3
        lift = (yb[top] - y0[top]).mean() * 1e6
        drift = float("nan")
        if len(same) > 1:
            x1, _ = fluid(frames[same[1]])
            drift = np.abs(x1[top] - xa[top]).max() / period * 1e3
        return spacing, zigzag, lift, drift, times[same[-1]]


def run(name, args):
    preset, sets, case = spec(name)
    out = os.path.join(args.out, name)
    modes = [int(s.split("=")[1]) for s in sets if s.startswith("initial.mode=")]
    period = linear_period(modes[-1] if modes else MODE)
    cmd = ["nice", args.isph2, "run", os.path.join(ROOT, case), "--until", str(args.until),
           "--out", out, "--set", f"output.interval={period / 8!r}"]
    if preset:
        cmd += ["--scheme", preset]
    for s in sets:
        cmd += ["--set", s]
    env = dict(os.environ, OMP_NUM_THREADS="1", OMP_WAIT_POLICY="passive")
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    rc = subprocess.run(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE).returncode
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime
    diag = diagnostics(out)
    peaks = ke_peaks(diag, period)
    kept = peaks[-1][1] / peaks[0][1] if len(peaks) > 1 else float("nan")
    at3 = [e for t, e in peaks if abs(t - 3 * period) < period / 4]
    kept3 = at3[0] / peaks[0][1] if at3 else float("nan")
    period = 2 * np.mean(np.diff([t for t, _ in peaks])) if len(peaks) > 2 else float("nan")
    surface = surface_figures(out, WIDTH, period)
    if surface:
        (s0, s1), zig, lift, drift, at = surface
        tail = f"{s0:.2f} -> {s1:.2f} (t {at:.2f}) | {zig:.1f} | {lift:+.0f} | {drift:.2f}"
    else:
        tail = "- | - | - | -"
    where = "" if case == CASE else f" {case}"
    return (f"| {name} | {' '.join(sets) or '-'}{' --scheme ' + preset if preset else ''}{where} | "
            f"{diag[-1]['time']:.3f} (rc {rc}) | {kept3:.3f}, {kept:.3f} | {period:.4f} | {tail} | {cpu:.1f} |")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--isph2", default=os.path.join(ROOT, "build", "bin", "isph2"))
    p.add_argument("--only", nargs="+", choices=list(RUNS), help="run only these variants")
    p.add_argument("--until", type=float, default=4.0, help="simulated seconds (default 4)")
    p.add_argument("--out", default=os.path.join(ROOT, "out", "standing_wave"))
    p.add_argument("--list", action="store_true", help="print the variants and exit")
    args = p.parse_args()
    if args.list:
        for name in RUNS:
            preset, sets, case = spec(name)
            print(f"{name}: {case} {' '.join(sets) or '(as shipped)'}{' --scheme ' + preset if preset else ''}")
        return 0
    if not os.access(args.isph2, os.X_OK):
        sys.exit(f"standing_wave.py: no isph2 binary at {args.isph2} (build first: sh scripts/build.sh)")
    os.makedirs(args.out, exist_ok=True)
    lines = ["| run | settings | reaches t s | KE kept at 3 T, at the end | period s | surface spacing at x = W/2 mm | "
             "zig-zag mm | top-row lift um | drift mm/s | cpu s |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    print("\n".join(lines), flush=True)
    for name in args.only or RUNS:
        line = run(name, args)
        print(line, flush=True)
        lines.append(line)
    summary = os.path.join(args.out, "summary.md")
    with open(summary, "w") as f:
        f.write("\n".join(lines) + "\n")
    print(f"written to {summary}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
