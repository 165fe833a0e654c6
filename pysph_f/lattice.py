"""Particle lattices for building scenes: fluid blocks and layers of wall particles."""

from __future__ import annotations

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


def box_walls(x_lo: float, y_lo: float, x_hi: float, y_hi: float, dx: float,
              n_layers: int, top: bool = False) -> tuple[np.ndarray, ...]:
    """Dummy-particle layers outside the box [x_lo, x_hi] x [y_lo, y_hi]: bed and both
    side walls (and the lid when ``top``), corners filled, on the fluid's lattice.

    Returns x, y and the unit normal (normal_x, normal_y) of each particle: from the
    particle towards the nearest point of the box, i.e. into the fluid (diagonal in
    the corners)."""
    pad = n_layers * dx
    x, y = block(x_lo - pad, y_lo - pad, (x_hi - x_lo) + 2 * pad,
                 (y_hi - y_lo) + (2 * pad if top else pad), dx)
    inside = (x > x_lo) & (x < x_hi) & (y > y_lo)
    if top:
        inside &= y < y_hi
    x, y = x[~inside], y[~inside]
    to_box_x = np.clip(x, x_lo, x_hi) - x
    to_box_y = np.clip(y, y_lo, y_hi if top else np.inf) - y
    length = np.hypot(to_box_x, to_box_y)
    return x, y, to_box_x / length, to_box_y / length
