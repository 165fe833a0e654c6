"""Sloshing in a rectangular tank forced to move: the internal-flow case of the source
paper (Colagrossi & Colicchio, INSEAN).

A 2D tank of breadth L and height H (closed by a lid) holds water of depth h and moves
by a prescribed law: sway X(t) = A sin(2 pi t / T), roll theta(t) about a stated axis,
or a measured history read from a CSV table (t, x, y, theta). The forced motions
start through a C2 ramp. Linear theory (pysph_f.theory.linear_sloshing) gives the natural
periods, T1 = 2 pi / omega_1 with omega_1^2 = (g pi / L) tanh(pi h / L), and the
response to a small sway; the source paper's case is h = 0.35 L, A = 0.05 L,
T = 0.945 T1, violent, with breaking at the walls.

Every boundary particle belongs to the tank. Probes move with it (sampled inside the
step loop): free-surface elevation on lines fixed in the tank at both walls (tilting
with it under roll), run-up along each wall, pressure on the walls, the force and
moment of the fluid on the tank, the power the tank puts in and its work, the tank's
own displacement, and the energy budget (kinetic, potential, elastic, viscous and
diffusive dissipation).

Built-in cases: ``sloshing`` (the source paper's violent case), ``sloshing-linear``
(small sway away from resonance, against linear theory) and ``sloshing-roll``
(SPHERIC benchmark Test 10 geometry, rolling).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import ClassVar

import numpy as np

from ..core.motion import RAMP_SHAPES, HarmonicMotion, Motion, TabulatedMotion, motion_record
from ..core.particles import BODY, FLUID, ParticleSet
from ..core.probes import Probe
from ..core.scheme import Scheme
from ..core.solver import Domain, Solver
from ..errors import CaseError
from ..geometry.lattice import block_particles, box_wall_particles, box_walls, fitted_block
from ..geometry.particle_sets import walls
from ..io import user_files
from ..metrics.sloshing import free_decay
from ..progress import ProgressDisplay
from ..theory.linear_sloshing import natural_period
from ..theory.sloshing_tank import TankTheory
from . import checks
from .base import Scene

FORCINGS = ("sway", "roll", "table", "none")
#: velocity resets per natural period while the still water settles
SETTLE_STEPS_PER_PERIOD = 25


@dataclass
class SloshingTank(Scene):
    """Water sloshing in a rectangular tank that moves by a prescribed law.

    breadth             L, inner breadth of the tank [m]
    tank_height         inner height [m] (default: L)
    lid                 close the tank at tank_height
    filling             h / L, still-water depth over breadth
    resolution          L / dx, particles across the breadth
    forcing             the tank's motion: sway, roll, table (a measured history,
                        motion_table) or none
    sway_amplitude      A of X(t) = A sin(2 pi t / T) [m]
    roll_amplitude      amplitude of theta(t) [degrees], about roll_axis
    roll_axis           (x, y) of the roll axis in the tank frame (bed-left corner at the
                        origin) [m]; default: the centre of the bed. The moment of the
                        loads is about this point, for every forcing
    period              forcing period T [s]; or give
    period_ratio        T / T1 (used when period is not given)
    ramp_periods        length of the start ramp, in forcing periods
    ramp_shape          smoothstep (C2 at both ends) or half_cosine (its acceleration
                        jumps where it ends: kept to show the wall-pressure spike)
    motion_table        CSV file with columns t [s], x [m], y [m], theta (table motion;
                        the pivot is roll_axis); relative paths from the working folder
    table_angle_unit    rad or deg, the unit of the table's theta column
    initial_tilt        amplitude [m] of a first-mode surface a cos(pi x / L) at rest at
                        t = 0, with its linear-theory pressure (free-decay tests)
    settle_periods      before t = 0 the still water settles in the tank held at rest for
                        this many natural periods T1, its velocities zeroed every T1/25
                        (dynamic relaxation): the run starts from the discrete equilibrium,
                        not from the lattice, whose corners at the walls and the free
                        surface otherwise start a spurious flow of about 0.02 sqrt(g h)
    wall_probe_distance distance of the two wall elevation probes from the walls [m]
                        (default 0.05 L)
    elevation_probes    further elevation probes, x in the tank frame [m]
    pressure_probes     heights [m] of the pressure probes on both side walls
                        (default: h / 2 and h)
    t_end_periods       end of the standard run, in forcing periods
    gravity             g [m/s^2]
    scheme              numerical scheme
    """

    name: ClassVar[str] = "sloshing"
    description: ClassVar[str] = ("sloshing tank under sway or roll (Colagrossi & Colicchio): "
                                  "wall elevations, run-up, pressures, loads, energy budget")

    breadth: float = 1.0
    tank_height: float | None = None
    lid: bool = True
    filling: float = 0.35
    resolution: int = 100
    forcing: str = "sway"
    sway_amplitude: float = 0.05
    roll_amplitude: float = 0.0
    roll_axis: tuple[float, float] | None = None
    period: float | None = None
    period_ratio: float = 0.945
    ramp_periods: float = 1.0
    ramp_shape: str = "smoothstep"
    motion_table: str = ""
    table_angle_unit: str = "rad"
    initial_tilt: float = 0.0
    settle_periods: float = 2.0
    wall_probe_distance: float | None = None
    elevation_probes: tuple[float, ...] = ()
    pressure_probes: tuple[float, ...] | None = None
    t_end_periods: float = 30.0
    gravity: float = 9.81
    scheme: Scheme = field(default_factory=Scheme)

    def __post_init__(self):
        checks.scheme("scheme", self.scheme)
        self.breadth = checks.length("breadth", self.breadth)
        if self.tank_height is None:
            self.tank_height = self.breadth
        self.tank_height = checks.length("tank_height", self.tank_height)
        self.lid = checks.boolean("lid", self.lid)
        self.filling = checks.number("filling", self.filling, 1e-6, 1e6, positive=True)
        self.resolution = checks.resolution("resolution", self.resolution, 1, "L/dx")
        checks.choice("forcing", self.forcing, FORCINGS)
        checks.choice("ramp_shape", self.ramp_shape, RAMP_SHAPES)
        if self.table_angle_unit not in ("rad", "deg"):
            raise CaseError("table_angle_unit", f"{checks.excerpt(self.table_angle_unit)} is not "
                                                f"rad or deg")
        if not isinstance(self.motion_table, str):
            raise CaseError("motion_table", f"must be a file name, got "
                                            f"{checks.excerpt(self.motion_table)}")
        self.sway_amplitude = checks.length("sway_amplitude", self.sway_amplitude, positive=False)
        self.roll_amplitude = checks.number("roll_amplitude", self.roll_amplitude)
        self.period_ratio = checks.number("period_ratio", self.period_ratio, 1e-3, 1e3,
                                          positive=True)
        if self.period is not None:
            self.period = checks.number("period", self.period, 1e-4, 1e6, positive=True, unit="s")
        self.ramp_periods = checks.number("ramp_periods", self.ramp_periods, 0.0, 1e4)
        self.t_end_periods = checks.duration("t_end_periods", self.t_end_periods)
        self.gravity = checks.gravity("gravity", self.gravity)
        self.initial_tilt = checks.length("initial_tilt", self.initial_tilt, positive=False)
        self.settle_periods = checks.number("settle_periods", self.settle_periods, 0.0, 100.0)
        if self.roll_axis is None:
            self.roll_axis = (0.5 * self.breadth, 0.0)
        axis = checks.sequence("roll_axis", self.roll_axis,
                               lambda name, value: checks.length(name, value, positive=False))
        if len(axis) != 2:
            raise CaseError("roll_axis", f"expected (x, y), got {checks.excerpt(self.roll_axis)}")
        self.roll_axis = axis
        if self.wall_probe_distance is None:
            self.wall_probe_distance = 0.05 * self.breadth
        self.wall_probe_distance = checks.length("wall_probe_distance", self.wall_probe_distance)
        self.elevation_probes = checks.sequence("elevation_probes", self.elevation_probes,
                                                checks.number)
        if self.pressure_probes is None:
            self.pressure_probes = (0.5 * self.depth, self.depth)
        self.pressure_probes = checks.sequence("pressure_probes", self.pressure_probes,
                                               checks.number)
        self._check_geometry()
        if self.forcing == "table":
            self._table = self._read_table()

    def estimated_particles(self) -> float:
        return block_particles(self.breadth, self.depth, self.dx) \
            + box_wall_particles(self.breadth, self.tank_height, self.dx,
                                          self.scheme.wall_layers(), top=self.lid)

    def _check_geometry(self) -> None:
        h, L, H = self.depth, self.breadth, self.tank_height
        if h >= H:
            raise CaseError("filling", f"the water depth {h:.4g} m reaches the tank height "
                                       f"{H:.4g} m: the tank is full")
        layers = self.scheme.wall_layers()
        if h / self.dx < 2 * self.scheme.support_factor * self.scheme.h_ratio:
            raise CaseError("resolution", f"{self.resolution} is too coarse: the water is "
                                          f"{h / self.dx:.1f} particles deep, less than two "
                                          f"kernel supports")
        if self.resolution < 2 * layers + 4:
            raise CaseError("resolution", f"{self.resolution} is too coarse for the tank")
        if abs(self.initial_tilt) >= min(h, H - h):
            raise CaseError("initial_tilt", f"{self.initial_tilt} m would leave the tank or dry "
                                            f"the bed (depth {h:.4g} m)")
        if not 0 < self.wall_probe_distance < 0.5 * L:
            raise CaseError("wall_probe_distance", f"{self.wall_probe_distance} m is not inside "
                                                   f"the tank's half breadth {0.5 * L:.4g} m")
        for x in self.elevation_probes:
            if not 0 < x < L:
                raise CaseError("elevation_probes", f"x = {x} m is not inside the tank (0, {L})")
        for y in self.pressure_probes:
            if not 0 < y < H:
                raise CaseError("pressure_probes", f"height {y} m is not on the side walls "
                                                   f"(0, {H})")
        if abs(self.sway_amplitude) > 2 * L:
            raise CaseError("sway_amplitude", f"{self.sway_amplitude} m is more than twice the "
                                              f"breadth")
        if not abs(self.roll_amplitude) < 60:
            raise CaseError("roll_amplitude", f"{self.roll_amplitude} degrees: at most 60")

    def _read_table(self) -> TabulatedMotion:
        if not self.motion_table:
            raise CaseError("motion_table", "forcing = \"table\" needs a CSV file "
                                            "(columns t, x, y, theta)")
        # a FIFO, a folder, a binary or oversized file: one line, before CSV reads it
        try:
            user_files.read_text(self.motion_table, "file", user_files.TABLE_BYTES)
        except CaseError as error:
            raise CaseError("motion_table", f"{error.parameter}: {error.reason}") from None
        table = TabulatedMotion.from_csv(Path(self.motion_table), pivot=self.roll_axis,
                                         angle_unit=self.table_angle_unit)
        if table.times[0] > 0:
            raise CaseError("motion_table", f"the table starts at t = {table.times[0]} s; it "
                                            f"must start at or before 0")
        return table

    # --- linear theory and scales ------------------------------------------------

    @property
    def depth(self) -> float:
        """h, the still-water depth [m]."""
        return self.filling * self.breadth

    @property
    def dx(self) -> float:
        return self.breadth / self.resolution

    @property
    def natural_period(self) -> float:
        """T1, the first natural period of linear theory [s]."""
        return float(natural_period(1, self.breadth, self.depth, self.gravity))

    @property
    def forcing_period(self) -> float:
        """T [s]: ``period``, else period_ratio T1 (for table and free motion: T1)."""
        if self.forcing in ("table", "none"):
            return self.period if self.period is not None else self.natural_period
        return self.period if self.period is not None else self.period_ratio * self.natural_period

    @property
    def reference_speed(self) -> float:
        """2 sqrt(g h): the speed of a bore running up a wall from depth h (the dam-break
        front speed), an upper bound of the flow speeds of violent sloshing; it also keeps
        the compressibility error of the sloshing frequencies (about g h / c0^2) near
        0.25 % at c_factor = 10."""
        return 2.0 * math.sqrt(self.gravity * self.depth)

    @property
    def time_scale(self) -> float:
        """The forcing period T: times are reported in periods."""
        return self.forcing_period

    @property
    def default_t_end(self) -> float:
        return self.t_end_periods * self.forcing_period

    @property
    def default_probe_interval(self) -> float:
        return self.forcing_period / 200.0

    @property
    def default_output_interval(self) -> float:
        # an eighth of a period: the half-period panels of the vorticity figure
        return self.forcing_period / 8.0

    # --- motion and geometry -----------------------------------------------------

    def motion_law(self) -> Motion:
        period = self.forcing_period
        ramp = self.ramp_periods * period
        if self.forcing == "sway":
            return HarmonicMotion.sway(self.sway_amplitude, period, ramp, self.ramp_shape,
                                       pivot=self.roll_axis)
        if self.forcing == "roll":
            return HarmonicMotion.roll(math.radians(self.roll_amplitude), period,
                                       self.roll_axis, ramp, self.ramp_shape)
        if self.forcing == "table":
            return self._table
        # at rest; the pivot is still where the moment is taken
        return HarmonicMotion(pivot=self.roll_axis)

    def motion(self) -> Motion | None:
        return self.motion_law()

    def _fluid(self) -> ParticleSet:
        """Still water: a lattice of L/dx columns whose rows are stretched to fill the
        depth h exactly (h/dx need not be an integer: rounding the row count would change
        the filling, by half a spacing at L/dx = 50 for h = 0.35 L), with the Tait density
        of the hydrostatic pressure and the mass of its cell."""
        dx, rho0, g, h = self.dx, self.scheme.rho0, self.gravity, self.depth
        x, y, cell_area = fitted_block(0.0, 0.0, self.breadth, h, dx)
        p = rho0 * g * (h - y)
        rho = self._tait_density(p)
        zeros = np.zeros(len(x))
        return ParticleSet(x=x, y=y, u=zeros, v=zeros.copy(), rho=rho, p=p,
                           m=rho * cell_area, kind=np.full(len(x), FLUID))

    def _tait_density(self, p: np.ndarray) -> np.ndarray:
        gamma, rho0 = self.scheme.gamma, self.scheme.rho0
        return rho0 * (1.0 + gamma * p / (rho0 * self.c0**2)) ** (1.0 / gamma)

    def particles(self) -> ParticleSet:
        """The geometry: still water in the tank, as built (see initial_particles)."""
        tank = walls(*box_walls(0.0, 0.0, self.breadth, self.tank_height, self.dx,
                                self.scheme.wall_layers(), top=self.lid),
                     self.scheme.rho0, kind=BODY)
        return ParticleSet.concatenate([self._fluid(), tank])

    @property
    def preparation_time(self) -> float:
        return self.settle_periods * self.natural_period

    def initial_particles(self, progress: ProgressDisplay | None = None) -> ParticleSet:
        """The state at t = 0: the still water settled (settle_periods, shown on
        ``progress``), then tilted to the first mode (initial_tilt)."""
        particles = self.particles()
        if self.settle_periods > 0:
            particles = self._settled(particles, progress)
        if self.initial_tilt != 0.0:
            particles = self._tilted(particles)
        return particles

    def preparation_note(self) -> str | None:
        if self.settle_periods <= 0:
            return None
        return (f"the still water settles for {self.settle_periods:g} T1 "
                f"({self.settle_periods * self.natural_period:.3g} s) before t = 0")

    def _settled(self, particles: ParticleSet,
                 progress: ProgressDisplay | None = None) -> ParticleSet:
        """Dynamic relaxation in the tank at rest: advance T1/25 at a time, zeroing the
        fluid's velocities after each."""
        rest = Solver(particles, self.scheme, self.dx, self.c0, self.domain(),
                      gravity=(0.0, -self.gravity), motion=HarmonicMotion(pivot=self.roll_axis))
        interval = self.natural_period / SETTLE_STEPS_PER_PERIOD
        resets = round(self.settle_periods * SETTLE_STEPS_PER_PERIOD)
        if progress:
            progress.start(rest.t, rest.step)
        for k in range(1, resets + 1):
            rest.advance_to(k * interval)
            fluid = rest.particles.kind == FLUID
            rest.particles.u[fluid] = 0.0
            rest.particles.v[fluid] = 0.0
            if progress:
                progress.update(rest.t, rest.step, final=k == resets)
        return rest.particles

    def _tilted(self, particles: ParticleSet) -> ParticleSet:
        """The fluid's columns stretched to the first-mode surface h + a cos(k x), k = pi/L,
        at rest, with linear theory's pressure for that mode, rho g (h - y) + rho g a
        cos(k x) cosh(k y) / cosh(k h), and each particle's volume stretched with it."""
        particles = particles.copy()
        fluid = particles.kind == FLUID
        h, k, a = self.depth, math.pi / self.breadth, self.initial_tilt
        rho0, g = self.scheme.rho0, self.gravity
        x = particles.x[fluid]
        stretch = 1.0 + a * np.cos(k * x) / h
        y = particles.y[fluid] * stretch
        p = rho0 * g * (h - y) + rho0 * g * a * np.cos(k * x) * np.cosh(k * y) / np.cosh(k * h)
        rho = self._tait_density(p)
        volume = particles.m[fluid] / particles.rho[fluid] * stretch
        particles.y[fluid] = y
        particles.p[fluid] = p
        particles.rho[fluid] = rho
        particles.m[fluid] = rho * volume
        return particles

    def domain(self) -> Domain:
        """The box the tank sweeps over its whole motion, with two spacings to spare, so
        that a moving tank never leaves it. An open tank gets room for splashes above."""
        outer = (self.scheme.wall_layers() + 0.5) * self.dx
        top = self.tank_height + (outer if self.lid else self.tank_height)
        corners_x = np.array([-outer, self.breadth + outer, self.breadth + outer, -outer])
        corners_y = np.array([-outer, -outer, top, top])
        law = self.motion_law()
        horizon = self.ramp_periods * self.forcing_period + 2.0 * self.forcing_period
        if isinstance(law, TabulatedMotion):
            horizon = max(horizon, law.times[-1])
        lo, hi = np.array([np.inf, np.inf]), np.array([-np.inf, -np.inf])
        for q in law.excursion(horizon):
            x, y = law.to_world(q, corners_x, corners_y)
            lo = np.minimum(lo, [x.min(), y.min()])
            hi = np.maximum(hi, [x.max(), y.max()])
        pad = 2.0 * self.dx
        return Domain(lo=tuple(float(v) for v in lo - pad), hi=tuple(float(v) for v in hi + pad))

    def wall_penetration(self, x: np.ndarray, y: np.ndarray, kind: np.ndarray,
                         t: float) -> dict:
        """Fluid particles past the tank's wall surfaces at time t (positions in the world
        frame, turned into the tank's): how many, how deep the deepest is in spacings, and
        how many are beyond the wall's particle layers, out of the tank. The wall surface
        is half a spacing inside the first layer of wall particles."""
        law = self.motion_law()
        fluid = kind == FLUID
        xb, yb = law.to_body(law.position(t), x[fluid], y[fluid])
        past = [-xb, xb - self.breadth, -yb]
        if self.lid:
            past.append(yb - self.tank_height)
        depth = np.max(past, axis=0) if xb.size else np.zeros(0)
        thickness = self.scheme.wall_layers() * self.dx
        return {"inside_wall": int(np.count_nonzero(depth > 0.0)),
                "deepest_dx": float(max(depth.max(initial=0.0), 0.0) / self.dx),
                "escaped": int(np.count_nonzero(depth > thickness))}

    # --- probes ------------------------------------------------------------------

    def elevation_probe_positions(self) -> dict[str, float]:
        """Probe name -> x in the tank frame of every elevation probe."""
        d = self.wall_probe_distance
        positions = {"eta_left": d, "eta_right": self.breadth - d}
        positions.update({f"eta_x{x:.3f}": x for x in self.elevation_probes})
        return positions

    def pressure_probe_positions(self) -> dict[str, tuple[float, float]]:
        positions = {}
        for y in self.pressure_probes:
            positions[f"p_left_y{y:.3f}"] = (0.0, y)
            positions[f"p_right_y{y:.3f}"] = (self.breadth, y)
        return positions

    @property
    def runup_band(self) -> float:
        """Width of the band along each wall in which the highest fluid is the run-up."""
        return 2.0 * self.dx

    def probes(self) -> list[Probe]:
        H = self.tank_height
        probes = [Probe.body_elevation(name, x, 0.0, H)
                  for name, x in self.elevation_probe_positions().items()]
        probes += [Probe.body_runup("runup_left", 0.0, self.runup_band),
                   Probe.body_runup("runup_right", self.breadth - self.runup_band,
                                    self.runup_band)]
        probes += [Probe.body_pressure(name, x, y)
                   for name, (x, y) in self.pressure_probe_positions().items()]
        return probes + Probe.body_loads() + Probe.body_motion() + Probe.energies() \
            + Probe.dissipation()

    # --- comparison with potential theory ----------------------------------------

    def has_linear_theory(self) -> bool:
        """Linear theory here covers horizontal motion of a tank starting at rest."""
        return self.forcing in ("sway", "none") and self.initial_tilt == 0.0

    def tank_theory(self) -> TankTheory:
        """Potential theory of this tank driven from rest by the acceleration the scene
        applies (ramp included), at its elevation probes (pysph_f.metrics.sloshing holds
        the probes to it)."""
        if not self.has_linear_theory():
            raise ValueError(f"no linear theory for forcing = {self.forcing!r} with an "
                             f"initial tilt of {self.initial_tilt} m")
        law = self.motion_law()
        return TankTheory(self.breadth, self.depth, self.gravity, self.scheme.rho0,
                          lambda t: law.acceleration(t)[..., 0],
                          self.elevation_probe_positions(), self.forcing_period,
                          self.sway_amplitude)

    # --- reporting ---------------------------------------------------------------

    def highlights(self) -> dict:
        """The derived quantities ``pysph-f cases`` prints."""
        values = {"h": self.depth, "h/L": self.filling, "T1": self.natural_period,
                  "T": self.forcing_period, "T/T1": self.forcing_period / self.natural_period}
        if self.forcing == "sway":
            values["A/L"] = self.sway_amplitude / self.breadth
        return values

    def key_results(self, times, probes) -> dict:
        """The largest elevation above the still level at each wall probe [m], the
        largest pressure on the walls [Pa] (every pressure probe) and the largest
        horizontal force on the tank, |F_x| [N/m]; each over the whole run, unfiltered.
        And the largest wall elevation over the last two forcing periods [m]: nearer the
        steady response, without the start-up's transient. A free oscillation (forcing
        "none" from an initial tilt) adds its period, against T1, and its damping."""
        def largest(values):
            values = np.asarray(values, dtype=float)
            values = values[np.isfinite(values)]
            return float(values.max()) if values.size else math.nan

        pressures = [probes[name] for name in self.pressure_probe_positions()]
        times = np.asarray(times, dtype=float)
        late = times >= (times[-1] - 2.0 * self.forcing_period if times.size else 0.0)
        results = {"eta_left_max_m": largest(probes["eta_left"]) - self.depth,
                   "eta_right_max_m": largest(probes["eta_right"]) - self.depth,
                   "p_wall_max_Pa": max((largest(p) for p in pressures), default=math.nan),
                   "force_x_max_N/m": largest(np.abs(probes["force_x"])),
                   "eta_last_2T_max_m": max(largest(np.asarray(probes[name])[late])
                                            for name in ("eta_left", "eta_right")) - self.depth}
        if self.forcing == "none" and self.initial_tilt != 0 and times.size > 16:
            results.update(self._free_decay_results(times, probes))
        return results

    def _free_decay_results(self, times, probes) -> dict:
        """A free oscillation's period (mean of the two wall probes' fits), its error
        against T1, the amplitude lost per period and the fitted amplitude [m]."""
        fits = [free_decay(times, np.asarray(probes[name], dtype=float), self.depth,
                           self.natural_period) for name in ("eta_left", "eta_right")]
        period = float(np.mean([fit["period"] for fit in fits]))
        return {"free_period_s": period,
                "free_period_error": period / self.natural_period - 1.0,
                "free_damping_per_period": float(np.mean([f["damping_per_period"] for f in fits])),
                "free_amplitude_m": float(np.mean([abs(f["amplitude"]) for f in fits]))}

    def recorded_values(self) -> dict:
        return {**super().recorded_values(), "breadth": self.breadth, "depth": self.depth,
                "tank_height": self.tank_height, "filling": self.filling,
                "resolution": self.resolution, "forcing": self.forcing,
                "sway_amplitude": self.sway_amplitude, "roll_amplitude": self.roll_amplitude,
                "forcing_period": self.forcing_period, "natural_period": self.natural_period,
                "wall_probe_distance": self.wall_probe_distance, "runup_band": self.runup_band,
                "elevation_probes": self.elevation_probe_positions(),
                "has_linear_theory": self.has_linear_theory(),
                "motion": motion_record(self.motion_law())}

    def summary(self) -> dict:
        return {**super().summary(), "natural_period_T1": self.natural_period,
                "forcing_period_T": self.forcing_period,
                "period_ratio_T_over_T1": self.forcing_period / self.natural_period,
                "depth_h": self.depth, "forcing": self.forcing}

    def warnings(self) -> list[str]:
        warnings = super().warnings()
        if self.forcing in ("sway", "roll") and self.ramp_shape == "half_cosine" \
                and self.ramp_periods > 0:
            warnings.append("ramp_shape = half_cosine: the tank acceleration jumps where the "
                            "ramp ends, a pressure spike at every wall particle")
        if self.forcing == "sway" and self.sway_amplitude == 0.0:
            warnings.append("sway_amplitude = 0: the tank does not move")
        if self.forcing == "roll" and self.roll_amplitude == 0.0:
            warnings.append("roll_amplitude = 0: the tank does not move")
        return warnings
