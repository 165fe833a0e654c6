"""Vorticity omega = dv/dx - du/dy by the renormalised SPH gradient of the velocity.

Only fluid particles enter the sums: the dummy wall particles' velocities are a
boundary device, not the flow. The renormalisation (sph.py) makes the estimate
exact for linear velocity fields even where the support is cut by the free surface
or a wall; particles too isolated for it (a near-singular moment matrix) get NaN.
"""

from __future__ import annotations

import numpy as np

from ..io.h5part import Snapshot
from .sph import KernelSpec, moment_matrix, particle_pairs, renormalisation, renormalised_gradient, volumes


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
