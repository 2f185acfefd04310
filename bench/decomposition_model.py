#!/usr/bin/env python3
"""A scaling model for a distributed isph2 (issue 18), from the particles themselves.

isph2 runs on one process; this script measures what a spatial domain decomposition would
have to exchange, without MPI: it splits real particle sets by recursive coordinate
bisection (RCB: median cuts along the longer side, so every part is a rectangle), counts each
part's halo (the particles of other parts within one kernel support of its rectangle: what
every phase that reads neighbours needs), and turns the counts into bytes per step with the
step's exchanges listed below. Then it extrapolates to 64-1024 ranks and 10^6-10^8 particles
(2D, as isph2) with the halo measured on synthetic lattices of up to 10^7 particles and the
surface-to-area law beyond, and prints a time model with stated network figures.

    /usr/bin/python3 bench/decomposition_model.py [--isph2 build/bin/isph2] [--out FILE.md]

What is measured: halo counts of RCB partitions of the cases' own particles (walls and dummies
included) and of lattices. What is assumed (not measured here: no MPI code exists yet): the
list of exchanges per step and their bytes, the latency and bandwidth of a network, and that
the step's compute time per particle stays what one process measures.
"""
import argparse
import os
import subprocess
import sys
import tempfile

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SUPPORT_OVER_DX = 2.6  # Wendland C2 at h/dx = 1.3 (the cases' default): support 2h

# Bytes per halo particle per exchange, from what each phase of the step reads at a neighbour
# (src/solver/simulation.cpp's phases). The PPE's Krylov solver exchanges one vector per
# iteration and does two global reductions.
EXCHANGES = [
    ("after predict/advect: position, velocity, mass, density, kind", 16 + 16 + 8 + 8 + 1),
    ("after geometry: det L, L^-1 (or recomputed over a second support)", 8 + 32),
    ("after surface detection: flag, normal", 1 + 16),
    ("after the solve: pressure", 8),
    ("after the correction: velocity (XSPH, shifting)", 16),
    ("after shifting: position", 16),
]
BYTES_PER_KRYLOV_ITERATION = 8  # one double per halo unknown
NETWORK = {"latency_s": 2e-6, "bandwidth_Bps": 10e9, "allreduce_per_level_s": 2e-6}


def rcb(points, parts):
    """Rectangles [xlo, xhi, ylo, yhi] of an RCB of `points` into `parts` (a power of 2)."""
    boxes = [(np.arange(len(points)), [-np.inf, np.inf, -np.inf, np.inf])]
    while len(boxes) < parts:
        split = []
        for idx, box in boxes:
            p = points[idx]
            axis = 0 if np.ptp(p[:, 0]) >= np.ptp(p[:, 1]) else 1
            order = np.argsort(p[:, axis], kind="stable")
            half = len(order) // 2
            cut = 0.5 * (p[order[half - 1], axis] + p[order[half], axis])
            lo, hi = list(box), list(box)
            lo[2 * axis + 1], hi[2 * axis] = cut, cut
            split += [(idx[order[:half]], lo), (idx[order[half:]], hi)]
        boxes = split
    return boxes


def halo_counts(points, boxes, support):
    """Per part: (owned, halo) with halo = particles outside the rectangle, within `support`."""
    out = []
    x, y = points[:, 0], points[:, 1]
    for idx, (xlo, xhi, ylo, yhi) in boxes:
        inside_grown = (x >= xlo - support) & (x < xhi + support) & (y >= ylo - support) & (
            y < yhi + support)
        out.append((len(idx), int(inside_grown.sum()) - len(idx)))
    return out


def case_particles(isph2, case, sets):
    """Positions of a case's particles at t = 0 (one step run, then its first frame)."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOH5part import vtkH5PartReader
    with tempfile.TemporaryDirectory() as out:
        cmd = [isph2, "run", os.path.join(ROOT, case), "--out", out, "--until", "1e-9"]
        for s in sets:
            cmd += ["--set", s]
        subprocess.run(cmd, check=True, capture_output=True)
        reader = vtkH5PartReader()
        reader.SetFileName(os.path.join(out, "particles.h5"))
        reader.Update()
        return vtk_to_numpy(reader.GetOutput().GetPoints().GetData())[:, :2].copy()


def lattice(n_side):
    g = (np.arange(n_side) + 0.5) / n_side
    xx, yy = np.meshgrid(g, g)
    return np.column_stack([xx.ravel(), yy.ravel()]), 1.0 / n_side


def bytes_per_step(halo, iterations):
    fixed = sum(b for _, b in EXCHANGES)
    return halo * (fixed + iterations * BYTES_PER_KRYLOV_ITERATION)


def step_time(n_per_rank, halo, ranks, iterations, us_per_particle_step, neighbours=4):
    compute = n_per_rank * us_per_particle_step * 1e-6
    messages = (len(EXCHANGES) + iterations) * neighbours
    comm = messages * NETWORK["latency_s"] + bytes_per_step(halo, iterations) / NETWORK[
        "bandwidth_Bps"]
    reductions = 2 * iterations * np.log2(max(ranks, 2)) * NETWORK["allreduce_per_level_s"]
    return compute, comm + reductions


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--isph2", default=os.path.join(ROOT, "build", "bin", "isph2"))
    ap.add_argument("--out", help="also write the tables (Markdown) to this file")
    ap.add_argument("--iterations", type=int, default=40,
                    help="Krylov iterations per step (measured 20-60 with AMG, docs/amg_solver.md)")
    ap.add_argument("--us", type=float, default=2.45,
                    help="compute per particle-step on one core [us] (5 mm rotating square, "
                         "AMG: 2.45, docs/amg_solver.md)")
    a = ap.parse_args()
    if not os.path.exists(a.isph2):
        sys.exit(f"decomposition_model.py: {a.isph2} not found: build first (sh scripts/build.sh)")
    lines = ["Measured: RCB halos of the cases' own particles (one kernel support, 2.6 dx).", "",
             "| case | particles | ranks | owned per rank | halo per rank (largest) | halo / owned "
             "| bytes per step per rank |", "|---|---|---|---|---|---|---|"]
    cases = [("dam break 5 mm", "cases/dam_break.toml", [], 0.005),
             ("rotating square 5 mm", "cases/rotating_square.toml", [], 0.005),
             ("solitary wave 1 cm", "cases/solitary_wave.toml", ["resolution.dx=0.01"], 0.01)]
    for label, case, sets, dx in cases:
        pts = case_particles(a.isph2, case, sets)
        for ranks in (2, 4, 16):
            counts = halo_counts(pts, rcb(pts, ranks), SUPPORT_OVER_DX * dx)
            owned = max(c[0] for c in counts)
            halo = max(c[1] for c in counts)
            kb = bytes_per_step(halo, a.iterations) / 1e3
            lines.append(f"| {label} | {len(pts):,} | {ranks} | {owned:,} | {halo:,} | "
                         f"{halo / owned:.3f} | {kb:.0f} kB |")
    lines += ["", "Measured on lattices (a unit square of fluid); for 10^8 the law halo = c "
              "sqrt(owned) fitted to them:", "",
              "| particles | ranks | owned per rank | halo per rank | halo / owned | step compute "
              "| step communication (model) | efficiency |", "|---|---|---|---|---|---|---|---|"]
    fit = []
    for n_side in (1000, 3163):
        pts, dx = lattice(n_side)
        for ranks in (64, 256, 1024):
            counts = halo_counts(pts, rcb(pts, ranks), SUPPORT_OVER_DX * dx)
            owned = max(c[0] for c in counts)
            halo = max(c[1] for c in counts)
            fit.append(halo / np.sqrt(owned))
            comp, comm = step_time(owned, halo, ranks, a.iterations, a.us)
            lines.append(f"| {len(pts):.0e} | {ranks} | {owned:,} | {halo:,} | "
                         f"{halo / owned:.4f} | {1e3 * comp:.1f} ms | {1e3 * comm:.2f} ms | "
                         f"{comp / (comp + comm):.3f} |")
    c = float(np.median(fit))
    for ranks in (64, 256, 1024):
        owned = int(1e8 / ranks)
        halo = int(c * np.sqrt(owned))
        comp, comm = step_time(owned, halo, ranks, a.iterations, a.us)
        lines.append(f"| 1e+08 (law) | {ranks} | {owned:,} | {halo:,} | {halo / owned:.4f} | "
                     f"{1e3 * comp:.1f} ms | {1e3 * comm:.2f} ms | {comp / (comp + comm):.3f} |")
    lines += ["", f"Fitted halo = {c:.2f} sqrt(owned). Exchanges per step: " +
              "; ".join(f"{name} ({b} B)" for name, b in EXCHANGES) +
              f"; and {a.iterations} Krylov iterations x {BYTES_PER_KRYLOV_ITERATION} B per halo "
              f"unknown with 2 reductions each. Network assumed: latency "
              f"{NETWORK['latency_s'] * 1e6:g} us per message (4 neighbours per exchange), "
              f"{NETWORK['bandwidth_Bps'] / 1e9:g} GB/s, {NETWORK['allreduce_per_level_s'] * 1e6:g}"
              f" us per reduction level; compute {a.us:g} us per particle-step per core."]
    text = "\n".join(lines)
    print(text)
    if a.out:
        with open(a.out, "w") as f:
            f.write(text + "\n")


if __name__ == "__main__":
    main()
