"""Matplotlib building blocks: particle scatter plots at true particle size, grid
contours and time series. Figures are made without pyplot (no global state, no
display needed)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from ..core.particles import BODY, WALL
from ..io.h5part import Snapshot

WALL_COLOUR = "0.78"
BODY_COLOUR = "0.45"


class ParticleFigure:
    """A figure whose particle markers are drawn one particle spacing across, however
    large the axes turn out after layout."""

    def __init__(self, width: float, height: float):
        self.figure = Figure(figsize=(width, height), layout="constrained", dpi=150)
        FigureCanvasAgg(self.figure)
        self._scatters = []

    def subplots(self, rows: int, columns: int, **options):
        return self.figure.subplots(rows, columns, squeeze=False, **options)

    def particles(self, ax, snapshot: Snapshot, values: np.ndarray, dx: float,
                  **scatter_options):
        """Walls and bodies in grey, the fluid coloured by ``values`` (one per particle).
        Returns the fluid's collection (for a colour bar)."""
        self.solids(ax, snapshot, dx)
        fluid = snapshot.fluid
        return self.points(ax, snapshot["x"][fluid], snapshot["y"][fluid], dx,
                           c=values[fluid], **scatter_options)

    def solids(self, ax, snapshot: Snapshot, dx: float) -> None:
        """Wall particles light grey, body particles dark grey."""
        kind = snapshot["kind"]
        for solid_kind, colour in ((WALL, WALL_COLOUR), (BODY, BODY_COLOUR)):
            solid = kind == solid_kind
            if solid.any():
                self.points(ax, snapshot["x"][solid], snapshot["y"][solid], dx, color=colour)
        ax.set_aspect("equal")

    def points(self, ax, x: np.ndarray, y: np.ndarray, dx: float, **scatter_options):
        """Markers of diameter dx at (x, y)."""
        collection = ax.scatter(x, y, s=1.0, linewidths=0, **scatter_options)
        self._scatters.append((ax, collection, dx))
        return collection

    def clear(self, ax) -> None:
        """Empty ``ax`` for the next frame of an animation."""
        ax.clear()
        self._scatters = [entry for entry in self._scatters if entry[0] is not ax]

    def fit_markers(self) -> None:
        """Lay the figure out, then size each marker to one particle spacing."""
        self.figure.draw_without_rendering()
        for ax, collection, dx in self._scatters:
            (x0, _), (x1, _) = ax.transData.transform([(0.0, 0.0), (dx, 0.0)])
            diameter_points = abs(x1 - x0) * 72.0 / self.figure.dpi
            collection.set_sizes([max(diameter_points, 0.5) ** 2])

    def save(self, path: Path) -> Path:
        self.fit_markers()
        self.figure.savefig(path)
        return Path(path)


def particle_limits(ax, snapshot: Snapshot, dx: float) -> None:
    """Frame all particles with one spacing to spare."""
    pad = dx
    ax.set_xlim(snapshot["x"].min() - pad, snapshot["x"].max() + pad)
    ax.set_ylim(snapshot["y"].min() - pad, snapshot["y"].max() + pad)


def symmetric_limit(values: np.ndarray) -> float:
    """A colour range +-L that is not set by a few extreme particles (99th percentile)."""
    finite = np.abs(values[np.isfinite(values)])
    if finite.size == 0:
        return 1.0
    return float(np.percentile(finite, 99)) or float(finite.max()) or 1.0


def time_axis_label(time_scale: float) -> str:
    """Times are shown in the scene's time unit (for gravity scenes sqrt(H / g))."""
    return f"t / T$_{{ref}}$   (T$_{{ref}}$ = {time_scale:.3g} s)"
