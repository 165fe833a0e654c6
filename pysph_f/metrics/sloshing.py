"""Errors of a sloshing tank's probe series against potential theory
(pysph_f.theory.sloshing_tank), and the period and damping of a free oscillation.

Elevations are scaled by the steady linear amplitude at the same probe, the force by
its own RMS; ``probes`` maps probe names to series sampled at ``times``.
"""

from __future__ import annotations

import math

import numpy as np

from ..theory.sloshing_tank import TankTheory
from .signals import fit_damped_oscillation, moving_average


def elevation_errors(theory: TankTheory, times: np.ndarray, probes: dict[str, np.ndarray],
                     order: int = 1, zeroed: bool = False) -> dict[str, float]:
    """RMS over the samples of (probe - h - theory), over the probe's steady linear
    amplitude, for every elevation probe of the theory in ``probes``; theory of the given
    order. With ``zeroed``, each probe is read from its own value at the first sample
    instead of from h, as a wave gauge is zeroed on the still water before a test: the
    settled surface's offset as the probe sees it (a fraction of dx) drops out, a drift
    of the level during the run does not."""
    expected = theory.elevations(times, order)
    amplitudes = theory.steady_amplitudes()
    errors = {}
    for name in expected:
        if name not in probes:
            continue
        still = probes[name][0] if zeroed else theory.depth
        difference = probes[name] - still - expected[name]
        errors[name] = float(np.sqrt(np.mean(difference ** 2)) / amplitudes[name])
    return errors


def antisymmetric_error(theory: TankTheory, times: np.ndarray,
                        probes: dict[str, np.ndarray]) -> float:
    """The same for the antisymmetric part of the two wall probes, (eta_left -
    eta_right) / 2, against linear theory at the left one. A horizontal motion drives
    the odd modes, antisymmetric about the centre; the first non-linear response, the
    even modes at second order, is symmetric and drops out of this part."""
    linear = theory.elevations(times)["eta_left"]
    odd = 0.5 * (probes["eta_left"] - probes["eta_right"])
    return float(np.sqrt(np.mean((odd - linear) ** 2)) / theory.steady_amplitudes()["eta_left"])


def symmetric_error(theory: TankTheory, times: np.ndarray, probes: dict[str, np.ndarray],
                    zeroed: bool = False) -> float:
    """The same for the symmetric part of the two wall probes, (eta_left + eta_right) / 2
    - h (or less its first value, ``zeroed``), against the second-order even modes
    alone: the first non-linear response, with the linear one (odd modes) out of it."""
    first, second = (theory.elevations(times, order)["eta_left"] for order in (1, 2))
    even = 0.5 * (probes["eta_left"] + probes["eta_right"])
    even = even - (even[0] if zeroed else theory.depth)
    return float(np.sqrt(np.mean((even - (second - first)) ** 2))
                 / theory.steady_amplitudes()["eta_left"])


def force_error(theory: TankTheory, times: np.ndarray, force_x: np.ndarray,
                window: float | None = None) -> float:
    """RMS of (force - linear force) over the RMS of the linear force, both smoothed by a
    centred running mean over ``window`` (default T/20: the acoustic ringing of a weakly
    compressible run is no sloshing load)."""
    window = theory.forcing_period / 20.0 if window is None else window
    linear = theory.force(times)
    difference = moving_average(times, force_x - linear, window)
    return float(np.sqrt(np.mean(difference**2)
                         / np.mean(moving_average(times, linear, window) ** 2)))


def free_decay(times: np.ndarray, elevation: np.ndarray, depth: float,
               natural_period: float) -> dict:
    """Period and damping of a free oscillation (a tank released from a tilted surface)
    from an elevation probe, by a least-squares fit of a decaying cosine about a level
    that may drift (the settled water's level moves by a fraction of a millimetre, which
    biases periods read from crossings of the still level): the period against the
    natural period T1 of linear theory, and the share of the amplitude lost per period."""
    eta = np.asarray(elevation) - depth
    fit = fit_damped_oscillation(times, eta, 2.0 * math.pi / natural_period)
    period = 2.0 * math.pi / fit["omega"]
    return {"period": period, "natural_period": natural_period,
            "period_error": period / natural_period - 1.0,
            "periods_measured": float((times[-1] - times[0]) / period),
            "damping_per_period": float(1.0 - math.exp(-fit["lam"] * period)),
            "amplitude": fit["amplitude"], "fit_rms": fit["rms_residual"]}
