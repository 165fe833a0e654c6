"""Operations on sampled time series (probe signals) shared by the scenes' comparisons."""

from __future__ import annotations

import numpy as np


def moving_average(t: np.ndarray, values: np.ndarray, window: float) -> np.ndarray:
    """Centred running mean over a time window (samples need not be uniform)."""
    cumulative = np.concatenate([[0.0], np.cumsum(values)])
    lo = np.searchsorted(t, t - 0.5 * window, side="left")
    hi = np.searchsorted(t, t + 0.5 * window, side="right")
    return (cumulative[hi] - cumulative[lo]) / (hi - lo)


def fit_damped_oscillation(t: np.ndarray, values: np.ndarray, omega_guess: float,
                           rounds: int = 4, points: int = 21) -> dict:
    """Least-squares fit of c + d t + exp(-lam t) (a cos(omega t) + b sin(omega t)): the
    frequency and decay rate of an oscillation about a level that may drift (a settling
    mean level biases crossing-based periods). For each (omega, lam) on a grid the rest
    is linear; the grid is refined ``rounds`` times around the best point, from omega in
    [0.8, 1.2] omega_guess and lam in [0, 0.2] omega_guess. Returns omega, lam, the
    amplitude sqrt(a^2 + b^2) and the RMS of the residual."""
    t = np.asarray(t, dtype=float) - t[0]
    values = np.asarray(values, dtype=float)

    def solve(omega, lam):
        envelope = np.exp(-lam * t)
        basis = np.column_stack([np.ones_like(t), t, envelope * np.cos(omega * t),
                                 envelope * np.sin(omega * t)])
        coefficients, *_ = np.linalg.lstsq(basis, values, rcond=None)
        residual = values - basis @ coefficients
        return float(np.sum(residual**2)), coefficients

    omega_span = (0.8 * omega_guess, 1.2 * omega_guess)
    lam_span = (0.0, 0.2 * omega_guess)
    best = None
    for _ in range(rounds):
        for omega in np.linspace(*omega_span, points):
            for lam in np.linspace(*lam_span, points):
                cost, coefficients = solve(omega, lam)
                if best is None or cost < best[0]:
                    best = (cost, omega, lam, coefficients)
        _, omega, lam, _ = best
        d_omega = (omega_span[1] - omega_span[0]) / (points - 1)
        d_lam = (lam_span[1] - lam_span[0]) / (points - 1)
        omega_span = (omega - d_omega, omega + d_omega)
        lam_span = (max(0.0, lam - d_lam), lam + d_lam)
    cost, omega, lam, coefficients = best
    return {"omega": float(omega), "lam": float(lam),
            "amplitude": float(np.hypot(coefficients[2], coefficients[3])),
            "rms_residual": float(np.sqrt(cost / len(t)))}
