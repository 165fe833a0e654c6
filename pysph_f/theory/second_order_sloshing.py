"""Second-order sloshing in a 2D rectangular tank moved horizontally: the symmetric (even-mode)
response that the quadratic free-surface terms drive from the linear solution.

Reference: the Stokes-type expansion of the free-surface conditions about z = 0, as in
Faltinsen (1974), "A nonlinear theory of sloshing in rectangular tanks", J. Ship Res. 18:224,
and Faltinsen & Timokha (2009), *Sloshing*, ch. 8, written here for any tank acceleration
history and solved mode by mode in time. tests/unit/test_second_order_sloshing.py holds it to the
deep-water standing wave of Penney & Price (1952) and to closed-form steady responses.

Set-up, as in pysph_f.theory.linear_sloshing: tank-frame xi in [0, L] from the left wall, z up from
the still level, relative potential phi, tank acceleration a(t) (first order). In the tank
frame the exact free-surface conditions at z = zeta are
    zeta_t + phi_xi zeta_xi = phi_z,
    phi_t + (phi_xi^2 + phi_z^2) / 2 + g zeta + a (xi - L/2) = C(t).
Expanded about z = 0, the second-order parts (phi2, zeta2) obey the linear conditions with
forcing by the first-order fields:
    zeta2_t - phi2_z = zeta1 phi1_zz - phi1_xi zeta1_xi = -(zeta1 phi1_xi)_xi,
    phi2_t + g zeta2 = -(phi1_xi^2 + phi1_z^2) / 2 - zeta1 phi1_zt       (+ C2(t)),
where phi1_zz = -phi1_xixi (Laplace) turned the kinematic forcing into a derivative (the
series of phi1_zz alone does not converge at the walls; phi1_xi vanishes there). The a-term
does not depend on z, so it has no second-order part, and the forcing has zero mean over the
breadth, so the mean level stays put. The first-order fields are antisymmetric about the
centre (odd modes), their products symmetric: only the even modes n = 2, 4, ... respond.

Modal form. With zeta2 = sum_m b_m cos(k_m xi), phi2 = sum_m R_m cos(k_m xi) cosh(k_m (z + h))
/ cosh(k_m h) and projections on cos(k_m xi),
    b_m' = k_m tanh(k_m h) R_m + F_m(t),    R_m' + g b_m = G_m(t),
    F_m = -(2 k_m / L) int_0^L zeta1 phi1_xi sin(k_m xi) dxi,
    G_m = (2 / L) int_0^L [-(phi1_xi^2 + phi1_z^2) / 2 - zeta1 phi1_zt] cos(k_m xi) dxi,
so that b_m'' + omega_m^2 b_m = k_m tanh(k_m h) G_m + F_m'. It is solved as b_m = c_m' + d_m
with c_m'' + omega_m^2 c_m = F_m and d_m'' + omega_m^2 d_m = k_m tanh(k_m h) G_m, exactly on
each interval for the cubic through the samples (pysph_f.theory.linear_sloshing._propagate): F_m is
never differentiated numerically. At z = 0 the first-order fields are, from the linear modal
amplitudes beta_n (odd n), zeta1 = sum beta_n cos, phi1_z = sum beta_n' cos, phi1_zt =
sum beta_n'' cos and phi1_xi = -sum (beta_n' / tanh(k_n h)) sin(k_n xi). The integrals are
midpoint sums, exact for the trigonometric products of the retained modes.

The second-order horizontal force on the tank is zero (symmetric pressures), so the linear
force is correct to second order.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pysph_f.theory.linear_sloshing import (LinearSloshing, ModalResponse, _propagate,
                                            modal_state, tank_positions)

DEFAULT_EVEN_MODES = 50
"""Even modes kept at second order (n = 2 ... 100). The forcing of mode n falls with n like
the first-order amplitudes' products; the wall elevation changes by under 1e-4 of its largest
value from 25 to 50 modes in the sloshing-linear case."""


@dataclass(frozen=True, eq=False)
class SecondOrderResponse:
    """Second-order amplitudes b_m of cos(k_m xi) [m] and their rates, at each time (rows)
    and even mode (columns)."""

    times: np.ndarray
    mode_numbers: np.ndarray
    b: np.ndarray
    b_rate: np.ndarray


@dataclass(frozen=True)
class SecondOrderSloshing:
    """The second-order (even-mode) sloshing response of the tank of `linear` (see the
    module docstring)."""

    linear: LinearSloshing
    n_modes: int = DEFAULT_EVEN_MODES

    def __post_init__(self):
        if isinstance(self.n_modes, bool) or int(self.n_modes) != self.n_modes \
                or self.n_modes < 1:
            raise ValueError(f"n_modes must be an integer >= 1, got {self.n_modes!r}")

    @property
    def mode_numbers(self) -> np.ndarray:
        """The even mode numbers 2, 4, ..., 2 n_modes."""
        return 2.0 * np.arange(1, int(self.n_modes) + 1)

    @property
    def wavenumbers(self) -> np.ndarray:
        return self.mode_numbers * np.pi / self.linear.breadth

    @property
    def frequencies(self) -> np.ndarray:
        k = self.wavenumbers
        return np.sqrt(self.linear.gravity * k * np.tanh(k * self.linear.depth))

    def forcing(self, first: ModalResponse) -> tuple[np.ndarray, np.ndarray]:
        """(F_m, G_m) at the times of a first-order response: the kinematic and dynamic
        forcing of the even modes, shape (n_times, n_modes) each."""
        if first.beta.shape[1] != int(self.linear.n_modes):
            raise ValueError(f"the first-order response has {first.beta.shape[1]} modes, "
                             f"its tank keeps {int(self.linear.n_modes)}")
        breadth = self.linear.breadth
        k_odd, k_even = self.linear.wavenumbers, self.wavenumbers
        # midpoints exact for cos(j pi xi / L), j below twice their number
        n_points = 2 * int(self.linear.n_modes) + 2 * int(self.n_modes) + 2
        xi = (np.arange(n_points) + 0.5) * breadth / n_points
        weight = 2.0 / n_points              # (2 / L) times the midpoint width L / n
        cos_odd, sin_odd = np.cos(np.outer(k_odd, xi)), np.sin(np.outer(k_odd, xi))
        zeta = first.beta @ cos_odd
        phi_z = first.beta_rate @ cos_odd
        phi_zt = first.beta_acceleration @ cos_odd
        phi_xi = -(first.beta_rate / np.tanh(k_odd * self.linear.depth)) @ sin_odd
        kinematic = -(zeta * phi_xi) @ (weight * k_even[:, None] * np.sin(np.outer(k_even, xi))).T
        dynamic = (-0.5 * (phi_xi ** 2 + phi_z ** 2) - zeta * phi_zt) \
            @ (weight * np.cos(np.outer(k_even, xi))).T
        return kinematic, dynamic

    def response(self, first: ModalResponse, *, initial_b=None,
                 initial_rate=None) -> SecondOrderResponse:
        """Integrate the even modes over the times of `first`, from rest unless
        `initial_b` / `initial_rate` give b_m and b_m' at the first time."""
        kinematic, dynamic = self.forcing(first)
        omega = self.frequencies
        k = self.wavenumbers
        b0 = self._initial_state("initial_b", initial_b)
        rate0 = self._initial_state("initial_rate", initial_rate)
        ones = np.ones_like(omega)
        c, c_rate = _propagate(first.times, kinematic, omega, ones,
                               np.zeros_like(omega), np.zeros_like(omega))
        # b = c' + d: d carries the initial state, less the kinematic forcing's jump
        d, d_rate = _propagate(first.times, k * np.tanh(k * self.linear.depth) * dynamic,
                               omega, ones, b0, rate0 - kinematic[0])
        c_acceleration = kinematic - omega ** 2 * c
        return SecondOrderResponse(times=first.times, mode_numbers=self.mode_numbers,
                                   b=c_rate + d, b_rate=c_acceleration + d_rate)

    def elevation(self, response: SecondOrderResponse, xi) -> np.ndarray:
        """Second-order elevation zeta2(xi, t) [m]: shape (n_times,) for scalar xi,
        (n_times, n_xi) for a 1-D array."""
        if response.b.shape[1] != int(self.n_modes):
            raise ValueError(f"response has {response.b.shape[1]} modes, this theory keeps "
                             f"{int(self.n_modes)}")
        positions = tank_positions(xi, self.linear.breadth)
        zeta = response.b @ np.cos(np.outer(self.wavenumbers, np.atleast_1d(positions)))
        return zeta[:, 0] if positions.ndim == 0 else zeta

    def _initial_state(self, name: str, value) -> np.ndarray:
        return modal_state(name, value, int(self.n_modes), "even")
