"""What every scene provides: geometry, probes, scales and a ready solver.

A scene is a dataclass of physical parameters (validated in __post_init__, raising
CaseError that names the parameter) plus a ``scheme``. The command line, the case
files and the output machinery only use the interface below.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from typing import ClassVar, Protocol

from ..core import limits
from ..core.motion import Motion
from ..core.particles import ParticleSet
from ..core.probes import Probe
from ..core.scheme import Scheme
from ..core.solver import AbsorbingLayer, Domain, Solver
from ..progress import ProgressDisplay
from . import checks


class OutputObserver(Protocol):
    """Sees the particles at every output of a run, in time order, and sums up what it
    found for summary.json."""

    def observe(self, time: float, particles: ParticleSet) -> None: ...

    def results(self) -> dict: ...


class Scene(ABC):
    #: name of the built-in case (``pysph-f run NAME``)
    name: ClassVar[str]
    #: one line for ``pysph-f cases``
    description: ClassVar[str]

    scheme: Scheme
    gravity: float

    @property
    @abstractmethod
    def dx(self) -> float:
        """Particle spacing [m]."""

    @property
    @abstractmethod
    def reference_speed(self) -> float:
        """Largest expected flow speed [m/s]; c0 = scheme.c_factor * reference_speed."""

    @property
    @abstractmethod
    def time_scale(self) -> float:
        """Time unit of the scene's non-dimensional results [s]."""

    @property
    @abstractmethod
    def default_t_end(self) -> float:
        """Physical end time of the standard run [s]."""

    @abstractmethod
    def particles(self) -> ParticleSet:
        """Initial particles: fluid, walls and bodies."""

    @abstractmethod
    def domain(self) -> Domain:
        """Box the fluid must stay in."""

    @abstractmethod
    def probes(self) -> list[Probe]:
        """Probes sampled inside the step loop."""

    @property
    def c0(self) -> float:
        return self.scheme.c_factor * self.reference_speed

    @property
    def default_probe_interval(self) -> float:
        return 0.01 * self.time_scale

    @property
    def default_output_interval(self) -> float | None:
        """Snapshot interval when the case gives none [s]; None: a fiftieth of the run."""
        return None

    def preparation_note(self) -> str | None:
        """What building the initial state does besides placing particles, for the
        command line to say before it runs (None: nothing)."""
        return None

    def highlights(self) -> dict:
        """Derived quantities worth a line in ``pysph-f cases`` (name -> value)."""
        return {}

    def motion(self) -> Motion | None:
        """Prescribed motion of the body particles, if any."""
        return None

    def absorbing_layer(self) -> AbsorbingLayer | None:
        """The sponge along edges of the domain that takes out sound and waves, if any."""
        return None

    def key_results(self, times, probes) -> dict:
        """The few numbers that sum up a run of this scene, from its probe series
        (``probes[name]`` sampled at ``times``): the columns a parameter sweep gathers
        (pysph_f.studies.sweep), name -> value. Names carry their unit or scale."""
        return {}

    def estimated_particles(self) -> float:
        """Particles the scene will build, from its geometry alone (nothing is built):
        what pysph_f.run.size checks before a run. By default the most that the
        domain box holds at one particle per dx^2; scenes give their exact count."""
        domain = self.domain()
        return (domain.hi[0] - domain.lo[0]) * (domain.hi[1] - domain.lo[1]) / self.dx**2

    @property
    def preparation_time(self) -> float:
        """Simulated time [s] that initial_particles() runs before t = 0 (0: none)."""
        return 0.0

    def initial_particles(self, progress: ProgressDisplay | None = None) -> ParticleSet:
        """The state a run starts from: particles(), unless a scene prepares it further
        (the sloshing tank lets its still water settle first, shown on ``progress``)."""
        return self.particles()

    def solver(self, probe_interval: float | None = None,
               particles: ParticleSet | None = None,
               progress: ProgressDisplay | None = None) -> Solver:
        """A solver from t = 0 on the scene's initial state, or on ``particles`` (a
        restart's checkpoint: then no initial state is built). ``progress`` shows the
        preparation of the initial state, where there is one."""
        interval = self.default_probe_interval if probe_interval is None else \
            checks.number("probe_interval", probe_interval, positive=True, unit="s")
        if particles is None:  # refuse what this machine cannot hold before building it
            limits.check_particle_memory(self)
            particles = self.initial_particles(progress)
        return Solver(particles, self.scheme, self.dx, self.c0, self.domain(),
                      gravity=(0.0, -self.gravity), motion=self.motion(),
                      probes=self.probes(), probe_interval=interval,
                      capacity=self.particle_capacity(particles),
                      absorbing_layer=self.absorbing_layer())

    def particle_capacity(self, particles: ParticleSet) -> int:
        """Rows the core's state has room for: the particles given, unless the scene's
        bodies create particles during the run (a deforming section sizes it from its
        largest section)."""
        return len(particles.x)

    def warnings(self) -> list[str]:
        """Non-fatal concerns about the parameters (for example a low sound speed)."""
        mach = 1.0 / self.scheme.c_factor
        if mach > 0.1 + 1e-12:
            return [f"scheme.c_factor = {self.scheme.c_factor}: the Mach number "
                    f"{mach:.2f} exceeds 0.1, density errors will exceed about 1 %"]
        return []

    def recorded_values(self) -> dict:
        """The scene's numbers that post-processing needs (sizes, scales, probe places,
        the body's motion law), recorded in the run's metadata ("scene_record") when the
        run starts, so that figures are drawn from the run's files alone. JSON values."""
        return {"rho0": self.scheme.rho0, "gravity": self.gravity, "dx": self.dx,
                "time_scale": self.time_scale}

    def output_observer(self) -> OutputObserver | None:
        """What the scene watches at every output of a run (the breaking events of a
        ship section), or None."""
        return None

    def summary(self) -> dict:
        """Derived quantities worth recording with a run."""
        return {"dx": self.dx, "h": self.scheme.h_ratio * self.dx, "c0": self.c0,
                "reference_speed": self.reference_speed, "time_scale": self.time_scale,
                "mach": self.reference_speed / self.c0,
                "acoustic_dt": self.scheme.cfl * self.scheme.h_ratio * self.dx / self.c0,
                "estimated_steps": math.ceil(self.default_t_end / self.scheme.time_step_bound(
                    self.scheme.h_ratio * self.dx, self.c0))}
