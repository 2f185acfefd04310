#!/usr/bin/python3
"""Where a still-water run's kinetic energy and volume go, per frame.

    /usr/bin/python3 scripts/still_water_anatomy.py OUT [--dx DX] [--times 1,5,10]

OUT is the output folder of an `isph2 run` of cases/hydrostatic.toml (particles.h5 and
diagnostics.csv; write frames often, e.g. --set output.interval=0.25). For each frame nearest
to --times (default: every frame) it prints:
  KE/peak  kinetic energy over its largest value in the first 0.2 s (diagnostics.csv), the
           issue's bound is 2;
  band     the share of the kinetic energy within 3 dx of the initial water line;
  wl       the water line: the mean over dx-wide columns of the highest fluid particle, less
           its value in the first frame [mm] (issue bound 1 mm);
  cm       the fluid's mean height less its first value [mm];
  rows     the mean vertical displacement [mm] of the particles that started in each of the
           top 7 rows (top first): sinking top rows over rising lower ones is mixing;
  nn       the median nearest-neighbour distance [dx] in that band and below it.
Particles are matched by their index, which a run keeps. Exit 2 on a missing file or option.
"""
import argparse
import csv
import os
import sys

import h5py
import numpy as np
from scipy.spatial import cKDTree


def frames(path):
    with h5py.File(path, "r") as f:
        names = sorted((k for k in f if k.startswith("Step#")), key=lambda s: int(s[5:]))
        for name in names:
            g = f[name]
            fluid = g["kind"][:] == 0
            yield (float(g.attrs["TimeValue"]), np.c_[g["x"][:], g["y"][:]],
                   np.c_[g["velocity_0"][:], g["velocity_1"][:]], fluid)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("out", help="the run's output folder")
    ap.add_argument("--dx", type=float, default=0.01, help="particle spacing [m] (default 0.01)")
    ap.add_argument("--times", help="comma-separated times [s] (default: every frame)")
    a = ap.parse_args()
    h5, diag = (os.path.join(a.out, n) for n in ("particles.h5", "diagnostics.csv"))
    for path in (h5, diag):
        if not os.path.isfile(path):
            print(f"still_water_anatomy: {path}: no such file", file=sys.stderr)
            return 2
    try:
        times = [float(t) for t in a.times.split(",")] if a.times else None
    except ValueError:
        print(f"still_water_anatomy: --times {a.times!r}: not a list of numbers", file=sys.stderr)
        return 2
    with open(diag) as f:
        rows = list(csv.DictReader(f))
    t_d = np.array([float(r["time"]) for r in rows])
    ke = np.array([float(r["kinetic_energy"]) for r in rows])
    peak = ke[t_d <= 0.2 + 1e-9].max() if (t_d <= 0.2 + 1e-9).any() else np.nan

    all_frames = list(frames(h5))
    t0, r0, _, fluid0 = all_frames[0]
    y0 = r0[fluid0, 1]
    top = y0.max()
    start_row = np.round((top - y0) / a.dx).astype(int)  # 0: the top row

    def water_line(r):
        columns = np.floor(r[:, 0] / a.dx).astype(int)
        return np.mean([r[columns == c, 1].max() for c in np.unique(columns)])

    wl0, cm0 = water_line(r0[fluid0]), y0.mean()
    chosen = all_frames
    if times:
        stamps = np.array([f[0] for f in all_frames])
        chosen = [all_frames[int(np.argmin(abs(stamps - t)))] for t in times]
    print("t s  KE/peak  band  wl mm  cm mm  rows (top first) mm  nn band/below dx")
    for t, r, v, fluid in chosen:
        r, v = r[fluid], v[fluid]
        e = 0.5 * (v ** 2).sum(axis=1)
        band = r[:, 1] > top - 3 * a.dx
        nn = cKDTree(r).query(r, 2)[0][:, 1] / a.dx
        k = ke[int(np.argmin(abs(t_d - t)))] / peak
        shift = [(r[start_row == s, 1] - y0[start_row == s]).mean() * 1e3 for s in range(7)]
        print(f"{t:5.2f} {k:7.2f} {e[band].sum() / max(e.sum(), 1e-300):5.2f} "
              f"{(water_line(r) - wl0) * 1e3:+6.2f} {(r[:, 1].mean() - cm0) * 1e3:+6.3f}  "
              + " ".join(f"{s:+5.2f}" for s in shift)
              + f"  {np.median(nn[band]):.2f}/{np.median(nn[~band]):.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
