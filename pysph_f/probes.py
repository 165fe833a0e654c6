"""Probes sampled inside the core's step loop, and the time series they produce."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

PRESSURE, ELEVATION, MAX_X, MAX_Y, KINETIC, POTENTIAL, ELASTIC = range(1, 8)


@dataclass(frozen=True)
class Probe:
    """One sampled quantity. Build probes with the constructors below."""

    name: str
    kind: int
    x: float = 0.0
    y: float = 0.0
    param: float = 0.0
    unit: str = ""

    @classmethod
    def pressure(cls, name: str, x: float, y: float) -> "Probe":
        """Shepard-interpolated fluid pressure at (x, y) [Pa]."""
        return cls(name, PRESSURE, x, y, 0.0, "Pa")

    @classmethod
    def elevation(cls, name: str, x: float, y_bottom: float, y_top: float) -> "Probe":
        """Free-surface height on the vertical line x, searched in [y_bottom, y_top] [m]."""
        return cls(name, ELEVATION, x, y_bottom, y_top, "m")

    @classmethod
    def front(cls, name: str, y_bed: float, band: float) -> "Probe":
        """Furthest x of fluid within ``band`` above the bed at y_bed [m]."""
        return cls(name, MAX_X, 0.0, y_bed, band, "m")

    @classmethod
    def column_height(cls, name: str, x_wall: float, band: float) -> "Probe":
        """Highest y of fluid within ``band`` of the wall at x_wall [m]."""
        return cls(name, MAX_Y, x_wall, 0.0, band, "m")

    @classmethod
    def energies(cls) -> list["Probe"]:
        """Kinetic, potential (-sum m g.x) and elastic (Tait) energy of the fluid [J/m]."""
        return [cls("kinetic_energy", KINETIC, unit="J/m"),
                cls("potential_energy", POTENTIAL, unit="J/m"),
                cls("elastic_energy", ELASTIC, unit="J/m")]


class ProbeSeries:
    """Growing time series of every probe: ``series.times`` and ``series[name]``."""

    def __init__(self, probes: list[Probe]):
        names = [p.name for p in probes]
        if len(set(names)) != len(names):
            raise ValueError(f"probe names must be unique: {names}")
        self.probes = list(probes)
        self._times: list[np.ndarray] = []
        self._values: list[np.ndarray] = []

    def append(self, times: np.ndarray, values: np.ndarray) -> None:
        """Add samples; ``values`` has shape (n_samples, n_probes)."""
        if len(times):
            values = np.where(values < -1e300, np.nan, values)  # empty band -> NaN
            self._times.append(np.array(times))
            self._values.append(np.array(values))

    @property
    def times(self) -> np.ndarray:
        return np.concatenate(self._times) if self._times else np.zeros(0)

    @property
    def values(self) -> np.ndarray:
        n = len(self.probes)
        return np.concatenate(self._values) if self._values else np.zeros((0, n))

    @property
    def names(self) -> list[str]:
        return [p.name for p in self.probes]

    def __getitem__(self, name: str) -> np.ndarray:
        return self.values[:, self.names.index(name)]

    def __len__(self) -> int:
        return sum(len(t) for t in self._times)

    def core_arguments(self) -> dict:
        """Probe arrays for the core; one unused slot when there are no probes, since
        the core's arrays may not be empty."""
        if not self.probes:
            return dict(n_probes=0, probe_kind=np.zeros(1, dtype=np.int32), probe_x=np.zeros(1),
                        probe_y=np.zeros(1), probe_param=np.zeros(1))
        return dict(n_probes=len(self.probes),
                    probe_kind=np.array([p.kind for p in self.probes], dtype=np.int32),
                    probe_x=np.array([p.x for p in self.probes], dtype=float),
                    probe_y=np.array([p.y for p in self.probes], dtype=float),
                    probe_param=np.array([p.param for p in self.probes], dtype=float))
