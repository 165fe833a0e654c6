"""The pressure of a square of fluid in rigid rotation, free on all sides (Colagrossi
2005, thesis section 3.4): the field that keeps the flow incompressible at t = 0, the
solution of laplacian(p) = 2 rho omega^2 with p = 0 on the square's sides, as the series

    p0(x, y) = -32 rho omega^2 L^2 / pi^4
               * sum over odd m, n of sin(m pi x* / L) sin(n pi y* / L) / (m n (m^2 + n^2))

with x*, y* measured from the square's lower-left corner; at the centre -0.1473 rho
omega^2 L^2."""

from __future__ import annotations

import numpy as np

#: odd series terms kept in each direction: the tail is below 1e-7 of the centre value
SERIES_TERMS = 200


def rotating_square_pressure(x_star: np.ndarray, y_star: np.ndarray, side: float,
                             rho: float, omega: float) -> np.ndarray:
    """p0 of the rotating square [Pa] at (x*, y*), measured from its lower-left corner."""
    odd = 2 * np.arange(SERIES_TERMS) + 1
    sx = np.sin(np.pi * np.outer(x_star, odd) / side)     # (points, m)
    sy = np.sin(np.pi * np.outer(y_star, odd) / side)     # (points, n)
    weight = 1.0 / (odd[:, None] * odd[None, :] * (odd[:, None] ** 2 + odd[None, :] ** 2))
    total = np.einsum("pm,mn,pn->p", sx, weight, sy)
    return -32.0 * rho * omega**2 * side**2 / np.pi**4 * total
