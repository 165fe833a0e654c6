"""The solver: advances a ParticleSet with a Scheme inside the Fortran core.

Python is entered only between calls to :meth:`Solver.advance_to`; the whole step
loop (sort, boundary motion, rates, predictor-corrector, probes) runs in Fortran.
"""

from __future__ import annotations

import math
import numbers
import os
import signal
import threading
import time as _time
from dataclasses import dataclass

import numpy as np

from .. import _codes, _core
from ..errors import STATUS_ERRORS, STATUS_STOP_REQUESTED, CaseError, StopRequested
from .motion import Motion
from .particles import BODY, INT_FIELDS, REAL_FIELDS, WALL, ParticleSet
from .probes import BUDGET_PROBE_KINDS, LOAD_PROBE_KINDS, Probe, ProbeSeries
from .scheme import (DIFFUSION_FORMS, KERNELS, REINIT_FORMS, SHIFTING_FORMS, TENSILE_CONTROLS,
                     VISCOUS_FORMS, WALL_CONDITIONS, Scheme)
from .thread_policy import ThreadPolicy, available_cpus

#: the energy budget's time integrals kept by the core (run_clock_t%budget)
BUDGET_TERMS = 4


@dataclass(frozen=True)
class Domain:
    """Box that fluid particles must stay in (and that bounds the cell grid).
    A periodic direction wraps at the box's edges instead."""

    lo: tuple[float, float]
    hi: tuple[float, float]
    periodic: tuple[bool, bool] = (False, False)

    def __post_init__(self):
        if not all(h > l for l, h in zip(self.lo, self.hi)):
            raise CaseError("domain", f"upper corner {self.hi} must exceed lower corner {self.lo}")


@dataclass(frozen=True)
class AbsorbingLayer:
    """A sponge along edges of the domain (fortran/core/sph_absorbing_layer.f90):
    inside it the fluid's velocity and its density's departure from hydrostatic (under
    still water at ``surface``) are damped at a rate that rises from 0 at the layer's
    inner edge to ``rate`` [1/s] at its outer one. ``x`` and ``y``: (start, full), the
    coordinates where the layer begins and where it reaches full strength along that
    axis (either way round), or None for no layer across it. Sound and waves that
    reach the layer are absorbed instead of reflected.

    :meth:`matched` gives the rate for a layer of a given width: 2 c0 / width, at which
    a thin layer at a wall takes up sound longer than itself without reflecting it (its
    impedance rho0 c0^2 / (mean rate * width) equals the water's rho0 c0)."""

    rate: float
    x: tuple[float, float] | None = None
    y: tuple[float, float] | None = None
    surface: float = 0.0

    def __post_init__(self):
        if not (_is_real(self.rate) and self.rate > 0 and math.isfinite(self.rate)):
            raise CaseError("absorbing_layer", f"rate must be positive and finite, got "
                                               f"{self.rate!r:.60}")
        if self.x is None and self.y is None:
            raise CaseError("absorbing_layer", "give the layer along x, along y, or both")
        for axis, ends in (("x", self.x), ("y", self.y)):
            if ends is None:
                continue
            if not (isinstance(ends, (tuple, list)) and len(ends) == 2
                    and all(_is_real(e) and math.isfinite(e) for e in ends)
                    and ends[0] != ends[1]):
                raise CaseError("absorbing_layer", f"{axis} must be (start, full), two "
                                                   f"different finite coordinates, got "
                                                   f"{ends!r:.60}")
        if not (_is_real(self.surface) and math.isfinite(self.surface)):
            raise CaseError("absorbing_layer", f"surface must be finite, got {self.surface!r:.60}")

    @classmethod
    def matched(cls, width: float, c0: float, x: tuple[float, float] | None = None,
                y: tuple[float, float] | None = None, surface: float = 0.0) -> "AbsorbingLayer":
        """A layer of the given width whose rate is matched to the sound speed c0."""
        return cls(2.0 * c0 / width, x, y, surface)

    def core_options(self) -> dict[str, float]:
        """The layer's entries of the core's real options (REAL_OPTION_ABSORBING_*)."""
        x = self.x or (0.0, 0.0)
        y = self.y or (0.0, 0.0)
        return {"ABSORBING_RATE": self.rate, "ABSORBING_START_X": x[0],
                "ABSORBING_FULL_X": x[1], "ABSORBING_START_Y": y[0],
                "ABSORBING_FULL_Y": y[1], "ABSORBING_SURFACE": self.surface}


def _is_real(value) -> bool:
    return isinstance(value, numbers.Real) and not isinstance(value, bool)


@dataclass
class StepStats:
    """Totals over the calls to advance_to made so far."""

    steps: int = 0
    dt_min: float = math.inf
    dt_max: float = 0.0
    dt_sum: float = 0.0
    wall_seconds: float = 0.0
    particle_steps: int = 0
    # of wall_seconds, timed inside the step loop: the neighbour rebuild (binning into
    # cells, and the whole sort: binning plus reordering every array), placing the
    # bodies by their law, and the probes with the energy budget
    binning_seconds: float = 0.0
    sort_seconds: float = 0.0
    motion_seconds: float = 0.0
    probe_seconds: float = 0.0
    # fluid particles a deforming section found inside the hull, behind its layers,
    # and retired (fortran/core/sph_section.f90)
    fluid_captured: int = 0

    @property
    def dt_mean(self) -> float:
        return self.dt_sum / self.steps if self.steps else 0.0

    @property
    def particle_steps_per_second(self) -> float:
        return self.particle_steps / self.wall_seconds if self.wall_seconds > 0 else 0.0


class Solver:
    """Weakly compressible SPH solver for one particle set.

    Parameters
    ----------
    particles : ParticleSet
        Fluid, wall and body particles; modified in place as the run proceeds.
    scheme : Scheme
        Numerical options.
    dx : float
        Particle spacing; the smoothing length is h = scheme.h_ratio * dx.
    c0 : float
        Sound speed [m/s], usually scheme.c_factor times the scene's reference speed.
    domain : Domain
        Box that the particles must stay inside.
    gravity : (gx, gy) in m/s^2.
    motion : Motion of the body particles (kind BODY), evaluated in the core; or a list
        of them, one per body: body particles with ``body`` b follow the b-th (1-based).
    probes : probes sampled every ``probe_interval`` seconds inside the step loop.
    absorbing_layer : an AbsorbingLayer along edges of the domain, or None.
    """

    def __init__(self, particles: ParticleSet, scheme: Scheme, dx: float, c0: float,
                 domain: Domain, gravity: tuple[float, float] = (0.0, -9.81),
                 motion: Motion | list[Motion] | None = None,
                 probes: list[Probe] | None = None,
                 probe_interval: float = 0.0, capacity: int | None = None,
                 absorbing_layer: AbsorbingLayer | None = None):
        if not (dx > 0 and math.isfinite(dx)):
            raise CaseError("dx", f"particle spacing must be positive, got {dx}")
        if not (c0 > 0 and math.isfinite(c0)):
            raise CaseError("c0", f"sound speed must be positive, got {c0}")
        probes = list(probes or [])
        if probes and not probe_interval > 0:
            raise CaseError("probe_interval", "must be positive when probes are given")
        self.particles = particles
        n = len(particles.x)
        self.capacity = n if capacity is None else capacity
        if not (isinstance(self.capacity, (int, np.integer)) and self.capacity >= n):
            raise CaseError("capacity", f"room for particles must be an integer of at least "
                                        f"the {n} given, got {capacity!r}")
        self.capacity = int(self.capacity)
        # ids are never reused: a particle the core creates gets the next one
        self.next_id = int(particles.id.max()) + 1 if n else 0
        self.scheme = scheme
        self.dx = float(dx)
        self.h = scheme.h_ratio * self.dx
        self.c0 = float(c0)
        self.domain = domain
        self.gravity = tuple(float(g) for g in gravity)
        if motion is None:
            motion = Motion()
        self.motions = list(motion) if isinstance(motion, (list, tuple)) else [motion]
        if not self.motions or not all(isinstance(m, Motion) for m in self.motions):
            raise CaseError("motion", "a Motion, or a list of one Motion per body")
        self.motion = self.motions[0]
        self.probe_interval = float(probe_interval)
        if absorbing_layer is not None and not isinstance(absorbing_layer, AbsorbingLayer):
            raise CaseError("absorbing_layer", f"an AbsorbingLayer or None, got {absorbing_layer!r}")
        self.absorbing_layer = absorbing_layer
        self.series = ProbeSeries(probes)
        self.t = 0.0
        self.step = 0
        self.steps_since_reinit = 0
        self.next_probe_time = 0.0
        # since t = 0: work of the body on the fluid, viscous and diffusive dissipation,
        # work of the wall condition (pysph_f.core.probes.Probe.dissipation)
        self.budget = np.zeros(BUDGET_TERMS)
        self.stats = StepStats()
        self._check_particle_state()
        self._check_bodies()
        self._check_load_probes()
        self._check_budget_probes()
        self._probe_arguments = self.series.core_arguments()
        self.motion_arguments = _body_arguments(self.motions)

    def _check_particle_state(self) -> None:
        ps = self.particles
        for name in REAL_FIELDS:
            values = getattr(ps, name)
            bad = ~np.isfinite(values)
            if bad.any():
                raise CaseError("particles", f"{name} of particle id {ps.id[bad][0]} is "
                                             f"{values[bad][0]}: every value must be finite")
        for axis, coord in enumerate((ps.x, ps.y)):
            if self.domain.periodic[axis]:
                continue
            if coord.min() < self.domain.lo[axis] or coord.max() > self.domain.hi[axis]:
                raise CaseError("domain", f"particles lie outside the domain box along "
                                          f"{'xy'[axis]}: [{coord.min():.4g}, {coord.max():.4g}] "
                                          f"not within [{self.domain.lo[axis]}, "
                                          f"{self.domain.hi[axis]}]")

    def _check_bodies(self) -> None:
        ps = self.particles
        n_bodies = len(self.motions)
        is_body = ps.kind == BODY
        wrong = is_body & ((ps.body < 1) | (ps.body > n_bodies)) | ~is_body & (ps.body != 0)
        if wrong.any():
            first = int(np.flatnonzero(wrong)[0])
            raise CaseError("particles", f"particle id {ps.id[first]} has body {ps.body[first]}: "
                                         f"a body particle's is 1 to {n_bodies} (one per "
                                         f"motion), every other particle's 0")
        for probe in self.series.probes:
            if not 1 <= probe.body <= n_bodies:
                raise CaseError("probes", f"probe {probe.name!r} follows body {probe.body}; "
                                          f"the run has {n_bodies}")

    def _check_load_probes(self) -> None:
        # the loads come from the fluid's momentum balance: they are the load on all
        # boundary particles, and the body power assumes that all of them move as one
        kinds = {probe.kind for probe in self.series.probes}
        if not kinds & LOAD_PROBE_KINDS:
            return
        if len(self.motions) > 1:
            raise CaseError("probes", "loads, body power and work are those of the whole "
                                      "boundary: they need a run with one body")
        present = set(np.unique(self.particles.kind).tolist())
        if WALL in present and BODY in present:
            raise CaseError("probes", "loads, body power and work need every boundary "
                                      "particle on the moving body; this set has fixed "
                                      "walls as well")

    def _check_budget_probes(self) -> None:
        if self.absorbing_layer is None:
            return
        budget = [probe.name for probe in self.series.probes if probe.kind in BUDGET_PROBE_KINDS]
        if budget:
            raise CaseError("probes", f"{', '.join(budget)}: the energy budget has no term "
                                      f"for the absorbing layer's damping")

    def clock(self) -> dict:
        """Everything besides the particles that a restart needs."""
        return dict(t=self.t, step=self.step, steps_since_reinit=self.steps_since_reinit,
                    next_probe_time=self.next_probe_time, budget=self.budget.tolist(),
                    next_id=self.next_id)

    def set_clock(self, t: float, step: int, steps_since_reinit: int, next_probe_time: float,
                  budget=(0.0,) * 4, next_id: int | None = None):
        self.t = float(t)
        self.step = int(step)
        self.steps_since_reinit = int(steps_since_reinit)
        self.next_probe_time = float(next_probe_time)
        # a checkpoint from before the wall work was kept holds three terms
        self.budget = np.zeros(BUDGET_TERMS)
        self.budget[:len(budget)] = budget
        # a checkpoint from before particles could be created has none: ids then run to
        # the largest in the state
        if next_id is not None:
            self.next_id = max(int(next_id), self.next_id)

    def advance_to(self, t_end: float) -> None:
        """Run the step loop in Fortran until t == t_end (the last step is shortened).

        Raises a :class:`~pysph_f.errors.SimulationError` subclass if the run fails;
        the particles then hold the last good state and ``self.t`` its time.
        """
        if t_end < self.t:
            raise ValueError(f"t_end = {t_end} is before the current time {self.t}")
        ps = self.particles
        n_probes = len(self.series.probes)
        if n_probes:
            capacity = int(math.ceil((t_end - self.t) / self.probe_interval)) + 2
        else:
            capacity = 1
        sample_times = np.zeros(capacity)
        sample_values = np.zeros(max(n_probes, 1) * capacity)
        state_real, state_int = _pack_state(ps, self.capacity)
        int_clock = np.zeros(_codes.INT_CLOCK_COUNT, dtype=np.int32)
        int_clock[_codes.INT_CLOCK_N_ACTIVE - 1] = len(ps.x)
        int_clock[_codes.INT_CLOCK_NEXT_ID - 1] = self.next_id
        int_clock[_codes.INT_CLOCK_STEP - 1] = self.step
        int_clock[_codes.INT_CLOCK_STEPS_SINCE_REINIT - 1] = self.steps_since_reinit
        real_clock = np.zeros(_codes.REAL_CLOCK_COUNT)
        real_clock[_codes.REAL_CLOCK_T - 1] = self.t
        real_clock[_codes.REAL_CLOCK_NEXT_PROBE_TIME - 1] = self.next_probe_time
        budget = slice(_codes.REAL_CLOCK_BUDGET - 1, _codes.REAL_CLOCK_BUDGET - 1 + BUDGET_TERMS)
        real_clock[budget] = self.budget
        int_report = np.zeros(_codes.INT_REPORT_COUNT, dtype=np.int32)
        # stays so if the core could not even read the report's layout
        int_report[_codes.INT_REPORT_STATUS - 1] = _codes.STATUS_INVALID_INPUT
        real_report = np.zeros(_codes.REAL_REPORT_COUNT)
        int_options, real_options = self._options(n_probes)

        THREADS.before_call()
        # signals reach Python only in the main thread, and only once the core returns:
        # there, the core notes them and stops between two steps instead
        stop_on_signals = _STOP_IN_ANY_THREAD or \
            threading.current_thread() is threading.main_thread()
        if stop_on_signals:
            _core.arm_stop_signals()
            if _STOP_IN_ANY_THREAD and _STOP_ASKED:  # it came between two calls
                _core.disarm_stop_signals()
                signum = _STOP_ASKED
                clear_stop()
                raise StopRequested(signum, self.t, self.step)
        started = _time.perf_counter()
        noted = 0
        try:
            _core.advance(state_real, state_int, int_options, real_options,
                          **self.motion_arguments, **self._probe_arguments,
                          int_clock=int_clock, real_clock=real_clock, t_target=float(t_end),
                          sample_times=sample_times, sample_values=sample_values,
                          int_report=int_report, real_report=real_report)
        finally:
            if stop_on_signals:
                noted = int(_core.disarm_stop_signals())
        elapsed = _time.perf_counter() - started
        n_active = int(int_clock[_codes.INT_CLOCK_N_ACTIVE - 1])
        if n_active == len(ps.x):
            _unpack_state(ps, state_real, state_int)
        else:
            # the core created or retired particles: a new set of the new size
            self.particles = _state_particles(state_real[:n_active], state_int[:n_active])
        self.next_id = int(int_clock[_codes.INT_CLOCK_NEXT_ID - 1])

        n_steps = int(int_report[_codes.INT_REPORT_STEPS - 1])
        n_samples = int(int_report[_codes.INT_REPORT_SAMPLES - 1])
        status = int(int_report[_codes.INT_REPORT_STATUS - 1])
        failed_id = int(int_report[_codes.INT_REPORT_FAILED_ID - 1])
        self.t = float(real_clock[_codes.REAL_CLOCK_T - 1])
        self.next_probe_time = float(real_clock[_codes.REAL_CLOCK_NEXT_PROBE_TIME - 1])
        self.budget = real_clock[budget].copy()
        self.step = int(int_clock[_codes.INT_CLOCK_STEP - 1])
        self.steps_since_reinit = int(int_clock[_codes.INT_CLOCK_STEPS_SINCE_REINIT - 1])
        if n_probes and n_samples:
            self.series.append(sample_times[:n_samples],
                               sample_values[:n_probes * n_samples].reshape(n_samples, n_probes))
        stats = self.stats
        stats.steps += n_steps
        stats.wall_seconds += elapsed
        stats.fluid_captured += int(int_report[_codes.INT_REPORT_FLUID_CAPTURED - 1])
        report = {name: float(real_report[getattr(_codes, f"REAL_REPORT_{name.upper()}") - 1])
                  for name in ("dt_min", "dt_max", "dt_sum", "binning_seconds", "sort_seconds",
                               "motion_seconds", "probe_seconds")}
        stats.binning_seconds += report["binning_seconds"]
        stats.sort_seconds += report["sort_seconds"]
        stats.motion_seconds += report["motion_seconds"]
        stats.probe_seconds += report["probe_seconds"]
        stats.particle_steps += n_steps * len(ps)
        if n_steps:
            stats.dt_min = min(stats.dt_min, report["dt_min"])
            stats.dt_max = max(stats.dt_max, report["dt_max"])
            stats.dt_sum += report["dt_sum"]
        if status == STATUS_STOP_REQUESTED:
            raise StopRequested(failed_id, self.t, self.step)
        if status == _codes.STATUS_OK and noted:
            # noted after the loop's last look (in the final pressure refresh): the
            # state at the target time is as whole, and the request is honoured
            raise StopRequested(noted, self.t, self.step)
        if status != _codes.STATUS_OK:
            error = STATUS_ERRORS.get(status)
            if error is None:
                raise RuntimeError(f"unknown core status {status}")
            raise error(self.t, self.step, failed_id)

    def core_arrays(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """The particle state and the options as the core's grouped arrays (state_real,
        state_int, int_options, real_options; layouts in fortran/core/sph_codes.f90)."""
        return (*_pack_state(self.particles), *self._options(len(self.series.probes)))

    def _options(self, n_probes: int) -> tuple[np.ndarray, np.ndarray]:
        """The core's integer and real option vectors (fortran/core/sph_codes.f90)."""
        scheme = self.scheme
        integers = {"KERNEL": KERNELS[scheme.kernel],
                    "DIFFUSION": DIFFUSION_FORMS[scheme.diffusion],
                    "REINIT": REINIT_FORMS[scheme.reinit], "REINIT_EVERY": scheme.reinit_every,
                    "PERIODIC_X": int(self.domain.periodic[0]),
                    "PERIODIC_Y": int(self.domain.periodic[1]),
                    "SHIFTING": SHIFTING_FORMS[scheme.shifting],
                    "TENSILE_CONTROL": TENSILE_CONTROLS[scheme.tensile_control],
                    "WALLS": WALL_CONDITIONS[scheme.walls],
                    "VISCOUS_FORM": VISCOUS_FORMS[scheme.viscous_form]}
        reals = {"H": self.h, "C0": self.c0, "RHO0": scheme.rho0, "GAMMA": scheme.gamma,
                 "GRAVITY_X": self.gravity[0], "GRAVITY_Y": self.gravity[1],
                 "ALPHA": scheme.alpha, "DELTA": scheme.delta, "CFL": scheme.cfl,
                 "FORCE_CFL": scheme.force_cfl, "BOX_LO_X": self.domain.lo[0],
                 "BOX_LO_Y": self.domain.lo[1], "BOX_HI_X": self.domain.hi[0],
                 "BOX_HI_Y": self.domain.hi[1],
                 "PROBE_INTERVAL": self.probe_interval if n_probes else 1.0,
                 "DX": self.dx, "VISCOSITY": scheme.viscosity,
                 "CAVITATION_PRESSURE": scheme.core_cavitation_pressure}
        if self.absorbing_layer is not None:
            reals.update(self.absorbing_layer.core_options())
        int_options = np.zeros(_codes.INT_OPTION_COUNT, dtype=np.int32)
        for name, value in integers.items():
            int_options[getattr(_codes, f"INT_OPTION_{name}") - 1] = value
        real_options = np.zeros(_codes.REAL_OPTION_COUNT)
        for name, value in reals.items():
            real_options[getattr(_codes, f"REAL_OPTION_{name}") - 1] = value
        return int_options, real_options

    @property
    def n_body(self) -> int:
        return int(np.count_nonzero(self.particles.kind == BODY))


def _body_arguments(motions: list[Motion]) -> dict:
    """The bodies' laws for the core: body_codes (law, ramp shape and the lengths of
    its stretches of the tables, a column per body), motion_params (a column per
    body) and the tables one after the other (fortran/core/sph_codes.f90)."""
    laws = [motion.core_arguments() for motion in motions]
    codes = np.zeros((_codes.BODY_CODE_COUNT, len(laws)), dtype=np.int32, order="F")
    for column, law in enumerate(laws):
        codes[_codes.BODY_CODE_LAW - 1, column] = law["motion_law"]
        codes[_codes.BODY_CODE_RAMP_SHAPE - 1, column] = law["ramp_shape"]
        codes[_codes.BODY_CODE_TABLE_T - 1, column] = len(law["table_t"])
        codes[_codes.BODY_CODE_TABLE_Q - 1, column] = len(law["table_q"])
    return dict(body_codes=codes,
                motion_params=np.asfortranarray(np.column_stack(
                    [np.asarray(law["motion_params"], float) for law in laws])),
                table_t=np.concatenate([np.asarray(law["table_t"], float) for law in laws]),
                table_q=np.concatenate([np.asarray(law["table_q"], float) for law in laws]))


def _pack_state(particles: ParticleSet, capacity: int | None = None
                ) -> tuple[np.ndarray, np.ndarray]:
    """The particle fields as the core's state_real and state_int (Fortran order), in
    rows 0 .. n - 1 of arrays with room for ``capacity`` (n if not given)."""
    n = len(particles.x)
    rows = n if capacity is None else capacity
    state_real = np.zeros((rows, _codes.REAL_FIELD_COUNT), order="F")
    for name in REAL_FIELDS:
        state_real[:n, getattr(_codes, f"REAL_FIELD_{name.upper()}") - 1] = getattr(particles, name)
    state_int = np.zeros((rows, _codes.INT_FIELD_COUNT), dtype=np.int32, order="F")
    for name in INT_FIELDS:
        state_int[:n, getattr(_codes, f"INT_FIELD_{name.upper()}") - 1] = getattr(particles, name)
    return state_real, state_int


def _state_particles(state_real: np.ndarray, state_int: np.ndarray) -> ParticleSet:
    """A particle set of the core's rows."""
    real = {name: state_real[:, getattr(_codes, f"REAL_FIELD_{name.upper()}") - 1].copy()
            for name in REAL_FIELDS}
    integer = {name: state_int[:, getattr(_codes, f"INT_FIELD_{name.upper()}") - 1].copy()
               for name in INT_FIELDS}
    return ParticleSet(**real, **integer)


def _unpack_state(particles: ParticleSet, state_real: np.ndarray, state_int: np.ndarray) -> None:
    """Copy the core's rows 0 .. n - 1 back into the particle arrays, in place."""
    n = len(particles.x)
    for name in REAL_FIELDS:
        getattr(particles, name)[:] = state_real[:n, getattr(_codes, f"REAL_FIELD_{name.upper()}") - 1]
    for name in INT_FIELDS:
        getattr(particles, name)[:] = state_int[:n, getattr(_codes, f"INT_FIELD_{name.upper()}") - 1]


#: fixed by OMP_NUM_THREADS or set_threads; otherwise chosen before each call of the
#: core from the cores other processes leave free (pysph_f.core.thread_policy)
THREADS = ThreadPolicy(most=int(_core.max_threads()), fixed="OMP_NUM_THREADS" in os.environ,
                       set_core_threads=lambda n: _core.set_threads(int(n)))


def threads() -> int:
    """The most OpenMP threads the core will use (all of them unless fewer cores are
    free, where the count is not fixed)."""
    return THREADS.most


#: arm the core's stop on SIGINT and SIGTERM in any thread, not only in the main one,
#: and the signal that came while the core was not running (stop_signals_in_any_thread)
_STOP_IN_ANY_THREAD = False
_STOP_ASKED = 0


def stop_signals_in_any_thread(on: bool = True) -> None:
    """Let SIGINT and SIGTERM stop the step loop between two steps in whatever thread
    calls the core, as they do in the main thread: for a process whose runs go in a
    thread of their own, as in a sweep's Dask worker, where a signal should stop the
    run, which then saves its state (pysph_f.run.driver), rather than the main thread. Called
    in the main thread, it also makes the two signals there only note that a stop was
    asked, which the next call of the core honours: a signal between two calls (an
    output being written) is not lost, nor does it end the process."""
    global _STOP_IN_ANY_THREAD
    _STOP_IN_ANY_THREAD = bool(on)
    if on and threading.current_thread() is threading.main_thread():
        for signum in (signal.SIGINT, signal.SIGTERM):
            signal.signal(signum, _note_stop)


def _note_stop(signum, frame) -> None:
    global _STOP_ASKED
    _STOP_ASKED = signum


def stop_signal_of_last_call() -> int:
    """The signal (its number; 0: none) that stopped, or asked to stop, the core's
    last call, kept until the next call or forget_stop_signal. A driver's own handler
    asks it to tell a signal that repeats the request the core is already honouring
    (its caller saving the stopped state) from a new one."""
    return int(_core.stop_signal_of_last_call())


def forget_stop_signal() -> None:
    """Forget the signal of the core's last call (a new run begins)."""
    _core.forget_stop_signal()


def clear_stop() -> None:
    """Forget a stop noted between two calls of the core (a new run starts)."""
    global _STOP_ASKED
    _STOP_ASKED = 0


def set_threads(n: int | None) -> None:
    """Fix the core's thread count at n, at most one per CPU this process may use;
    None: choose it before each call from the cores other processes leave free."""
    if n is None:
        THREADS.automatic()
        return
    cpus = len(available_cpus())
    if isinstance(n, bool) or not isinstance(n, numbers.Integral) or not 1 <= n <= cpus:
        raise CaseError("threads", f"must be a whole number from 1 to {cpus} (the CPUs this "
                                   f"process may use), got {n!r}")
    THREADS.fix(int(n))
