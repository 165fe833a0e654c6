"""A square patch of fluid set in rigid rotation, without gravity or walls: the classic
test of tensile instability at a free surface (Colagrossi 2005, thesis section 3.4;
Le Touze et al. 2013, Prog. Oceanogr., section 4).

The patch, of side L, starts in rigid rotation u = omega y, v = -omega x about its
centre, under the pressure field p0 that keeps the flow incompressible at t = 0 (a
series, pysph_f.theory.rotating_square). The pressure is negative inside (the centrifugal
pull is held by tension), which is where standard SPH breaks up: particles clump and
voids open in the middle. The corners are flung out into four arms.

Reference (exact): p0 at the centre, -0.1473 rho omega^2 L^2;
the centre is a stagnation point and, since reversing the rotation is a mirror image
of the square, the centre pressure is even in time: it leaves p0 only at second order
in omega t. The kinetic energy and the angular momentum of the inviscid incompressible
flow are conserved.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np

from ..core.particles import FLUID, ParticleSet
from ..core.probes import Probe
from ..core.scheme import Scheme
from ..core.solver import Domain
from ..errors import CaseError
from ..geometry.lattice import block, block_particles
from ..metrics.voids import interior_voids
from ..theory.rotating_square import rotating_square_pressure
from . import checks
from .base import Scene


@dataclass
class RotatingPatch(Scene):
    """A square of fluid in rigid rotation, free on all sides, without gravity.

    side            L, side of the square [m]
    omega           angular velocity [rad/s], clockwise (u = omega y, v = -omega x)
    resolution      L / dx, particles along a side
    t_end_omega     end time of the standard run, in units of 1 / omega
    scheme          numerical scheme
    """

    name: ClassVar[str] = "rotating-patch"
    description: ClassVar[str] = ("square patch in rigid rotation, no gravity (Colagrossi "
                                  "2005): tensile instability, centre pressure")

    side: float = 1.0
    omega: float = 1.0
    resolution: int = 50
    t_end_omega: float = 2.0
    scheme: Scheme = field(default_factory=Scheme)

    #: no gravity: the patch is held together by its own pressure field alone
    gravity: ClassVar[float] = 0.0

    def __post_init__(self):
        checks.scheme("scheme", self.scheme)
        self.side = checks.length("side", self.side)
        self.omega = checks.number("omega", self.omega, 1e-6, 1e6, positive=True,
                                   unit="rad/s")
        self.resolution = checks.resolution("resolution", self.resolution, 8, "L/dx")
        self.t_end_omega = checks.duration("t_end_omega", self.t_end_omega)
        if self.resolution < 2 * self.scheme.support_factor * self.scheme.h_ratio:
            raise CaseError("resolution", f"{self.resolution} is too coarse: the patch is "
                                          f"narrower than two kernel supports")

    @property
    def dx(self) -> float:
        return self.side / self.resolution

    @property
    def reference_speed(self) -> float:
        """omega L: above the corners' initial omega L / sqrt(2), for the arms that the
        corners are flung into."""
        return self.omega * self.side

    @property
    def time_scale(self) -> float:
        """1 / omega: times are reported as t omega."""
        return 1.0 / self.omega

    @property
    def default_t_end(self) -> float:
        return self.t_end_omega * self.time_scale

    @property
    def pressure_scale(self) -> float:
        """rho omega^2 L^2 [Pa]: pressures are reported as p / (rho omega^2 L^2)."""
        return self.scheme.rho0 * self.omega**2 * self.side**2

    @property
    def centre_pressure(self) -> float:
        """The exact p0 at the centre [Pa]."""
        half = np.array([0.5 * self.side])
        return float(rotating_square_pressure(half, half, self.side, self.scheme.rho0,
                                              self.omega)[0])

    def estimated_particles(self) -> float:
        return block_particles(self.side, self.side, self.dx)

    def particles(self) -> ParticleSet:
        half = 0.5 * self.side
        x, y = block(-half, -half, self.side, self.side, self.dx)
        rho0, c0, gamma = self.scheme.rho0, self.c0, self.scheme.gamma
        p = rotating_square_pressure(x + half, y + half, self.side, rho0, self.omega)
        # the Tait density of p0, so that the core's pressure is p0 at t = 0
        rho = rho0 * (1.0 + gamma * p / (rho0 * c0**2)) ** (1.0 / gamma)
        return ParticleSet(x=x, y=y, u=self.omega * y, v=-self.omega * x, rho=rho, p=p,
                           m=rho * self.dx**2, kind=np.full(len(x), FLUID))

    def domain(self) -> Domain:
        """A box of 5 L around the patch: the arms reach about 1.2 L from the centre by
        t omega = 3; a particle thrown further is a failure the run reports."""
        reach = 2.5 * self.side
        return Domain(lo=(-reach, -reach), hi=(reach, reach))

    def probes(self) -> list[Probe]:
        return [Probe.pressure("p_centre", 0.0, 0.0), *Probe.energies()]

    def highlights(self) -> dict:
        return {"p0 at the centre / (rho omega^2 L^2)": round(self.centre_pressure
                                                             / self.pressure_scale, 5)}

    def recorded_values(self) -> dict:
        return {**super().recorded_values(), "side": self.side, "resolution": self.resolution,
                "pressure_scale": self.pressure_scale, "centre_pressure": self.centre_pressure}

    def summary(self) -> dict:
        return {**super().summary(), "centre_pressure_exact": self.centre_pressure,
                "pressure_scale": self.pressure_scale}

    # --- comparison with the exact solution ---------------------------------

    @staticmethod
    def angular_momentum(particles: ParticleSet) -> float:
        """Sum of m (x v - y u) over the fluid about the origin [kg m^2/s per m]."""
        fluid = particles.fluid
        return float(np.sum(particles.m[fluid] * (particles.x[fluid] * particles.v[fluid]
                                                  - particles.y[fluid] * particles.u[fluid])))

    def interior_voids(self, particles: ParticleSet) -> int:
        """Empty 2 dx x 2 dx cells within the inner half of the patch's extent
        (pysph_f.metrics.voids): tensile instability opens such holes."""
        fluid = particles.fluid
        return interior_voids(particles.x[fluid], particles.y[fluid], self.dx, self.side)
