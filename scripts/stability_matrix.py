#!/usr/bin/python3
"""Stability matrix: runs `isph2 run` over sweeps of one parameter at a time and writes
docs/stability.md with a cell per run: "survives" (to the end time), "fails at t (check)"
(exit 3, parsed from the numerical-failure message), "rejected" (exit 2, the case itself is
invalid, e.g. dt above the gravity limit) or "timeout".

Sweeps, for the rotating square and the paper's dam break, each with both schemes:
  dt          the case's dt, doublings up to the CFL limit (from `isph2 info`), and beyond
  disorder    [initial] disorder 0, 0.1, 0.25, 0.4 dx (fluid particles, seeded)
  resolution  from 10 particles across the column/square to the paper's dx
  h/dx        1.2 to 2.0
  long        to t = 10 s at the base settings
Each row varies one parameter from the base settings (coarse dx, the case's dt, h/dx 1.3,
no disorder).

  scripts/stability_matrix.py --quick      coarse and short (a few minutes)
  scripts/stability_matrix.py              the full matrix (paper resolutions: hours)
Options: --isph2 PATH (default build/bin/isph2), --out FILE (default docs/stability.md),
--jobs N (parallel runs, default 1), --timeout S (per run). Runs use OMP_NUM_THREADS=1.
"""
import argparse
import concurrent.futures
import datetime
import os
import re
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# Per case: file, the size that "particles across" refers to, the paper's dx, the end time of
# ordinary rows and the coarse dx (10 across) that is the base of the sweeps.
CASES = {
    "rotating_square": dict(file="cases/rotating_square.toml", across=1.0, paper_dx=0.005),
    "dam_break": dict(file="cases/dam_break.toml", across=0.4, paper_dx=0.005),
}
SCHEMES = ["isph2", "conventional"]


def plan(quick):
    """The rows: (sweep, label, --set overrides, end time) per case."""
    rows = {}
    for name, c in CASES.items():
        coarse = c["across"] / 10
        end = 1.0 if quick else 3.0
        base = {"resolution.dx": coarse}
        r = []
        r.append(("dt", "case dt", dict(base), end))
        r += [("dt", None, dict(base), end)]  # placeholder: filled from the CFL limit
        for d in ([0.1, 0.25, 0.4] if quick else [0.1, 0.25, 0.4]):
            r.append(("disorder", "+-%g dx" % d, dict(base, **{"initial.disorder": d}), end))
        across = [10, 20] if quick else [10, 20, 40, 80, round(c["across"] / c["paper_dx"])]
        for n in across:
            dx = c["across"] / n
            label = "%d across (dx = %g m)%s" % (n, dx, ", paper" if dx == c["paper_dx"] else "")
            r.append(("resolution", label, {"resolution.dx": dx}, end))
        for h in ([1.2, 1.5, 2.0] if quick else [1.2, 1.3, 1.5, 1.7, 2.0]):
            r.append(("h/dx", "h/dx = %g" % h, dict(base, **{"resolution.h_over_dx": h}), end))
        r.append(("long", "to t = %g s" % (3.0 if quick else 10.0), dict(base),
                  3.0 if quick else 10.0))
        rows[name] = r
    return rows


def case_dt_and_cfl(isph2, case, sets):
    """dt of the case and its CFL limit at these settings, from `isph2 info`."""
    args = [isph2, "info", os.path.join(ROOT, case)]
    for k, v in sets.items():
        args += ["--set", "%s=%r" % (k, v)]
    text = subprocess.run(args, capture_output=True, text=True, check=True).stdout
    dt = float(re.search(r"^\s*dt\s+([0-9.eE+-]+) s", text, re.M).group(1))
    cfl = re.search(r"^\s*CFL\s+([0-9.eE+-]+) s", text, re.M)
    return dt, float(cfl.group(1)) if cfl else None


def expand_dt_rows(isph2, rows, quick):
    for name, r in rows.items():
        base = r[0][2]
        dt, cfl = case_dt_and_cfl(isph2, CASES[name]["file"], base)
        values = []
        if cfl:
            v = dt * (10 if quick else 2)
            while v < cfl and len(values) < 8:
                values.append((v, "%g (%.2g x case)" % (v, v / dt)))
                v *= 10 if quick else 2
            values += [(cfl, "%.3g (the CFL limit)" % cfl), (2 * cfl, "%.3g (2 x CFL)" % (2 * cfl))]
        new = [r[0]]
        for v, label in values:
            new.append(("dt", label, dict(base, **{"time.dt": v}), r[0][3]))
        rows[name] = new + [row for row in r[1:] if row[1] is not None]
    return rows


FAILURE = re.compile(r"numerical failure \(([^)]*)\) at step (\d+), t = ([0-9.eE+-]+) s")


def run_cell(isph2, case, scheme, sets, end, timeout, workdir):
    out = tempfile.mkdtemp(dir=workdir)
    args = [isph2, "run", os.path.join(ROOT, case), "--scheme", scheme, "--until", repr(end),
            "--out", out, "--set", "output.interval=1000", "--set",
            "output.checkpoint_interval=0"]
    for k, v in sets.items():
        args += ["--set", "%s=%r" % (k, v)]
    env = dict(os.environ, OMP_NUM_THREADS="1")
    start = time.time()
    try:
        p = subprocess.run(args, capture_output=True, text=True, timeout=timeout, env=env)
    except subprocess.TimeoutExpired:
        return "timeout (> %d s)" % timeout
    seconds = time.time() - start
    if p.returncode == 0:
        return "survives (%.0f s)" % seconds
    m = FAILURE.search(p.stderr)
    if p.returncode == 3 and m:
        return "fails at t = %.3g s (%s)" % (float(m.group(3)), m.group(1))
    if p.returncode == 2:
        why = p.stderr.strip().splitlines()[-1] if p.stderr.strip() else ""
        why = why.split(": ", 3)[-1] if why else ""
        return "rejected (%s)" % why.replace("|", "\\|")
    return "exit %d" % p.returncode


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="coarse and short: a few minutes")
    ap.add_argument("--isph2", default=os.path.join(ROOT, "build", "bin", "isph2"))
    ap.add_argument("--out", default=os.path.join(ROOT, "docs", "stability.md"))
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--timeout", type=int, default=None)
    a = ap.parse_args()
    timeout = a.timeout or (120 if a.quick else 24 * 3600)
    rows = expand_dt_rows(a.isph2, plan(a.quick), a.quick)
    started = time.time()
    results = {}
    with tempfile.TemporaryDirectory() as work, \
            concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        futures = {}
        for name, r in rows.items():
            for i, (_, _, sets, end) in enumerate(r):
                for scheme in SCHEMES:
                    futures[(name, i, scheme)] = pool.submit(
                        run_cell, a.isph2, CASES[name]["file"], scheme, sets, end, timeout, work)
        for key, f in futures.items():
            results[key] = f.result()
            print(key[0], rows[key[0]][key[1]][1], key[2], "->", results[key], flush=True)
    write_report(a, rows, results, time.time() - started)


def write_report(a, rows, results, seconds):
    rev = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True,
                         text=True).stdout.strip()
    lines = ["# Stability matrix", "",
             "Generated by `scripts/stability_matrix.py%s` on %s (git %s), %.0f s in all. "
             "Each row changes one setting from the base (10 particles across the column or "
             "square, the case's dt, h/dx 1.3, no disorder) and runs to the end time of its "
             "sweep; a cell says whether the run survives, fails (exit 3: the first failed "
             "check and when), is rejected as invalid input (exit 2) or times out." %
             (" --quick" if a.quick else "", datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M UTC"),
              rev, seconds), ""]
    if a.quick:
        lines += ["*Quick mode: coarse and short (t = 1 s, long rows t = 3 s). The full matrix "
                  "(`scripts/stability_matrix.py`, paper resolutions, t = 3 s and 10 s) is to be "
                  "regenerated once the solver fixes are in.*", ""]
    for name, r in rows.items():
        lines += ["## %s (%s)" % (name.replace("_", " "), CASES[name]["file"]), "",
                  "| sweep | setting | end t [s] | I-SPH(2) | conventional |", "|---|---|---|---|---|"]
        for i, (sweep, label, _, end) in enumerate(r):
            lines.append("| %s | %s | %g | %s | %s |" % (sweep, label, end, results[(name, i, "isph2")],
                                                       results[(name, i, "conventional")]))
        lines.append("")
    os.makedirs(os.path.dirname(a.out), exist_ok=True)
    with open(a.out, "w") as f:
        f.write("\n".join(lines))
    print("wrote", a.out)


if __name__ == "__main__":
    sys.exit(main())
