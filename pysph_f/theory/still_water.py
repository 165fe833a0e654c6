"""Still water, exactly: the hydrostatic pressure of the weakly compressible equations
(Tait equation of state) that the solver integrates; the incompressible one is
rho0 g (H - y)."""

from __future__ import annotations

import numpy as np


def compressible_pressure(y: np.ndarray, depth: float, rho0: float, c0: float,
                          gamma: float, gravity: float) -> np.ndarray:
    """The exact still water of the weakly compressible equations [Pa]: dp/dy =
    -rho(p) g with the Tait density rho(p) = rho0 (1 + p / B)^(1/gamma), B = rho0
    c0^2 / gamma, and p = 0 at the surface H:
        p = B [(1 + (1 - 1/gamma) rho0 g (H - y) / B)^(gamma / (gamma - 1)) - 1].
    It lies above rho0 g (H - y) by about (rho0 g (H - y))^2 / (2 rho0 c0^2), 0.5 % of
    rho0 g H at the bed for c0 = 10 sqrt(g H): the floor of the incompressible
    reference, which no refinement in dx removes. (Compressed so, the column's level
    drops by about 2e-5 H from that of p = rho0 g (H - y); this leaves it out.)"""
    stiffness = rho0 * c0 ** 2 / gamma
    head = rho0 * gravity * (depth - np.asarray(y, dtype=float))
    return stiffness * ((1.0 + (1.0 - 1.0 / gamma) * head / stiffness)
                        ** (gamma / (gamma - 1.0)) - 1.0)
