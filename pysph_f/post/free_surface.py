"""Free-surface particles, after Marrone, Colagrossi, Le Touzé & Graziani (2010),
"Fast free-surface detection and level-set function definition in SPH solvers",
J. Comput. Phys. 229:3652.

Step 1: lambda_i, the smallest eigenvalue of the moment matrix M_i (sph.py), is 1 in
the bulk and drops where the kernel support is truncated. lambda <= 0.2 marks a
free-surface particle (splashes, thin jets); lambda > 0.75 an interior one.

Step 2, for 0.2 < lambda <= 0.75: the normal n_i = -<grad lambda>_i / |...| points
out of the fluid. With T = x_i + h n_i and tau the tangent, particle i is at the
free surface unless a neighbour j occupies the umbrella-shaped region ahead of it:

    |x_j - x_i| >= sqrt(2) h   and   |x_j - T| < h, or
    |x_j - x_i| <  sqrt(2) h   and   |n.(x_j - T)| + |tau.(x_j - T)| < h.

Wall and body particles count as neighbours, so that fluid touching a wall is not
marked; only fluid particles are classified.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..io.h5part import Snapshot
from .sph import (KernelSpec, moment_matrix, particle_pairs, renormalisation,
                  renormalised_gradient, smallest_eigenvalue, volumes)

SURFACE_LAMBDA = 0.2
INTERIOR_LAMBDA = 0.75


@dataclass
class FreeSurface:
    """Per particle (all kinds): ``surface`` mask (fluid only), ``eigenvalue`` lambda
    and the outward ``normal`` (NaN where undefined)."""

    surface: np.ndarray
    eigenvalue: np.ndarray
    normal: np.ndarray


def detect_free_surface(snapshot: Snapshot, kernel: KernelSpec, dx: float) -> FreeSurface:
    x, y = snapshot["x"], snapshot["y"]
    fluid = snapshot.fluid
    everything = np.ones(len(x), dtype=bool)
    kp = particle_pairs(x, y, volumes(snapshot, dx), everything, kernel)
    matrix = moment_matrix(kp)
    eigenvalue = smallest_eigenvalue(matrix)

    gradient = renormalised_gradient(kp, eigenvalue, renormalisation(matrix))
    length = np.hypot(gradient[:, 0], gradient[:, 1])
    with np.errstate(invalid="ignore", divide="ignore"):
        normal = -gradient / length[:, None]

    candidate = fluid & (eigenvalue > SURFACE_LAMBDA) & (eigenvalue <= INTERIOR_LAMBDA) \
        & np.isfinite(normal).all(axis=1)
    p = kp.pairs
    considered = candidate[p.i] & (p.i != p.j)
    i = p.i[considered]
    h = kernel.h
    nx, ny = normal[i, 0], normal[i, 1]
    # x_j - T with T = x_i + h n_i; (dx, dy) of a pair is x_i - x_j
    to_j_x = -p.dx[considered] - h * nx
    to_j_y = -p.dy[considered] - h * ny
    far = p.r[considered] >= np.sqrt(2.0) * h
    occupied = np.where(far, np.hypot(to_j_x, to_j_y) < h,
                        np.abs(nx * to_j_x + ny * to_j_y)
                        + np.abs(-ny * to_j_x + nx * to_j_y) < h)
    blocked = np.bincount(i[occupied], minlength=len(x)) > 0

    surface = fluid & ((eigenvalue <= SURFACE_LAMBDA) | (candidate & ~blocked))
    return FreeSurface(surface=surface, eigenvalue=eigenvalue, normal=normal)
