"""A linear standing wave of wavenumber k in water of depth H, decaying under a
kinematic viscosity nu (Lamb 1932, sections 348 and 349).

To leading order in 1/Re the kinetic energy goes as

    E_k(t) / E_k(0) = exp(-4 nu k^2 t) (1 + cos(2 omega t)) / 2,   omega^2 = g k tanh(k H).

Beyond it, the amplitude goes as exp(s t), s the root near i omega of the linearised
Navier-Stokes dispersion relation of a clean surface, (s + 2 nu k^2)^2 + g k tanh(k H)
= 4 nu^2 k^3 sqrt(k^2 + s / nu) (the deep-water form, the bed's effect being of order
exp(-2 k H), 0.2 % at k H = pi). Its decay is 2 nu k^2 (1 - (nu k^2 / (2 omega))^(1/2)
+ ...): at Re = 250 the exact linear wave decays 10.7 % slower than exp(-4 nu k^2 t),
at Re = 1000 5.3 % slower.
"""

from __future__ import annotations

import cmath
import math

import numpy as np


def dispersion_omega(wavenumber: float, depth: float, gravity: float) -> float:
    """omega from the linear dispersion relation omega^2 = g k tanh(k H) [rad/s]."""
    return math.sqrt(gravity * wavenumber * math.tanh(wavenumber * depth))


def viscous_decay(wavenumber: float, depth: float, gravity: float, omega: float,
                  viscosity: float) -> complex:
    """s of the linearised Navier-Stokes wave, amplitude ~ exp(s t) [1/s]: the root
    near i omega - 2 nu k^2 of the dispersion relation above, by Newton's method (a
    derivative by complex step; converged to 1e-12)."""
    k, nu = wavenumber, viscosity
    restoring = gravity * k * math.tanh(k * depth)

    def residual(s: complex) -> complex:
        return (s + 2 * nu * k * k) ** 2 + restoring \
            - 4 * nu * nu * k**3 * cmath.sqrt(k * k + s / nu)

    s = complex(-2 * nu * k * k, omega)
    if nu == 0:
        return s
    for _ in range(100):
        step = 1e-7 * abs(s)
        slope = (residual(s + step) - residual(s - step)) / (2 * step)
        update = residual(s) / slope
        s -= update
        if abs(update) < 1e-12 * abs(s):
            return s
    raise ArithmeticError("the dispersion relation's root did not converge")


def kinetic_energy_ratio(t: np.ndarray, viscosity: float, wavenumber: float,
                         omega: float) -> np.ndarray:
    """The leading-order E_k(t) / E_k(0) of viscosity nu."""
    t = np.asarray(t, dtype=float)
    return np.exp(-4.0 * viscosity * wavenumber**2 * t) * 0.5 * (1.0 + np.cos(2.0 * omega * t))
