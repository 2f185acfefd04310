#!/usr/bin/python3
"""Fixed against adaptive time step (time.dt = "adaptive"): steps, wall and CPU time, and the
accuracy figures the observables give, one run at a time (the machine's cores are shared).

  /usr/bin/python3 bench/adaptive_dt.py                 # every run below (about 15 min)
  /usr/bin/python3 bench/adaptive_dt.py --only dam_break_2cm mm2_2cm
  /usr/bin/python3 bench/adaptive_dt.py --only dam_break_1cm --half
  /usr/bin/python3 bench/adaptive_dt.py --list

Each run: `nice isph2 run CASE --set time.dt=FIXED|adaptive ...`, OMP_NUM_THREADS=1 (--threads)
and OMP_WAIT_POLICY=passive. Figures:
  steps           the last step of diagnostics.csv
  wall s, cpu s   of the process (CPU: user + system, less sensitive to the machine's load)
  dam break       the output time the front first reaches x = 2.5 m, and the largest
                  front_x difference (in dx) at common output times up to t = 0.8 s between
                  adaptive and fixed, and (--half) each against the fixed run at dt / 2
  Martin & Moyce  RMS relative front error against the experiment (bench/trade_study.py)
  solitary wave   RMS crest-height error at the gauges against theory (bench/trade_study.py)
Written to out/adaptive_dt/summary.md (the run in the docs: bench/results/adaptive_dt.md).
"""
import argparse
import csv
import math
import os
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import trade_study  # noqa: E402  (its observables measures)

# name: (case file, fixed dt, extra --set overrides)
RUNS = {
    "dam_break_2cm": ("cases/dam_break.toml", "5e-4", ["resolution.dx=0.02"]),
    "dam_break_1cm": ("cases/dam_break.toml", "5e-4", ["resolution.dx=0.01"]),
    "dam_break_5mm": ("cases/dam_break.toml", "5e-4", []),
    "mm2_2cm": ("cases/dam_break_mm2.toml", "5e-4", ["resolution.dx=0.02"]),
    "mm2_1cm": ("cases/dam_break_mm2.toml", "5e-4", []),
    # dt 2e-3 s: the fixed dt the solitary wave runs with at dx = 2 cm (README, main job).
    "solitary_2cm": ("cases/solitary_wave.toml", "2e-3", ["resolution.dx=0.02"]),
}
DEFAULT = ["dam_break_2cm", "dam_break_1cm", "mm2_2cm", "mm2_1cm", "solitary_2cm"]


def read_rows(path):
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]


def run(isph2, name, mode, out_root, threads):
    case, fixed, sets = RUNS[name]
    out = os.path.join(out_root, name, mode)
    args = [isph2, "run", os.path.join(ROOT, case), "--out", out]
    dt = {"fixed": fixed, "half": repr(float(fixed) / 2), "adaptive": "adaptive"}[mode]
    for s in sets + ["time.dt=" + dt]:
        args += ["--set", s]
    env = dict(os.environ, OMP_NUM_THREADS=str(threads), OMP_WAIT_POLICY="passive")
    load0 = os.getloadavg()[0]
    start = time.monotonic()
    proc = subprocess.Popen(["nice", *args], env=env, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, text=True)
    log = proc.stderr.read()
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.monotonic() - start
    diag = read_rows(os.path.join(out, "diagnostics.csv"))
    r = {"name": name, "mode": mode, "exit": os.waitstatus_to_exitcode(status), "wall": wall,
         "cpu": usage.ru_utime + usage.ru_stime, "load": (load0 + os.getloadavg()[0]) / 2,
         "steps": int(diag[-1]["step"]) if diag else 0,
         "t_end": diag[-1]["time"] if diag else 0.0,
         "dt_min": min(d["dt"] for d in diag) if diag else math.nan,
         "dt_max": max(d["dt"] for d in diag) if diag else math.nan,
         "out": out, "command": " ".join(["nice", *args]),
         "failure": "" if "numerical failure" not in log else
         log[log.index("numerical failure"):].splitlines()[0]}
    print(f"adaptive_dt: {name} {mode}: exit {r['exit']}, {r['steps']} steps to t = "
          f"{r['t_end']:.4g} s, wall {wall:.1f} s, cpu {r['cpu']:.1f} s", flush=True)
    return r


def fronts(run):
    return {round(r["time"], 9): r["front_x"]
            for r in read_rows(os.path.join(run["out"], "observables.csv"))}


def front_difference(a, b):
    """Max |front_x difference| [m] at the common output times up to t = 0.8 s (before the
    front reaches the far wall, where every front reads 3 m)."""
    common = [t for t in sorted(set(a) & set(b)) if t <= 0.8]
    return max((abs(a[t] - b[t]) for t in common), default=math.nan)


def arrival(series):
    """The first output time the front is at x >= 2.5 m."""
    return next((t for t in sorted(series) if series[t] >= 2.5), math.nan)


def dam_break_accuracy(fixed, adaptive, half, dx):
    a, b = fronts(fixed), fronts(adaptive)
    text = (f"front at x = 2.5 m at t = {arrival(a):.3f} s (fixed) / {arrival(b):.3f} s "
            f"(adaptive); max front difference adaptive - fixed, t <= 0.8 s: "
            f"{front_difference(a, b) / dx:.1f} dx")
    if half:
        c = fronts(half)
        text += (f"; against dt/2 (front at 2.5 m at {arrival(c):.3f} s): fixed "
                 f"{front_difference(a, c) / dx:.1f} dx, adaptive {front_difference(b, c) / dx:.1f} dx")
    return text


def accuracy(name, fixed, adaptive, half):
    case = RUNS[name][0]
    if "dam_break.toml" in case:
        sets = RUNS[name][2]
        dx = float(sets[0].split("=")[1]) if sets else 0.005
        return dam_break_accuracy(fixed, adaptive, half, dx)
    if "mm2" in case:
        f, a = (trade_study.measure_dam_break(r["out"]) for r in (fixed, adaptive))
        return (f"RMS front error vs Martin & Moyce: {100 * f['error']:.1f} % / "
                f"{100 * a['error']:.1f} % ({f['points']} points)")
    f, a = (trade_study.measure_solitary(r["out"]) for r in (fixed, adaptive))
    return (f"RMS crest error at the gauges: {100 * f['error']:.1f} % / {100 * a['error']:.1f} %; "
            f"crest/theory per gauge {f.get('gauge_peaks', '-')} / {a.get('gauge_peaks', '-')}")


def row(r):
    status = "" if r["exit"] == 0 else f" (exit {r['exit']}: {r['failure']})"
    return (f"| {r['name']} | {r['mode']}{status} | {r['steps']:,} | {r['t_end']:.3g} | "
            f"{r['dt_min']:.2g} - {r['dt_max']:.2g} | {r['wall']:.1f} | {r['cpu']:.1f} | "
            f"{r['load']:.1f} |")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--isph2", default=os.path.join(ROOT, "build", "bin", "isph2"))
    p.add_argument("--out", default=os.path.join(ROOT, "out", "adaptive_dt"))
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--only", nargs="+", choices=sorted(RUNS), default=DEFAULT)
    p.add_argument("--list", action="store_true")
    p.add_argument("--half", action="store_true",
                   help="also the fixed run at half its dt, the reference of the dam break's "
                        "time-step error")
    a = p.parse_args()
    if a.list:
        for name, (case, fixed, sets) in RUNS.items():
            print(f"{name}: {case} --set time.dt={fixed}|adaptive " + " ".join(
                "--set " + s for s in sets))
        return
    lines = ["| run | dt | steps | t end s | dt range s | wall s | cpu s | load |",
             "|---|---|---|---|---|---|---|---|"]
    notes = []
    for name in a.only:
        fixed = run(a.isph2, name, "fixed", a.out, a.threads)
        adaptive = run(a.isph2, name, "adaptive", a.out, a.threads)
        half = run(a.isph2, name, "half", a.out, a.threads) if a.half else None
        lines += [row(fixed), row(adaptive)] + ([row(half)] if half else [])
        saving = (f"{fixed['steps'] / max(adaptive['steps'], 1):.2f}x fewer steps, "
                  f"{fixed['cpu'] / max(adaptive['cpu'], 1e-9):.2f}x less CPU time")
        notes.append(f"- {name}: {saving}; {accuracy(name, fixed, adaptive, half)}")
        notes.append(f"  `{adaptive['command']}`")
    text = "\n".join(lines + [""] + notes) + "\n"
    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.out, "summary.md"), "w") as f:
        f.write(text)
    print(text)


if __name__ == "__main__":
    main()
