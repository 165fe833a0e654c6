"""The natural cubic spline (C2, zero curvature at both ends), as the core evaluates it
for tabulated motion (fortran/core/sph_motion.f90): prescribed motions and hull
offsets use it wherever a table must give smooth velocities and accelerations."""

from __future__ import annotations

import numpy as np


def natural_spline_curvature(t: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Second derivatives at the knots of the natural cubic spline through (t, q),
    by the Thomas algorithm as in the core (q may have trailing dimensions)."""
    n = len(t)
    curvature = np.zeros_like(q, dtype=float)
    if n < 3:
        return curvature
    upper = np.zeros(n)
    rhs = np.zeros_like(q, dtype=float)
    for j in range(1, n - 1):
        left, right = t[j] - t[j - 1], t[j + 1] - t[j]
        pivot = 2 * (left + right) - left * upper[j - 1]
        upper[j] = right / pivot
        rhs[j] = (6 * ((q[j + 1] - q[j]) / right - (q[j] - q[j - 1]) / left)
                  - left * rhs[j - 1]) / pivot
    for j in range(n - 2, 0, -1):
        curvature[j] = rhs[j] - upper[j] * curvature[j + 1]
    return curvature


def natural_spline(knots: np.ndarray, values: np.ndarray, curvature: np.ndarray,
                   t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Value, first and second derivative at ``t`` (flat) of the spline through
    (knots, values) with the knots' ``curvature``; values may have one trailing
    dimension. Outside the knots the end segments are continued."""
    k = np.clip(np.searchsorted(knots, t, side="right") - 1, 0, len(knots) - 2)
    span = knots[k + 1] - knots[k]
    b = (t - knots[k]) / span
    a = 1 - b
    if values.ndim > 1:
        a, b, span = a[:, None], b[:, None], span[:, None]
    q = a * values[k] + b * values[k + 1] \
        + ((a**3 - a) * curvature[k] + (b**3 - b) * curvature[k + 1]) * span**2 / 6
    dq = (values[k + 1] - values[k]) / span - (3 * a * a - 1) / 6 * span * curvature[k] \
        + (3 * b * b - 1) / 6 * span * curvature[k + 1]
    ddq = a * curvature[k] + b * curvature[k + 1]
    return q, dq, ddq
