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
                "conventional": dict(color="tab:red", lw=2.5, marker="s", ms=7)}


def finite(x):
    return x is not None and isinstance(x, (int, float)) and math.isfinite(x) and x > 0


def draw_problem(ax, results, problem, error_name, variants=None):
    rs = [r for r in results if r["problem"] == problem]
    names = variants or list(dict.fromkeys(r["variant"] for r in rs))
    cmap = plt.get_cmap("tab20")
    failed_drawn = False
    for k, v in enumerate(names):
        pts = sorted((r for r in rs if r["variant"] == v), key=lambda r: -r["dx"])
        ok = [r for r in pts if r["exit"] == 0 and finite(r.get("error"))
              and finite(r["cpu_per_sim_s"])]
        style = PRESET_STYLE.get(v, dict(color=cmap(k % 20), lw=1, marker=".", ms=6))
        if ok:
            ax.plot([r["cpu_per_sim_s"] for r in ok], [r["error"] for r in ok], label=v, **style)
            for r in ok:
                if v in PRESET_STYLE:
                    ax.annotate(f"{r['dx']:.3g}", (r["cpu_per_sim_s"], r["error"]), fontsize=7,
                                xytext=(3, 3), textcoords="offset points")
        for r in pts:
            if r["exit"] != 0 and finite(r["cpu_per_sim_s"]) and finite(r.get("error")):
                ax.plot(r["cpu_per_sim_s"], r["error"], "x", color=style["color"], ms=9,
                        label=None if failed_drawn else "failed run (error up to the failure)")
                failed_drawn = True
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("CPU seconds per simulated second (1 thread)")
    ax.set_ylabel(error_name)
    ax.grid(True, which="both", alpha=0.3)


def plot_all(results, out_dir, error_names, problems):
    done = [p for p in problems if any(r["problem"] == p for r in results)]
    for p in done:
        fig, ax = plt.subplots(figsize=(9, 6))
        draw_problem(ax, results, p, error_names[p][0])
        ax.set_title(f"{p}: error against cost (each curve: one variant, coarse to fine)")
        ax.legend(fontsize=7, ncol=2, loc="best")
        fig.tight_layout()
        fig.savefig(os.path.join(out_dir, f"{p}.png"), dpi=110)
        plt.close(fig)
    if done:
        fig, axes = plt.subplots(1, len(done), figsize=(5 * len(done), 4.5), squeeze=False)
        for ax, p in zip(axes[0], done):
            draw_problem(ax, results, p, error_names[p][0], ["isph2", "conventional"])
            ax.set_title(p, fontsize=10)
            ax.legend(fontsize=7)
        fig.suptitle("Presets: error against cost, labels = dx")
        fig.tight_layout()
        fig.savefig(os.path.join(out_dir, "presets.png"), dpi=110)
        plt.close(fig)
