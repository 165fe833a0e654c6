"""The Taylor-Green vortex in a periodic square box of side L, exactly:

    u = -U exp(b t) cos(2 pi x / L) sin(2 pi y / L),
    v =  U exp(b t) sin(2 pi x / L) cos(2 pi y / L),
    p = -rho U^2 exp(2 b t) (cos(4 pi x / L) + cos(4 pi y / L)) / 4,
    b = -8 pi^2 nu / L^2,

so the largest speed decays as exp(b t) and the kinetic energy as exp(2 b t)
(the analytic decay tabulated in the refdata's taylor_green_vortex_decay_analytic.csv)."""

from __future__ import annotations

import math

import numpy as np


def decay_rate(viscosity: float, side: float) -> float:
    """b = -8 pi^2 nu / L^2 [1/s]."""
    return -8.0 * math.pi**2 * viscosity / side**2


def speed_ratio(t, viscosity: float, side: float) -> np.ndarray:
    """The largest speed over U: exp(b t)."""
    return np.exp(decay_rate(viscosity, side) * np.asarray(t, dtype=float))


def energy_ratio(t, viscosity: float, side: float) -> np.ndarray:
    """The kinetic energy over its initial value: exp(2 b t)."""
    return np.exp(2.0 * decay_rate(viscosity, side) * np.asarray(t, dtype=float))


def velocity(x, y, t: float, side: float, speed: float,
             viscosity: float) -> tuple[np.ndarray, np.ndarray]:
    """The exact (u, v) [m/s] at the points (x, y) at time t, U = ``speed``."""
    k = 2.0 * math.pi / side
    amplitude = speed * float(speed_ratio(t, viscosity, side))
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    return (-amplitude * np.cos(k * x) * np.sin(k * y),
            amplitude * np.sin(k * x) * np.cos(k * y))
