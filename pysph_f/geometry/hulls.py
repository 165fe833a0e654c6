"""Hull descriptions for the 2D+t model of a slender ship.

A ship of length LPP moves at speed U; a transverse plane fixed in space holds at time
t the hull section at xi = U t / LPP behind the forward perpendicular. Each hull gives
its half-breadth b(xi, z) with the derivatives in xi that the deforming section needs:
the contour moves sideways at db/dt = (U / LPP) db/dxi and accelerates at
(U / LPP)^2 d2b/dxi2, so b must be C2 in xi for the wall pressure (which takes the wall
acceleration) to be free of jumps.

Coordinates: xi = (x_FP - x) / LPP (0 at the forward perpendicular, 0.5 amidships),
z up from the calm waterline (the keel of a draft-T hull at z = -T), b >= 0 the
distance from the centre plane, 0 where the plane holds no hull.
"""

from __future__ import annotations

import functools
import math
from abc import ABC, abstractmethod
from dataclasses import dataclass, field

import numpy as np

from ..core.splines import natural_spline, natural_spline_curvature
from ..errors import CaseError
from ..io.reference import load_reference

#: the DTMB 5415 sections shipped in cases/reference, derived from a full-scale STL
#: (their header): LPP 142.0 m, design draft 6.15 m
DTMB5415_SECTIONS = "dtmb5415_sections_halfbreadth_from_stl.csv"
DTMB5415_WATERLINE = "dtmb5415_waterline_halfbreadth_from_stl.csv"
DTMB5415_LPP = 142.0
DTMB5415_DRAFT = 6.15
#: INSEAN model 2340 of DTMB 5415, the source paper's frigate
INSEAN_2340_LPP = 5.72


class Hull(ABC):
    """A hull's half-breadth over the sections xi in [0, xi_max]."""

    lpp: float
    draft: float

    @property
    def xi_max(self) -> float:
        """The last section the description holds."""
        return 1.0

    @abstractmethod
    def section(self, xi: float, z: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """b, db/dxi and d2b/dxi2 [m] of the section xi at the heights z [m]."""

    @abstractmethod
    def keel(self, xi: float) -> tuple[float, float, float]:
        """The section's lowest point z [m] and its first and second derivative in xi."""

    def half_breadth(self, xi: float, z) -> np.ndarray:
        return self.section(xi, np.asarray(z, dtype=float))[0]

    def _check_section(self, xi: float) -> float:
        xi = float(xi)
        if not 0.0 <= xi <= self.xi_max:
            raise CaseError("section", f"xi = {xi:g} is outside the hull description "
                                       f"[0, {self.xi_max:g}]")
        return xi


@dataclass(frozen=True)
class WedgeBow(Hull):
    """A vertical-sided wedge of the given half-angle and draft: each section is a
    vertical plate of half-breadth xi LPP tan(half_angle) from the keel up."""

    half_angle: float = 10.0     # [degrees]
    draft: float = 0.2
    lpp: float = 5.72

    def __post_init__(self):
        if not 0.0 < self.half_angle < 45.0:
            raise CaseError("half_angle", f"must be in (0, 45) degrees, got {self.half_angle}")

    @property
    def xi_max(self) -> float:
        return 1.0

    def section(self, xi, z):
        xi = self._check_section(xi)
        slope = self.lpp * math.tan(math.radians(self.half_angle))
        wet = np.asarray(z) >= -self.draft
        return (np.where(wet, slope * xi, 0.0), np.where(wet, slope, 0.0),
                np.zeros(np.shape(z)))

    def keel(self, xi):
        self._check_section(xi)
        return -self.draft, 0.0, 0.0


@dataclass(frozen=True)
class WigleyHull(Hull):
    """The Wigley hull: b = (B / 2) (1 - (2 x / L)^2) (1 - (z / T)^2) below the waterline,
    x measured from amidships, wall-sided above it."""

    lpp: float = 2.5
    beam: float = 0.25
    draft: float = 0.15625

    def section(self, xi, z):
        xi = self._check_section(xi)
        z = np.asarray(z, dtype=float)
        x = self.lpp * (0.5 - xi)
        depth = np.clip(z / self.draft, -1.0, 0.0)
        vertical = 0.5 * self.beam * (1.0 - depth**2) * (z >= -self.draft)
        b = vertical * (1.0 - (2.0 * x / self.lpp) ** 2)
        # d/dxi (1 - (2x/L)^2) = 8 x / L, d2/dxi2 = -8 (dx/dxi = -L)
        return b, vertical * 8.0 * x / self.lpp, -8.0 * vertical

    def keel(self, xi):
        self._check_section(xi)
        return -self.draft, 0.0, 0.0


@dataclass(frozen=True)
class OffsetsHull(Hull):
    """A hull from an offsets table: half-breadths at heights z_levels for the sections
    xi_stations, and each section's lowest point. Between stations each height level
    is a natural cubic spline in xi (C2: smooth contour velocity and acceleration);
    between levels b is linear in z, and below the lowest level it falls linearly to
    zero at the section's lowest point (the table says nothing in between: the sonar
    dome of DTMB 5415 is drawn so). A level that the first section does not reach
    (its keel above the level, no breadth there) starts where the keel line comes
    down to it, at zero breadth, and its spline runs from that point: no level holds
    breadth before the keel reaches it, and none appears at once across a level.
    (DTMB 5415's keel falls 0.35 m between its first two stations. Splined from the
    stem, the levels held up to 52 mm of breadth above a keel that had not reached
    them, and where the keel passed the lowest level the contour's corner crossed
    that breadth within a step of the table, at hundreds of m/s.) The lowest points
    are a natural spline in xi too; where the dome ends (xi 0.1 to 0.125 on DTMB 5415,
    the keel rising 1.4 m at full scale within 0.025 LPP) it overshoots the flat keel
    by up to 0.14 m (T / 44) before settling: within a particle spacing at draft / 40,
    and to be revisited with the deforming-section law.

    xi_stations   (n,) increasing, from 0
    z_levels      (m,) increasing heights above the waterline [m]
    breadths      (n, m) half-breadths [m], 0 where the plane holds no hull
    keel_depths   (n,) z of each section's lowest point [m]
    """

    xi_stations: np.ndarray = field(repr=False, default=None)
    z_levels: np.ndarray = field(repr=False, default=None)
    breadths: np.ndarray = field(repr=False, default=None)
    keel_depths: np.ndarray = field(repr=False, default=None)
    lpp: float = INSEAN_2340_LPP
    draft: float = INSEAN_2340_LPP * DTMB5415_DRAFT / DTMB5415_LPP

    def __post_init__(self):
        xi, z = np.asarray(self.xi_stations, float), np.asarray(self.z_levels, float)
        b, keel = np.asarray(self.breadths, float), np.asarray(self.keel_depths, float)
        if xi.ndim != 1 or len(xi) < 3 or np.any(np.diff(xi) <= 0) or xi[0] != 0.0:
            raise CaseError("xi_stations", "need at least three increasing sections from 0")
        if z.ndim != 1 or len(z) < 2 or np.any(np.diff(z) <= 0):
            raise CaseError("z_levels", "need at least two increasing heights")
        if b.shape != (len(xi), len(z)) or keel.shape != xi.shape:
            raise CaseError("breadths", f"expected ({len(xi)}, {len(z)}) half-breadths and "
                                        f"{len(xi)} keel depths")
        if not (np.all(np.isfinite(b)) and np.all(b >= 0) and np.all(np.isfinite(keel))):
            raise CaseError("breadths", "half-breadths must be finite and >= 0")
        for name, value in (("xi_stations", xi), ("z_levels", z), ("breadths", b),
                            ("keel_depths", keel)):
            value = value.copy()
            value.setflags(write=False)     # a hull is shared (dtmb5415 is built once)
            object.__setattr__(self, name, value)
        object.__setattr__(self, "_keel_curvature", natural_spline_curvature(xi, keel))
        object.__setattr__(self, "_level_splines",
                           [self._level_spline(j) for j in range(len(z))])

    @classmethod
    def from_table(cls, rows: np.ndarray, table_lpp: float, table_draft: float,
                   lpp: float) -> "OffsetsHull":
        """From the rows (xi, x, z/T, z, b) of an offsets CSV in the layout of
        cases/reference/dtmb5415_sections_halfbreadth_from_stl.csv (z/T = -1 marks a
        section's lowest point, in its z column; b NaN where the plane cuts no hull),
        measured on a hull of length table_lpp and draft table_draft [m], scaled to
        length lpp."""
        scale = lpp / table_lpp
        xi_all, z_over_t, z_base, b = rows[:, 0], rows[:, 2], rows[:, 3], rows[:, 4]
        stations = np.unique(xi_all)
        lowest = z_over_t == -1
        levels = np.unique(z_over_t[~lowest])
        breadths = np.zeros((len(stations), len(levels)))
        keel = np.zeros(len(stations))
        for i, xi in enumerate(stations):
            at = xi_all == xi
            for j, level in enumerate(levels):
                value = b[at & (z_over_t == level) & ~lowest]
                breadths[i, j] = value[0] if len(value) and np.isfinite(value[0]) else 0.0
            keel[i] = z_base[at & lowest][0]
        # z from the waterline: z_base - T
        return cls(xi_stations=stations, z_levels=(levels * table_draft - table_draft) * scale,
                   breadths=breadths * scale, keel_depths=(keel - table_draft) * scale,
                   lpp=lpp, draft=table_draft * scale)

    @classmethod
    def dtmb5415(cls, lpp: float = INSEAN_2340_LPP) -> "OffsetsHull":
        """DTMB 5415, forward half, scaled to length lpp (default INSEAN model 2340).
        Built once per length: its level splines take tens of milliseconds, and a scene
        asks for its hull at every derived quantity."""
        return _dtmb5415(float(lpp))

    @property
    def xi_max(self) -> float:
        return float(self.xi_stations[-1])

    def _level_spline(self, j: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Knots, breadths and curvatures of level j's spline in xi: from the first
        station, or, where the first section's keel lies above the level with no
        breadth on it, from the point where the keel line comes down to the level."""
        xi, breadths, level = self.xi_stations, self.breadths[:, j], self.z_levels[j]
        below = np.nonzero(self.keel_depths < level)[0]
        if self.keel_depths[0] > level and breadths[0] == 0.0 and len(below) \
                and np.all(breadths[:below[0]] == 0.0):
            start = self._keel_crossing(level, xi[below[0] - 1], xi[below[0]])
            knots = np.concatenate([[start], xi[below[0]:]])
            values = np.concatenate([[0.0], breadths[below[0]:]])
        else:
            knots, values = xi, breadths
        return knots, values, natural_spline_curvature(knots, values)

    def _keel_crossing(self, level: float, lo: float, hi: float) -> float:
        """The section in (lo, hi) where the keel line comes down to ``level``
        (above it at lo, below at hi), by bisection."""
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if self.keel(mid)[0] > level else (lo, mid)
        return 0.5 * (lo + hi)

    def _levels(self, xi: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """b and its xi derivatives on every height level at the section xi (0 on a
        level before its spline starts)."""
        values = np.zeros((3, len(self.z_levels)))
        at = np.array([xi])
        for j, (knots, breadths, curvature) in enumerate(self._level_splines):
            if xi >= knots[0]:
                q, dq, ddq = natural_spline(knots, breadths, curvature, at)
                values[:, j] = q[0], dq[0], ddq[0]
        return values[0], values[1], values[2]

    def section(self, xi, z):
        xi = self._check_section(xi)
        z = np.asarray(z, dtype=float)
        breadth, rate, rate2 = self._levels(xi)
        # a spline through a level that starts at zero can dip below it
        levels = (np.clip(breadth, 0.0, None), rate, rate2)
        keel, keel_rate, keel_rate2 = self.keel(xi)
        lowest = self.z_levels[0]
        b, rate, rate2 = (np.interp(z, self.z_levels, values) for values in levels)
        below = z < lowest
        if keel < lowest and np.any(below):
            # b = b_lowest(xi) w(xi, z), w = (z - keel) / (lowest - keel): linear from the
            # keel (b = 0) up to the lowest level
            span = lowest - keel
            w = np.clip((z - keel) / span, 0.0, 1.0)
            under = (z - lowest) * (z >= keel)
            w1 = keel_rate * under / span**2
            w2 = keel_rate2 * under / span**2 + 2 * keel_rate**2 * under / span**3
            v, v1, v2 = (values[0] for values in levels)
            b = np.where(below, v * w, b)
            rate = np.where(below, v1 * w + v * w1, rate)
            rate2 = np.where(below, v2 * w + 2 * v1 * w1 + v * w2, rate2)
        elif np.any(below):
            b, rate, rate2 = (np.where(below, 0.0, values) for values in (b, rate, rate2))
        # a clipped spline has no slope where it is clipped
        wet = b > 0
        return b, np.where(wet, rate, 0.0), np.where(wet, rate2, 0.0)

    def keel(self, xi):
        xi = self._check_section(xi)
        q, dq, ddq = natural_spline(self.xi_stations, self.keel_depths, self._keel_curvature,
                                    np.array([xi]))
        return float(q[0]), float(dq[0]), float(ddq[0])


#: the hulls a ship section can name
HULLS = ("wedge", "wigley", "dtmb5415")


def hull_of(name: str, half_angle: float = 10.0, draft: float = 0.2) -> Hull:
    """The hull a 2D+t case names: the wedge bow (its half-angle [degrees] and draft
    [m]), the Wigley hull (its draft) or DTMB 5415 (INSEAN model 2340, its own draft)."""
    if name == "wedge":
        return WedgeBow(half_angle=half_angle, draft=draft)
    if name == "wigley":
        return WigleyHull(draft=draft)
    if name == "dtmb5415":
        return OffsetsHull.dtmb5415()
    raise CaseError("hull", f"{name!r} is not one of {', '.join(HULLS)}")


@functools.lru_cache(maxsize=8)
def _dtmb5415(lpp: float) -> OffsetsHull:
    return OffsetsHull.from_table(load_reference(DTMB5415_SECTIONS), DTMB5415_LPP,
                                  DTMB5415_DRAFT, lpp)
