#!/usr/bin/python3
"""The step against its memory-bandwidth limit (issue 16): for each phase of an I-SPH(2) step,
the bytes it moves per step (estimated from the data layout) next to its measured time.

    /usr/bin/python3 bench/bandwidth.py [--build build] [--out out/bandwidth]
        [--square-until 0.015] [--dam-until 0.1] [--skip 5] [--repeats 2]
        [--results bench/results/bandwidth.md]

1. Memory bandwidth: build/bench/isph2_bench_stream_triad (a[i] = b[i] + s c[i]) on 805 MB,
   the DRAM reference, and on 25 MB and 6 MB for what the caches give; 1 and 2 threads;
   before and after the runs.
2. The 5 mm rotating square (cases/rotating_square.toml as shipped, 150 steps) and the 5 mm
   dam break (cases/dam_break.toml at resolution.dx = 0.005, 200 steps), I-SPH(2), one
   thread, nice: ms per step of each phase from diagnostics.csv (the first --skip steps left
   out; the lower of --repeats runs' means).
3. Sizes from each run's last checkpoint (build/bench/isph2_bench_layout_counts: particles,
   neighbour pairs, PPE rows and non-zeros) and the PPE iterations from diagnostics.csv,
   turned into bytes per phase by the model in phase_bytes() below, which follows the code.
4. Prints and writes bench/results/bandwidth.md: per case and phase ms/step, MB/step, bytes
   per particle-step, GB/s, fraction of the 1-thread DRAM triad, and a verdict against the
   phase's ceiling: the DRAM triad, or the 25 MB (in-cache) triad when the phase's data
   fit in 25 MB (phase_data()). Half the ceiling or more: bandwidth-bound; a quarter to a
   half: partly; less: compute/latency-bound.

The byte counts are minimum compulsory traffic: every array a pass touches is read (or
written) once per pass, per-particle arrays gathered through the neighbour list count once
(particles are stored in lattice order, so a row's neighbours are in cache), temporaries
that stay in L1 (a row of ~20 pairs) are not counted, and neither is the read a
write-allocate cache adds before a store (the triad does not count it either). Real traffic
is higher, so an achieved GB/s is a lower bound and a low fraction is a safe verdict.
"""
import argparse
import csv
import datetime
import os
import re
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PHASES = ["neighbours", "geometry", "predict", "surface", "assemble", "solve", "correct",
          "shift", "diagnostics"]
TRIAD_SIZES = [1 << 25, 1 << 20, 1 << 18]  # elements per array: 805 MB, 25 MB, 6 MB in all
# Storage sizes in bytes (src/neighbours/neighbour_list.hpp, src/operators/geometry.hpp,
# sph2_operators.hpp, src/pressure/: Eigen row-major CSR with int indices).
IDX, OFF, DBL, VEC, MAT2, MAT3, MAT23, FLAG = 4, 8, 8, 16, 32, 72, 48, 1
CSR = DBL + IDX  # a non-zero: value and column

REPORT = []


def say(line=""):
    print(line, flush=True)
    REPORT.append(line)


def nice_env(threads=1):
    return dict(os.environ, OMP_NUM_THREADS=str(threads), OMP_WAIT_POLICY="passive")


def triad(binary):
    """{(elements, threads): best GB/s}, from isph2_bench_stream_triad's output lines."""
    out = subprocess.run(["nice", "-n", "5", binary, *map(str, TRIAD_SIZES)], check=True,
                         stdout=subprocess.PIPE, text=True, env=nice_env()).stdout
    result = {}
    for m in re.finditer(r"elements=(\d+) bytes=\d+ threads=(\d+) best_GBps=([\d.]+) "
                         r"median_GBps=([\d.]+)", out):
        result[(int(m.group(1)), int(m.group(2)))] = (float(m.group(3)), float(m.group(4)))
    return result


def run_case(binary, case, out, args, skip):
    """One 1-thread run; per-phase mean ms/step after `skip` steps and the rows themselves."""
    command = ["nice", "-n", "5", binary, "run", case, "--out", out, "--scheme", "isph2", *args]
    proc = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                          env=nice_env())
    if proc.returncode != 0:
        sys.exit(f"bandwidth: {' '.join(command)} exited {proc.returncode}:\n{proc.stdout[-2000:]}")
    with open(os.path.join(out, "diagnostics.csv")) as f:
        rows = list(csv.DictReader(f))[skip:]
    if not rows:
        sys.exit(f"bandwidth: {out}: no steps after the first {skip}")
    ms = {p: 1e3 * statistics.fmean(float(r["s_" + p]) for r in rows) for p in PHASES}
    ms["total"] = 1e3 * statistics.fmean(float(r["s_total"]) for r in rows)
    shown = [os.path.relpath(x, ROOT) if os.path.isabs(x) else x for x in command[3:]]
    return {"ms": ms, "rows": rows, "command": " ".join(shown)}


def layout_counts(binary, checkpoint):
    out = subprocess.run([binary, checkpoint], check=True, stdout=subprocess.PIPE,
                         text=True).stdout
    return {k: float(v) for k, v in re.findall(r"(\w+)=([\d.eE+-]+)", out)}


def searches_per_step(rows):
    """Steps whose neighbour phase took over twice the median: those that searched the cell
    list afresh (the others only filter the Verlet candidates). The median is a filtering
    step as long as fewer than half the steps search; the split is printed to check that."""
    t = [float(r["s_neighbours"]) for r in rows]
    median = statistics.median(t)
    search = [x for x in t if x > 2.0 * median]
    filtering = [x for x in t if x <= 2.0 * median]
    return len(search) / len(t), 1e3 * statistics.fmean(filtering), (
        1e3 * statistics.fmean(search) if search else float("nan"))


def phase_bytes(c, s):
    """Bytes per step of each phase: {phase: [(what, bytes), ...]}. c: layout counts; s: the
    scheme's switches for this case (calls, viscous, shifting, xsph, clamp, iterations,
    searches). Each term names the code it counts (src/...); per-call terms are multiplied by
    the calls per step (a viscous step builds the neighbours and geometry twice: at r^n for
    the viscous term and at r*, src/solver/simulation.cpp)."""
    N, P, Pc = c["particles"], c["pairs"], c["candidate_pairs"]
    Pf, R, Pr, Z = c["fluid_pairs"], c["ppe_rows"], c["ppe_row_pairs"], c["ppe_nonzeros"]
    calls, I = s["calls"], s["iterations"]
    stencil = ("ppeStencilSph2: indices, F_ij, r_ij, grad~w, write c_ij; M_inv",
               P * (IDX + DBL + VEC + VEC + DBL) + N * (OFF + MAT3 + 2 * FLAG + DBL))
    gradient = ("gradientCorrected: indices, grad~w; volume, phi, write grad",
                P * (IDX + VEC) + N * (OFF + DBL + DBL + VEC))
    b = {}
    b["neighbours"] = [
        ("NeighbourCache::find, %.0f calls: validity (position, reference)" % calls,
         calls * N * 2 * VEC),
        ("filter: candidates (indices, offsets) and positions twice, write the list",
         calls * (2 * (Pc * IDX + N * (OFF + VEC)) + P * IDX + N * 4 * OFF)),
        # positions -> keys (8 B), sorted keys written and read with the sorted index (4 B),
        # positions again, the candidates written, concatenated (read, write), the offsets,
        # the reference positions copied; the sort itself runs in cache (N * 4 B < 1 MB L2).
        ("cell-list search, %.3f per step: keys, sorted index, candidates, reference" %
         s["searches"], s["searches"] * (N * (VEC + 2 * 8 + (8 + IDX) + VEC + 3 * OFF + 2 * VEC) +
                                         Pc * 3 * IDX))]
    b["geometry"] = [
        ("rebuildGeometry x%.0f: volume checked and copied" % calls, calls * N * 3 * DBL),
        ("computePairs: indices, positions; write r_ij, w_ij, grad w",
         calls * (P * (IDX + VEC + DBL + VEC) + N * (OFF + VEC))),
        ("computeMomentMatrices: indices, grad w, r_ij, volume; write grad~w, L, L^-1, "
         "det L, lambda_min", calls * (P * (IDX + VEC + VEC + VEC) +
                                       N * (OFF + DBL + 2 * MAT2 + 2 * DBL + FLAG))),
        ("rebuildSph2Geometry: indices, r_ij, grad~w, volume; write F_ij, G, M^-1",
         calls * (P * (IDX + VEC + VEC + DBL) + N * (OFF + DBL + MAT23 + MAT3 + FLAG)))]
    predict = [("advect: copy positions, kind, position, velocity",
                N * (2 * VEC + FLAG + 2 * VEC + VEC))]
    if s["viscous"]:
        predict += [stencil,
                    ("viscous: two components, applyStencil each (indices, c_ij, phi)",
                     2 * (P * (IDX + DBL) + N * (VEC + OFF + 3 * DBL + FLAG + VEC))),
                    ("v* = v + dt (a + g): acceleration, velocity", N * (3 * VEC + VEC + FLAG))]
    else:
        predict += [("v* = v (no viscosity, no gravity): kind", N * FLAG)]
    b["predict"] = predict
    b["surface"] = [
        ("surfaceNormal + classify per fluid row: indices, grad w; L^-1, lambda, det L",
         Pf * (IDX + VEC) + N * (OFF + DBL + MAT2 + 2 * DBL + 2 * FLAG + VEC + FLAG)),
        ("closeParticleCount: indices, r_ij per fluid row", Pf * (IDX + VEC) + N * (OFF + FLAG)),
        ("copy det L, lambda_min to the state; candidate and detached masks",
         N * (4 * DBL + 4 * FLAG))]
    b["assemble"] = [
        stencil,
        ("pressureSource: divergenceNearSurface (indices, grad w or grad~w; v, volume, det L)",
         P * (IDX + VEC) + N * (2 * VEC + VEC + OFF + 3 * DBL + 2 * DBL + FLAG)),
        ("assignRoles, weak rows: kind, free surface; write role, row_of, particle_of",
         N * (5 * FLAG + OFF) + R * IDX),
        ("assembleRows: per PPE row indices, c_ij; role, row_of, mirror; write scratch, b",
         Pr * (IDX + DBL) + N * (FLAG + 2 * OFF + DBL) + (Pr + R) * (IDX + DBL) +
         R * (3 * OFF + DBL)),
        ("pack into CSR: read scratch, write values, columns, row starts",
         2 * Z * CSR + R * (IDX + 2 * OFF))]
    spmv = Z * CSR + R * (IDX + DBL + DBL)             # A, row starts, x gathered, y written
    # L and U (row starts and diagonal positions read twice), x = b, x read and written twice.
    ilu_solve = Z * CSR + R * (4 * IDX + 6 * DBL)
    b["solve"] = [
        ("ILU(0) factorisation: copy A, read and update the copy", 2 * (Z * CSR + R * IDX) +
         Z * (CSR + DBL) + R * 2 * IDX),
        ("BiCGSTAB start: r = b - A x, r0, norms; the report's true residual",
         2 * spmv + R * 14 * DBL),
        # Eigen's bicgstab(): r.r, r0.r, p = r + beta (p - w v), r0.v, s = r - alpha v, t.t,
        # t.s, x += alpha y + w z, r = s - w t: 9 passes over 22 vectors.
        ("%.1f iterations x (2 ILU(0) solves + 2 spmv + 9 vector passes)" % I,
         I * (2 * ilu_solve + 2 * spmv + R * 22 * DBL)),
        ("gather and scatter the pressure; clamp" if s["clamp"] else
         "gather and scatter the pressure", N * (2 * FLAG + 3 * OFF + 3 * DBL) + R * (IDX + DBL) +
         (N * 2 * DBL if s["clamp"] else 0))]
    correct = [gradient,
               ("v -= dt/rho grad p: kind, density, velocity", N * (FLAG + DBL + 2 * VEC)),
               ("positions from r^n + dt v: kind, start, velocity, write position",
                N * (FLAG + 3 * VEC))]
    if s["walls"]:
        correct += [("stopAtWalls: indices per fluid row; kind, wall normal, velocity",
                     Pf * IDX + N * (OFF + FLAG + 2 * VEC))]
    if s["xsph"]:
        correct += [("XSPH: indices, w_ij per fluid row; mass, density, v; write",
                     Pf * (IDX + DBL) + N * (OFF + FLAG + 2 * DBL + 2 * VEC) + N * VEC)]
    b["correct"] = correct
    b["shift"] = [] if not s["shifting"] else [
        ("Fickian shift per fluid row: indices, w_ij, grad w; volume, velocity; write dr",
         Pf * (IDX + DBL + VEC) + N * (VEC + OFF + DBL + 2 * FLAG + 2 * VEC)),
        ("wall guard on dr", Pf * IDX + N * (OFF + FLAG + 2 * VEC)),
        ("carried fields: split v, copy p, 3 x gradientCorrected",
         N * 2 * (VEC + DBL) + 3 * (gradient[1])),
        ("apply: dr, position, velocity, pressure, gradients, neighbour range (indices)",
         Pf * IDX + N * (FLAG + VEC + 2 * VEC + VEC + 3 * VEC + 3 * DBL + FLAG + 2 * DBL)),
        ("wrap positions", N * 2 * VEC)]
    energy = N * (FLAG + VEC + DBL + (VEC if s["gravity"] else 0))
    b["diagnostics"] = [
        ("4 energy accounts: kind, velocity, mass (position with gravity)", 4 * energy),
        ("checkStep: every field finite (9 arrays), place, surface count",
         N * (4 * VEC + 6 * DBL + VEC + 3 * FLAG))]
    return b


def verdict(fraction):
    """fraction: of the ceiling that applies (the DRAM triad, or the in-cache one when the
    phase's data fit in the 25 MB the triad still runs from cache)."""
    if fraction >= 0.5:
        return "bandwidth-bound (half its ceiling or more): fewer or smaller arrays would pay"
    if fraction >= 0.25:
        return "partly bandwidth-limited (a quarter to half its ceiling)"
    return "compute/latency-bound: its bytes are not the limit"


def phase_data(phase, nbytes, c, s):
    """MB a phase's passes cover (its working set), to tell whether it can run from cache:
    the solve re-reads A, its ILU(0) factor and ~12 vectors every iteration; neighbours and
    geometry rewrite the same arrays in each of their calls; the rest touch each array about
    once, so their bytes per step bound their data."""
    if phase == "solve":
        return (2 * c["ppe_nonzeros"] * CSR + c["ppe_rows"] * (2 * IDX + 12 * DBL)) / 1e6
    if phase in ("neighbours", "geometry"):
        return nbytes / s["calls"] / 1e6
    return nbytes / 1e6


def working_set(c):
    """MB of the per-pair arrays, the candidates and the PPE matrix with its ILU(0) copy:
    what a step streams again and again (per-particle arrays are ~1/20 of it)."""
    per_pair = IDX + VEC + DBL + VEC + VEC + DBL + DBL  # index, r, w, grad w, grad~w, F, c
    return (c["pairs"] * per_pair + c["candidate_pairs"] * IDX +
            2 * c["ppe_nonzeros"] * CSR) / 1e6


def case_section(name, results, counts, switches, bw, bw_cache, cache_mb):
    say(f"### {name}")
    say()
    N = counts["particles"]
    ws = working_set(counts)
    say(f"- `{results['command']}`; {len(results['rows'])} steps timed")
    say(f"- counted on the last state (t = {counts['time']:.4g} s): {N:.0f} particles "
        f"({counts['fluid']:.0f} fluid, {counts['surface']:.0f} of them on the surface, "
        f"{counts['wall']:.0f} wall, {counts['dummy']:.0f} dummy), {counts['pairs']:.0f} pairs "
        f"= {counts['pairs'] / N:.1f} neighbours per particle (support {counts['support']:.4g} m; "
        f"{counts['candidate_pairs'] / N:.1f} Verlet candidates), PPE {counts['ppe_rows']:.0f} "
        f"rows, {counts['ppe_nonzeros']:.0f} non-zeros "
        f"({counts['ppe_nonzeros'] / counts['ppe_rows']:.1f} per row)")
    say(f"- {switches['iterations']:.1f} PPE iterations per step (mean); neighbour and geometry "
        f"builds per step: {switches['calls']:.0f}; steps with a fresh cell-list search: "
        f"{100 * switches['searches']:.0f} % (neighbours {switches['ms_filter']:.2f} ms on the "
        f"other steps, {switches['ms_search']:.2f} ms on these)")
    say(f"- per-pair arrays, candidates and PPE matrix + ILU(0) together: {ws:.1f} MB")
    say()
    say("| phase | ms/step | MB/step | B per particle-step | GB/s | fraction of DRAM triad "
        "(1 thread) | data of the phase, MB | its ceiling | fraction of it | verdict |")
    say("|---|---|---|---|---|---|---|---|---|---|")
    terms = phase_bytes(counts, switches)
    total_b, total_ms = 0.0, 0.0
    for p in PHASES:
        ms = results["ms"][p]
        nbytes = sum(x for _, x in terms[p])
        if ms < 0.005 and nbytes == 0:
            continue
        total_b, total_ms = total_b + nbytes, total_ms + ms
        gbs = nbytes / (ms * 1e-3) / 1e9 if ms > 0 else float("nan")
        data = phase_data(p, nbytes, counts, switches)
        ceiling = bw_cache if data <= cache_mb else bw
        say(f"| {p} | {ms:.2f} | {nbytes / 1e6:.2f} | {nbytes / N:.0f} | {gbs:.2f} | "
            f"{gbs / bw:.2f} | {data:.1f} | {'cache' if data <= cache_mb else 'DRAM'} "
            f"{ceiling:.1f} GB/s | {gbs / ceiling:.2f} | {verdict(gbs / ceiling)} |")
    gbs = total_b / (total_ms * 1e-3) / 1e9
    say(f"| step | {total_ms:.2f} | {total_b / 1e6:.2f} | {total_b / N:.0f} | {gbs:.2f} | "
        f"{gbs / bw:.2f} | | | | |")
    say()
    say("<details><summary>the terms of the estimate</summary>")
    say()
    for p in PHASES:
        for what, x in terms[p]:
            say(f"- {p}: {what}: {x / 1e6:.3f} MB")
    say()
    say("</details>")
    say()


def triad_table(t):
    say("| arrays in all | 1 thread best / median GB/s | 2 threads best / median GB/s |")
    say("|---|---|---|")
    for n in TRIAD_SIZES:
        say(f"| {24 * n / 1e6:.0f} MB | {t[(n, 1)][0]:.2f} / {t[(n, 1)][1]:.2f} | "
            f"{t[(n, 2)][0]:.2f} / {t[(n, 2)][1]:.2f} |")
    say()


def git_commit():
    try:
        return subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], check=True,
                              stdout=subprocess.PIPE, text=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--build", default=os.path.join(ROOT, "build"))
    p.add_argument("--out", default=os.path.join(ROOT, "out", "bandwidth"))
    p.add_argument("--square-until", type=float, default=0.015, help="dt 1e-4 s: 150 steps")
    p.add_argument("--dam-until", type=float, default=0.1, help="dt 5e-4 s: 200 steps")
    p.add_argument("--skip", type=int, default=5, help="first steps left out of the means")
    p.add_argument("--repeats", type=int, default=2, help="runs per case; the lower mean counts")
    p.add_argument("--results", default=os.path.join(ROOT, "bench", "results", "bandwidth.md"))
    a = p.parse_args()
    isph2 = os.path.join(a.build, "bin", "isph2")
    stream = os.path.join(a.build, "bench", "isph2_bench_stream_triad")
    counter = os.path.join(a.build, "bench", "isph2_bench_layout_counts")
    for b in (isph2, stream, counter):
        if not os.access(b, os.X_OK):
            sys.exit(f"bandwidth: no executable {b} (build first: sh scripts/build.sh)")
    os.makedirs(a.out, exist_ok=True)
    start_load = os.getloadavg()
    say("# The step against the memory bandwidth (bench/bandwidth.py)")
    say()
    say(f"`{' '.join(['bench/bandwidth.py', *sys.argv[1:]])}`; "
        f"{datetime.datetime.now(datetime.timezone.utc):%Y-%m-%d %H:%M} UTC, commit "
        f"{git_commit()}, {os.uname().nodename}, {os.cpu_count()} cores; load average at the "
        f"start {start_load[0]:.2f} {start_load[1]:.2f} {start_load[2]:.2f}.")
    say()
    say("## Memory bandwidth (isph2_bench_stream_triad: a[i] = b[i] + s c[i], 24 B per element)")
    say()
    # Run before the cases and after them: other work on the machine shares the memory bus,
    # and the better of the two is the nearer to what the machine sustains.
    t = triad(stream)
    say("Measured before the runs (after them: below).")
    say()
    triad_table(t)
    bw = t[(TRIAD_SIZES[0], 1)][0]
    bw_cache = t[(TRIAD_SIZES[1], 1)][0]
    cache_mb = 24 * TRIAD_SIZES[1] / 1e6
    say(f"The ceilings below: the {24 * TRIAD_SIZES[0] / 1e6:.0f} MB triad's best on 1 thread "
        f"for a phase whose data exceed {cache_mb:.0f} MB (DRAM), the {cache_mb:.0f} MB "
        f"triad's for one whose data fit (cache; shared with the other core's work).")
    say()
    say(f"## Phases of an I-SPH(2) step, 1 thread (load before the runs {os.getloadavg()[0]:.2f})")
    say()
    say("Minimum compulsory traffic (see the script's docstring): each array once per pass, "
        "no write-allocate reads, gathers through the neighbour list counted once. GB/s = "
        "estimated bytes / measured time: a lower bound of what the phase moves.")
    say()
    cases = [
        ("rotating square dx 5 mm (cases/rotating_square.toml)",
         os.path.join(ROOT, "cases", "rotating_square.toml"), ["--until", repr(a.square_until)],
         {"viscous": False, "shifting": False, "xsph": True, "walls": False, "clamp": False,
          "gravity": False}),
        ("dam break dx 5 mm (cases/dam_break.toml)", os.path.join(ROOT, "cases", "dam_break.toml"),
         ["--set", "resolution.dx=0.005", "--until", repr(a.dam_until)],
         {"viscous": True, "shifting": True, "xsph": False, "walls": True, "clamp": True,
          "gravity": True})]
    for label, case, args, switches in cases:
        runs = []
        for k in range(a.repeats):
            out = os.path.join(a.out, f"{os.path.basename(case)[:-5]}_{k}")
            runs.append(run_case(isph2, case, out, args, a.skip))
            runs[-1]["out"] = out
        best = min(runs, key=lambda r: r["ms"]["total"])
        best["ms"] = {ph: min(r["ms"][ph] for r in runs) for ph in best["ms"]}
        counts = layout_counts(counter, os.path.join(best["out"], "checkpoint.h5"))
        s = dict(switches)
        s["calls"] = 2 if s["viscous"] else 1
        s["iterations"] = statistics.fmean(float(r["ppe_iterations"]) for r in best["rows"])
        s["searches"], s["ms_filter"], s["ms_search"] = searches_per_step(best["rows"])
        case_section(label, best, counts, s, bw, bw_cache, cache_mb)
    say("## Memory bandwidth after the runs")
    say()
    triad_table(triad(stream))
    say(f"- load average at the end: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    os.makedirs(os.path.dirname(a.results), exist_ok=True)
    with open(a.results, "w") as f:
        f.write("\n".join(REPORT) + "\n")
    print(f"bandwidth: wrote {a.results}")


if __name__ == "__main__":
    main()
