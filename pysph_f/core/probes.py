"""Probes sampled inside the core's step loop, and the time series they produce.

The kind codes are the core's (fortran/core/sph_codes.f90, read through _codes). Probes "in the body frame"
are fixed to the moving body (a sloshing tank): their coordinates are body-frame
coordinates, and the core moves them with the body's law at every sample.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from .. import _codes

PRESSURE, ELEVATION = _codes.PROBE_PRESSURE, _codes.PROBE_ELEVATION
MAX_X, MAX_Y = _codes.PROBE_MAX_X, _codes.PROBE_MAX_Y
KINETIC, POTENTIAL = _codes.PROBE_KINETIC_ENERGY, _codes.PROBE_POTENTIAL_ENERGY
ELASTIC = _codes.PROBE_ELASTIC_ENERGY
BODY_PRESSURE, BODY_ELEVATION = _codes.PROBE_BODY_PRESSURE, _codes.PROBE_BODY_ELEVATION
BODY_RUNUP = _codes.PROBE_BODY_RUNUP
LOAD_X, LOAD_Y, LOAD_MOMENT = _codes.PROBE_LOAD_X, _codes.PROBE_LOAD_Y, _codes.PROBE_LOAD_MOMENT
BODY_POWER, WORK = _codes.PROBE_BODY_POWER, _codes.PROBE_WORK
VISCOUS_DISSIPATION = _codes.PROBE_VISCOUS_DISSIPATION
DIFFUSIVE_DISSIPATION = _codes.PROBE_DIFFUSIVE_DISSIPATION
BODY_X, BODY_Y, BODY_THETA = _codes.PROBE_BODY_X, _codes.PROBE_BODY_Y, _codes.PROBE_BODY_THETA
WALL_WORK = _codes.PROBE_WALL_WORK

#: kinds whose value comes from the fluid's momentum balance (sph_loads.f90)
LOAD_PROBE_KINDS = {LOAD_X, LOAD_Y, LOAD_MOMENT, BODY_POWER, WORK}
#: kinds that read the energy budget's time integrals (sph_probes.F90, probes_track_energy)
BUDGET_PROBE_KINDS = {WORK, VISCOUS_DISSIPATION, DIFFUSIVE_DISSIPATION, WALL_WORK}
#: kind code -> name, as stored with each probe series
KIND_NAMES = {PRESSURE: "pressure", ELEVATION: "elevation", MAX_X: "front",
              MAX_Y: "column_height", KINETIC: "kinetic_energy",
              POTENTIAL: "potential_energy", ELASTIC: "elastic_energy",
              BODY_PRESSURE: "body_pressure", BODY_ELEVATION: "body_elevation",
              BODY_RUNUP: "body_runup", LOAD_X: "load_x", LOAD_Y: "load_y",
              LOAD_MOMENT: "load_moment", BODY_POWER: "body_power", WORK: "work",
              VISCOUS_DISSIPATION: "viscous_dissipation",
              DIFFUSIVE_DISSIPATION: "diffusive_dissipation", BODY_X: "body_x",
              BODY_Y: "body_y", BODY_THETA: "body_theta", WALL_WORK: "wall_work"}


@dataclass(frozen=True)
class Probe:
    """One sampled quantity. Build probes with the constructors below."""

    name: str
    kind: int
    x: float = 0.0
    y: float = 0.0
    param: float = 0.0
    unit: str = ""
    #: the body (1, 2, ...) whose frame or contour a body probe follows
    body: int = 1

    def of_body(self, body: int) -> "Probe":
        """The same probe on another body of a run with several."""
        return replace(self, body=int(body))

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

    @classmethod
    def dissipation(cls) -> list["Probe"]:
        """Energy taken out of the fluid since t = 0 by the viscosity (artificial and
        laminar together) and by the density diffusion, each summed from its own term in the pair loop, and the
        work of the wall condition: the boundary particles' pressure acting on the
        fluid's motion relative to them, which a physical wall does not do [J/m]."""
        return [cls("viscous_dissipation", VISCOUS_DISSIPATION, unit="J/m"),
                cls("diffusive_dissipation", DIFFUSIVE_DISSIPATION, unit="J/m"),
                cls("wall_work", WALL_WORK, unit="J/m")]

    # --- fixed to the moving body (x, y in its frame) -------------------------------

    @classmethod
    def body_pressure(cls, name: str, x: float, y: float) -> "Probe":
        """Fluid pressure at the body-frame point (x, y), moving with the body [Pa]; on
        a deforming section, x out from the contour at the height y."""
        return cls(name, BODY_PRESSURE, x, y, 0.0, "Pa")

    @classmethod
    def body_elevation(cls, name: str, x: float, y_bottom: float, length: float) -> "Probe":
        """Free surface on the line from the body-frame point (x, y_bottom) along the
        body's up direction (it tilts when the body rolls): its distance from that
        point [m], 0 when the line is dry."""
        return cls(name, BODY_ELEVATION, x, y_bottom, length, "m")

    @classmethod
    def body_runup(cls, name: str, x_lo: float, width: float) -> "Probe":
        """Highest body-frame y of fluid whose body-frame x is in [x_lo, x_lo + width]:
        the run-up along a wall [m]."""
        return cls(name, BODY_RUNUP, x_lo, 0.0, width, "m")

    @classmethod
    def body_loads(cls) -> list["Probe"]:
        """Force of the fluid on the body [N/m], its moment about the moving pivot
        [N m/m], the power the body puts into the fluid [W/m] and its time integral,
        the work [J/m]. Every boundary particle must belong to the body, the run's
        only one (the solver refuses them with several bodies)."""
        return [cls("force_x", LOAD_X, unit="N/m"), cls("force_y", LOAD_Y, unit="N/m"),
                cls("moment", LOAD_MOMENT, unit="N m/m"), cls("power", BODY_POWER, unit="W/m"),
                cls("work", WORK, unit="J/m")]

    @classmethod
    def body_motion(cls) -> list["Probe"]:
        """The body's own displacement X, Y [m] and rotation theta [rad], as the run
        applied it."""
        return [cls("body_x", BODY_X, unit="m"), cls("body_y", BODY_Y, unit="m"),
                cls("body_theta", BODY_THETA, unit="rad")]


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
        """Probe arrays for the core: the kinds, and x, y, param and the body as the
        columns of probe_geometry (fortran/core/sph_codes.f90); one unused slot when
        there are no probes, since the core's arrays may not be empty."""
        slots = max(len(self.probes), 1)
        kinds = np.zeros(slots, dtype=np.int32)
        geometry = np.zeros((slots, _codes.PROBE_GEOMETRY_COUNT), order="F")
        for row, probe in enumerate(self.probes):
            kinds[row] = probe.kind
            geometry[row, _codes.PROBE_GEOMETRY_X - 1] = probe.x
            geometry[row, _codes.PROBE_GEOMETRY_Y - 1] = probe.y
            geometry[row, _codes.PROBE_GEOMETRY_PARAM - 1] = probe.param
            geometry[row, _codes.PROBE_GEOMETRY_BODY - 1] = probe.body
        if not self.probes:
            geometry[0, _codes.PROBE_GEOMETRY_BODY - 1] = 1
        return dict(n_probes=len(self.probes), probe_kind=kinds, probe_geometry=geometry)
