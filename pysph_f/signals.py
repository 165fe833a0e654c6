"""Operations on sampled time series (probe signals) shared by the scenes' comparisons."""

from __future__ import annotations

import numpy as np


def moving_average(t: np.ndarray, values: np.ndarray, window: float) -> np.ndarray:
    """Centred running mean over a time window (samples need not be uniform)."""
    cumulative = np.concatenate([[0.0], np.cumsum(values)])
    lo = np.searchsorted(t, t - 0.5 * window, side="left")
    hi = np.searchsorted(t, t + 0.5 * window, side="right")
    return (cumulative[hi] - cumulative[lo]) / (hi - lo)


def crossings(t: np.ndarray, values: np.ndarray, level: float = 0.0,
              rising: bool = True) -> np.ndarray:
    """Times at which ``values`` crosses ``level`` upwards (or downwards), by linear
    interpolation between samples."""
    above = values - level
    if rising:
        k = np.flatnonzero((above[:-1] < 0) & (above[1:] >= 0))
    else:
        k = np.flatnonzero((above[:-1] > 0) & (above[1:] <= 0))
    fraction = above[k] / (above[k] - above[k + 1])
    return t[k] + fraction * (t[k + 1] - t[k])


def extrema_between_crossings(t: np.ndarray, values: np.ndarray, level: float = 0.0):
    """(times, values) of the largest |values - level| between successive crossings of
    the level, each refined by a parabola through its sample and the two beside it:
    the half-period peaks and troughs of an oscillation."""
    above = values - level
    sign_change = np.flatnonzero(np.sign(above[:-1]) != np.sign(above[1:])) + 1
    times, peaks = [], []
    for lo, hi in zip(sign_change[:-1], sign_change[1:]):
        k = lo + int(np.argmax(np.abs(above[lo:hi])))
        if 0 < k < len(t) - 1:
            y0, y1, y2 = above[k - 1:k + 2]
            curvature = y0 - 2 * y1 + y2
            shift = 0.5 * (y0 - y2) / curvature if curvature != 0 else 0.0
            shift = float(np.clip(shift, -1.0, 1.0))
            step = 0.5 * (t[k + 1] - t[k - 1])
            times.append(t[k] + shift * step)
            peaks.append(y1 - 0.25 * (y0 - y2) * shift)
        else:
            times.append(t[k])
            peaks.append(above[k])
    return np.array(times), np.array(peaks) + level
