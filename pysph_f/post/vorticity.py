"""Vorticity omega = dv/dx - du/dy by the renormalised SPH gradient of the velocity.

Only fluid particles enter the sums: the dummy wall particles' velocities are a
boundary device, not the flow. The renormalisation (sph.py) makes the estimate
exact for linear velocity fields even where the support is cut by the free surface
or a wall; particles too isolated for it (a near-singular moment matrix) get NaN.
"""

from __future__ import annotations

import numpy as np

from ..io.h5part import Snapshot
from .sph import (KernelSpec, moment_matrix, particle_pairs, renormalisation,
                  renormalised_gradient, volumes)


def vorticity(snapshot: Snapshot, kernel: KernelSpec, dx: float) -> np.ndarray:
    """omega at every particle [1/s]; NaN at wall and body particles."""
    fluid = snapshot.fluid
    kp = particle_pairs(snapshot["x"], snapshot["y"], volumes(snapshot, dx), fluid, kernel)
    inverse = renormalisation(moment_matrix(kp))
    grad_u = renormalised_gradient(kp, snapshot["u"], inverse)
    grad_v = renormalised_gradient(kp, snapshot["v"], inverse)
    omega = grad_v[:, 0] - grad_u[:, 1]
    omega[~fluid] = np.nan
    return omega


def draw_vorticity(figure, ax, snapshot: Snapshot, omega: np.ndarray, kernel: KernelSpec,
                   dx: float, limit: float, levels) -> object:
    """One panel: walls and bodies grey, the fluid coloured by ``omega`` within
    [-limit, limit], and its contours at ``levels`` on a grid (MLS). Returns the fluid's
    collection (for a colour bar)."""
    from .interpolation import Grid, interpolate

    collection = figure.particles(ax, snapshot, omega, dx, cmap="RdBu_r", vmin=-limit,
                                  vmax=limit)
    fluid = snapshot.fluid
    grid = Grid.covering(snapshot["x"][fluid], snapshot["y"][fluid], 0.5 * dx, pad=0.5 * dx)
    # spray too isolated for the renormalised curl has NaN: no source of contours
    on_grid = interpolate(snapshot, np.nan_to_num(omega, nan=0.0), grid, kernel, dx,
                          method="mls")
    if np.isfinite(on_grid).any():
        ax.contour(grid.x, grid.y, on_grid, levels=levels, colors="k", linewidths=0.5)
    return collection
