#!/usr/bin/python3
"""Plots and figures of solitary-wave runs (cases/solitary_wave.toml) for one or more schemes.

Usage:
  /usr/bin/python3 scripts/plot_solitary.py --run isph2=out-sw-isph2 \
      --run conventional=out-sw-conv --out out/plots_solitary

Each --run is LABEL=DIR, DIR an output folder of `build/bin/isph2 run` (case.toml,
observables.csv, diagnostics.csv). --until T uses every run only up to t = T (for figures
from before a run broke down). Writes, as PNG (matplotlib, Agg):
  solitary_gauges.png  free-surface elevation at each gauge against the Goring/Boussinesq
                       theory H sech^2(k (x - c t + lambda))
  solitary_crest.png   crest height H(x)/H0 along the flume (crest tracking and gauge maxima)
  solitary_energy.png  kinetic, potential and total energy of the wave against time: the
                       energies above the still water's, less rho g h^2 X / 2 (the paddle's
                       work against the hydrostatic force, which only lifts the displaced
                       water), against the solitary-wave energy
  solitary_paddle.png  paddle displacement and velocity
and prints (and writes to summary.txt) per run: crest height at each gauge, celerity from the
crest's arrival times at the first and last gauge and from the tracked crest position, the
retention H(last gauge)/H(first gauge), and the total-energy drift after the paddle stopped.
"""
import argparse
import csv
import math
import os
import sys
import tomllib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, data = rows[0], rows[1:]
    cols = {name: [] for name in header}
    for row in data:
        for name, value in zip(header, row):
            cols[name].append(float(value) if value not in ("", "nan", "NaN") else math.nan)
    return cols


def cut(cols, until):
    """The rows with time <= until (all rows for until None)."""
    if until is None:
        return cols
    keep = [i for i, t in enumerate(cols["time"]) if t <= until + 1e-9]
    return {name: [v[i] for i in keep] for name, v in cols.items()}


class Run:
    def __init__(self, label, folder, until=None):
        self.label, self.folder = label, folder
        with open(os.path.join(folder, "case.toml"), "rb") as f:
            case = tomllib.load(f)
        wm = case["wave_maker"]
        self.H = wm["wave_height"]
        fluid = case["geometry"]["fluid"]
        self.h = wm.get("depth", max(b["origin"][1] + b["size"][1] for b in fluid))
        self.g = abs(case["physics"]["gravity"][1])
        self.k = math.sqrt(3 * self.H / (4 * self.h**3))
        self.c = math.sqrt(self.g * (self.h + self.H))
        self.k_lambda = wm.get("k_lambda", 3.8)
        stroke = 2 * self.H / (self.k * self.h)
        self.paddle_end = wm.get("start", 0.0) + (
            2 * self.k_lambda / self.k + stroke * math.tanh(self.k_lambda)) / self.c
        self.dx = case["resolution"]["dx"]
        self.dt = case["time"]["dt"]
        self.scheme = case.get("scheme", {}).get("preset", "isph2")
        self.obs = cut(read_csv(os.path.join(folder, "observables.csv")), until)
        self.diag = cut(read_csv(os.path.join(folder, "diagnostics.csv")), until)
        self.gauges = [float(n[len("eta_x"):]) for n in self.obs if n.startswith("eta_x")]


def peak(t, y):
    """Time and value of the maximum of y(t), refined by a parabola through 3 samples."""
    best = max((i for i in range(len(y)) if not math.isnan(y[i])), key=lambda i: y[i], default=None)
    if best is None:
        return math.nan, math.nan
    if 0 < best < len(y) - 1 and not (math.isnan(y[best - 1]) or math.isnan(y[best + 1])):
        a, b, c = y[best - 1], y[best], y[best + 1]
        curv = a - 2 * b + c
        if curv < 0:
            s = 0.5 * (a - c) / curv
            step = 0.5 * (t[best + 1] - t[best - 1])
            return t[best] + s * step, b - 0.25 * (a - c) * s
    return t[best], y[best]


def crest_passed(run, t_peak, eta_peak):
    """Whether a gauge's maximum is the crest gone by: at least H/5, and not at the end of the
    run (a crest still arriving, or a run that stopped before it came)."""
    return (not math.isnan(t_peak) and eta_peak > 0.2 * run.H
            and t_peak < run.obs["time"][-1] - 0.3)


def linear_fit(x, y):
    n = len(x)
    mx, my = sum(x) / n, sum(y) / n
    sxx = sum((a - mx) ** 2 for a in x)
    return sum((a - mx) * (b - my) for a, b in zip(x, y)) / sxx


def summarise(run):
    lines = [f"{run.label} ({run.folder}): dx = {run.dx}, dt = {run.dt}, H = {run.H}, "
             f"h = {run.h}, c = {run.c:.4f} m/s"]
    t = run.obs["time"]
    end = t[-1]
    lines.append(f"  simulated to t = {end:.3f} s")
    arrivals = []
    for x in run.gauges:
        tp, ep = peak(t, run.obs[f"eta_x{x:g}"])
        passed = crest_passed(run, tp, ep)
        arrivals.append((x, tp, ep, passed))
        lines.append(f"  gauge x = {x:g} m: max eta = {ep:.5f} m = {ep / run.H:.4f} H at "
                     f"t = {tp:.3f} s" + ("" if passed else " (crest not past yet)"))
    ok = [a for a in arrivals if a[3]]
    if len(ok) >= 2:
        (x0, t0, e0, _), (x1, t1, e1, _) = ok[0], ok[-1]
        c = (x1 - x0) / (t1 - t0)
        lines.append(f"  celerity from crest arrivals {x0:g} -> {x1:g} m: {c:.4f} m/s "
                     f"({100 * (c / run.c - 1):+.2f} % of theory)")
        lines.append(f"  retention H({x1:g})/H({x0:g}) = {e1 / e0:.4f}")
    # The tracked crest from the first gauge passed to the last (or to where the run ended).
    if ok:
        x_last = ok[-1][0] if len(ok) >= 2 else math.inf
        track = [(tt, xc, ec) for tt, xc, ec in zip(t, run.obs["crest_x"], run.obs["crest_eta"])
                 if not math.isnan(xc) and ok[0][0] <= xc <= x_last and tt <= end - 0.3]
        if len(track) > 10:
            c = linear_fit([a for a, _, _ in track], [b for _, b, _ in track])
            (_, x0, e0), (_, x1, e1) = track[0], track[-1]
            lines.append(f"  tracked crest {x0:.2f} -> {x1:.2f} m: celerity {c:.4f} m/s "
                         f"({100 * (c / run.c - 1):+.2f} %), height {e0 / run.H:.4f} H -> "
                         f"{e1 / run.H:.4f} H (ratio {e1 / e0:.4f})")
    td, wave = run.diag["time"], wave_energy(run)
    after = [(a, b) for a, b in zip(td, wave) if a >= run.paddle_end]
    theory = solitary_energy(run)
    if after:
        (ts, Es), (te, Ee) = after[0], after[-1]
        lines.append(f"  wave energy when the paddle stops (t = {ts:.2f} s): {Es:.3f} J/m "
                     f"(solitary-wave theory {theory:.3f} J/m)")
        lines.append(f"  total-energy drift {ts:.2f} -> {te:.2f} s: {Ee - Es:+.4f} J/m = "
                     f"{100 * (Ee - Es) / Es:+.2f} % of the wave energy")
        # The kinetic energy alone is free of the potential energy's volume drift.
        ke = [(a, b) for a, b in zip(td, run.diag["kinetic_energy"]) if a >= run.paddle_end]
        (_, ks), (_, kend) = ke[0], ke[-1]
        lines.append(f"  kinetic energy {ks:.3f} -> {kend:.3f} J/m ({100 * (kend / ks - 1):+.2f} %; "
                     f"theory {theory / 2:.3f} J/m, half the wave's)")
    return lines


def solitary_energy(run):
    """Energy of a solitary wave per unit width, (8 / (3 sqrt 3)) rho g H^1.5 h^1.5 (half
    kinetic, half potential)."""
    return 8 / (3 * math.sqrt(3)) * 1000 * run.g * run.H**1.5 * run.h**1.5


def paddle_lift(run, t):
    """rho g h^2 X(t) / 2: the work of the paddle against the still water's hydrostatic force,
    which lifts the water it displaces by h / 2 on average and is no part of the wave."""
    obs_t, X = run.obs["time"], run.obs["paddle_X"]
    out, j = [], 0
    for tt in t:
        while j + 1 < len(obs_t) and obs_t[j + 1] <= tt:
            j += 1
        out.append(0.5 * 1000 * run.g * run.h**2 * X[j])
    return out


def wave_energy(run):
    """Total energy above the still water's, less the paddle's hydrostatic lift [J/m]."""
    pe0 = run.diag["potential_energy"][0]  # still water (the first row is after one step)
    lift = paddle_lift(run, run.diag["time"])
    return [e - pe0 - l for e, l in zip(run.diag["total_energy"], lift)]


def plot_gauges(runs, out):
    gauges = runs[0].gauges
    fig, axes = plt.subplots(len(gauges), 1, figsize=(8, 1.9 * len(gauges) + 0.6), sharex=True,
                             squeeze=False)
    for ax, x in zip(axes[:, 0], gauges):
        first = True
        for run in runs:
            name = f"eta_x{x:g}"
            if name not in run.obs:
                continue
            if first:
                ax.plot(run.obs["time"], [v / run.H for v in run.obs[f"eta_theory_x{x:g}"]], "k--",
                        lw=1, label="theory")
                first = False
            ax.plot(run.obs["time"], [v / run.H for v in run.obs[name]], lw=1.2, label=run.label)
        ax.set_ylabel(f"eta/H at {x:g} m")
        ax.grid(alpha=0.3)
    axes[0, 0].legend(loc="upper left", fontsize=8)
    axes[-1, 0].set_xlabel("t [s]")
    fig.suptitle("Solitary wave: gauge records against H sech^2(k(x - ct + lambda))")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "solitary_gauges.png"), dpi=120)
    plt.close(fig)


def plot_crest(runs, out):
    fig, ax = plt.subplots(figsize=(8, 4))
    for run in runs:
        pts = [(x, e / run.H) for x, e in zip(run.obs["crest_x"], run.obs["crest_eta"])
               if not math.isnan(x) and x > 0.5]
        line, = ax.plot([p[0] for p in pts], [p[1] for p in pts], lw=1, label=f"{run.label} crest")
        gmax = []
        for x in run.gauges:  # only gauges the crest has passed
            tp, ep = peak(run.obs["time"], run.obs[f"eta_x{x:g}"])
            if crest_passed(run, tp, ep):
                gmax.append((x, ep / run.H))
        ax.plot([g[0] for g in gmax], [g[1] for g in gmax], "o", color=line.get_color(),
                label=f"{run.label} gauge maxima")
    ax.axhline(1.0, color="k", ls="--", lw=1, label="H0")
    ax.set_xlabel("crest position x [m]")
    ax.set_ylabel("H(x) / H0")
    ax.set_ylim(0.5, 1.3)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title("Crest height along the flume")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "solitary_crest.png"), dpi=120)
    plt.close(fig)


def plot_energy(runs, out):
    fig, ax = plt.subplots(figsize=(8, 4))
    for run in runs:
        t = run.diag["time"]
        ke, pe = run.diag["kinetic_energy"], run.diag["potential_energy"]
        lift = paddle_lift(run, t)
        line, = ax.plot(t, wave_energy(run), lw=1.5, label=f"{run.label} total")
        ax.plot(t, ke, ":", color=line.get_color(), lw=1, label=f"{run.label} kinetic")
        ax.plot(t, [e - pe[0] - l for e, l in zip(pe, lift)], "--", color=line.get_color(), lw=1,
                label=f"{run.label} potential")
    run = runs[0]
    ax.axhline(solitary_energy(run), color="k", lw=0.8, ls="-.",
               label="solitary-wave energy (theory)")
    ax.axvline(run.paddle_end, color="grey", lw=0.8, ls=":")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("wave energy [J/m]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    ax.set_title("Energy (the paddle works until the dotted line)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "solitary_energy.png"), dpi=120)
    plt.close(fig)


def plot_paddle(runs, out):
    run = runs[0]
    fig, ax = plt.subplots(figsize=(8, 3))
    ax.plot(run.obs["time"], run.obs["paddle_X"], label="X [m]")
    ax.plot(run.obs["time"], run.obs["paddle_U"], label="U [m/s]")
    ax.set_xlabel("t [s]")
    ax.grid(alpha=0.3)
    ax.legend()
    ax.set_title("Goring paddle motion")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "solitary_paddle.png"), dpi=120)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--run", action="append", required=True, metavar="LABEL=DIR")
    ap.add_argument("--out", default="out/plots_solitary")
    ap.add_argument("--until", type=float, metavar="T",
                    help="use each run only up to t = T [s], e.g. before a breakdown")
    args = ap.parse_args()
    runs = []
    for spec in args.run:
        if "=" not in spec:
            sys.exit(f"plot_solitary.py: --run {spec}: expected LABEL=DIR")
        label, folder = spec.split("=", 1)
        runs.append(Run(label, folder, args.until))
    os.makedirs(args.out, exist_ok=True)
    lines = []
    for run in runs:
        lines += summarise(run)
    print("\n".join(lines))
    with open(os.path.join(args.out, "summary.txt"), "w") as f:
        f.write("\n".join(lines) + "\n")
    plot_gauges(runs, args.out)
    plot_crest(runs, args.out)
    plot_energy(runs, args.out)
    plot_paddle(runs, args.out)
    print(f"plots in {args.out}")


if __name__ == "__main__":
    main()
