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

Beyond leading order the exact linear wave decays slower (10.7 % at Re = 250, 5.3 % at
1000; pysph_f.theory.standing_wave), which a run must be held to before the rest is
put down to it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np

from ..core.particles import ParticleSet
from ..core.probes import Probe
from ..core.scheme import Scheme
from ..core.solver import Domain
from ..errors import CaseError
from ..metrics.wave_decay import measured_viscosity
from ..theory.standing_wave import dispersion_omega, kinetic_energy_ratio, viscous_decay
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
        return dispersion_omega(self.wavenumber, self.depth, self.gravity)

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
        """s of the linearised Navier-Stokes wave, amplitude ~ exp(s t) [1/s]
        (pysph_f.theory.standing_wave.viscous_decay)."""
        return viscous_decay(self.wavenumber, self.depth, self.gravity, self.omega, viscosity)

    def kinetic_energy_ratio(self, t: np.ndarray, viscosity: float) -> np.ndarray:
        """The analytic E_k(t) / E_k(0) of viscosity nu."""
        return kinetic_energy_ratio(t, viscosity, self.wavenumber, self.omega)

    def measured_viscosity(self, times: np.ndarray, kinetic: np.ndarray) -> dict:
        """The viscosity read from the decay of the kinetic energy's peaks
        (pysph_f.metrics.wave_decay)."""
        return measured_viscosity(times, kinetic, self.wavenumber)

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
