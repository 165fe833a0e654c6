"""Particle lattices for building scenes: fluid blocks and layers of wall particles."""

from __future__ import annotations

import math

import numpy as np


def block(x0: float, y0: float, width: float, height: float, dx: float) -> tuple[np.ndarray, np.ndarray]:
    """Cell-centred square lattice filling [x0, x0+width] x [y0, y0+height].

    Particles sit at the centres of dx-cells, so a block of width L holds round(L/dx)
    columns and its particles' volume adds up to exactly width * height.
    """
    nx = int(round(width / dx))
    ny = int(round(height / dx))
    if nx < 1 or ny < 1:
        raise ValueError(f"block {width} x {height} holds no particle at dx = {dx}")
    xs = x0 + (np.arange(nx) + 0.5) * dx
    ys = y0 + (np.arange(ny) + 0.5) * dx
    gx, gy = np.meshgrid(xs, ys, indexing="xy")
    return gx.ravel(), gy.ravel()


def fitted_block(x0: float, y0: float, width: float, height: float,
                 dx: float) -> tuple[np.ndarray, np.ndarray, float]:
    """A block(...) whose round(width/dx) columns and round(height/dx) rows are
    stretched to fill [x0, x0+width] x [y0, y0+height] exactly, so that its edges sit
    dx/2 (stretched) inside the box's walls and its top is the box's top whatever the
    ratio of the sizes to dx: a still surface stays where the scene puts it.

    Returns x, y and the area of each particle's cell (dx^2 times both stretches).
    """
    columns, stretch_x = _spacings(width, dx)
    rows, stretch_y = _spacings(height, dx)
    x, y = block(0.0, 0.0, columns * dx, rows * dx, dx)
    return x0 + x * stretch_x, y0 + y * stretch_y, dx * dx * stretch_x * stretch_y


def _spacings(length: float, dx: float) -> tuple[int, float]:
    """The whole number of dx nearest length (at least one), and the stretch that
    makes them fill it: exactly 1 where length is a whole number of dx."""
    if not length > 0:
        raise ValueError(f"a fitted block needs a positive size, not {length}")
    count = max(1, round(length / dx))
    stretch = length / (count * dx)
    return count, 1.0 if abs(stretch - 1.0) < 1e-12 else stretch


def box_walls(x_lo: float, y_lo: float, x_hi: float, y_hi: float, dx: float,
              n_layers: int, top: bool = False) -> tuple[np.ndarray, ...]:
    """Dummy-particle layers outside the box [x_lo, x_hi] x [y_lo, y_hi]: bed and both
    side walls (and the lid when ``top``), corners filled.

    Each wall's layers sit at (k + 1/2) dx from its face, whatever the box size, so the
    fluid sees the wall where the box says. Along the bed and lid the spacing is
    stretched to divide x_hi - x_lo evenly; each particle's area says so.

    Returns x, y, the unit normal (normal_x, normal_y) from the particle towards the
    nearest point of the box, i.e. into the fluid (diagonal in the corners), and area.
    """
    depth = (np.arange(n_layers) + 0.5) * dx
    n_along = max(1, int(round((x_hi - x_lo) / dx)))
    along = x_lo + (np.arange(n_along) + 0.5) * (x_hi - x_lo) / n_along
    side_top = y_hi + (n_layers * dx if top else 0.0)
    n_up = int(np.floor((side_top - y_lo) / dx + 1e-9)) + n_layers
    up = y_lo - n_layers * dx + (np.arange(n_up) + 0.5) * dx

    parts = [np.meshgrid(along, y_lo - depth),              # bed
             np.meshgrid(x_lo - depth, up),                 # left wall and its corners
             np.meshgrid(x_hi + depth, up)]                 # right wall and its corners
    areas = [np.full(n_along * n_layers, dx * (x_hi - x_lo) / n_along),
             np.full(n_layers * n_up, dx * dx), np.full(n_layers * n_up, dx * dx)]
    if top:
        parts.append(np.meshgrid(along, y_hi + depth))
        areas.append(areas[0])
    x = np.concatenate([gx.ravel() for gx, _ in parts])
    y = np.concatenate([gy.ravel() for _, gy in parts])
    to_box_x = np.clip(x, x_lo, x_hi) - x
    to_box_y = np.clip(y, y_lo, y_hi if top else np.inf) - y
    length = np.hypot(to_box_x, to_box_y)
    return x, y, to_box_x / length, to_box_y / length, np.concatenate(areas)


# --- counts, without building: what the estimate of a run's size takes ---------

def block_particles(width: float, height: float, dx: float) -> float:
    """Particles of block(0, 0, width, height, dx), or of fitted_block."""
    return max(1.0, _rounded(width / dx)) * max(1.0, _rounded(height / dx))


def box_wall_particles(width: float, height: float, dx: float, layers: int,
                       top: bool = False) -> float:
    """Particles of box_walls(0, 0, width, height, dx, layers, top)."""
    along = max(1.0, _rounded(width / dx))
    side_top = height + (layers * dx if top else 0.0)
    up = math.floor(side_top / dx + 1e-9) + layers if math.isfinite(side_top / dx) else math.inf
    return layers * (along * (2 if top else 1) + 2 * up)


def _rounded(value: float) -> float:
    return float(round(value)) if math.isfinite(value) else math.inf
