"""Pareto-optimal configurations of error against wall time, and their plot."""

from __future__ import annotations

import math

import numpy as np


def pareto_optimal(wall: np.ndarray, error: np.ndarray) -> np.ndarray:
    """Mask of the runs that no other run beats on both wall time and error
    (a tie on one and a win on the other counts as beating)."""
    wall, error = np.asarray(wall, float), np.asarray(error, float)
    valid = np.isfinite(wall) & np.isfinite(error)
    optimal = np.zeros(len(wall), dtype=bool)
    for k in np.nonzero(valid)[0]:
        no_worse = valid & (wall <= wall[k]) & (error <= error[k])
        better = no_worse & ((wall < wall[k]) | (error < error[k]))
        optimal[k] = not better.any()
    return optimal


def plot_error_against_time(rows: list[dict], title: str, error_label: str,
                            reference: str, path, resolution_label: str = "H/dx") -> None:
    """Log-log error against wall time: one marker style per variant, runs of a variant
    joined in order of resolution, Pareto-optimal runs ringed and the front drawn."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ok = [r for r in rows if r["status"] == "ok" and r["error"] is not None
          and r["error"] > 0 and math.isfinite(r["error"])]
    fig, ax = plt.subplots(figsize=(7.5, 5.2))
    variants = list(dict.fromkeys(r["variant"] for r in ok))
    markers = "os^vD<>pPXh*"
    for k, variant in enumerate(variants):
        runs = sorted((r for r in ok if r["variant"] == variant), key=lambda r: r["resolution"])
        style = dict(color="black", lw=2.2, zorder=4) if variant == "default" else dict(lw=1)
        ax.plot([r["wall_s"] for r in runs], [r["error"] for r in runs],
                marker=markers[k % len(markers)], label=variant, **style)
        for r in runs:
            ax.annotate(str(r["resolution"]), (r["wall_s"], r["error"]), fontsize=6,
                        xytext=(3, 3), textcoords="offset points")
    if ok:
        wall = np.array([r["wall_s"] for r in ok])
        error = np.array([r["error"] for r in ok])
        front = pareto_optimal(wall, error)
        order = np.argsort(wall[front])
        ax.step(wall[front][order], error[front][order], where="post", color="tab:red",
                lw=1, ls="--", zorder=2, label="Pareto front")
        ax.scatter(wall[front], error[front], s=140, facecolors="none",
                   edgecolors="tab:red", lw=1.5, zorder=5)
    failed = [r for r in rows if r["status"] != "ok"]
    if failed:
        names = ", ".join(f"{r['variant']} @ {r['resolution']}" for r in failed)
        ax.text(0.01, 0.01, f"failed: {names}", transform=ax.transAxes, fontsize=7,
                color="tab:red")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("wall time of the solve [s]")
    ax.set_ylabel(f"{error_label}\nagainst {reference}")
    ax.set_title(f"{title}\n(labels: resolution {resolution_label}; ringed: Pareto-optimal)",
                 fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, ncol=2, loc="upper right")
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)
