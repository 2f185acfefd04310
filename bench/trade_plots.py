"""Accuracy-per-cost plots for bench/trade_study.py (matplotlib, Agg, PNG).

Per problem: error against CPU seconds per simulated second, one curve per variant across
its resolutions (finer to the right); the two presets drawn bold. presets.png puts the two
presets of every problem side by side: where a conventional point lies below and left of an
I-SPH(2) point, the finer conventional run is the better buy.
"""
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

PRESET_STYLE = {"isph2": dict(color="tab:blue", lw=2.5, marker="o", ms=7),
                "conventional": dict(color="tab:red", lw=2.5, marker="s", ms=7),
                "conv+dt1e-3": dict(color="tab:orange", lw=2.5, marker="^", ms=7)}


def finite(x):
    return x is not None and isinstance(x, (int, float)) and math.isfinite(x) and x > 0


def draw_problem(ax, results, problem, error_name, variants=None, key="error"):
    rs = [r for r in results if r["problem"] == problem]
    names = variants or list(dict.fromkeys(r["variant"] for r in rs))
    cmap = plt.get_cmap("tab20")
    failed_drawn = False
    for k, v in enumerate(names):
        pts = sorted((r for r in rs if r["variant"] == v), key=lambda r: -r["dx"])
        ok = [r for r in pts if r["exit"] == 0 and finite(r.get(key))
              and finite(r["cpu_per_sim_s"])]
        style = PRESET_STYLE.get(v, dict(color=cmap(k % 20), lw=1, marker=".", ms=6))
        if ok:
            ax.plot([r["cpu_per_sim_s"] for r in ok], [r[key] for r in ok], label=v, **style)
            for r in ok:
                if v in PRESET_STYLE:
                    ax.annotate(f"{r['dx']:.3g}", (r["cpu_per_sim_s"], r[key]), fontsize=7,
                                xytext=(3, 3), textcoords="offset points")
        for r in pts:
            # A failed run's error up to the failure; above 100 % it says nothing more.
            if r["exit"] != 0 and finite(r["cpu_per_sim_s"]) and finite(r.get(key)) \
                    and r[key] <= 1.0:
                ax.plot(r["cpu_per_sim_s"], r[key], "x", color=style["color"], ms=9,
                        label=None if failed_drawn else "failed run (error up to the failure)")
                failed_drawn = True
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("CPU seconds per simulated second (1 thread)")
    ax.set_ylabel(error_name)
    ax.grid(True, which="both", alpha=0.3)


def plot_all(results, out_dir, error_names, problems):
    done = [p for p in problems if any(r["problem"] == p for r in results)]
    # The dam break also against its late front error (T >= 2, error2): the early points
    # are much the same for every variant.
    figures = [(p, "error", 0, p) for p in done] + \
        [(p, "error2", 1, f"{p}_late") for p in done if p == "dam_break"]
    for p, key, which, name in figures:
        fig, ax = plt.subplots(figsize=(9, 6))
        draw_problem(ax, results, p, error_names[p][which], key=key)
        ax.set_title(f"{p}: error against cost (each curve: one variant, coarse to fine)")
        ax.legend(fontsize=7, ncol=2, loc="best")
        fig.tight_layout()
        fig.savefig(os.path.join(out_dir, f"{name}.png"), dpi=110)
        plt.close(fig)
    if done:
        cols = min(2, len(done))
        rows = (len(done) + cols - 1) // cols
        fig, axes = plt.subplots(rows, cols, figsize=(6.5 * cols, 4.8 * rows), squeeze=False)
        for ax in axes.flat[len(done):]:
            ax.set_visible(False)
        for ax, p in zip(axes.flat, done):
            # conv+dt1e-3 is the solitary wave's working conventional step.
            draw_problem(ax, results, p, error_names[p][0], ["isph2", "conventional"] +
                         (["conv+dt1e-3"] if p == "solitary" else []))
            ax.set_title(p, fontsize=10)
            ax.legend(fontsize=7)
        fig.suptitle("Presets: error against cost, labels = dx")
        fig.tight_layout()
        fig.savefig(os.path.join(out_dir, "presets.png"), dpi=110)
        plt.close(fig)
