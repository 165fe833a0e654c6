"""A linear standing wave in a closed tank, decaying under viscosity: the check of the
laminar viscous term at a free surface, and the measure of how far an "inviscid" run
is from the Euler equations.

The tank is one wavelength L long and H deep (k H = pi by default, H = L / 2), with
free-slip walls and bed. At t = 0 the surface is flat and the velocity is that of the
first antisymmetric-free mode at its largest, from the potential

    phi = -(eps H g / (2 omega)) cosh(k y) / cosh(k H) cos(k x),  eps = 2 A / H,

y from the bed, omega^2 = g k tanh(k H). Reference (analytic, Lamb 1932, section 348;
leading order in 1/Re, valid for Re >> 1 and small eps): the kinetic energy

    E_k(t) / E_k(0) = exp(-4 nu k^2 t) (1 + cos(2 omega t)) / 2,

so the viscosity a run has can be read from the decay of its energy peaks:
nu = -(d ln E_peak / dt) / (4 k^2). Re = H sqrt(g H) / nu. The set-up is that of
Antuono et al. (2010, CPC 181:532) and Colagrossi et al. (2013, PRE 87:023302).

Beyond leading order (Lamb 1932, section 349): the amplitude goes as exp(s t), s the
root near i omega of the linearised Navier-Stokes dispersion relation of a clean
surface, (s + 2 nu k^2)^2 + g k tanh(k H) = 4 nu^2 k^3 sqrt(k^2 + s / nu) (the deep-water
form, the bed's effect being of order exp(-2 k H), 0.2 % at k H = pi). Its decay is
2 nu k^2 (1 - (nu k^2 / (2 omega))^(1/2) + ...): at Re = 250 the exact linear wave
decays 10.7 % slower than exp(-4 nu k^2 t), at Re = 1000 5.3 % slower
(exact_linear_decay), which a run must be held to before the rest is put down to it.
"""

from __future__ import annotations

import cmath
import math
from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np

from ..core.particles import ParticleSet
from ..core.probes import Probe
from ..core.scheme import Scheme
from ..core.solver import Domain
from ..errors import CaseError
from . import checks
from .base import Scene
from .hydrostatic import HydrostaticTank


@dataclass
class StandingWave(Scene):
    """A standing wave of one wavelength in a closed tank, released at its largest
    velocity over a flat surface.

    wavelength     L, the tank's length [m]
    depth          H, the water depth [m] (default L / 2: k H = pi)
    steepness      eps = 2 A / H, A the wave's amplitude
    resolution     H / dx, particles across the depth
    gravity        g [m/s^2]
    t_end_periods  end time of the standard run, in wave periods
    scheme         numerical scheme (its viscosity is the physical one)
    """

    name: ClassVar[str] = "standing-wave"
    description: ClassVar[str] = ("standing wave kH = pi decaying under viscosity (Lamb 1932): "
                                  "the viscosity a run has, read from its energy")

    wavelength: float = 1.0
    depth: float | None = None
    steepness: float = 0.1
    resolution: int = 20
    gravity: float = 9.81
    t_end_periods: float = 5.0
    scheme: Scheme = field(default_factory=Scheme)

    def __post_init__(self):
        checks.scheme("scheme", self.scheme)
        self.wavelength = checks.length("wavelength", self.wavelength)
        if self.depth is None:
            self.depth = 0.5 * self.wavelength
        self.depth = checks.length("depth", self.depth)
        self.steepness = checks.number("steepness", self.steepness, 0.0, 0.5, positive=True)
        self.resolution = checks.resolution("resolution", self.resolution, 4, "H/dx")
        self.gravity = checks.gravity("gravity", self.gravity)
        self.t_end_periods = checks.duration("t_end_periods", self.t_end_periods)
        if self.wavelength / self.dx < 2 * self.scheme.support_factor * self.scheme.h_ratio:
            raise CaseError("resolution", "too coarse: the tank is shorter than two kernel "
                                          "supports")

    # --- the wave ------------------------------------------------------------

    @property
    def wavenumber(self) -> float:
        return 2.0 * math.pi / self.wavelength

    @property
    def omega(self) -> float:
        """omega from the linear dispersion relation omega^2 = g k tanh(k H) [rad/s]."""
        k = self.wavenumber
        return math.sqrt(self.gravity * k * math.tanh(k * self.depth))

    @property
    def period(self) -> float:
        return 2.0 * math.pi / self.omega

    @property
    def amplitude(self) -> float:
        """A = eps H / 2, the wave's amplitude [m]."""
        return 0.5 * self.steepness * self.depth

    def reynolds_of(self, viscosity: float) -> float:
        """Re = H sqrt(g H) / nu (inf for nu = 0); also nu of a given Re, the relation
        being its own inverse."""
        return self.depth * math.sqrt(self.gravity * self.depth) / viscosity \
            if viscosity > 0 else math.inf

    @property
    def reynolds(self) -> float:
        """Re of the scheme's viscosity."""
        return self.reynolds_of(self.scheme.viscosity)

    def velocity(self, x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """grad phi at t = 0, y from the bed [m/s]."""
        k, depth = self.wavenumber, self.depth
        scale = self.steepness * depth * self.gravity / (2.0 * self.omega) * k / np.cosh(k * depth)
        return (scale * np.sin(k * x) * np.cosh(k * y),
                -scale * np.cos(k * x) * np.sinh(k * y))

    def exact_linear_decay(self, viscosity: float) -> complex:
        """s of the linearised Navier-Stokes wave, amplitude ~ exp(s t) [1/s]: the root
        near i omega - 2 nu k^2 of the dispersion relation in the module's docstring,
        by Newton's method (a derivative by complex step; converged to 1e-12)."""
        k, nu = self.wavenumber, viscosity
        restoring = self.gravity * k * math.tanh(k * self.depth)

        def residual(s: complex) -> complex:
            return (s + 2 * nu * k * k) ** 2 + restoring \
                - 4 * nu * nu * k**3 * cmath.sqrt(k * k + s / nu)

        s = complex(-2 * nu * k * k, self.omega)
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

    def kinetic_energy_ratio(self, t: np.ndarray, viscosity: float) -> np.ndarray:
        """The analytic E_k(t) / E_k(0) of viscosity nu."""
        t = np.asarray(t, dtype=float)
        return np.exp(-4.0 * viscosity * self.wavenumber**2 * t) \
            * 0.5 * (1.0 + np.cos(2.0 * self.omega * t))

    def measured_viscosity(self, times: np.ndarray, kinetic: np.ndarray) -> dict:
        """The viscosity read from the decay of the kinetic energy's peaks (at t = n T / 2):
        each peak located by a parabola through log E_k at its three samples, the first
        left out (the start-up from the initial state), and
        nu = -(slope of ln E_peak) / (4 k^2) from a least-squares line through the rest.
        Also the peaks' mean spacing, as the period. Needs at least three peaks."""
        times, kinetic = np.asarray(times, dtype=float), np.asarray(kinetic, dtype=float)
        inner = np.flatnonzero((kinetic[1:-1] > kinetic[:-2]) & (kinetic[1:-1] >= kinetic[2:])) + 1
        peak_times, peak_logs = [], []
        for j in inner:
            below, top, above = np.log(kinetic[j - 1:j + 2])
            curvature = below - 2.0 * top + above
            offset = 0.5 * (below - above) / curvature if curvature < 0 else 0.0
            peak_times.append(times[j] + offset * (times[j + 1] - times[j]))
            peak_logs.append(top - 0.25 * (below - above) * offset)
        if len(peak_times) < 4:
            raise ValueError(f"{len(peak_times)} energy peaks: too few to read a decay "
                             f"(run at least 2 periods, sampled at T / 20 or finer)")
        slope = np.polyfit(peak_times[1:], peak_logs[1:], 1)[0]
        return {"viscosity": -slope / (4.0 * self.wavenumber**2),
                "period": 2.0 * float(np.mean(np.diff(peak_times))),
                "peaks": len(peak_times)}

    # --- the scene: the still tank of HydrostaticTank, set moving ------------------

    def _tank(self) -> HydrostaticTank:
        """The tank of still water the wave starts from: its geometry, particles and
        domain; walls 1.5 H high, above the crests (H + A) by far."""
        return HydrostaticTank(depth=self.depth, width=self.wavelength,
                               resolution=self.resolution, wall_height=1.5 * self.depth,
                               gravity=self.gravity, scheme=self.scheme)

    @property
    def dx(self) -> float:
        return self.depth / self.resolution

    @property
    def reference_speed(self) -> float:
        """sqrt(g H), the speed scale of gravity waves in the tank."""
        return self._tank().reference_speed

    @property
    def time_scale(self) -> float:
        """sqrt(H / g): times are reported as t sqrt(g / H)."""
        return self._tank().time_scale

    @property
    def default_t_end(self) -> float:
        return self.t_end_periods * self.period

    @property
    def default_probe_interval(self) -> float:
        """T / 80: each energy peak sampled finely enough for its parabola."""
        return self.period / 80.0

    def estimated_particles(self) -> float:
        return self._tank().estimated_particles()

    def particles(self) -> ParticleSet:
        particles = self._tank().particles()
        fluid = particles.fluid
        particles.u[fluid], particles.v[fluid] = self.velocity(particles.x[fluid],
                                                               particles.y[fluid])
        return particles

    def domain(self) -> Domain:
        return self._tank().domain()

    def probes(self) -> list[Probe]:
        return [*Probe.energies(), *Probe.dissipation()]

    def highlights(self) -> dict:
        return {"T": round(self.period, 5), "T sqrt(g/H)": round(self.period / self.time_scale, 5),
                "Re": round(self.reynolds, 1) if math.isfinite(self.reynolds) else "inf"}
