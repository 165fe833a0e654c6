"""Collapse of a water column on a dry bed: the standard validation of free-surface SPH.

A column of height H and length L rests against the left wall of a tank and is
released at t = 0 in hydrostatic equilibrium. Probes sampled in the step loop give
the front along the bed, the residual column height at the upstream wall, wall
pressures on the downstream wall and the energy budget. Comparison functions read
the experiments shipped in cases/reference (Martin & Moyce 1952, Koshizuka & Oka
1996, Buchner 2002).

Built-in cases: ``dam-break`` (Zhou / Buchner, as in Colagrossi & Landrini 2003) and
``martin-moyce`` (column a wide and 2a high on a long dry bed).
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
from ..metrics.dam_break import P1_LOW_PASS, front_series, impact_time, residual_height_series
from ..metrics.signals import moving_average
from . import checks
from .base import Scene


@dataclass
class DamBreak(Scene):
    """Dam break in a rectangular tank.

    column_height    H, height of the water column [m]
    column_length    L, length of the column along the bed [m]
    tank_length      distance from the upstream to the downstream wall [m]
    tank_height      height of the side walls [m]
    lid              close the tank with a lid at tank_height (the run-up on the
                     downstream wall can otherwise spill over it)
    resolution       H / dx, particles across the column height
    pressure_probes  heights [m] of the pressure probes on the downstream wall
    front_band       height above the bed, in particle spacings, within which the
                     furthest fluid particle marks the front
    gravity          g [m/s^2]
    t_end_star       end time of the standard run, in units of sqrt(H / g)
    scheme           numerical scheme
    """

    name: ClassVar[str] = "dam-break"
    description: ClassVar[str] = ("dam break, Zhou / Buchner set-up of Colagrossi & Landrini "
                                  "(2003): front, wall pressure P1, energy")

    column_height: float = 0.6
    column_length: float = 1.2
    tank_length: float = 3.22
    tank_height: float = 1.8
    lid: bool = True
    resolution: int = 40
    pressure_probes: tuple[float, ...] = (0.12, 0.16)
    front_band: float = 2.0
    gravity: float = 9.81
    t_end_star: float = 8.0
    scheme: Scheme = field(default_factory=Scheme)

    def __post_init__(self):
        checks.scheme("scheme", self.scheme)
        for name in ("column_height", "column_length", "tank_length", "tank_height"):
            setattr(self, name, checks.length(name, getattr(self, name)))
        self.lid = checks.boolean("lid", self.lid)
        self.resolution = checks.resolution("resolution", self.resolution, 1, "H/dx")
        self.front_band = checks.number("front_band", self.front_band, 0.0, 100.0,
                                            positive=True)
        self.gravity = checks.gravity("gravity", self.gravity)
        self.t_end_star = checks.duration("t_end_star", self.t_end_star)
        self.pressure_probes = checks.sequence("pressure_probes", self.pressure_probes,
                                                   checks.number)
        if self.column_length > self.tank_length:
            raise CaseError("column_length", f"{self.column_length} m exceeds the tank length "
                                             f"{self.tank_length} m: the fluid is outside the tank")
        if self.column_height > self.tank_height:
            raise CaseError("column_height", f"{self.column_height} m exceeds the tank height "
                                             f"{self.tank_height} m: the fluid is outside the tank")
        thinnest = min(self.column_height, self.column_length)
        if thinnest / self.dx < 2 * self.scheme.support_factor * self.scheme.h_ratio:
            raise CaseError("resolution", f"{self.resolution} is too coarse: the column is "
                                          f"{thinnest / self.dx:.1f} particles across, less than "
                                          f"two kernel supports")
        for y in self.pressure_probes:
            if not 0 < y < self.tank_height:
                raise CaseError("pressure_probes", f"probe height {y} m is not on the "
                                                   f"downstream wall (0, {self.tank_height})")

    def estimated_particles(self) -> float:
        return block_particles(self.column_length, self.column_height, self.dx) \
            + box_wall_particles(self.tank_length, self.tank_height, self.dx,
                                          self.scheme.wall_layers(), top=self.lid)

    # --- scales ----------------------------------------------------------------

    @property
    def dx(self) -> float:
        return self.column_height / self.resolution

    @property
    def reference_speed(self) -> float:
        """2 sqrt(g H), the shallow-water (Ritter) front speed: the largest speed of the
        flow, so that c0 = c_factor times it keeps the Mach number below 1 / c_factor.
        (With c0 = 10 sqrt(g H) the front runs at Mach 0.2, and the release wave's
        elastic energy pushed the total energy 0.3 to 0.5 % above its initial value
        at H/dx = 80 to 160.)"""
        return 2.0 * math.sqrt(self.gravity * self.column_height)

    @property
    def time_scale(self) -> float:
        return math.sqrt(self.column_height / self.gravity)

    @property
    def default_t_end(self) -> float:
        return self.t_end_star * self.time_scale

    @property
    def default_probe_interval(self) -> float:
        # resolves the impact peak: 0.005 in t sqrt(g/H), a tenth of the low-pass window
        return 0.005 * self.time_scale

    # --- geometry --------------------------------------------------------------

    def particles(self) -> ParticleSet:
        dx, rho0 = self.dx, self.scheme.rho0
        # fitted: the column is L x H whatever their ratio to dx
        x, y, cell_area = fitted_block(0.0, 0.0, self.column_length, self.column_height, dx)
        column = still_water(x, y, self.column_height, cell_area, rho0, self.c0,
                             self.scheme.gamma, self.gravity)
        tank = walls(*box_walls(0.0, 0.0, self.tank_length, self.tank_height, dx,
                                self.scheme.wall_layers(), top=self.lid), rho0)
        return ParticleSet.concatenate([column, tank])

    def domain(self) -> Domain:
        pad = (self.scheme.wall_layers() + 2) * self.dx
        # an open tank leaves room above the walls for splashes
        top = self.tank_height + pad if self.lid else 2.0 * self.tank_height
        return Domain(lo=(-pad, -pad), hi=(self.tank_length + pad, top))

    def probe_name(self, y: float) -> str:
        return f"p_wall_y{y:.3f}"

    def probes(self) -> list[Probe]:
        probes = [Probe.front("front", 0.0, self.front_band * self.dx),
                  Probe.column_height("column_height", 0.0, self.front_band * self.dx)]
        probes += [Probe.pressure(self.probe_name(y), self.tank_length, y)
                   for y in self.pressure_probes]
        return probes + Probe.energies()

    # --- comparison with experiments -------------------------------------------

    def front_series(self, times: np.ndarray, front: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(T, Z) in the Martin & Moyce convention: Z = x / L, T = t sqrt(2 g / L)."""
        return front_series(times, front, self.column_length, self.gravity)

    def pressure_star(self, pressure: np.ndarray) -> np.ndarray:
        return pressure / (self.scheme.rho0 * self.gravity * self.column_height)

    def recorded_values(self) -> dict:
        return {**super().recorded_values(), "column_height": self.column_height,
                "column_length": self.column_length, "tank_length": self.tank_length,
                "resolution": self.resolution,
                "pressure_probes": {self.probe_name(y): y for y in self.pressure_probes}}

    def key_results(self, times, probes) -> dict:
        """The front's arrival at the downstream wall (the first time the front probe is
        within dx of it) and, at P1 (the first pressure probe), the peak and the impact
        time (the first pass of 0.2) of p/(rho g H) low-passed over P1_LOW_PASS; times
        in t sqrt(g/H), NaN where it did not happen."""
        t_star = np.asarray(times, dtype=float) / self.time_scale
        front = np.asarray(probes["front"], dtype=float)
        arrived = np.nonzero(front >= self.tank_length - self.dx)[0]
        results = {"front_arrival_t*": float(t_star[arrived[0]]) if arrived.size else math.nan}
        if self.pressure_probes and t_star.size:
            p_star = self.pressure_star(np.asarray(probes[self.probe_name(
                self.pressure_probes[0])], dtype=float))
            smooth = moving_average(t_star, p_star, P1_LOW_PASS)
            results.update({"P1_peak_p*": float(np.max(smooth)),
                            "P1_impact_t*": impact_time(t_star, smooth)})
        return results


MARTIN_MOYCE_A = 0.05715  # 2.25 in, the column base of Martin & Moyce's n^2 = 2 series


@dataclass
class MartinMoyce(DamBreak):
    """Martin & Moyce (1952) n^2 = 2: a column a wide and 2a high on a dry bed long
    enough (10 a) that the front does not reach the far wall while it is measured.
    Koshizuka & Oka (1996) ran the same aspect ratio."""

    name: ClassVar[str] = "martin-moyce"
    description: ClassVar[str] = ("collapse of a column a wide and 2a high (Martin & Moyce "
                                  "1952): front and residual height against experiment")

    column_height: float = 2 * MARTIN_MOYCE_A
    column_length: float = MARTIN_MOYCE_A
    tank_length: float = 10 * MARTIN_MOYCE_A
    tank_height: float = 4 * MARTIN_MOYCE_A
    lid: bool = False
    pressure_probes: tuple[float, ...] = ()
    t_end_star: float = 3.0

    def residual_height_series(self, times: np.ndarray,
                               height: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(tau, H) in Martin & Moyce's Table 6 convention: tau = t sqrt(g / a),
        H = eta / (n^2 a) with n^2 a the initial column height."""
        return residual_height_series(times, height, self.column_length, self.column_height,
                                      self.gravity)
