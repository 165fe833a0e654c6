"""Potential theory of a rectangular tank moved horizontally from rest, at the tank's
elevation probes: the linear modal solution (pysph_f.theory.linear_sloshing) and its
second order (pysph_f.theory.second_order_sloshing) driven by the tank's acceleration
history, the horizontal force on the tank, and the steady linear amplitude under a
sway without its ramp (the scale of the sloshing errors, pysph_f.metrics.sloshing).

    theory = TankTheory(breadth, depth, gravity, rho0, acceleration, probes,
                        forcing_period, sway_amplitude)
    zeta = theory.elevations(times, order=2)["eta_left"]

It takes numbers and a function of time only, so that a scene, post-processing (from
the numbers a run records) and a test build the same theory.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .linear_sloshing import LinearSloshing, ModalResponse
from .second_order_sloshing import SecondOrderSloshing


@dataclass(frozen=True)
class TankTheory:
    """breadth L, still-water depth h [m], gravity g, fluid density rho0;
    acceleration(t): the tank's horizontal acceleration [m/s^2] at the times t (an
    array); probes: elevation probe name -> x from the left wall [m]; forcing_period and
    sway_amplitude: the sway X = A sin(2 pi t / T) whose steady response scales the
    errors."""

    breadth: float
    depth: float
    gravity: float
    rho0: float
    acceleration: Callable[[np.ndarray], np.ndarray]
    probes: dict[str, float]
    forcing_period: float
    sway_amplitude: float

    @property
    def linear(self) -> LinearSloshing:
        return LinearSloshing(self.breadth, self.depth, self.gravity, self.rho0)

    def response(self, times: np.ndarray) -> tuple[LinearSloshing, ModalResponse]:
        """The linear modal solution driven from rest by the tank's acceleration."""
        theory = self.linear
        return theory, theory.modal_response(np.asarray(times, dtype=float), self.acceleration)

    def elevations(self, times: np.ndarray, order: int = 1) -> dict[str, np.ndarray]:
        """Free-surface elevation above the still level at every probe (name -> series):
        linear theory (order 1), or linear theory plus the second-order even modes that
        the linear solution drives (order 2)."""
        if order not in (1, 2):
            raise ValueError(f"order must be 1 or 2, got {order!r}")
        theory, response = self.response(times)
        names, xs = zip(*self.probes.items())
        zeta = theory.elevation(response, np.array(xs))
        if order == 2:
            second = SecondOrderSloshing(theory)
            zeta = zeta + second.elevation(second.response(response), np.array(xs))
        return {name: zeta[:, k] for k, name in enumerate(names)}

    def force(self, times: np.ndarray) -> np.ndarray:
        """Linear horizontal force of the fluid on the tank [N/m]: -M a plus the
        sloshing modes' part."""
        theory, response = self.response(times)
        return theory.horizontal_force_on_tank(response)

    def steady_amplitudes(self) -> dict[str, float]:
        """Steady-state amplitude of the linear elevation at every probe under the sway
        without its ramp [m] (probe name -> amplitude)."""
        theory = self.linear
        period, amplitude = self.forcing_period, self.sway_amplitude
        beta, rate = theory.steady_modal_state(amplitude, period)
        times = np.linspace(0.0, period, 401)
        omega = 2.0 * math.pi / period
        response = theory.modal_response(
            times, lambda t: -amplitude * omega**2 * np.sin(omega * t),
            initial_beta=beta, initial_rate=rate)
        names, xs = zip(*self.probes.items())
        zeta = theory.elevation(response, np.array(xs))
        return {name: float(np.abs(zeta[:, k]).max()) for k, name in enumerate(names)}
