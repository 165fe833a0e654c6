"""Prescribed rigid motion of body particles, evaluated by the core at every sub-step.

Position of a body particle at time t: x = pivot + (X, Y) + R(theta) (x_ref - pivot).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .errors import CaseError

LAW_NONE, LAW_HARMONIC, LAW_TABLE = 0, 1, 2


@dataclass(frozen=True)
class Motion:
    """No motion: the base of the prescribed laws."""

    def core_arguments(self) -> dict:
        return dict(motion_law=LAW_NONE, motion_params=np.zeros(12),
                    table_t=np.zeros(1), table_q=np.zeros(3))

    def position(self, t: float) -> np.ndarray:
        """(X, Y, theta) at time t."""
        return np.zeros(3)


@dataclass(frozen=True)
class HarmonicMotion(Motion):
    """X = A_x sin(w_x t + phi_x), likewise Y and theta (roll), each multiplied by a
    half-cosine ramp from 0 to 1 over ``ramp_time`` for a smooth start."""

    amplitude: tuple[float, float, float] = (0.0, 0.0, 0.0)
    period: tuple[float, float, float] = (1.0, 1.0, 1.0)
    phase: tuple[float, float, float] = (0.0, 0.0, 0.0)
    pivot: tuple[float, float] = (0.0, 0.0)
    ramp_time: float = 0.0

    def __post_init__(self):
        if any(p <= 0 for p in self.period):
            raise CaseError("motion.period", "periods must be positive")
        if self.ramp_time < 0:
            raise CaseError("motion.ramp_time", "must be >= 0")

    @classmethod
    def sway(cls, amplitude: float, period: float, ramp_time: float = 0.0) -> "HarmonicMotion":
        return cls(amplitude=(amplitude, 0.0, 0.0), period=(period, 1.0, 1.0), ramp_time=ramp_time)

    @classmethod
    def roll(cls, amplitude_rad: float, period: float, pivot: tuple[float, float],
             ramp_time: float = 0.0) -> "HarmonicMotion":
        return cls(amplitude=(0.0, 0.0, amplitude_rad), period=(1.0, 1.0, period),
                   pivot=pivot, ramp_time=ramp_time)

    @property
    def omega(self) -> tuple[float, float, float]:
        return tuple(2 * math.pi / p for p in self.period)

    def core_arguments(self) -> dict:
        params = np.array([*self.pivot, self.ramp_time, *self.amplitude, *self.omega, *self.phase])
        return dict(motion_law=LAW_HARMONIC, motion_params=params,
                    table_t=np.zeros(1), table_q=np.zeros(3))

    def position(self, t: float) -> np.ndarray:
        if self.ramp_time > 0 and t < self.ramp_time:
            ramp = 0.5 * (1 - math.cos(math.pi * max(t, 0.0) / self.ramp_time))
        else:
            ramp = 1.0
        return np.array([ramp * a * math.sin(w * t + ph)
                         for a, w, ph in zip(self.amplitude, self.omega, self.phase)])


@dataclass(frozen=True)
class TabulatedMotion(Motion):
    """(X, Y, theta) at tabulated times, cubic Hermite interpolation in the core."""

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

    def core_arguments(self) -> dict:
        params = np.zeros(12)
        params[0:2] = self.pivot
        return dict(motion_law=LAW_TABLE, motion_params=params,
                    table_t=np.asarray(self.times, dtype=float),
                    table_q=np.asarray(self.values, dtype=float).ravel())

    def position(self, t: float) -> np.ndarray:
        q = np.asarray(self.values, dtype=float)
        return np.array([np.interp(t, self.times, q[:, k]) for k in range(3)])
