"""Figures of the stability suite (pysph_f.studies.stability): one per case that has a history or a
shape worth looking at, drawn from what the case measured."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..core.particles import ParticleSet
from .drawing import ParticleFigure


def histories(path: Path, title: str, series: dict[str, tuple[np.ndarray, np.ndarray]],
              xlabel: str, ylabel: str, bounds: dict[str, float] = None,
              logarithmic: bool = True) -> Path:
    """One line per entry of ``series`` (label -> (t, values)), with dashed bounds."""
    figure = ParticleFigure(7.0, 4.0)
    ax = figure.subplots(1, 1)[0, 0]
    for label, (t, values) in series.items():
        ax.plot(t, values, lw=0.9, label=label)
    for label, value in (bounds or {}).items():
        ax.axhline(value, color="tab:red", ls="--", lw=0.9, label=label)
    if logarithmic:
        ax.set_yscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    figure.figure.suptitle(title, fontsize=10)
    return figure.save(path)


def patch_shapes(path: Path, title: str, variants: dict[str, tuple[ParticleSet, float]],
                 pressure_scale: float, limit: float) -> Path:
    """The rotating patch of each variant (label -> (particles, dx)) coloured by
    p / pressure_scale over [-limit, limit / 4]."""
    figure = ParticleFigure(3.6 * len(variants) + 1.0, 4.0)
    axes = figure.subplots(1, len(variants), sharex=True, sharey=True)[0]
    reach = max(float(np.max(np.abs(np.concatenate([p.x, p.y])))) for p, _ in variants.values())
    collection = None
    for ax, (label, (particles, dx)) in zip(axes, variants.items()):
        collection = figure.points(ax, particles.x, particles.y, dx,
                                   c=particles.p / pressure_scale, cmap="viridis",
                                   vmin=-limit, vmax=0.25 * limit)
        ax.set_xlim(-reach, reach)
        ax.set_ylim(-reach, reach)
        ax.set_aspect("equal")
        ax.set_title(label, fontsize=8)
        ax.set_xlabel("x [m]")
    axes[0].set_ylabel("y [m]")
    colour_bar = figure.figure.colorbar(collection, ax=list(axes), shrink=0.85)
    colour_bar.set_label(r"$p / \rho \omega^2 L^2$")
    figure.figure.suptitle(title, fontsize=10)
    return figure.save(path)


def wall_pressures(path: Path, title: str,
                   signals: dict[str, tuple[np.ndarray, np.ndarray, np.ndarray]],
                   reference: tuple[np.ndarray, np.ndarray] | None = None) -> Path:
    """P1 of each run (label -> (t*, p*, low-passed p*)): the raw signal thin, its
    low-pass thick, and the experiment as dots."""
    figure = ParticleFigure(8.0, 4.4)
    ax = figure.subplots(1, 1)[0, 0]
    for index, (label, (t, raw, smooth)) in enumerate(signals.items()):
        colour = f"C{index}"
        ax.plot(t, raw, color=colour, lw=0.4, alpha=0.5)
        ax.plot(t, smooth, color=colour, lw=1.3, label=label)
    if reference is not None:
        ax.plot(*reference, "k.", ms=3, label="Buchner (2002), experiment")
    ax.set_xlabel(r"$t \sqrt{g / H}$")
    ax.set_ylabel(r"$p / \rho g H$")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    figure.figure.suptitle(title, fontsize=10)
    return figure.save(path)
