"""Breaking events found on the free surface of a transverse plane (2D+t ship
sections): the first overturning of the bow wave, its plunge point, and the
splash-ups after it.

Each snapshot's fluid is drawn on a grid of dx-wide cells and closed (one dilation
then one erosion, 3 x 3), which fills the holes of a disordered lattice and any gap
narrower than two cells, below what the particles resolve. The main body of water is
the fluid connected to the bottom (spray and detached drops are not), the air is what
is neither fluid nor hull, and the atmosphere is the air connected to the top of the
grid. Then:

- an **overhang** is atmosphere below main water in the same column, at least two
  cells deep, under water at least two cells thick, over at least two neighbouring
  columns: the wave's front has turned past the vertical. Its tip is the outermost
  (farthest from the centre plane) water cell above such air. A sheet one particle
  thick is below what the particles resolve, as a gap of one cell is.
- a **cavity** is a connected pocket of air that the atmosphere does not reach, at
  least four cells, away from the grid's edges (the centre plane, the far wall, the
  bottom: a void there is a wall's or the sonar dome's, not a wave's), most of whose
  cells were atmosphere at the previous output: the jet has closed on the water ahead
  of it, trapping air (a void that opens inside the water was water before). The
  outermost cell of the outermost such pocket is the plunge point.
- air under water that touches the hull is neither: the water has left the hull's
  side (ventilation, where the section's side slows and the water thrown outwards
  runs on), and is reported as such, at its deepest cell. A pocket within three cells
  of the hull counts as touching it: one or two particle layers between do not make
  it a wave's.

The first overhang is the overturning, the first cavity at or after it the plunge;
a splash-up is an overhang that appears after the plunge with its tip beyond the
last event's by more than two cells (the jet thrown up ahead by the plunge, or by the
splash before it).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Callable, Iterable

import numpy as np

#: overhangs and cavities smaller than these are not resolved (cells of dx)
MIN_OVERHANG_DEPTH = 2
MIN_OVERHANG_WIDTH = 2
MIN_SHEET_CELLS = 2
MIN_CAVITY_CELLS = 4
#: a pocket of air this close to the hull (cells) is the hull's ventilation seen through
#: a particle layer or two, not air a wave trapped
NEAR_HULL_CELLS = 3
#: a splash-up's tip lies beyond the last event's by more than this (cells)
SPLASH_STEP = 2


@dataclass(frozen=True)
class SurfaceEvent:
    """time [s]; y across and z up [m] of the tip (overturning, splash-up) or the
    plunge point; crest: the highest main water at that time [m]."""

    kind: str
    time: float
    y: float
    z: float
    crest: float

    def as_dict(self, time_scale: float, lpp: float, draft: float) -> dict:
        """In the units of a ship study: x / LPP = t U / LPP, y / LPP, heights over T."""
        return {"kind": self.kind, "t": self.time, "x_over_lpp": self.time / time_scale,
                "y_over_lpp": self.y / lpp, "height_over_draft": self.z / draft,
                "crest_over_draft": self.crest / draft}


@dataclass(frozen=True)
class SurfaceGrid:
    """Cells of size dx over [y0, y0 + n_y dx) x [z0, z0 + n_z dx); index [iy, iz]."""

    y0: float
    z0: float
    dx: float
    n_y: int
    n_z: int

    def cells(self, y: np.ndarray, z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        iy = np.floor((np.asarray(y) - self.y0) / self.dx).astype(int)
        iz = np.floor((np.asarray(z) - self.z0) / self.dx).astype(int)
        return iy, iz

    def centres(self) -> tuple[np.ndarray, np.ndarray]:
        y = self.y0 + (np.arange(self.n_y) + 0.5) * self.dx
        z = self.z0 + (np.arange(self.n_z) + 0.5) * self.dx
        return np.meshgrid(y, z, indexing="ij")

    def occupied(self, y: np.ndarray, z: np.ndarray) -> np.ndarray:
        iy, iz = self.cells(y, z)
        inside = (iy >= 0) & (iy < self.n_y) & (iz >= 0) & (iz < self.n_z)
        grid = np.zeros((self.n_y, self.n_z), bool)
        grid[iy[inside], iz[inside]] = True
        return grid


def _dilate(mask: np.ndarray) -> np.ndarray:
    out = mask.copy()
    out[1:, :] |= mask[:-1, :]
    out[:-1, :] |= mask[1:, :]
    grown = out.copy()
    grown[:, 1:] |= out[:, :-1]
    grown[:, :-1] |= out[:, 1:]
    return grown


def _erode(mask: np.ndarray) -> np.ndarray:
    return ~_dilate(~mask)


def _grow(mask: np.ndarray) -> np.ndarray:
    """mask and its 4-neighbours."""
    out = mask.copy()
    out[1:, :] |= mask[:-1, :]
    out[:-1, :] |= mask[1:, :]
    out[:, 1:] |= mask[:, :-1]
    out[:, :-1] |= mask[:, 1:]
    return out


def _connected(allowed: np.ndarray, seeds: np.ndarray) -> np.ndarray:
    """The cells of `allowed` reached from `seeds` through 4-neighbours."""
    reached = seeds & allowed
    count = np.count_nonzero(reached)
    while True:
        reached = _grow(reached) & allowed
        grown = np.count_nonzero(reached)
        if grown == count:
            return reached
        count = grown


def _pockets(mask: np.ndarray, min_cells: int, was_air: np.ndarray | None = None
             ) -> np.ndarray:
    """The connected parts (4-neighbours) of `mask` of at least `min_cells` cells that
    touch no edge of the grid and, given `was_air`, lie mostly in it."""
    edge = np.zeros_like(mask)
    edge[0, :] = edge[-1, :] = edge[:, 0] = edge[:, -1] = True
    left = mask & ~_connected(mask, edge)
    out = np.zeros_like(mask)
    while left.any():
        seed = np.zeros_like(mask)
        seed[np.unravel_index(np.argmax(left), left.shape)] = True
        part = _connected(left, seed)
        cells = np.count_nonzero(part)
        if cells >= min_cells and (was_air is None
                                   or 2 * np.count_nonzero(part & was_air) >= cells):
            out |= part
        left &= ~part
    return out


def _sheet_thickness(top_air: np.ndarray, water: np.ndarray) -> np.ndarray:
    """Per column: the water cells in a row directly above its cell top_air (0 where
    top_air is -1, no air under water)."""
    thickness = np.zeros(len(top_air), int)
    for column in np.flatnonzero(top_air >= 0):
        above = water[column, top_air[column] + 1:]
        thickness[column] = above.size if above.all() else int(np.argmin(above))
    return thickness


def _hull_then_air(solid: np.ndarray, air: np.ndarray) -> np.ndarray:
    """Cells whose row, from the centre plane out, meets only air between the hull
    and them."""
    out = np.zeros_like(air)
    behind_hull = solid[0].copy()
    for iy in range(1, air.shape[0]):
        behind_hull = solid[iy] | (behind_hull & air[iy])
        out[iy] = behind_hull & air[iy]
    return out


def _water_beyond(water: np.ndarray) -> np.ndarray:
    """Cells with water further out in their row."""
    out = np.zeros_like(water)
    out[:-1] = np.flip(np.logical_or.accumulate(np.flip(water[1:], 0), axis=0), 0)
    return out


def _in_runs_of(mask: np.ndarray, length: int) -> np.ndarray:
    """The entries of a 1D mask that belong to a run of at least `length` Trues."""
    edges = np.diff(np.concatenate([[0], mask.astype(int), [0]]))
    starts, ends = np.flatnonzero(edges == 1), np.flatnonzero(edges == -1)
    out = np.zeros_like(mask)
    for start, end in zip(starts, ends):
        if end - start >= length:
            out[start:end] = True
    return out


@dataclass(frozen=True)
class SurfaceTopology:
    """What one snapshot's free surface holds: overhang tip, cavity's outer point and
    the deepest air along the hull under water (y, z), each or None; the crest: the
    highest particle of the main water (spray and detached drops left out), its
    centre's height plus dx / 2 and its y."""

    overhang_tip: tuple[float, float] | None
    cavity_outer: tuple[float, float] | None
    crest: float
    ventilation: tuple[float, float] | None = None
    crest_y: float = float("nan")
    #: the cells of air connected to the top of the grid, for the next output's cavities
    atmosphere: np.ndarray | None = field(default=None, repr=False, compare=False)


def surface_topology(grid: SurfaceGrid, fluid_y: np.ndarray, fluid_z: np.ndarray,
                     solid: np.ndarray, previous_atmosphere: np.ndarray | None = None
                     ) -> SurfaceTopology:
    """One snapshot: the fluid particles' positions, and the cells the hull (or any
    wall) holds, `solid` (n_y, n_z); previous_atmosphere: the previous output's
    atmosphere, without which every closed pocket of air counts as trapped."""
    fluid = _erode(_dilate(grid.occupied(fluid_y, fluid_z))) & ~solid
    bottom = np.zeros_like(fluid)
    bottom[:, 0] = True
    water = _connected(fluid, bottom)
    air = ~fluid & ~solid
    top = np.zeros_like(air)
    top[:, -1] = True
    atmosphere = _connected(air, top)
    cavity = air & ~atmosphere
    cy, cz = grid.centres()
    # the highest particle in the main water's cells: its centre plus dx / 2, as
    # the profiles take the surface
    crest = crest_y = float("nan")
    iy, iz = grid.cells(fluid_y, fluid_z)
    inside = (iy >= 0) & (iy < grid.n_y) & (iz >= 0) & (iz < grid.n_z)
    in_water = np.zeros(len(iy), bool)
    in_water[inside] = water[iy[inside], iz[inside]]
    if in_water.any():
        highest = np.flatnonzero(in_water)[np.argmax(np.asarray(fluid_z)[in_water])]
        crest = float(fluid_z[highest] + 0.5 * grid.dx)
        crest_y = float(fluid_y[highest])

    # water above atmosphere in the same column, the air at least MIN_OVERHANG_DEPTH deep
    # water_above[iy, iz]: main water in some cell above (iy, iz)
    water_above = np.zeros_like(water)
    water_above[:, :-1] = np.flip(np.logical_or.accumulate(np.flip(water[:, 1:], 1), axis=1), 1)
    under = atmosphere & water_above
    # air under water along the hull, and reached from the hull through air that
    # lies, row by row, between the hull and the water: ventilation, not a wave's
    # overhang or cavity
    beside_hull = _grow(solid) & ~solid
    between = atmosphere & _hull_then_air(solid, air) & _water_beyond(water)
    vented = _connected(under | between, between & beside_hull) & under
    near_hull = solid
    for _ in range(NEAR_HULL_CELLS):
        near_hull = _grow(near_hull)
    vented |= _connected(cavity, cavity & near_hull & ~solid)
    under &= ~vented
    cavity = cavity & ~vented
    depth = np.zeros(under.shape, int)
    run = np.zeros(under.shape[0], int)
    for k in range(under.shape[1] - 1, -1, -1):
        run = np.where(under[:, k], run + 1, 0)
        depth[:, k] = run
    # each column's highest air under water (-1: none)
    top_air = np.where(under.any(axis=1),
                       under.shape[1] - 1 - np.argmax(under[:, ::-1], axis=1), -1)
    wide = _in_runs_of((depth.max(axis=1) >= MIN_OVERHANG_DEPTH)
                       & (_sheet_thickness(top_air, water) >= MIN_SHEET_CELLS),
                       MIN_OVERHANG_WIDTH)
    tip = None
    if wide.any():
        column = int(np.flatnonzero(wide).max())
        # the water right above that column's air (a sheet of two cells at least)
        tip = (float(cy[column, 0]), float(cz[0, top_air[column] + 1] - 0.5 * grid.dx))
    outer = None
    cavity = _pockets(cavity, MIN_CAVITY_CELLS, previous_atmosphere)
    if cavity.any():
        column = int(np.flatnonzero(cavity.any(axis=1)).max())
        rows = np.flatnonzero(cavity[column])
        outer = (float(cy[column, 0] + 0.5 * grid.dx), float(cz[0, rows].mean()))
    ventilation = None
    if np.count_nonzero(vented) >= MIN_CAVITY_CELLS:
        deepest = np.unravel_index(np.argmin(np.where(vented, cz, np.inf)), vented.shape)
        ventilation = (float(cy[deepest]), float(cz[deepest] - 0.5 * grid.dx))
    return SurfaceTopology(tip, outer, crest, ventilation, crest_y, atmosphere)


def breaking_events(times: Iterable[float],
                    topologies: Iterable[SurfaceTopology], dx: float) -> list[SurfaceEvent]:
    """The overturning, the plunge and the splash-ups, from each snapshot's topology;
    and the first ventilation of the hull's side."""
    events: list[SurfaceEvent] = []
    overturned = plunged = vented = False
    reach = -np.inf
    for time, topology in zip(times, topologies):
        if not vented and topology.ventilation is not None:
            vented = True
            events.append(SurfaceEvent("ventilation", time, *topology.ventilation,
                                       topology.crest))
        if not overturned and topology.overhang_tip is not None:
            overturned = True
            events.append(SurfaceEvent("overturning", time, *topology.overhang_tip,
                                       topology.crest))
        if overturned and not plunged and topology.cavity_outer is not None:
            plunged = True
            reach = topology.cavity_outer[0]
            events.append(SurfaceEvent("plunge", time, *topology.cavity_outer,
                                       topology.crest))
            continue
        if plunged and topology.overhang_tip is not None \
                and topology.overhang_tip[0] > reach + SPLASH_STEP * dx:
            reach = topology.overhang_tip[0]
            events.append(SurfaceEvent("splash-up", time, *topology.overhang_tip,
                                       topology.crest))
    return events


def find_breaking_events(snapshots: Iterable[tuple[float, np.ndarray, np.ndarray]],
                         grid: SurfaceGrid,
                         solid_at: Callable[[float], np.ndarray]) -> list[SurfaceEvent]:
    """snapshots: (time, fluid y, fluid z) in time order; solid_at(t): the solid
    cells of the grid at time t."""
    detector = BreakingDetector(grid, solid_at)
    for time, y, z in snapshots:
        detector.observe(time, y, z)
    return detector.events()


class BreakingDetector:
    """find_breaking_events one snapshot at a time, as a run writes them: ``observe``
    each snapshot's fluid in time order, ``events`` at any time gives those found so
    far."""

    def __init__(self, grid: SurfaceGrid, solid_at: Callable[[float], np.ndarray]):
        self.grid = grid
        self.solid_at = solid_at
        self.times: list[float] = []
        self.topologies: list[SurfaceTopology] = []
        self.atmosphere = None

    def observe(self, time: float, y: np.ndarray, z: np.ndarray) -> None:
        topology = surface_topology(self.grid, y, z, self.solid_at(time), self.atmosphere)
        self.atmosphere = topology.atmosphere
        self.times.append(time)
        self.topologies.append(replace(topology, atmosphere=None))   # one mask kept, not all

    def events(self) -> list[SurfaceEvent]:
        return breaking_events(self.times, self.topologies, self.grid.dx)


def surface_profile(y: np.ndarray, z: np.ndarray, dx: float, half_width: float,
                    bins: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """zeta(y) across a transverse plane [0, half_width]: the highest fluid particle's
    centre plus dx/2 in dx-wide columns (NaN where a column holds no fluid), from the
    fluid's positions (y across, z up); returns the columns' centres and zeta."""
    if bins is None:
        bins = np.arange(0.0, half_width + 0.5 * dx, dx)
    column = np.digitize(y, bins) - 1
    top = np.full(len(bins) - 1, -np.inf)
    inside = (column >= 0) & (column < len(top))
    np.maximum.at(top, column[inside], z[inside])
    top = np.where(np.isfinite(top), top + 0.5 * dx, np.nan)
    return 0.5 * (bins[1:] + bins[:-1]), top
