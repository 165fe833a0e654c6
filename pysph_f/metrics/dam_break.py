"""Measures of a dam break from its probe series, in the conventions of the
experiments (cases/reference): the front Z = x / L against T = t sqrt(2 g / L) and the
residual column height of Martin & Moyce (1952), the front's error against a
reference, and the wall pressure's impact time and its difference from a measured
history (Buchner 2002) after a running mean."""

from __future__ import annotations

import math

import numpy as np

from .signals import moving_average

#: the running mean over which P1 is read, in t sqrt(g/H) (the figures, the bench, the
#: key results): the acoustic ringing of a weakly compressible run is no impact load
P1_LOW_PASS = 0.05


def front_series(times: np.ndarray, front: np.ndarray, column_length: float,
                 gravity: float) -> tuple[np.ndarray, np.ndarray]:
    """(T, Z) in the Martin & Moyce convention: Z = x / L, T = t sqrt(2 g / L), L the
    column's length along the bed."""
    return times * math.sqrt(2 * gravity / column_length), front / column_length


def residual_height_series(times: np.ndarray, height: np.ndarray, column_length: float,
                           column_height: float, gravity: float
                           ) -> tuple[np.ndarray, np.ndarray]:
    """(tau, H) in Martin & Moyce's Table 6 convention: tau = t sqrt(g / a), H = eta /
    (n^2 a) with a the column's length and n^2 a its initial height."""
    return times * math.sqrt(gravity / column_length), height / column_height


def front_error(T: np.ndarray, Z: np.ndarray, reference: np.ndarray, z_max: float = 3.5) -> float:
    """RMS relative difference in Z at the reference times, where Z_ref <= z_max."""
    T_ref, Z_ref = reference[:, 0], reference[:, 1]
    keep = (Z_ref <= z_max) & (T_ref <= T.max())
    Z_sim = np.interp(T_ref[keep], T, Z)
    return float(np.sqrt(np.mean(((Z_sim - Z_ref[keep]) / Z_ref[keep]) ** 2)))


def impact_time(t_star: np.ndarray, p_star: np.ndarray, threshold: float = 0.2) -> float:
    """First time p* exceeds the threshold, linearly interpolated; NaN if never."""
    above = np.nonzero(p_star > threshold)[0]
    if len(above) == 0:
        return math.nan
    k = above[0]
    if k == 0:
        return float(t_star[0])
    fraction = (threshold - p_star[k - 1]) / (p_star[k] - p_star[k - 1])
    return float(t_star[k - 1] + fraction * (t_star[k] - t_star[k - 1]))


def pressure_metrics(t_star: np.ndarray, p_star: np.ndarray, reference: np.ndarray,
                     window: float = 0.05, span: tuple[float, float] = (2.3, 6.5)) -> dict:
    """Impact time against the experiment's and the mean absolute difference in p*
    over ``span``, the simulated signal low-passed by a centred running mean over
    ``window`` in t sqrt(g/H) and read at the reference's sample times."""
    order = np.argsort(reference[:, 0], kind="stable")
    t_ref, p_ref = reference[order, 0], reference[order, 1]
    smooth = moving_average(t_star, p_star, window)
    inside = (t_ref >= span[0]) & (t_ref <= span[1]) & (t_ref <= t_star.max())
    mad = float(np.mean(np.abs(np.interp(t_ref[inside], t_star, smooth) - p_ref[inside])))
    t_impact = impact_time(t_star, smooth)
    t_impact_ref = impact_time(t_ref, p_ref)
    return {"impact_time": t_impact, "impact_time_reference": t_impact_ref,
            "impact_delay": t_impact - t_impact_ref, "mean_abs_difference": mad,
            "peak": float(np.max(smooth)), "window": window}
