"""The Taylor-Green vortex in a periodic box: the decay of a viscous flow with an exact
solution, and the test of how long the particle lattice survives a flow that stretches
it.

its speed decaying as exp(b t), b = -8 pi^2 nu / L^2 = -8 pi^2 U / (L Re)
(pysph_f.theory.taylor_green). The stagnation points
stretch the Lagrangian lattice exponentially (rate 2 pi U / L): without shifting it
breaks into lines along the outflow axes within t U / L of about 0.2, and on the
stretched lattice the SPH divergence is biased, so the particles' volume sum shrinks
and the mean pressure climbs (by a drift that falls steeply with h/dx: the lattice
quadrature error; validation/viscous_flows/taylor_green.py).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np

from ..core.particles import FLUID, ParticleSet
from ..core.probes import Probe
from ..core.scheme import Scheme
from ..core.solver import Domain
from ..geometry.lattice import block, block_particles
from ..theory import taylor_green as exact
from . import checks
from .base import Scene


@dataclass
class TaylorGreen(Scene):
    """The Taylor-Green vortex in a periodic square box of side L.

    side           L [m]
    speed          U, the initial largest speed [m/s]
    resolution     L / dx, particles along a side
    t_end_scaled   end time of the standard run, in units of L / U
    scheme         numerical scheme (its viscosity is the physical one: Re = U L / nu)
    """

    name: ClassVar[str] = "taylor-green"
    description: ClassVar[str] = ("Taylor-Green vortex, periodic box: the decay of its speed "
                                  "and energy against the exact solution")

    side: float = 1.0
    speed: float = 1.0
    resolution: int = 50
    t_end_scaled: float = 1.0
    scheme: Scheme = field(default_factory=Scheme)

    #: no gravity: a periodic box has no up
    gravity: ClassVar[float] = 0.0

    def __post_init__(self):
        checks.scheme("scheme", self.scheme)
        self.side = checks.length("side", self.side)
        self.speed = checks.number("speed", self.speed, 1e-6, 1e3, positive=True, unit="m/s")
        self.resolution = checks.resolution("resolution", self.resolution, 8, "L/dx")
        self.t_end_scaled = checks.duration("t_end_scaled", self.t_end_scaled)

    @property
    def dx(self) -> float:
        return self.side / self.resolution

    @property
    def reference_speed(self) -> float:
        return self.speed

    @property
    def time_scale(self) -> float:
        """L / U: times are reported as t U / L."""
        return self.side / self.speed

    @property
    def default_t_end(self) -> float:
        return self.t_end_scaled * self.time_scale

    @property
    def reynolds(self) -> float:
        """Re = U L / nu of the scheme's viscosity (inf without one)."""
        nu = self.scheme.viscosity
        return self.speed * self.side / nu if nu > 0 else math.inf

    @property
    def decay_rate(self) -> float:
        """b = -8 pi^2 nu / L^2 [1/s]."""
        return exact.decay_rate(self.scheme.viscosity, self.side)

    def exact_speed_ratio(self, t) -> np.ndarray:
        """The largest speed over U: exp(b t)."""
        return exact.speed_ratio(t, self.scheme.viscosity, self.side)

    def exact_energy_ratio(self, t) -> np.ndarray:
        """The kinetic energy over its initial value: exp(2 b t)."""
        return exact.energy_ratio(t, self.scheme.viscosity, self.side)

    def estimated_particles(self) -> float:
        return block_particles(self.side, self.side, self.dx)

    def particles(self) -> ParticleSet:
        k = 2.0 * math.pi / self.side
        x, y = block(0.0, 0.0, self.side, self.side, self.dx)
        rho0, c0, gamma = self.scheme.rho0, self.c0, self.scheme.gamma
        p = -0.25 * rho0 * self.speed**2 * (np.cos(2 * k * x) + np.cos(2 * k * y))
        # the Tait density of p, so that the core's pressure is p at t = 0
        rho = rho0 * (1.0 + gamma * p / (rho0 * c0**2)) ** (1.0 / gamma)
        return ParticleSet(x=x, y=y, u=-self.speed * np.cos(k * x) * np.sin(k * y),
                           v=self.speed * np.sin(k * x) * np.cos(k * y), rho=rho, p=p,
                           m=rho * self.dx**2, kind=np.full(len(x), FLUID))

    def domain(self) -> Domain:
        return Domain(lo=(0.0, 0.0), hi=(self.side, self.side), periodic=(True, True))

    def probes(self) -> list[Probe]:
        return [*Probe.energies(), *Probe.dissipation()]

    def highlights(self) -> dict:
        return {"Re": round(self.reynolds, 1) if math.isfinite(self.reynolds) else "inf"}

    # --- comparison with the exact solution ---------------------------------

    @staticmethod
    def energy_and_speed(particles: ParticleSet) -> tuple[float, float]:
        """The fluid's kinetic energy [J/m] and its largest speed [m/s]."""
        fluid = particles.fluid
        m, u, v = particles.m[fluid], particles.u[fluid], particles.v[fluid]
        return 0.5 * float(np.sum(m * (u * u + v * v))), float(np.sqrt(np.max(u * u + v * v)))

    def exact_velocity(self, x, y, t: float) -> tuple[np.ndarray, np.ndarray]:
        """The exact (u, v) [m/s] at the points (x, y) at time t."""
        return exact.velocity(x, y, t, self.side, self.speed, self.scheme.viscosity)

    def velocity_error(self, particles: ParticleSet, t: float) -> float:
        """The mass-weighted L2 norm of the velocity's difference from the exact field at
        the particles' positions, over the exact field's: a norm of the whole field, in
        which amplitude and shape errors add instead of cancelling as they can in the
        kinetic energy."""
        fluid = particles.fluid
        m = particles.m[fluid]
        u_exact, v_exact = self.exact_velocity(particles.x[fluid], particles.y[fluid], t)
        difference = (particles.u[fluid] - u_exact) ** 2 + (particles.v[fluid] - v_exact) ** 2
        return float(np.sqrt(np.sum(m * difference) / np.sum(m * (u_exact**2 + v_exact**2))))

    def errors(self, particles: ParticleSet, t: float, initial: ParticleSet) -> dict:
        """At time t: the kinetic energy and the largest speed over their exact decay
        from the initial state ``initial`` (whose lattice samples the speed's maximum
        only to O(dx^2)), minus 1; the velocity field's relative L2 error
        (:meth:`velocity_error`); the mean pressure over rho U^2 (exactly 0); and the
        particles' volume sum over L^2, minus 1 (exactly 0)."""
        energy, speed = self.energy_and_speed(particles)
        energy0, speed0 = self.energy_and_speed(initial)
        fluid = particles.fluid
        m = particles.m[fluid]
        return {"energy": energy / energy0 / float(self.exact_energy_ratio(t)) - 1.0,
                "velocity": self.velocity_error(particles, t),
                "speed": speed / speed0 / float(self.exact_speed_ratio(t)) - 1.0,
                "mean_pressure": float(np.mean(particles.p[fluid]))
                / (self.scheme.rho0 * self.speed**2),
                "volume": float(np.sum(m / particles.rho[fluid])) / self.side**2 - 1.0}
