"""Animation of the particles through all snapshots: mp4 through ffmpeg where it is
installed, otherwise an animated GIF through pillow."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
from matplotlib.animation import FFMpegWriter, PillowWriter

from .plots import ParticleFigure, particle_limits
from .run_view import RunView

MAX_FRAMES = 200


def animation_writer(fps: int):
    """(writer, file suffix): ffmpeg if present, else pillow."""
    if shutil.which("ffmpeg"):
        return FFMpegWriter(fps=fps, bitrate=2400), ".mp4"
    return PillowWriter(fps=fps), ".gif"


def animate(run: RunView, stem: Path, fps: int = 10) -> Path:
    """Particles coloured by pressure, one frame per snapshot (at most MAX_FRAMES,
    evenly spaced); returns the file written (``stem`` plus .mp4 or .gif)."""
    frames = np.unique(np.linspace(0, len(run.times) - 1, min(len(run.times), MAX_FRAMES))
                       .round().astype(int))
    final = run.snapshot(-1)
    vmin, vmax = np.percentile(final["p"][final.fluid], [0.5, 99.5]) / 1e3
    figure = ParticleFigure(7.0, 4.5)
    ax = figure.subplots(1, 1)[0, 0]
    writer, suffix = animation_writer(fps)
    path = Path(stem).with_suffix(suffix)
    with writer.saving(figure.figure, str(path), dpi=100):
        colour_bar = None
        for index in frames:
            figure.clear(ax)
            snapshot = run.directory.snapshot(int(index))
            collection = figure.particles(ax, snapshot, snapshot["p"] / 1e3, run.dx,
                                          cmap="viridis", vmin=vmin, vmax=vmax)
            particle_limits(ax, final, run.dx)
            ax.set_title(f"{run.name}: t = {snapshot.time:.3g} s "
                         f"({snapshot.time / run.time_scale:.3g} T$_{{ref}}$)")
            if colour_bar is None:
                colour_bar = figure.figure.colorbar(collection, ax=ax, label="p [kPa]")
            figure.fit_markers()
            writer.grab_frame()
    return path
