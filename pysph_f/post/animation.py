"""Animation of the particles through all snapshots: mp4 through ffmpeg where it is
installed, otherwise an animated GIF through pillow.

The particles are coloured by pressure (the default) or by vorticity omega T_ref
(renormalised SPH curl, vorticity.py) with symmetric limits fixed over the run; the
frame covers every particle of every frame shown, so a moving tank stays in view.
"""

from __future__ import annotations

import shutil
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np
from matplotlib.animation import FFMpegWriter, PillowWriter

from ..io.h5part import Snapshot
from .drawing import ParticleFigure, symmetric_limit
from .run_view import RunView
from .vorticity import vorticity

MAX_FRAMES = 200
#: colour option -> snapshot fields it needs
COLOURS = {"pressure": {"p"}, "vorticity": {"u", "v"}}


def animation_writer(fps: int):
    """(writer, file suffix): ffmpeg if present, else pillow."""
    if shutil.which("ffmpeg"):
        return FFMpegWriter(fps=fps, bitrate=2400), ".mp4"
    return PillowWriter(fps=fps), ".gif"


@dataclass
class _Colouring:
    values: Callable[[int, Snapshot], np.ndarray]   # (frame index, snapshot) -> per particle
    label: str
    options: dict                                   # cmap, vmin, vmax


def _pressure(run: RunView, frames: np.ndarray) -> _Colouring:
    final = run.snapshot(-1)
    vmin, vmax = np.percentile(final["p"][final.fluid], [0.5, 99.5]) / 1e3
    return _Colouring(lambda index, snapshot: snapshot["p"] / 1e3, "p [kPa]",
                      dict(cmap="viridis", vmin=vmin, vmax=vmax))


def _vorticity(run: RunView, frames: np.ndarray) -> _Colouring:
    values, fluid_values = {}, []
    for index in frames:
        snapshot = run.directory.snapshot(int(index))
        omega = vorticity(snapshot, run.kernel, run.dx) * run.time_scale
        values[int(index)] = omega
        fluid_values.append(omega[snapshot.fluid])
    limit = symmetric_limit(np.concatenate(fluid_values))
    return _Colouring(lambda index, snapshot: values[index], r"vorticity $\omega$ T$_{ref}$",
                      dict(cmap="RdBu_r", vmin=-limit, vmax=limit))


def _extent(run: RunView, frames: np.ndarray) -> tuple[float, float, float, float]:
    """(x0, x1, y0, y1) around every particle of every frame, one spacing to spare."""
    lo, hi = np.full(2, np.inf), np.full(2, -np.inf)
    for index in frames:
        snapshot = run.directory.snapshot(int(index))
        lo = np.minimum(lo, [snapshot["x"].min(), snapshot["y"].min()])
        hi = np.maximum(hi, [snapshot["x"].max(), snapshot["y"].max()])
    pad = run.dx
    return lo[0] - pad, hi[0] + pad, lo[1] - pad, hi[1] + pad


def animate(run: RunView, stem: Path, fps: int = 10, colour: str = "pressure") -> Path:
    """Particles coloured by ``colour`` ("pressure" or "vorticity"), one frame per
    snapshot (at most MAX_FRAMES, evenly spaced); returns the file written (``stem``
    plus .mp4 or .gif)."""
    if colour not in COLOURS:
        raise ValueError(f"colour must be one of {', '.join(COLOURS)}, got {colour!r}")
    frames = np.unique(np.linspace(0, len(run.times) - 1, min(len(run.times), MAX_FRAMES))
                       .round().astype(int))
    colouring = (_pressure if colour == "pressure" else _vorticity)(run, frames)
    x0, x1, y0, y1 = _extent(run, frames)
    figure = ParticleFigure(7.0, 4.5)
    ax = figure.subplots(1, 1)[0, 0]
    writer, suffix = animation_writer(fps)
    path = Path(stem).with_suffix(suffix)
    with writer.saving(figure.figure, str(path), dpi=100):
        colour_bar = None
        for index in frames:
            figure.clear(ax)
            snapshot = run.directory.snapshot(int(index))
            values = colouring.values(int(index), snapshot)
            collection = figure.particles(ax, snapshot, values, run.dx, **colouring.options)
            ax.set_xlim(x0, x1)
            ax.set_ylim(y0, y1)
            ax.set_xlabel("x [m]")
            ax.set_ylabel("y [m]")
            ax.set_title(f"{run.name}: t = {snapshot.time:.3g} s "
                         f"({snapshot.time / run.time_scale:.3g} T$_{{ref}}$)")
            if colour_bar is None:
                colour_bar = figure.figure.colorbar(collection, ax=ax, label=colouring.label)
            figure.fit_markers()
            writer.grab_frame()
    return path
