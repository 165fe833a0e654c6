"""Still water in a rectangular tank: the exact solution is hydrostatic pressure.

Reference (exact): p = rho0 g (H - y), u = 0. The initial state is in exact
discrete-free equilibrium only in the continuum, so the test measures how far
the scheme drifts from it: pressure error, spurious velocities, particles leaking
through walls and settling of the free surface.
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
from ..geometry.lattice import block_particles, box_wall_particles, box_walls, fitted_block
from ..geometry.particle_sets import still_water, walls
from ..metrics import still_water as still_water_metrics
from ..theory.still_water import compressible_pressure
from . import checks
from .base import Scene


@dataclass
class HydrostaticTank(Scene):
    """Water of depth H at rest in a tank of the given width (walls on bed and sides).

    depth         water depth H [m]
    width         tank width [m]
    resolution    H / dx, particles across the depth
    wall_height   height of the side walls [m] (default 1.5 H)
    gravity       g [m/s^2]
    t_end_star    end time of the standard run, in units of sqrt(H / g)
    scheme        numerical scheme
    """

    name: ClassVar[str] = "hydrostatic"
    description: ClassVar[str] = ("still water in a tank, against the exact hydrostatic "
                                  "pressure (the core's acceptance case)")

    depth: float = 1.0
    width: float = 2.0
    resolution: int = 40
    wall_height: float | None = None
    gravity: float = 9.81
    t_end_star: float = 50.0
    scheme: Scheme = field(default_factory=Scheme)

    def __post_init__(self):
        checks.scheme("scheme", self.scheme)
        self.depth = checks.length("depth", self.depth)
        self.width = checks.length("width", self.width)
        if self.wall_height is None:
            self.wall_height = 1.5 * self.depth
        self.wall_height = checks.length("wall_height", self.wall_height)
        self.resolution = checks.resolution("resolution", self.resolution, 4, "H/dx")
        self.gravity = checks.gravity("gravity", self.gravity)
        self.t_end_star = checks.duration("t_end_star", self.t_end_star)
        if self.wall_height < self.depth:
            raise CaseError("wall_height", f"{self.wall_height} is below the water depth "
                                           f"{self.depth}: the fluid would be outside the tank")
        if self.width / self.dx < 2 * self.scheme.support_factor * self.scheme.h_ratio:
            raise CaseError("resolution", "too coarse: the tank is narrower than two kernel supports")

    def estimated_particles(self) -> float:
        return block_particles(self.width, self.depth, self.dx) \
            + box_wall_particles(self.width, self.wall_height, self.dx,
                                          self.scheme.wall_layers())

    @property
    def dx(self) -> float:
        return self.depth / self.resolution

    @property
    def reference_speed(self) -> float:
        """sqrt(g H), the speed scale of gravity waves in the tank."""
        return math.sqrt(self.gravity * self.depth)

    @property
    def time_scale(self) -> float:
        """sqrt(H / g): times are reported as t sqrt(g / H)."""
        return math.sqrt(self.depth / self.gravity)

    @property
    def default_t_end(self) -> float:
        return self.t_end_star * self.time_scale

    @property
    def default_probe_interval(self) -> float:
        return 0.1 * self.time_scale

    def particles(self) -> ParticleSet:
        dx, rho0 = self.dx, self.scheme.rho0
        # fitted: the side walls' gap is dx/2 whatever width / dx is
        x, y, cell_area = fitted_block(0.0, 0.0, self.width, self.depth, dx)
        fluid = still_water(x, y, self.depth, cell_area, rho0, self.c0, self.scheme.gamma,
                            self.gravity)
        tank = walls(*box_walls(0.0, 0.0, self.width, self.wall_height, dx,
                                self.scheme.wall_layers()), rho0)
        return ParticleSet.concatenate([fluid, tank])

    def domain(self) -> Domain:
        pad = (self.scheme.wall_layers() + 2) * self.dx
        return Domain(lo=(-pad, -pad), hi=(self.width + pad, self.wall_height + pad))

    def probes(self) -> list[Probe]:
        return [Probe.pressure("p_bed_centre", 0.5 * self.width, 0.5 * self.dx),
                Probe.elevation("eta_centre", 0.5 * self.width, 0.0, self.wall_height),
                *Probe.energies()]

    def recorded_values(self) -> dict:
        return {**super().recorded_values(), "depth": self.depth, "width": self.width,
                "resolution": self.resolution, "reference_speed": self.reference_speed}

    # --- comparison with the exact solution ---------------------------------

    def pressure_error(self, particles: ParticleSet) -> float:
        """Relative L2 error of p / (rho0 g H) against 1 - y / H over the fluid."""
        fluid = particles.fluid
        return still_water_metrics.pressure_error(particles.y[fluid], particles.p[fluid],
                                                  self.scheme.rho0, self.gravity, self.depth)

    def compressible_pressure(self, y: np.ndarray) -> np.ndarray:
        """The exact still water of the weakly compressible equations [Pa]
        (pysph_f.theory.still_water), above rho0 g (H - y) by about 0.5 % of rho0 g H
        at the bed for c0 = 10 sqrt(g H)."""
        return compressible_pressure(y, self.depth, self.scheme.rho0, self.c0,
                                     self.scheme.gamma, self.gravity)

    def max_speed(self, particles: ParticleSet) -> float:
        """max |u| / sqrt(g H) over the fluid."""
        fluid = particles.fluid
        return still_water_metrics.max_speed(particles.u[fluid], particles.v[fluid],
                                             self.reference_speed)

    def particles_in_walls(self, particles: ParticleSet) -> int:
        """Fluid particles inside or beyond a wall (bed y < 0, sides x < 0 or x > width)."""
        fluid = particles.fluid
        return still_water_metrics.particles_outside(particles.x[fluid], particles.y[fluid],
                                                     self.width)

    def surface_tops(self, particles: ParticleSet) -> np.ndarray:
        """Height of the top fluid particle in each dx-wide column that holds fluid."""
        fluid = particles.fluid
        return still_water_metrics.surface_tops(particles.x[fluid], particles.y[fluid],
                                                self.dx, self.width)

    def mean_surface_level(self, particles: ParticleSet) -> float:
        """Mean over dx-wide columns of the top fluid particle's height, plus dx/2."""
        fluid = particles.fluid
        return still_water_metrics.mean_surface_level(particles.x[fluid], particles.y[fluid],
                                                      self.dx, self.width)
