"""Prescribed rigid motion of body particles, evaluated by the core at every sub-step.

Position of a body particle at time t: x = pivot + (X, Y) + R(theta) (x_ref - pivot).

The Adami wall condition puts the wall's acceleration into the wall pressure, so a
jump in the acceleration is a pressure jump at every wall particle. Both laws are
therefore C2 in time: the harmonic law starts through the quintic smoothstep ramp
(displacement, velocity and acceleration continuous at both of its ends) and a
table is interpolated by a natural cubic spline. The methods here evaluate the
same formulas as the core (fortran/core/sph_motion.f90); tests hold them together.
"""

from __future__ import annotations

import csv
import dataclasses
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .. import _codes
from ..errors import CaseError
from .splines import natural_spline, natural_spline_curvature

LAW_NONE, LAW_HARMONIC, LAW_TABLE = _codes.MOTION_NONE, _codes.MOTION_HARMONIC, _codes.MOTION_TABLE
#: start ramps: the default is C2 at both ends; the half-cosine (acceleration jumps
#: where it ends) is kept to show what that does to the wall pressure
RAMP_SHAPES = {"smoothstep": _codes.RAMP_SMOOTHSTEP, "half_cosine": _codes.RAMP_HALF_COSINE}


def motion_parameters(**values) -> np.ndarray:
    """A law's parameters for the core, by name (pivot, ramp_time, amplitude, omega,
    phase), at the positions of fortran/core/sph_codes.f90; the rest zero."""
    params = np.zeros(_codes.MOTION_PARAM_COUNT)
    for name, value in values.items():
        start = getattr(_codes, f"MOTION_PARAM_{name.upper()}") - 1
        value = np.atleast_1d(np.asarray(value, dtype=float))
        params[start:start + len(value)] = value
    return params


@dataclass(frozen=True)
class Motion:
    """No motion: the base of the prescribed laws."""

    def core_arguments(self) -> dict:
        return dict(motion_law=LAW_NONE, motion_params=motion_parameters(),
                    ramp_shape=RAMP_SHAPES["smoothstep"],
                    table_t=np.zeros(1), table_q=np.zeros(3))

    def evaluate(self, t) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(X, Y, theta) and their first and second time derivatives at the times t,
        each of shape t.shape + (3,)."""
        shape = np.shape(t) + (3,)
        return np.zeros(shape), np.zeros(shape), np.zeros(shape)

    def position(self, t) -> np.ndarray:
        """(X, Y, theta) at time(s) t."""
        return self.evaluate(t)[0]

    def velocity(self, t) -> np.ndarray:
        return self.evaluate(t)[1]

    def acceleration(self, t) -> np.ndarray:
        return self.evaluate(t)[2]

    @property
    def pivot_point(self) -> tuple[float, float]:
        return (0.0, 0.0)

    def is_moving(self) -> bool:
        return False

    def excursion(self, t_end: float, samples: int = 4001) -> np.ndarray:
        """(X, Y, theta) at ``samples`` times in [0, t_end]: what the body sweeps."""
        return self.position(np.linspace(0.0, t_end, samples))

    def to_world(self, q: np.ndarray, x_ref, y_ref) -> tuple[np.ndarray, np.ndarray]:
        """World coordinates of body-frame points when the body is at q = (X, Y, theta)."""
        px, py = self.pivot_point
        c, s = math.cos(q[2]), math.sin(q[2])
        rx, ry = np.asarray(x_ref) - px, np.asarray(y_ref) - py
        return px + q[0] + c * rx - s * ry, py + q[1] + s * rx + c * ry

    def to_body(self, q: np.ndarray, x, y) -> tuple[np.ndarray, np.ndarray]:
        """Body-frame coordinates of world points when the body is at q."""
        px, py = self.pivot_point
        c, s = math.cos(q[2]), math.sin(q[2])
        rx, ry = np.asarray(x) - px - q[0], np.asarray(y) - py - q[1]
        return px + c * rx + s * ry, py - s * rx + c * ry


def start_ramp(shape: str, ramp_time: float, t) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Ramp r(t) from 0 to 1 over ramp_time and its first two derivatives."""
    t = np.asarray(t, dtype=float)
    if ramp_time <= 0:
        return np.ones_like(t), np.zeros_like(t), np.zeros_like(t)
    s = np.clip(t / ramp_time, 0.0, 1.0)
    inside = (t > 0) & (t < ramp_time)
    if shape == "half_cosine":
        w = math.pi / ramp_time
        r = 0.5 * (1 - np.cos(math.pi * s))
        dr = np.where(inside, 0.5 * w * np.sin(math.pi * s), 0.0)
        ddr = np.where(inside, 0.5 * w * w * np.cos(math.pi * s), 0.0)
    else:
        r = s**3 * (10 - 15 * s + 6 * s * s)
        dr = np.where(inside, 30 * s * s * (1 - s) ** 2 / ramp_time, 0.0)
        ddr = np.where(inside, 60 * s * (1 - s) * (1 - 2 * s) / ramp_time**2, 0.0)
    return r, dr, ddr


@dataclass(frozen=True)
class HarmonicMotion(Motion):
    """X = A_x sin(w_x t + phi_x), likewise Y and theta (roll, about ``pivot``), each
    multiplied by a ramp from 0 to 1 over ``ramp_time`` for a smooth start
    (``ramp_shape``: smoothstep, the default, or half_cosine)."""

    amplitude: tuple[float, float, float] = (0.0, 0.0, 0.0)
    period: tuple[float, float, float] = (1.0, 1.0, 1.0)
    phase: tuple[float, float, float] = (0.0, 0.0, 0.0)
    pivot: tuple[float, float] = (0.0, 0.0)
    ramp_time: float = 0.0
    ramp_shape: str = "smoothstep"

    def __post_init__(self):
        if any(not (p > 0 and math.isfinite(p)) for p in self.period):
            raise CaseError("motion.period", "periods must be positive and finite")
        if not (self.ramp_time >= 0 and math.isfinite(self.ramp_time)):
            raise CaseError("motion.ramp_time", f"must be >= 0, got {self.ramp_time}")
        if self.ramp_shape not in RAMP_SHAPES:
            raise CaseError("motion.ramp_shape", f"{self.ramp_shape!r} is not one of "
                                                 f"{', '.join(RAMP_SHAPES)}")
        if not all(math.isfinite(v) for v in (*self.amplitude, *self.phase, *self.pivot)):
            raise CaseError("motion.amplitude", "amplitudes, phases and pivot must be finite")

    @classmethod
    def sway(cls, amplitude: float, period: float, ramp_time: float = 0.0,
             ramp_shape: str = "smoothstep",
             pivot: tuple[float, float] = (0.0, 0.0)) -> "HarmonicMotion":
        """Horizontal motion; ``pivot`` only sets the point that the loads' moment is
        taken about (it moves with the body)."""
        return cls(amplitude=(amplitude, 0.0, 0.0), period=(period, 1.0, 1.0),
                   pivot=pivot, ramp_time=ramp_time, ramp_shape=ramp_shape)

    @classmethod
    def roll(cls, amplitude_rad: float, period: float, pivot: tuple[float, float],
             ramp_time: float = 0.0, ramp_shape: str = "smoothstep") -> "HarmonicMotion":
        return cls(amplitude=(0.0, 0.0, amplitude_rad), period=(1.0, 1.0, period),
                   pivot=pivot, ramp_time=ramp_time, ramp_shape=ramp_shape)

    @property
    def omega(self) -> tuple[float, float, float]:
        return tuple(2 * math.pi / p for p in self.period)

    @property
    def pivot_point(self) -> tuple[float, float]:
        return tuple(self.pivot)

    def is_moving(self) -> bool:
        return any(a != 0 for a in self.amplitude)

    def core_arguments(self) -> dict:
        params = motion_parameters(pivot=self.pivot, ramp_time=self.ramp_time,
                                   amplitude=self.amplitude, omega=self.omega, phase=self.phase)
        return dict(motion_law=LAW_HARMONIC, motion_params=params,
                    ramp_shape=RAMP_SHAPES[self.ramp_shape],
                    table_t=np.zeros(1), table_q=np.zeros(3))

    def evaluate(self, t):
        t = np.asarray(t, dtype=float)
        r, dr, ddr = start_ramp(self.ramp_shape, self.ramp_time, t)
        q, dq, ddq = (np.empty(t.shape + (3,)) for _ in range(3))
        for k, (a, w, phi) in enumerate(zip(self.amplitude, self.omega, self.phase)):
            s = a * np.sin(w * t + phi)
            c = a * w * np.cos(w * t + phi)
            q[..., k] = r * s
            dq[..., k] = dr * s + r * c
            ddq[..., k] = ddr * s + 2 * dr * c - r * w * w * s
        return q, dq, ddq


@dataclass(frozen=True)
class TabulatedMotion(Motion):
    """(X, Y, theta) at tabulated times, interpolated by a natural cubic spline (C2,
    so the wall acceleration is continuous); held at the end values, at rest,
    outside the table. A table should start and end at rest."""

    times: tuple[float, ...] = ()
    values: tuple[tuple[float, float, float], ...] = ()
    pivot: tuple[float, float] = (0.0, 0.0)

    def __post_init__(self):
        t = np.asarray(self.times, dtype=float)
        q = np.asarray(self.values, dtype=float)
        if t.ndim != 1 or len(t) < 2 or np.any(np.diff(t) <= 0):
            raise CaseError("motion.times", "need at least two strictly increasing times")
        if q.shape != (len(t), 3):
            raise CaseError("motion.values", f"expected shape ({len(t)}, 3), got {q.shape}")
        if not (np.all(np.isfinite(t)) and np.all(np.isfinite(q))):
            raise CaseError("motion.values", "the table holds a value that is not finite")

    @classmethod
    def from_csv(cls, path, pivot: tuple[float, float] = (0.0, 0.0),
                 angle_unit: str = "rad") -> "TabulatedMotion":
        """A measured motion: a CSV file with the columns t [s], x [m], y [m], theta
        (radians, or degrees with angle_unit="deg"), one header row naming them, and
        # comment lines anywhere before it."""
        path = Path(path)
        if not path.is_file():
            raise CaseError("motion_table", f"no such file: {path}")
        with open(path, newline="") as file:
            rows = [row for row in csv.reader(line for line in file
                                              if line.strip() and not line.startswith("#"))]
        if not rows:
            raise CaseError("motion_table", f"{path} holds no rows")
        header = [name.strip().lower() for name in rows[0]]
        if header[:4] != ["t", "x", "y", "theta"]:
            raise CaseError("motion_table", f"{path}: the header must be t, x, y, theta, "
                                            f"got {', '.join(rows[0])}")
        try:
            table = np.array([[float(v) for v in row[:4]] for row in rows[1:]])
        except ValueError as error:
            raise CaseError("motion_table", f"{path}: {error}") from None
        if table.ndim != 2 or table.shape[0] < 2 or table.shape[1] != 4:
            raise CaseError("motion_table", f"{path}: need at least two rows of four values")
        if angle_unit not in ("rad", "deg"):
            raise CaseError("motion_table_angle_unit", f"{angle_unit!r} is not rad or deg")
        if angle_unit == "deg":
            table[:, 3] = np.radians(table[:, 3])
        return cls(times=tuple(table[:, 0]), values=tuple(map(tuple, table[:, 1:])),
                   pivot=pivot)

    @property
    def pivot_point(self) -> tuple[float, float]:
        return tuple(self.pivot)

    def is_moving(self) -> bool:
        return bool(np.any(np.asarray(self.values) != np.asarray(self.values)[0]))

    def core_arguments(self) -> dict:
        return dict(motion_law=LAW_TABLE, motion_params=motion_parameters(pivot=self.pivot),
                    ramp_shape=RAMP_SHAPES["smoothstep"],
                    table_t=np.asarray(self.times, dtype=float),
                    table_q=np.asarray(self.values, dtype=float).ravel())

    def evaluate(self, t):
        times = np.asarray(self.times, dtype=float)
        values = np.asarray(self.values, dtype=float)
        curvature = natural_spline_curvature(times, values)
        t = np.asarray(t, dtype=float)
        flat = t.ravel()
        q, dq, ddq = natural_spline(times, values, curvature, flat)
        before, after = flat <= times[0], flat >= times[-1]
        q[before], q[after] = values[0], values[-1]
        dq[before | after] = 0.0
        ddq[before | after] = 0.0
        shape = t.shape + (3,)
        return q.reshape(shape), dq.reshape(shape), ddq.reshape(shape)


def motion_record(motion: Motion) -> dict | None:
    """A rigid law as JSON values, for the run's metadata (motion_from_record builds it
    again); None for a law it does not cover (a deforming section)."""
    if isinstance(motion, (HarmonicMotion, TabulatedMotion)):
        law = "harmonic" if isinstance(motion, HarmonicMotion) else "table"
        return {"law": law, **{f.name: _as_lists(getattr(motion, f.name))
                               for f in dataclasses.fields(motion)}}
    if type(motion) is Motion:
        return {"law": "none"}
    return None


def motion_from_record(record: dict) -> Motion:
    """The law that motion_record wrote."""
    values = {key: _as_tuples(value) for key, value in record.items() if key != "law"}
    laws = {"none": Motion, "harmonic": HarmonicMotion, "table": TabulatedMotion}
    return laws[record["law"]](**values)


def _as_lists(value):
    return [_as_lists(item) for item in value] if isinstance(value, tuple) else value


def _as_tuples(value):
    return tuple(_as_tuples(item) for item in value) if isinstance(value, list) else value
