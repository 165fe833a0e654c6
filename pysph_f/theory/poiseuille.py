"""Plane Poiseuille flow between no-slip walls at y = 0 and y = L, started from rest by
a body force F along the channel: the steady parabola u = F / (2 nu) y (L - y) and the
start-up series of Morris, Fox & Zhu (1997), eq. 21,

    u(y, t) = F / (2 nu) y (L - y)
              - sum_n 4 F L^2 / (nu pi^3 (2n+1)^3) sin((2n+1) pi y / L)
                      exp(-(2n+1)^2 pi^2 nu t / L^2).
"""

from __future__ import annotations

import math

import numpy as np


def startup_velocity(y: np.ndarray, t: float, width: float, viscosity: float,
                     force: float, terms: int = 200) -> np.ndarray:
    """u(y, t) [m/s] of the channel of width L = ``width`` (t = inf: the parabola)."""
    y = np.asarray(y, dtype=float)
    u = force / (2.0 * viscosity) * y * (width - y)
    if math.isinf(t):
        return u
    for n in range(terms):
        k = 2 * n + 1
        u -= (4.0 * force * width**2 / (viscosity * math.pi**3 * k**3)
              * np.sin(k * math.pi * y / width)
              * math.exp(-k**2 * math.pi**2 * viscosity * t / width**2))
    return u
