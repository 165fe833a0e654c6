"""Linear sloshing in a 2D rectangular tank moved horizontally: natural frequencies, the modal
response to any tank acceleration history, the free-surface elevation and the fluid force.

Reference: Faltinsen & Timokha (2009), *Sloshing*, Cambridge University Press, ch. 4-5;
Faltinsen (1978), J. Ship Res. 22:193-202. The tests compare it with
cases/reference/sloshing_linear_natural_frequencies.csv and with closed-form solutions; the
SPH sloshing cases compare their wall probes with it.

Set-up. Tank of breadth L, still-water depth h, gravity g, fluid density rho, per unit width.
The tank moves horizontally by x_T(t), acceleration a(t) = x_T''(t). Tank-frame coordinates:
xi in [0, L] from the LEFT wall, z up from the still-water level (bottom at z = -h).

Modal equations. In the tank frame the relative velocity potential phi satisfies Laplace's
equation, phi_xi = 0 on the walls, phi_z = 0 on the bottom and, linearised at z = 0,
    zeta_t = phi_z,    phi_t + g zeta + a(t) (xi - L/2) = 0,
where a (xi - L/2) is the potential of the inertial body force -a (zero mean over the breadth,
so the mean level does not move). With k_n = n pi / L and omega_n^2 = g k_n tanh(k_n h),
    phi = sum_n R_n(t) cos(k_n xi) cosh(k_n (z + h)) / cosh(k_n h),
    zeta = sum_n beta_n(t) cos(k_n xi).
The kinematic condition gives beta_n' = k_n tanh(k_n h) R_n; the dynamic one, projected on
cos(k_n xi), R_n' + g beta_n + c_n a = 0 with c_n = (2/L) int_0^L (xi - L/2) cos(k_n xi) dxi
= -4 L / (n^2 pi^2) for odd n and 0 for even n. Eliminating R_n:
    beta_n'' + omega_n^2 beta_n = Q_n a(t),    Q_n = -omega_n^2 c_n / g
                                                   = 4 L omega_n^2 / (g n^2 pi^2),  n odd.
Only odd modes are forced; they are the ones kept here (n = 1, 3, ..., 2 n_modes - 1).

Horizontal force. The fluid's horizontal momentum per unit width in the inertial frame is
    P = M x_T' + rho int int phi_xi dA,    M = rho L h,
(the first term exact by mass conservation, the second over the mean domain to first order),
and int int phi_xi dA = int_{-h}^0 [phi(L, z) - phi(0, z)] dz = -2 sum_odd R_n tanh(k_n h) / k_n
= -2 sum_odd beta_n' / k_n^2. Gravity is vertical and the free-surface pressure is zero, so
only the tank pushes the fluid horizontally: the force on the fluid is
dP/dt = M a - 2 rho sum_odd beta_n'' / k_n^2, and the force of the fluid ON THE TANK is
    F_x = -M a + 2 rho sum_odd beta_n'' / k_n^2.
The same follows from the linear wall pressure p = -rho phi_t - rho a (xi - L/2) - rho g z over
the mean wetted walls, F_x = int_{-h}^0 [p(L, z) - p(0, z)] dz: the a-term gives -M a and the
phi_t-term 2 rho sum R_n' tanh(k_n h) / k_n = 2 rho sum beta_n'' / k_n^2. The hydrostatic head
of zeta is inside p (p = rho g zeta at z = 0); the strip between z = 0 and zeta adds
rho g zeta^2 / 2 per wall, second order. tests/unit/test_linear_sloshing.py checks this by
quadrature of the wall pressures. The vertical force on the tank is -M g to linear order
(phi_t has zero mean over the bottom and over the surface).

Truncation (mode-acceleration, or static, correction). The modes above the retained ones follow
a smooth forcing quasi-statically, beta_n = (Q_n / omega_n^2) a, and that static part summed
over ALL odd modes is the tilted plane -(a / g) (xi - L/2). So
    zeta = -(a / g) (xi - L/2) + sum_retained (beta_n - (Q_n / omega_n^2) a) cos(k_n xi).
The plain modal sum converges at the walls only like 1/n_modes (the cosine series of the
plane); the corrected one like 1/n_modes^2. The force needs no correction (quasi-static modes
have beta_n'' = 0).

Time integration. Over each interval between samples, a(t) is the cubic through the four
nearest samples, and the modal equations are solved exactly there (free oscillation plus the
polynomial particular solution p / omega^2 - p'' / omega^4). The only error is the O(dt^4)
interpolation of a(t): the scheme is unconditionally stable, has no phase error for any
omega dt, and does not drift over long runs.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

DEFAULT_MODES = 100
"""Odd modes kept by default (n = 1 ... 199). With the static correction the truncation error
of the wall elevation is about 5e-6 (sigma / omega_1)^2 of the quasi-static tilt a L / (2 g)
(h/L = 0.05 ... 1), i.e. below 3e-5 for forcing up to twice the first natural frequency; 40
modes would give 6 times more."""

CALLABLE_SUBSTEPS = 4
"""Sub-intervals per output interval on which a callable acceleration is sampled."""

RESONANCE_TOLERANCE = 1e-10
"""Relative distance |omega_n^2 - sigma^2| / sigma^2 below which a forcing is at resonance."""


def _check_positive(name: str, value: float) -> float:
    value = float(value)
    if not np.isfinite(value) or value <= 0.0:
        raise ValueError(f"{name} must be a positive finite number, got {value!r}")
    return value


def _check_positive_array(name: str, value) -> np.ndarray:
    values = np.asarray(value, dtype=float)
    if not np.all(np.isfinite(values)) or np.any(values <= 0.0):
        raise ValueError(f"{name} must be positive finite numbers, got {value!r}")
    return values


def _mode_numbers(n) -> np.ndarray:
    modes = np.asarray(n)
    if modes.size == 0 or not np.all(np.isfinite(modes)):
        raise ValueError(f"n must be finite mode numbers, got {n!r}")
    if np.any(modes < 1) or np.any(modes != np.round(modes)):
        raise ValueError(f"n must be integers >= 1, got {n!r}")
    return modes.astype(float)


def natural_frequency(n, breadth, depth, gravity=9.81):
    """omega_n = sqrt(g k_n tanh(k_n h)), k_n = n pi / L [rad/s]; n, breadth, depth and
    gravity may be scalars or arrays that broadcast together."""
    breadth = _check_positive_array("breadth", breadth)
    depth = _check_positive_array("depth", depth)
    gravity = _check_positive_array("gravity", gravity)
    wavenumber = _mode_numbers(n) * np.pi / breadth
    omega = np.sqrt(gravity * wavenumber * np.tanh(wavenumber * depth))
    return float(omega) if omega.ndim == 0 else omega


def natural_period(n, breadth, depth, gravity=9.81):
    """T_n = 2 pi / omega_n [s], with the arguments of natural_frequency."""
    return 2.0 * np.pi / natural_frequency(n, breadth, depth, gravity)


@dataclass(frozen=True, eq=False)
class ModalResponse:
    """Modal amplitudes of the odd modes at each time (rows) and mode (columns).

    beta is the free-surface amplitude of cos(k_n xi) [m], beta_rate and beta_acceleration its
    first and second time derivatives; acceleration is the tank acceleration a(t) [m/s^2] at
    the same times, needed by the static correction and the force."""

    times: np.ndarray
    mode_numbers: np.ndarray
    beta: np.ndarray
    beta_rate: np.ndarray
    beta_acceleration: np.ndarray
    acceleration: np.ndarray


@dataclass(frozen=True)
class LinearSloshing:
    """Linear potential-flow sloshing of a 2D rectangular tank forced horizontally (see the
    module docstring for the equations). SI units; forces per unit width [N/m]."""

    breadth: float
    depth: float
    gravity: float = 9.81
    rho: float = 1000.0
    n_modes: int = DEFAULT_MODES

    def __post_init__(self):
        for name in ("breadth", "depth", "gravity", "rho"):
            _check_positive(name, getattr(self, name))
        if isinstance(self.n_modes, bool) or int(self.n_modes) != self.n_modes \
                or self.n_modes < 1:
            raise ValueError(f"n_modes must be an integer >= 1, got {self.n_modes!r}")

    # ----- tank and mode properties -------------------------------------------------------

    @property
    def fluid_mass(self) -> float:
        """M = rho L h, the fluid mass per unit width [kg/m]."""
        return self.rho * self.breadth * self.depth

    @property
    def mode_numbers(self) -> np.ndarray:
        """The retained (odd) mode numbers 1, 3, ..., 2 n_modes - 1."""
        return 2.0 * np.arange(int(self.n_modes)) + 1.0

    @property
    def wavenumbers(self) -> np.ndarray:
        """k_n = n pi / L of the retained modes [1/m]."""
        return self.mode_numbers * np.pi / self.breadth

    @property
    def frequencies(self) -> np.ndarray:
        """omega_n of the retained modes [rad/s]."""
        return natural_frequency(self.mode_numbers, self.breadth, self.depth, self.gravity)

    @property
    def static_gains(self) -> np.ndarray:
        """Q_n / omega_n^2 = 4 L / (g n^2 pi^2): quasi-static beta_n per unit a [s^2]."""
        return 4.0 * self.breadth / (self.gravity * (self.mode_numbers * np.pi) ** 2)

    @property
    def forcing_coefficients(self) -> np.ndarray:
        """Q_n = 4 L omega_n^2 / (g n^2 pi^2) in beta_n'' + omega_n^2 beta_n = Q_n a [-]."""
        return self.static_gains * self.frequencies ** 2

    # ----- time response ------------------------------------------------------------------

    def modal_response(self, times, acceleration: Callable | np.ndarray, *,
                       initial_beta=None, initial_rate=None,
                       substeps: int | None = None) -> ModalResponse:
        """Integrate the modal equations over `times` for a tank acceleration history.

        `acceleration` is a callable a(t), vectorised over numpy arrays, or the samples of
        a(t) at `times`. The fluid starts at rest (beta = beta' = 0 at times[0]) unless
        `initial_beta` / `initial_rate` give the odd-mode amplitudes and rates there. A
        callable is sampled on each interval of `times` split into `substeps` (default
        CALLABLE_SUBSTEPS) equal parts; samples are used as given (substeps must then be 1
        or None). The error is that of the piecewise-cubic interpolation of a(t), about
        0.02 (sigma dt)^4 relative for a harmonic a(t) of frequency sigma sampled every dt."""
        times = np.asarray(times, dtype=float)
        if times.ndim != 1 or times.size < 2:
            raise ValueError("times must be a 1-D array of at least two instants")
        if not np.all(np.isfinite(times)) or np.any(np.diff(times) <= 0.0):
            raise ValueError("times must be finite and strictly increasing")

        if callable(acceleration):
            substeps = CALLABLE_SUBSTEPS if substeps is None else substeps
            if isinstance(substeps, bool) or int(substeps) != substeps or substeps < 1:
                raise ValueError(f"substeps must be an integer >= 1, got {substeps!r}")
            substeps = int(substeps)
            fractions = np.arange(substeps) / substeps
            fine_times = np.append(
                (times[:-1, None] + np.diff(times)[:, None] * fractions).ravel(), times[-1])
            fine_acceleration = _evaluate(acceleration, fine_times)
        else:
            if substeps not in (None, 1):
                raise ValueError("substeps applies to a callable acceleration only; "
                                 "sampled accelerations are used as given")
            substeps = 1
            fine_times = times
            fine_acceleration = np.asarray(acceleration, dtype=float)
            if fine_acceleration.shape != times.shape:
                raise ValueError(f"acceleration samples have shape {fine_acceleration.shape}, "
                                 f"times have shape {times.shape}")
            if not np.all(np.isfinite(fine_acceleration)):
                raise ValueError("acceleration samples must be finite")

        beta0 = self._initial_state("initial_beta", initial_beta)
        rate0 = self._initial_state("initial_rate", initial_rate)
        omega = self.frequencies
        beta, rate = _propagate(fine_times, fine_acceleration, omega,
                                self.forcing_coefficients, beta0, rate0, keep_every=substeps)
        samples = fine_acceleration[::substeps]
        beta_acceleration = self.forcing_coefficients * samples[:, None] - omega ** 2 * beta
        return ModalResponse(times=times, mode_numbers=self.mode_numbers, beta=beta,
                             beta_rate=rate, beta_acceleration=beta_acceleration,
                             acceleration=samples)

    def steady_modal_state(self, amplitude: float, period: float, time: float = 0.0):
        """(beta, beta') of the steady harmonic response to x_T = A sin(2 pi t / period) at
        `time`: beta_n = -Q_n A sigma^2 sin(sigma t) / (omega_n^2 - sigma^2). Use it as the
        initial state of modal_response to start on the steady solution."""
        sigma = self._forcing_frequency(amplitude, period)
        gain = -self.forcing_coefficients * amplitude * sigma ** 2 \
            / (self.frequencies ** 2 - sigma ** 2)
        return gain * np.sin(sigma * time), gain * sigma * np.cos(sigma * time)

    # ----- outputs ------------------------------------------------------------------------

    def elevation(self, response: ModalResponse, xi, *, static_correction: bool = True):
        """Free-surface elevation zeta(xi, t) [m] at tank-frame positions xi (0 = left wall):
        shape (n_times,) for scalar xi, (n_times, n_xi) for a 1-D array. With
        static_correction (default) the quasi-static part of all the modes beyond the
        retained ones is included exactly; without it, the plain truncated modal sum."""
        self._check_response(response)
        positions = tank_positions(xi, self.breadth)
        shapes = np.cos(np.multiply.outer(np.atleast_1d(positions), self.wavenumbers))
        beta = response.beta
        if static_correction:
            beta = beta - response.acceleration[:, None] * self.static_gains
        zeta = beta @ shapes.T
        if static_correction:
            zeta -= np.multiply.outer(response.acceleration,
                                      np.atleast_1d(positions) - 0.5 * self.breadth) \
                / self.gravity
        return zeta[:, 0] if positions.ndim == 0 else zeta

    def horizontal_force_on_tank(self, response: ModalResponse) -> np.ndarray:
        """F_x(t) = -M a + 2 rho sum_odd beta_n'' / k_n^2 [N/m], the horizontal force of the
        fluid on the tank (positive to the right; derivation in the module docstring)."""
        self._check_response(response)
        sloshing = 2.0 * self.rho * response.beta_acceleration @ (1.0 / self.wavenumbers ** 2)
        return -self.fluid_mass * response.acceleration + sloshing

    def vertical_force_on_tank(self, response: ModalResponse) -> np.ndarray:
        """F_z(t) = -M g [N/m]: the fluid's weight, unchanged by horizontal sloshing to first
        order."""
        self._check_response(response)
        return np.full(response.times.shape, -self.fluid_mass * self.gravity)

    def steady_wall_amplitude(self, amplitude: float, period: float) -> float:
        """Signed amplitude Z [m] of the steady elevation zeta(0, t) = Z sin(sigma t) at the
        left wall for x_T = A sin(sigma t), sigma = 2 pi / period (Faltinsen & Timokha 2009):
            Z = -(4 L A sigma^2 / (pi^2 g)) sum_odd omega_n^2 / (n^2 (omega_n^2 - sigma^2)).
        The sum is split as pi^2/8 (exact) + sigma^2 sum 1/(n^2 (omega_n^2 - sigma^2)), which
        converges like n^-3. Z < 0 below the first resonance (the wall rises when the tank
        decelerates); the right wall has -Z."""
        sigma = self._forcing_frequency(amplitude, period)
        n = self.mode_numbers
        series = np.pi ** 2 / 8.0 \
            + sigma ** 2 * np.sum(1.0 / (n ** 2 * (self.frequencies ** 2 - sigma ** 2)))
        return float(-4.0 * self.breadth * amplitude * sigma ** 2 / (np.pi ** 2 * self.gravity)
                     * series)

    # ----- checks -------------------------------------------------------------------------

    def _forcing_frequency(self, amplitude: float, period: float) -> float:
        if not np.isfinite(float(amplitude)):
            raise ValueError(f"amplitude must be finite, got {amplitude!r}")
        sigma = 2.0 * np.pi / _check_positive("period", period)
        omega = self.frequencies
        near = np.abs(omega ** 2 - sigma ** 2) <= RESONANCE_TOLERANCE * sigma ** 2
        if np.any(near):
            mode = int(self.mode_numbers[np.argmax(near)])
            raise ValueError(f"period {period!r} is the natural period of mode n = {mode}: "
                             "the linear steady response is unbounded")
        if sigma >= omega[-1]:
            raise ValueError(f"period {period!r} is not longer than the natural period of the "
                             f"highest retained mode ({2.0 * np.pi / omega[-1]:.6g} s); "
                             "raise n_modes")
        return sigma

    def _initial_state(self, name: str, value) -> np.ndarray:
        return modal_state(name, value, int(self.n_modes), "odd")

    def _check_response(self, response: ModalResponse):
        if response.beta.shape[1] != int(self.n_modes):
            raise ValueError(f"response has {response.beta.shape[1]} modes, this tank "
                             f"keeps {int(self.n_modes)}")


def tank_positions(xi, breadth: float) -> np.ndarray:
    """xi as an array, checked: a scalar or a 1-D array of tank-frame positions in
    [0, breadth] (to 1e-12 of the breadth)."""
    positions = np.asarray(xi, dtype=float)
    if positions.ndim > 1:
        raise ValueError("xi must be a scalar or a 1-D array")
    tolerance = 1e-12 * breadth
    if not np.all(np.isfinite(positions)) or np.any(positions < -tolerance) \
            or np.any(positions > breadth + tolerance):
        raise ValueError(f"xi must lie in [0, breadth] = [0, {breadth}], got {xi!r}")
    return positions


def modal_state(name: str, value, n_modes: int, parity: str) -> np.ndarray:
    """An initial modal state (one value per retained mode, of the given parity), or
    zeros for None."""
    if value is None:
        return np.zeros(n_modes)
    state = np.asarray(value, dtype=float)
    if state.shape != (n_modes,) or not np.all(np.isfinite(state)):
        raise ValueError(f"{name} must hold {n_modes} finite values, one per {parity} "
                         f"mode, got shape {state.shape}")
    return state


def _evaluate(acceleration: Callable, times: np.ndarray) -> np.ndarray:
    """a(t) from a vectorised callable; a constant (scalar) result is broadcast."""
    values = np.asarray(acceleration(times), dtype=float)
    if values.ndim == 0:
        values = np.full(times.shape, float(values))
    if values.shape != times.shape:
        raise ValueError(f"acceleration(t) returned shape {values.shape} for times of shape "
                         f"{times.shape}; it must be vectorised")
    if not np.all(np.isfinite(values)):
        raise ValueError("acceleration(t) returned non-finite values")
    return values


def _interval_derivatives(times: np.ndarray, samples: np.ndarray, start: int, stop: int):
    """Step and derivatives (slope, curvature at both ends, third derivative) on intervals
    start..stop-1 of the cubic through the four samples nearest each (fewer if fewer).
    samples has one row per time and one column per forced series; each derivative comes
    back as (intervals, columns)."""
    n_nodes = min(4, times.size)
    intervals = np.arange(start, stop)
    first = np.clip(intervals - 1, 0, times.size - n_nodes)
    nodes = first[:, None] + np.arange(n_nodes)
    step = times[intervals + 1] - times[intervals]
    local = (times[nodes] - times[intervals, None]) / step[:, None]
    vandermonde = local[:, :, None] ** np.arange(n_nodes)
    scaled = np.zeros((intervals.size, 4, samples.shape[1]))
    scaled[:, :n_nodes] = np.linalg.solve(vandermonde, samples[nodes])
    step = step[:, None]
    c1, c2, c3 = scaled[:, 1] / step, scaled[:, 2] / step ** 2, scaled[:, 3] / step ** 3
    slope_start, slope_end = c1, c1 + step * (2.0 * c2 + 3.0 * c3 * step)
    curvature_start, curvature_end = 2.0 * c2, 2.0 * c2 + 6.0 * c3 * step
    return step, slope_start, slope_end, curvature_start, curvature_end, 6.0 * c3


def _propagate(times, samples, omega, forcing, beta0, rate0, keep_every=1):
    """Exact solution of beta'' + omega^2 beta = forcing f(t), f a piecewise cubic through
    `samples`, from (beta0, rate0) at times[0]; returns beta and beta' at every
    keep_every-th time. samples is one series (shape (n_times,), shared by every mode, as
    the tank acceleration is) or one per mode (shape (n_times, n_modes))."""
    samples = samples[:, None] if samples.ndim == 1 else samples
    n_modes = omega.size
    n_intervals = times.size - 1
    n_kept = n_intervals // keep_every + 1
    beta = np.empty((n_kept, n_modes))
    rate = np.empty((n_kept, n_modes))
    beta[0], rate[0] = beta0, rate0
    state, state_rate = beta0.copy(), rate0.copy()
    omega2, omega4 = omega ** 2, omega ** 4
    chunk = max(64, 2 ** 19 // n_modes)
    for start in range(0, n_intervals, chunk):
        stop = min(start + chunk, n_intervals)
        step, slope0, slope1, curv0, curv1, jerk = _interval_derivatives(
            times, samples, start, stop)
        # particular solution x_p = Q (p / omega^2 - p'' / omega^4) at both ends
        part0 = forcing * (samples[start:stop] / omega2 - curv0 / omega4)
        part_rate0 = forcing * (slope0 / omega2 - jerk / omega4)
        part1 = forcing * (samples[start + 1:stop + 1] / omega2 - curv1 / omega4)
        part_rate1 = forcing * (slope1 / omega2 - jerk / omega4)
        phase = omega * step
        cosine, sine = np.cos(phase), np.sin(phase)
        for local, interval in enumerate(range(start, stop)):
            free = state - part0[local]
            free_rate = (state_rate - part_rate0[local]) / omega
            state = part1[local] + free * cosine[local] + free_rate * sine[local]
            state_rate = part_rate1[local] \
                + omega * (free_rate * cosine[local] - free * sine[local])
            if (interval + 1) % keep_every == 0:
                beta[(interval + 1) // keep_every] = state
                rate[(interval + 1) // keep_every] = state_rate
    return beta, rate
