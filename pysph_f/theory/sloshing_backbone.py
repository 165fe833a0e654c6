"""How the frequency of a free standing wave in a tank depends on its amplitude: the
third-order result of Tadjbakhsh & Keller (1960), "Standing surface waves of finite
amplitude", J. Fluid Mech. 8:442,

    omega = omega_1 (1 + (k a)^2 w(kh)),
    w = (9 s^-4 - 12 s^-2 - 3 - 2 s^2) / 64,   s = tanh(k h),

for the first mode of a tank of breadth L (k = pi / L), a the amplitude of its surface
at the walls. In deep water w = -1/8, the standing wave of Penney & Price (1952); w
changes sign at kh = 1.058 (h / L = 0.3368): below it the frequency rises with the
amplitude (a hard spring: a forced tank's response peaks below T1), above it falls (a
soft spring). Faltinsen's multimodal theory of the forced tank puts the same change at
h / L = 0.3374.
"""

from __future__ import annotations

import math

import numpy as np


def frequency_coefficient(kh) -> np.ndarray:
    """w(kh) of omega = omega_1 (1 + (k a)^2 w)."""
    s = np.tanh(np.asarray(kh, dtype=float))
    return (9.0 / s**4 - 12.0 / s**2 - 3.0 - 2.0 * s**2) / 64.0


def critical_filling() -> float:
    """h / L where w = 0 (bisection on kh = pi h / L)."""
    lo, hi = 0.5, 2.0              # w > 0 at kh = 0.5, < 0 at 2
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        if frequency_coefficient(mid) > 0:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi) / math.pi


def period_shift(filling, amplitude_over_breadth, reference_over_breadth=0.0) -> np.ndarray:
    """T(a) / T(a_ref) - 1 of the first mode at h / L = filling, for surface amplitudes
    a and a_ref at the walls given as fractions of the breadth (to third order)."""
    kh = math.pi * np.asarray(filling, dtype=float)
    w = frequency_coefficient(kh)
    ka = math.pi * np.asarray(amplitude_over_breadth, dtype=float)
    ka_ref = math.pi * np.asarray(reference_over_breadth, dtype=float)
    return (1.0 + ka_ref**2 * w) / (1.0 + ka**2 * w) - 1.0
