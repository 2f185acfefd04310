#!/usr/bin/python3
"""The main job's page: OUT/report.html with the plots, the measured numbers beside the
paper's claims, the settings of every run and the commands for the paper's resolution.

Reads OUT/runs.json (written by scripts/main_job.py) and the runs' diagnostics.csv and
observables.csv; draws OUT/plots/*.png (matplotlib). Stops with an error that names the file
when a reference is missing, and names the plot and the run when a plot would be empty.

  /usr/bin/python3 pvpython/report.py --out out [--reference FILE]
"""
import argparse
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import plot_solitary  # noqa: E402  (crest tracking, gauge peaks)
from report_page import page  # noqa: E402

REFERENCE = os.path.join(ROOT, "data", "reference", "dam_break_martin_moyce_n2_surge_front.csv")


class ReportError(Exception):
    pass


def read_csv(path):
    if not os.path.isfile(path):
        raise ReportError("%s is missing" % path)
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    if not rows:
        return {}
    cols = {name: [] for name in rows[0]}
    for n, row in enumerate(rows[1:], 2):
        for name, value in zip(rows[0], row):
            try:
                cols[name].append(float(value) if value not in ("", "nan") else math.nan)
            except ValueError:
                raise ReportError("%s, row %d: %s = %r is not a number" % (
                    path, n, name, value)) from None
    return cols


def column(cols, name, path):
    values = cols.get(name)
    if values is None:
        raise ReportError("%s has no column %r" % (path, name))
    return values


class Run:
    def __init__(self, out, meta):
        self.meta = meta
        self.group, self.name = meta["group"], meta["name"]
        self.dir = os.path.join(out, meta["dir"])
        self.diag_path = os.path.join(self.dir, "diagnostics.csv")
        self.obs_path = os.path.join(self.dir, "observables.csv")
        self.diag = read_csv(self.diag_path)
        self.obs = read_csv(self.obs_path)
        self.stopped = meta["exit_code"] == 3
        times = self.diag.get("time") or [0.0]
        self.end = times[-1]
        meta["end_text"] = "%.3f s" % self.end

    def outcome(self):
        if self.stopped:
            return "stopped at t = %.3f s: %s" % (self.end, self.meta.get("failure", "?"))
        return "ran to t = %.3f s" % self.end


def plotted(ax, x, y, plot, run, what):
    """Plots a line that must have at least two finite points, else the plot is empty."""
    pts = [(a, b) for a, b in zip(x, y) if math.isfinite(a) and math.isfinite(b)]
    if len(pts) < 2:
        raise ReportError("plot %s would be empty: run %s/%s has no %s (%s)" % (
            plot, run.group, run.name, what, run.dir))
    return ax.plot([p[0] for p in pts], [p[1] for p in pts])[0]


def save(fig, out, name):
    path = os.path.join(out, "plots", name)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    if not os.path.isfile(path) or os.path.getsize(path) == 0:
        raise ReportError("%s was not written" % path)
    return os.path.relpath(path, out)


def mark_stop(ax, line, run, x, y):
    if run.stopped and x:
        ax.plot([x[-1]], [y[-1]], "x", color=line.get_color(), ms=10, mew=2)


LABEL = {"isph2": "I-SPH(2)", "conventional": "conventional ISPH",
         "isph2_without_detL": "I-SPH(2) without det L (Marrone only)",
         "sph2_without_surface_improvements": "SPH(2) without the surface improvements"}


# --- dam break ---------------------------------------------------------------------------

def dam_break(runs, out):
    """The paper's tank: the front x(t) and the energy; when the front reaches the wall."""
    fig, (front, energy) = plt.subplots(1, 2, figsize=(11, 4))
    rows, facts = [], {}
    for run in runs:
        t = column(run.obs, "time", run.obs_path)
        x = column(run.obs, "front_x", run.obs_path)
        line = plotted(front, t, x, "dam_break.png", run, "front_x")
        line.set_label(LABEL[run.name])
        mark_stop(front, line, run, t, x)
        td = column(run.diag, "time", run.diag_path)
        e = column(run.diag, "total_energy", run.diag_path)
        line = plotted(energy, td, e, "dam_break.png", run, "total_energy")
        line.set_label(LABEL[run.name])
        mark_stop(energy, line, run, td, e)
        width = wall_position(run)
        dx = run_dx(run)
        hit = next((a for a, b in zip(t, x) if b >= width - 1.5 * dx), None)
        facts[run.name] = {"stopped": run.stopped, "end": run.end, "hit": hit}
        rows.append([LABEL[run.name], run.outcome(),
                     "t = %.3f s" % hit if hit is not None else "not reached",
                     "%.1f %%" % (100 * (e[-1] / e[0] - 1))])
    front.set(xlabel="t [s]", ylabel="surge front x [m]", title="surge front (far wall at "
              "x = %.1f m)" % wall_position(runs[0]))
    energy.set(xlabel="t [s]", ylabel="J/m", title="total energy (x: run stopped)")
    for ax in (front, energy):
        ax.grid(alpha=0.3)
        ax.legend()
    return save(fig, out, "dam_break.png"), rows, facts


def wall_position(run):
    import tomllib
    with open(os.path.join(run.dir, "case.toml"), "rb") as f:
        return tomllib.load(f)["geometry"]["tank"]["width"]


def run_dx(run):
    import tomllib
    with open(os.path.join(run.dir, "case.toml"), "rb") as f:
        return tomllib.load(f)["resolution"]["dx"]


def martin_moyce(runs, out, reference):
    if not os.path.isfile(reference):
        raise ReportError("the Martin & Moyce reference %s is missing" % reference)
    ref = read_csv(reference)
    rt, rz = column(ref, "T", reference), column(ref, "Z", reference)
    if len(rt) < 2:
        raise ReportError("the Martin & Moyce reference %s has no data rows" % reference)
    fig, ax = plt.subplots(figsize=(6.5, 4))
    ax.plot(rt, rz, "ko", label="Martin & Moyce (1952)")
    rows, facts = [], {}
    for run in runs:
        T = column(run.obs, "T", run.obs_path)
        Z = column(run.obs, "Z", run.obs_path)
        line = plotted(ax, T, Z, "martin_moyce.png", run, "Z(T)")
        line.set_label(LABEL[run.name])
        mark_stop(ax, line, run, T, Z)
        errors = []
        for tr, zr in zip(rt, rz):
            later = [z for tt, z in zip(T, Z) if tt >= tr]
            if tr <= 3.0 and later:
                errors.append(abs(later[0] - zr) / zr)
        facts[run.name] = {"mean_error": sum(errors) / len(errors) if errors else None}
        rows.append([LABEL[run.name], run.outcome(), "%d of %d" % (
            len(errors), sum(1 for tr in rt if tr <= 3.0)),
            "%.1f %%" % (100 * sum(errors) / len(errors)) if errors else "-",
            "%.1f %%" % (100 * max(errors)) if errors else "-"])
    ax.set(xlabel="T = t sqrt(2g/a)", ylabel="Z = x / a", title="surge front, column a x 2a")
    ax.grid(alpha=0.3)
    ax.legend()
    return save(fig, out, "martin_moyce.png"), rows, facts


# --- rotating square ---------------------------------------------------------------------

def rotating_square(runs, out):
    fig, (ke, det) = plt.subplots(1, 2, figsize=(11, 4))
    rows, facts = [], {}
    for run in runs:
        t = column(run.diag, "time", run.diag_path)
        k = column(run.diag, "kinetic_energy", run.diag_path)
        d = column(run.diag, "detached_surface", run.diag_path)
        n = run.meta["fluid_particles"]
        k0 = run.obs["kinetic_energy"][0] if run.obs.get("kinetic_energy") else k[0]
        rel = [100 * (v / k0 - 1) for v in k]
        line = plotted(ke, t, rel, "rotating_square.png", run, "kinetic_energy")
        line.set_label(LABEL[run.name])
        mark_stop(ke, line, run, t, rel)
        share = [100 * v / n for v in d]
        line = plotted(det, t, share, "rotating_square.png", run, "detached_surface")
        line.set_label(LABEL[run.name])
        mark_stop(det, line, run, t, share)
        off = next((a for a, b in zip(t, rel) if abs(b) > 1.0), None)
        # Break-up: the largest speed above twice its initial value (the corners').
        v = column(run.diag, "max_speed", run.diag_path)
        broke = next((a for a, b in zip(t, v) if b > 2.0 * v[0]), None)
        at1 = next((b for a, b in zip(t, share) if a >= 1.0 - 1e-9), None)
        facts[run.name] = {"stopped": run.stopped, "end": run.end, "off": off,
                           "broke": broke, "detached_end": share[-1]}
        rows.append([LABEL[run.name], run.outcome(),
                     "t = %.3f s" % broke if broke is not None else "no",
                     "t = %.3f s" % off if off is not None else "no",
                     "%.1f %%" % at1 if at1 is not None else "-",
                     "%.1f %% at t = %.2f s" % (share[-1], t[-1])])
    ke.set(xlabel="t [s]", ylabel="kinetic energy change [%]", title="kinetic energy "
           "(inviscid: should stay at 0)")
    ke.set_ylim(-5, 5)
    det.set(xlabel="t [s]", ylabel="% of the fluid particles",
            title="detached surface particles (x: run stopped)")
    for ax in (ke, det):
        ax.axvline(1.32, color="grey", ls=":", lw=1)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    return save(fig, out, "rotating_square.png"), rows, facts


# --- solitary wave -----------------------------------------------------------------------

def solitary(runs, out):
    waves = []
    for run in runs:
        wave = plot_solitary.Run(LABEL[run.name], run.dir)
        if sum(1 for x in wave.obs.get("crest_x", []) if math.isfinite(x)) < 2:
            raise ReportError("plot solitary_crest.png would be empty: run %s/%s has no "
                              "crest_x (%s)" % (run.group, run.name, run.obs_path))
        waves.append((run, wave))
    plot_solitary.plot_crest([w for _, w in waves], os.path.join(out, "plots"))
    path = os.path.join("plots", "solitary_crest.png")
    if not os.path.getsize(os.path.join(out, path)):
        raise ReportError("%s was not written" % os.path.join(out, path))
    rows, facts = [], {}
    for run, wave in waves:
        cells = []
        passed = []
        for x in wave.gauges:
            tp, ep = plot_solitary.peak(wave.obs["time"], wave.obs["eta_x%g" % x])
            ok = plot_solitary.crest_passed(wave, tp, ep)
            cells.append("%.3f" % (ep / wave.H) if ok else "-")
            if ok:
                passed.append(ep)
        keep = "%.3f" % (passed[-1] / passed[0]) if len(passed) >= 2 else "-"
        facts[run.name] = {"stopped": run.stopped, "end": run.end,
                           "retention": passed[-1] / passed[0] if len(passed) >= 2 else None}
        rows.append([LABEL[run.name], run.outcome()] + cells + [keep])
    gauges = ["%g m" % x for x in waves[0][1].gauges]
    return path, rows, facts, gauges


# --- the page ----------------------------------------------------------------------------

def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--out", required=True, help="the main job's output folder")
    p.add_argument("--reference", default=REFERENCE,
                   help="Martin & Moyce surge-front CSV (default: %(default)s)")
    args = p.parse_args(sys.argv[1:] if argv is None else argv)
    out = os.path.abspath(args.out)
    try:
        meta_path = os.path.join(out, "runs.json")
        if not os.path.isfile(meta_path):
            raise ReportError("%s is missing (scripts/main_job.py writes it)" % meta_path)
        with open(meta_path) as f:
            meta = json.load(f)
        os.makedirs(os.path.join(out, "plots"), exist_ok=True)
        groups = {}
        for m in meta["runs"]:
            groups.setdefault(m["group"], []).append(Run(out, m))
        sections = {}
        if "dam_break" in groups:
            sections["dam_break"] = dam_break(groups["dam_break"], out)
        if "martin_moyce" in groups:
            sections["martin_moyce"] = martin_moyce(groups["martin_moyce"], out,
                                                    args.reference)
        if "rotating_square" in groups:
            sections["rotating_square"] = rotating_square(groups["rotating_square"], out)
        if "solitary_wave" in groups:
            sections["solitary_wave"] = solitary(groups["solitary_wave"], out)
        text = page(meta, sections, out)
    except ReportError as e:
        sys.exit("report.py: %s" % e)
    path = os.path.join(out, "report.html")
    with open(path, "w") as f:
        f.write(text)
    print("wrote " + path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
