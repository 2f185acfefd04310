#!/usr/bin/python3
"""Plots the observables of isph2 runs, one line per run, against reference data.

For a dam break (observables "dam_break"): surge front Z = x/a against T = t sqrt(2g/a)
with Martin & Moyce (1952), and the residual column height. For any case: the total,
kinetic and potential energy from diagnostics.csv. Writes PNG files.

  plot_observables.py --run isph2=out/a --run conventional=out/b --out out/plots
Runs with /usr/bin/python3 (Debian's python3-matplotlib); no ParaView needed.
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_REFERENCE = os.path.join(HERE, "..", "data", "reference",
                                 "dam_break_martin_moyce_n2_surge_front.csv")


def read_csv(path):
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    header = rows[0]
    return {name: [float(r[k]) for r in rows[1:]] for k, name in enumerate(header)}


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--run", action="append", required=True, metavar="LABEL=DIR",
                   help="a run's output directory (isph2 run --out DIR), repeatable")
    p.add_argument("--out", required=True, help="directory for the PNG files")
    p.add_argument("--reference", default=DEFAULT_REFERENCE,
                   help="Martin & Moyce surge-front CSV (columns T, Z)")
    args = p.parse_args(argv)
    runs = []
    for item in args.run:
        if "=" not in item:
            p.error("--run %r: expected LABEL=DIR" % item)
        label, directory = item.split("=", 1)
        for name in ("observables.csv", "diagnostics.csv"):
            if not os.path.isfile(os.path.join(directory, name)):
                p.error("--run %s: %s has no %s" % (label, directory, name))
        runs.append((label, directory))
    return args, runs


def save(fig, out, name):
    path = os.path.join(out, name)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def plot_dam_break(runs, reference, out):
    fig, (front, column) = plt.subplots(1, 2, figsize=(11, 4.2))
    if not os.path.isfile(reference):
        sys.exit("plot_observables.py: the Martin & Moyce reference %s is missing "
                 "(data/reference/README.md; --reference FILE)" % reference)
    ref = read_csv(reference)
    if not ref.get("T") or not ref.get("Z"):
        sys.exit("plot_observables.py: %s has no T, Z rows" % reference)
    front.plot(ref["T"], ref["Z"], "ko", label="Martin & Moyce (1952)")
    for label, directory in runs:
        obs = read_csv(os.path.join(directory, "observables.csv"))
        front.plot(obs["T"], obs["Z"], label=label)
        column.plot(obs["T"], obs["H"], label=label)
    front.set(xlabel="T = t sqrt(2g/a)", ylabel="Z = x / a", title="surge front", xlim=(0, 3.5))
    column.set(xlabel="T = t sqrt(2g/a)", ylabel="H = height / initial height",
               title="residual column", xlim=(0, 3.5))
    for ax in (front, column):
        ax.grid(alpha=0.3)
        ax.legend()
    return save(fig, out, "dam_break_front.png")


def plot_energy(runs, out):
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for label, directory in runs:
        d = read_csv(os.path.join(directory, "diagnostics.csv"))
        ax.plot(d["time"], d["total_energy"], label=label + " total")
        ax.plot(d["time"], d["kinetic_energy"], "--", label=label + " kinetic")
    ax.set(xlabel="t [s]", ylabel="energy per unit depth [J/m]", title="energy")
    ax.grid(alpha=0.3)
    ax.legend()
    return save(fig, out, "energy.png")


def main(argv):
    args, runs = parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    written = [plot_energy(runs, args.out)]
    first = read_csv(os.path.join(runs[0][1], "observables.csv"))
    if "Z" in first:
        written.append(plot_dam_break(runs, args.reference, args.out))
    for path in written:
        print("wrote " + path)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
