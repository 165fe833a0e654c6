"""Particle fields interpolated onto a regular grid, for contour plots.

Shepard (zeroth order): f(x) = sum_j f_j W_j V_j / sum_j W_j V_j, exact for constants.
MLS (first order, as in Colagrossi & Landrini 2003's density filter):
f(x) = e1 . A^-1 sum_j W_j V_j p_j f_j, with p_j = (1, x_j - x, y_j - y) and
A = sum_j W_j V_j p_j p_j^T, exact for linear fields; where A is ill-conditioned
(a handful of particles) the Shepard value is used.

Only fluid particles are sources. Grid points where the fluid's kernel sum
sum_j W_j V_j is below one half lie outside the fluid (beyond the free surface, or
inside a wall) and get NaN, so contours follow the fluid's shape.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..io.h5part import Snapshot
from .sph import KernelSpec, kernel_pairs, volumes

INSIDE_KERNEL_SUM = 0.5


@dataclass
class Grid:
    """Cell-centred grid: x (nx,), y (ny,); fields come as (ny, nx) arrays."""

    x: np.ndarray
    y: np.ndarray

    @classmethod
    def covering(cls, x: np.ndarray, y: np.ndarray, spacing: float, pad: float = 0.0) -> "Grid":
        """A grid of the given spacing over the points' bounding box widened by ``pad``
        (half a particle spacing reaches the edge of the particles' volumes)."""
        x0, y0 = x.min() - pad, y.min() - pad
        nx = max(int(np.ceil((x.max() + pad - x0) / spacing)), 1)
        ny = max(int(np.ceil((y.max() + pad - y0) / spacing)), 1)
        return cls(x0 + (np.arange(nx) + 0.5) * spacing, y0 + (np.arange(ny) + 0.5) * spacing)

    def points(self) -> tuple[np.ndarray, np.ndarray]:
        gx, gy = np.meshgrid(self.x, self.y, indexing="xy")
        return gx.ravel(), gy.ravel()

    @property
    def shape(self) -> tuple[int, int]:
        return len(self.y), len(self.x)


def interpolate(snapshot: Snapshot, values: np.ndarray, grid: Grid, kernel: KernelSpec,
                dx: float, method: str = "mls") -> np.ndarray:
    """``values`` (one per particle) on ``grid``, NaN outside the fluid."""
    if method not in ("mls", "shepard"):
        raise ValueError(f"method must be 'mls' or 'shepard', got {method!r}")
    fluid = np.flatnonzero(snapshot.fluid)
    qx, qy = grid.points()
    kp = kernel_pairs(qx, qy, snapshot["x"][fluid], snapshot["y"][fluid],
                      volumes(snapshot, dx)[fluid], kernel)
    weight = kp.w * kp.volume
    f = np.asarray(values, float)[fluid][kp.pairs.j]
    kernel_sum = kp.sum(weight)
    with np.errstate(invalid="ignore", divide="ignore"):
        result = kp.sum(weight * f) / kernel_sum
    if method == "mls":
        result = _mls(kp, weight, f, result, kernel.h)
    result[kernel_sum < INSIDE_KERNEL_SUM] = np.nan
    return result.reshape(grid.shape)


def _mls(kp, weight: np.ndarray, f: np.ndarray, shepard: np.ndarray, h: float) -> np.ndarray:
    # basis in units of h, so that the conditioning test does not depend on scale
    basis = np.column_stack([np.ones_like(weight), -kp.pairs.dx / h, -kp.pairs.dy / h])
    moments = np.zeros((kp.n_query, 3, 3))
    right = np.zeros((kp.n_query, 3))
    for a in range(3):
        right[:, a] = kp.sum(weight * basis[:, a] * f)
        for b in range(a, 3):
            moments[:, a, b] = moments[:, b, a] = kp.sum(weight * basis[:, a] * basis[:, b])
    with np.errstate(invalid="ignore", divide="ignore"):
        conditioned = np.linalg.cond(moments) < 1e6
    result = shepard.copy()
    if conditioned.any():
        solved = np.linalg.solve(moments[conditioned], right[conditioned][:, :, None])
        result[conditioned] = solved[:, 0, 0]
    return result
