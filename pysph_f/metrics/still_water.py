"""How far a tank of still water has drifted from rest, from its fluid particles'
positions, velocities and pressures: the pressure's error against rho0 g (H - y), the
largest speed, particles in or beyond the walls and the free surface's level."""

from __future__ import annotations

import numpy as np


def pressure_error(y: np.ndarray, p: np.ndarray, rho0: float, gravity: float,
                   depth: float) -> float:
    """Relative L2 error of p / (rho0 g H) against 1 - y / H, y up from the bed."""
    p_star = p / (rho0 * gravity * depth)
    exact = 1.0 - y / depth
    return float(np.sqrt(np.sum((p_star - exact) ** 2) / np.sum(exact**2)))


def max_speed(u: np.ndarray, v: np.ndarray, speed_scale: float) -> float:
    """max |u| over ``speed_scale`` (sqrt(g H) for a tank of depth H)."""
    return float(np.max(np.hypot(u, v)) / speed_scale)


def particles_outside(x: np.ndarray, y: np.ndarray, width: float) -> int:
    """Particles inside or beyond a wall of the tank [0, width] x [0, inf): bed y < 0,
    sides x < 0 or x > width."""
    return int(np.count_nonzero((x < 0) | (x > width) | (y < 0)))


def surface_tops(x: np.ndarray, y: np.ndarray, dx: float, width: float) -> np.ndarray:
    """Height of the top particle in each dx-wide column of [0, width] that holds one."""
    column = np.clip((x / dx).astype(int), 0, int(round(width / dx)) - 1)
    tops = np.full(column.max() + 1, -np.inf)
    np.maximum.at(tops, column, y)
    return tops[np.isfinite(tops)]


def mean_surface_level(x: np.ndarray, y: np.ndarray, dx: float, width: float) -> float:
    """Mean over dx-wide columns of the top particle's height, plus dx/2."""
    return float(np.mean(surface_tops(x, y, dx, width)) + 0.5 * dx)
