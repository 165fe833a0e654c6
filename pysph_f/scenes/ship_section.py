"""The 2D+t model of a fast slender ship (Colagrossi & Colicchio; SPEC section 5): a
transverse plane fixed in space sees the hull pass, and holds at time t the hull's
section at x = U t behind the forward perpendicular. In that plane the flow is 2D
and unsteady, around a body whose contour deforms (pysph_f.geometry.deforming_section).

Coordinates of the solver: x across the plane (the ship's y, 0 at the centre plane,
a symmetry wall), y up (the ship's z, 0 at the calm waterline). The water fills
[0, half_width] x [-depth, 0] at t = 0 (the plane is ahead of the stem), with a wall
on the far side and on the bottom; both are far enough that a wave they reflect does
not come back to the hull during the run (checked when the scene is built: the
shallow-water speed sqrt(g depth) over twice the half-width must take longer than the
run).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np

from ..core.motion import TabulatedMotion
from ..core.particles import BODY, ParticleSet
from ..core.probes import Probe
from ..core.scheme import Scheme
from ..core.solver import AbsorbingLayer, Domain
from ..errors import CaseError
from ..geometry.deforming_section import DeformingSection
from ..geometry.hulls import HULLS, Hull, hull_of
from ..geometry.lattice import block_particles, box_wall_particles, box_walls, fitted_block
from ..geometry.particle_sets import still_water, walls
from ..metrics.surface_topology import (BreakingDetector, SurfaceGrid, surface_profile,
                                        surface_topology)
from . import checks
from .base import Scene


@dataclass
class ShipSection(Scene):
    """A transverse plane of the 2D+t model.

    hull          "wedge" (vertical-sided, half_angle), "wigley" or "dtmb5415" (INSEAN
                  model 2340, LPP 5.72 m)
    half_angle    the wedge's half-angle [degrees]
    draft         the draft T [m] of the wedge and the Wigley hull (DTMB 5415: its own)
    froude        Fr = U / sqrt(g LPP)
    xi_end        the last section of the run, as x / LPP behind the stem
    half_width    the plane's extent from the centre plane [m]
    depth         water depth [m]
    freeboard     height of the hull's side above the waterline [m] (default 2 T: the
                  bow wave climbs the side)
    absorbing_width  width [m] of an absorbing layer along the far wall and the bottom,
                  which takes out the sound and the waves that reach them (its rate is
                  matched to the sound speed: pysph_f.core.solver.AbsorbingLayer); 0: none,
                  the walls reflect
    resolution    T / dx
    body          "deforming" (the hull section), or "rigid_plate" (the wedge only: a
                  rigid block whose side moves at U tan(half_angle), the same section)
    """

    name: ClassVar[str] = "ship-section"
    description: ClassVar[str] = ("2D+t transverse plane of a slender ship: the hull "
                                  "section deforms as the ship passes")

    hull: str = "wedge"
    half_angle: float = 10.0
    draft: float = 0.2
    froude: float = 0.41
    xi_end: float = 0.2
    half_width: float = 1.0
    depth: float = 0.6
    freeboard: float | None = None
    absorbing_width: float = 0.0
    resolution: int = 20
    body: str = "deforming"
    gravity: float = 9.81
    scheme: Scheme = field(default_factory=lambda: Scheme(h_ratio=2.0))

    def __post_init__(self):
        checks.scheme("scheme", self.scheme)
        if self.hull not in HULLS:
            raise CaseError("hull", f"{self.hull!r} is not one of {', '.join(HULLS)}")
        if self.body not in ("deforming", "rigid_plate"):
            raise CaseError("body", f"{self.body!r} is not 'deforming' or 'rigid_plate'")
        if self.body == "rigid_plate" and self.hull != "wedge":
            raise CaseError("body", "a rigid plate has the same section only for the wedge")
        self.draft = checks.length("draft", self.draft)
        self.half_width = checks.length("half_width", self.half_width)
        self.depth = checks.length("depth", self.depth)
        self.froude = checks.number("froude", self.froude, positive=True)
        self.xi_end = checks.number("xi_end", self.xi_end, positive=True)
        self.resolution = checks.resolution("resolution", self.resolution, 4, "T/dx")
        self.gravity = checks.gravity("gravity", self.gravity)
        if self.freeboard is None:
            self.freeboard = 2.0 * self.hull_shape.draft
        self.freeboard = checks.length("freeboard", self.freeboard)
        if self.xi_end > self.hull_shape.xi_max:
            raise CaseError("xi_end", f"{self.xi_end:g} is beyond the hull description's "
                                      f"last section, {self.hull_shape.xi_max:g}")
        if self.depth <= self.hull_shape.draft + 4 * self.dx:
            raise CaseError("depth", f"{self.depth:g} m leaves less than 4 dx under the keel "
                                     f"(draft {self.hull_shape.draft:g} m)")
        widest = float(max(np.max(self.hull_shape.half_breadth(xi, self._hull_heights()))
                           for xi in np.linspace(0.0, self.xi_end, 33)))
        if self.half_width < widest + 8 * self.dx:
            raise CaseError("half_width", f"{self.half_width:g} m leaves less than 8 dx beside "
                                          f"the widest section ({widest:.3g} m)")
        self._check_absorbing_width(widest)
        echo = 2 * (self.half_width - widest) / math.sqrt(self.gravity * self.depth)
        if echo < self.default_t_end:
            raise CaseError("half_width", f"a wave reflected by the far wall would come back "
                                          f"to the hull after {echo:.3g} s, within the run "
                                          f"({self.default_t_end:.3g} s): widen the plane")

    def _check_absorbing_width(self, widest: float) -> None:
        self.absorbing_width = checks.number("absorbing_width", self.absorbing_width, 0.0,
                                             checks.LENGTH_MAX, unit="m")
        width = self.absorbing_width
        if width == 0:
            return
        if width < 4 * self.dx:
            raise CaseError("absorbing_width", f"{width:g} m is less than 4 dx "
                                               f"({4 * self.dx:.3g} m): the layer's rise "
                                               f"would reflect what it should absorb")
        if self.half_width - width < widest + 8 * self.dx:
            raise CaseError("absorbing_width", f"{width:g} m leaves less than 8 dx between "
                                               f"the layer and the widest section "
                                               f"({widest:.3g} m): narrow it or widen the plane")
        if self.depth - width < self.hull_shape.draft + 4 * self.dx:
            raise CaseError("absorbing_width", f"{width:g} m leaves less than 4 dx between "
                                               f"the layer and the keel (draft "
                                               f"{self.hull_shape.draft:g} m): narrow it or "
                                               f"deepen the plane")

    # --- the hull and the ship ---------------------------------------------------------

    @property
    def hull_shape(self) -> Hull:
        return hull_of(self.hull, self.half_angle, self.draft)

    def _hull_heights(self) -> np.ndarray:
        shape = self.hull_shape
        return np.linspace(-1.5 * shape.draft, self.freeboard, 64)

    @property
    def speed(self) -> float:
        """U = Fr sqrt(g LPP)."""
        return self.froude * math.sqrt(self.gravity * self.hull_shape.lpp)

    @property
    def dx(self) -> float:
        return self.hull_shape.draft / self.resolution

    @property
    def reference_speed(self) -> float:
        """The fastest motion of the section's contour: sideways, U max |db/dx|, or
        down or up where the keel line slopes, U max |dz_keel/dx| (the front of DTMB
        5415's sonar dome, 3.6 times faster than its fastest sideways motion); c0 =
        c_factor times the largest of these and sqrt(g T)."""
        shape = self.hull_shape
        heights = self._hull_heights()
        sections = np.linspace(0.0, self.xi_end, 129)
        sideways = max(float(np.max(np.abs(shape.section(xi, heights)[1]))) for xi in sections)
        vertical = max(abs(shape.keel(xi)[1]) for xi in sections)
        slope = max(sideways, vertical) / shape.lpp
        return max(self.speed * slope, math.sqrt(self.gravity * shape.draft))

    @property
    def time_scale(self) -> float:
        """LPP / U: times are reported as t U / LPP = x / LPP, the section's position."""
        return self.hull_shape.lpp / self.speed

    @property
    def default_t_end(self) -> float:
        return self.xi_end * self.time_scale

    @property
    def default_probe_interval(self) -> float:
        return 0.002 * self.time_scale

    # --- particles ---------------------------------------------------------------------

    def _deforming(self) -> DeformingSection:
        return DeformingSection.from_hull(self.hull_shape, self.speed, self.default_t_end,
                                          self.dx, self.freeboard,
                                          layers=self.scheme.wall_layers(),
                                          rest_density=self.scheme.rho0)

    def estimated_particles(self) -> float:
        """The particles particles() builds (the body's the law creates are counted by
        particle_capacity), without building them."""
        dx, layers = self.dx, self.scheme.wall_layers()
        total = block_particles(self.half_width, self.depth, dx) \
            + box_wall_particles(self.half_width, self.depth + self.freeboard, dx,
                                          layers)
        if not math.isfinite(total):
            return total
        # the centre plane's wall above the cut (particles() drops them)
        n_up = math.floor((self.depth + self.freeboard) / dx + 1e-9) + layers
        up = -self.depth - layers * dx + (np.arange(n_up) + 0.5) * dx
        total -= layers * int(np.count_nonzero(up > self._centre_plane_cut()))
        if self.body == "rigid_plate":
            total += len(self._rigid_block().x)
        return float(total)

    def _centre_plane_cut(self) -> float:
        """Above this height the centre plane's fixed wall gives way to the body: the
        rigid block, or the deforming section's own particles above the shallowest keel
        of the run."""
        if self.body == "rigid_plate":
            return -self.draft
        return max(self.hull_shape.keel(xi)[0] for xi in np.linspace(0.0, self.xi_end, 65))

    def particles(self) -> ParticleSet:
        dx, rho0, layers = self.dx, self.scheme.rho0, self.scheme.wall_layers()
        # fitted to the plane: the still surface at z = 0 whatever depth / dx is, so
        # that crests read from the calm waterline at every resolution
        x, y, cell_area = fitted_block(0.0, -self.depth, self.half_width, self.depth, dx)
        fluid = still_water(x, y, 0.0, cell_area, rho0, self.c0, self.scheme.gamma,
                            self.gravity)
        x, y, nx, ny, area = box_walls(0.0, -self.depth, self.half_width, self.freeboard, dx,
                                       layers)
        parts = [fluid]
        if self.body == "rigid_plate":
            parts.append(self._rigid_block())
        keep = ~((x < 0) & (y > self._centre_plane_cut()))
        x, y, nx, ny, area = x[keep], y[keep], nx[keep], ny[keep], area[keep]
        parts.insert(1, walls(x, y, nx, ny, area, rho0))
        return ParticleSet.concatenate(parts)

    def _rigid_block(self) -> ParticleSet:
        """A block as wide as the last section plus its layers, with its side at x = 0 at
        t = 0 and its bottom at the keel: layers inside the side (full height) and
        inside the bottom (beyond the side's layers)."""
        dx, layers = self.dx, self.scheme.wall_layers()
        width = self.hull_shape.half_breadth(self.xi_end, [0.0])[0] + (layers + 1) * dx
        inside = (np.arange(layers) + 0.5) * dx
        n_up = int(round((self.draft + self.freeboard) / dx))
        up = -self.draft + (np.arange(n_up) + 0.5) * dx
        n_across = int(round(width / dx))
        across = -(np.arange(layers, n_across) + 0.5) * dx
        side_x, side_y = np.meshgrid(-inside, up)
        bottom_x, bottom_y = np.meshgrid(across, -self.draft + inside)
        x = np.concatenate([side_x.ravel(), bottom_x.ravel()])
        y = np.concatenate([side_y.ravel(), bottom_y.ravel()])
        # towards the nearer face, into the fluid
        to_side, to_bottom = -x, y + self.draft
        normal_x = np.where(to_side <= to_bottom, 1.0, 0.0)
        normal_y = np.where(to_bottom <= to_side, -1.0, 0.0)
        length = np.hypot(normal_x, normal_y)
        return walls(x, y, normal_x / length, normal_y / length, np.full(len(x), dx * dx),
                     self.scheme.rho0, kind=BODY)

    def motion(self):
        if self.body == "rigid_plate":
            times = np.linspace(0.0, self.default_t_end, 65)
            sideways = self.hull_shape.half_breadth(1.0, [0.0])[0] * times / self.time_scale
            values = np.column_stack([sideways, np.zeros_like(times), np.zeros_like(times)])
            return TabulatedMotion(times=times, values=values)
        return self._deforming()

    def absorbing_layer(self) -> AbsorbingLayer | None:
        """Along the far wall and the bottom, absorbing_width wide (none when it is 0)."""
        width = self.absorbing_width
        if width == 0:
            return None
        return AbsorbingLayer.matched(width, self.c0, x=(self.half_width - width, self.half_width),
                                      y=(-self.depth + width, -self.depth), surface=0.0)

    def particle_capacity(self, particles: ParticleSet) -> int:
        if self.body == "rigid_plate":
            return len(particles.x)
        return len(particles.x) + self._deforming().capacity

    def domain(self) -> Domain:
        pad = (self.scheme.wall_layers() + 2) * self.dx
        # room for the bow wave's jets and splashes above the hull
        top = self.freeboard + 6 * self.hull_shape.draft
        return Domain(lo=(-pad - (self.half_width if self.body == "rigid_plate" else 0.0),
                          -self.depth - pad),
                      hi=(self.half_width + pad, top))

    #: the hull pressure probes, at these fractions of the draft below the waterline
    HULL_PROBE_DEPTHS: ClassVar[tuple[float, ...]] = (0.25, 0.5, 0.75)

    def probes(self) -> list[Probe]:
        """The fluid pressure on the hull's side (on the contour, at a quarter, half and
        three quarters of the draft), and the energies."""
        return [*(Probe.body_pressure(f"p_hull_{round(100 * depth)}", 0.0,
                                      -depth * self.hull_shape.draft)
                  for depth in self.HULL_PROBE_DEPTHS),
                *Probe.energies()]

    def recorded_values(self) -> dict:
        shape = self.hull_shape
        return {**super().recorded_values(),
                "hull": {"name": self.hull, "half_angle": self.half_angle, "draft": self.draft},
                "lpp": shape.lpp, "draft": shape.draft, "xi_max": shape.xi_max,
                "froude": self.froude, "resolution": self.resolution,
                "half_width": self.half_width}

    def output_observer(self) -> BreakingWatch:
        """The breaking events of the free surface, found at every output."""
        return BreakingWatch(self)

    def summary(self) -> dict:
        layer = self.absorbing_layer()
        return {**super().summary(), "speed": self.speed, "lpp": self.hull_shape.lpp,
                "hull_draft": self.hull_shape.draft,
                **({"absorbing_rate": layer.rate} if layer else {})}

    # --- the free surface --------------------------------------------------------------

    def section_side(self, t: float, z: np.ndarray) -> np.ndarray:
        """The half-breadth [m] that the plane holds at time t at heights z (0 where no
        hull; above the side's top, nothing)."""
        z = np.asarray(z, float)
        if self.body == "rigid_plate":
            side = self.hull_shape.half_breadth(1.0, [0.0])[0] * t / self.time_scale
            held = (z >= -self.draft) & (z <= self.freeboard)
            return np.where(held, side, 0.0)
        xi = min(t / self.time_scale, self.hull_shape.xi_max)
        keel = self.hull_shape.keel(xi)[0]
        held = (z >= keel) & (z <= self.freeboard)
        return np.where(held, self.hull_shape.half_breadth(xi, z), 0.0)

    def surface_grid(self) -> SurfaceGrid:
        """The grid of dx cells on which breaking events are found: the plane from
        the centre plane out and from the bottom to the domain's top."""
        top = self.domain().hi[1]
        return SurfaceGrid(0.0, -self.depth, self.dx, int(math.ceil(self.half_width / self.dx)),
                           int(math.ceil((top + self.depth) / self.dx)))

    def hull_cells(self, grid: SurfaceGrid, t: float) -> np.ndarray:
        """The grid's cells inside the hull at time t."""
        y, z = grid.centres()
        return y < self.section_side(t, z[0])[None, :]

    def crest(self, particles: ParticleSet, t: float) -> tuple[float, float]:
        """The bow wave's crest at time t: y across [m] and height [m] of the highest
        water connected to the bulk (spray and detached drops left out), on dx cells
        (pysph_f.metrics.surface_topology)."""
        grid = self.surface_grid()
        fluid = particles.fluid
        topology = surface_topology(grid, particles.x[fluid], particles.y[fluid],
                                    self.hull_cells(grid, t))
        return topology.crest_y, topology.crest

    def surface_profile(self, particles: ParticleSet, bins: np.ndarray | None = None
                        ) -> tuple[np.ndarray, np.ndarray]:
        """zeta(y): the highest fluid particle's centre plus dx/2 in dx-wide columns
        across the plane (NaN where a column holds no fluid)."""
        fluid = particles.fluid
        return surface_profile(particles.x[fluid], particles.y[fluid], self.dx,
                               self.half_width, bins)


class BreakingWatch:
    """The breaking events of a ship section's free surface (pysph_f.metrics.
    surface_topology), found from the fluid at each output of its run; for summary.json
    in x / LPP, y / LPP and heights over the draft."""

    def __init__(self, scene: ShipSection):
        self.scene = scene
        grid = scene.surface_grid()
        self.detector = BreakingDetector(grid, lambda t: scene.hull_cells(grid, t))

    def observe(self, time: float, particles: ParticleSet) -> None:
        fluid = particles.fluid
        self.detector.observe(time, particles.x[fluid], particles.y[fluid])

    def results(self) -> dict:
        shape = self.scene.hull_shape
        events = [event.as_dict(self.scene.time_scale, shape.lpp, shape.draft)
                  for event in self.detector.events()]
        return {"breaking": {"events": events,
                             "found": sorted({event["kind"] for event in events}),
                             "method": "overhangs and trapped air of the free surface on dx "
                                       "cells (pysph_f.metrics.surface_topology)"}}
