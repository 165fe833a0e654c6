"""The solver: advances a ParticleSet with a Scheme inside the Fortran core.

Python is entered only between calls to :meth:`Solver.advance_to`; the whole step
loop (sort, boundary motion, rates, predictor-corrector, probes) runs in Fortran.
"""

from __future__ import annotations

import math
import numbers
import os
import threading
import time as _time
from dataclasses import dataclass

import numpy as np

from . import _core
from .errors import STATUS_ERRORS, STATUS_STOP_REQUESTED, CaseError, StopRequested
from .motion import Motion
from .particles import BODY, REAL_FIELDS, WALL, ParticleSet
from .probes import LOAD_PROBE_KINDS, Probe, ProbeSeries
from .scheme import DIFFUSION_FORMS, KERNELS, REINIT_FORMS, Scheme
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
    motion : Motion of the body particles (kind BODY), evaluated in the core.
    probes : probes sampled every ``probe_interval`` seconds inside the step loop.
    """

    def __init__(self, particles: ParticleSet, scheme: Scheme, dx: float, c0: float,
                 domain: Domain, gravity: tuple[float, float] = (0.0, -9.81),
                 motion: Motion | None = None, probes: list[Probe] | None = None,
                 probe_interval: float = 0.0):
        if not (dx > 0 and math.isfinite(dx)):
            raise CaseError("dx", f"particle spacing must be positive, got {dx}")
        if not (c0 > 0 and math.isfinite(c0)):
            raise CaseError("c0", f"sound speed must be positive, got {c0}")
        probes = list(probes or [])
        if probes and not probe_interval > 0:
            raise CaseError("probe_interval", "must be positive when probes are given")
        self.particles = particles
        self.scheme = scheme
        self.dx = float(dx)
        self.h = scheme.h_ratio * self.dx
        self.c0 = float(c0)
        self.domain = domain
        self.gravity = tuple(float(g) for g in gravity)
        self.motion = motion or Motion()
        self.probe_interval = float(probe_interval)
        self.series = ProbeSeries(probes)
        self.t = 0.0
        self.step = 0
        self.steps_since_reinit = 0
        self.next_probe_time = 0.0
        # since t = 0: work of the body on the fluid, viscous and diffusive dissipation,
        # work of the wall condition (pysph_f.probes.Probe.dissipation)
        self.budget = np.zeros(BUDGET_TERMS)
        self.stats = StepStats()
        self._check_particle_state()
        self._check_load_probes()
        self._probe_arguments = self.series.core_arguments()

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

    def _check_load_probes(self) -> None:
        # the loads come from the fluid's momentum balance: they are the load on all
        # boundary particles, and the body power assumes that all of them move as one
        kinds = {probe.kind for probe in self.series.probes}
        if not kinds & LOAD_PROBE_KINDS:
            return
        present = set(np.unique(self.particles.kind).tolist())
        if WALL in present and BODY in present:
            raise CaseError("probes", "loads, body power and work need every boundary "
                                      "particle on the moving body; this set has fixed "
                                      "walls as well")

    def clock(self) -> dict:
        """Everything besides the particles that a restart needs."""
        return dict(t=self.t, step=self.step, steps_since_reinit=self.steps_since_reinit,
                    next_probe_time=self.next_probe_time, budget=self.budget.tolist())

    def set_clock(self, t: float, step: int, steps_since_reinit: int, next_probe_time: float,
                  budget=(0.0,) * 4):
        self.t = float(t)
        self.step = int(step)
        self.steps_since_reinit = int(steps_since_reinit)
        self.next_probe_time = float(next_probe_time)
        # a checkpoint from before the wall work was kept holds three terms
        self.budget = np.zeros(BUDGET_TERMS)
        self.budget[:len(budget)] = budget

    def advance_to(self, t_end: float) -> None:
        """Run the step loop in Fortran until t == t_end (the last step is shortened).

        Raises a :class:`~pysph_f.errors.SimulationError` subclass if the run fails;
        the particles then hold the last good state and ``self.t`` its time.
        """
        if t_end < self.t:
            raise ValueError(f"t_end = {t_end} is before the current time {self.t}")
        ps = self.particles
        scheme = self.scheme
        n_probes = len(self.series.probes)
        if n_probes:
            capacity = int(math.ceil((t_end - self.t) / self.probe_interval)) + 2
        else:
            capacity = 1
        sample_times = np.zeros(capacity)
        sample_values = np.zeros(max(n_probes, 1) * capacity)
        t = np.array(self.t)
        next_probe_time = np.array(self.next_probe_time)
        step = np.array(self.step, dtype=np.int32)
        since_reinit = np.array(self.steps_since_reinit, dtype=np.int32)
        budget = np.array(self.budget, dtype=float)

        THREADS.before_call()
        # signals reach Python only in the main thread, and only once the core returns:
        # there, the core notes them and stops between two steps instead
        stop_on_signals = threading.current_thread() is threading.main_thread()
        if stop_on_signals:
            _core.arm_stop_signals()
        started = _time.perf_counter()
        try:
            (n_steps, dt_min, dt_max, dt_sum, timings, n_samples, status,
             failed_id) = self._advance_in_core(ps, scheme, t, next_probe_time, step,
                                                since_reinit, budget, sample_times,
                                                sample_values, n_probes, t_end)
        finally:
            if stop_on_signals:
                _core.disarm_stop_signals()
        elapsed = _time.perf_counter() - started

        self.t = float(t)
        self.step = int(step)
        self.steps_since_reinit = int(since_reinit)
        self.next_probe_time = float(next_probe_time)
        self.budget = budget
        if n_probes and n_samples:
            self.series.append(sample_times[:n_samples],
                               sample_values[:n_probes * n_samples].reshape(n_samples, n_probes))
        stats = self.stats
        stats.steps += int(n_steps)
        stats.wall_seconds += elapsed
        stats.binning_seconds += float(timings[0])
        stats.sort_seconds += float(timings[1])
        stats.motion_seconds += float(timings[2])
        stats.probe_seconds += float(timings[3])
        stats.particle_steps += int(n_steps) * len(ps)
        if n_steps:
            stats.dt_min = min(stats.dt_min, float(dt_min))
            stats.dt_max = max(stats.dt_max, float(dt_max))
            stats.dt_sum += float(dt_sum)
        if status == STATUS_STOP_REQUESTED:
            raise StopRequested(int(failed_id), self.t, self.step)
        if status != 0:
            error = STATUS_ERRORS.get(int(status))
            if error is None:
                raise RuntimeError(f"unknown core status {status}")
            raise error(self.t, self.step, int(failed_id))

    def _advance_in_core(self, ps, scheme, t, next_probe_time, step, since_reinit, budget,
                         sample_times, sample_values, n_probes, t_end):
        """One call of the core's step loop, on the solver's arrays (updated in place)."""
        return _core.advance(
            ps.x, ps.y, ps.u, ps.v, ps.rho, ps.p, ps.m, ps.x_ref, ps.y_ref,
            ps.normal_x, ps.normal_y, ps.kind, ps.id,
            kernel=KERNELS[scheme.kernel], h=self.h, c0=self.c0, rho0=scheme.rho0,
            gamma=scheme.gamma, gravity_x=self.gravity[0], gravity_y=self.gravity[1],
            alpha=scheme.alpha, diffusion=DIFFUSION_FORMS[scheme.diffusion],
            delta=scheme.delta, reinit=REINIT_FORMS[scheme.reinit],
            reinit_every=scheme.reinit_every, cfl=scheme.cfl, force_cfl=scheme.force_cfl,
            box_lo_x=self.domain.lo[0], box_lo_y=self.domain.lo[1],
            box_hi_x=self.domain.hi[0], box_hi_y=self.domain.hi[1],
            periodic_x=int(self.domain.periodic[0]), periodic_y=int(self.domain.periodic[1]),
            **self.motion.core_arguments(), **self._probe_arguments,
            probe_interval=self.probe_interval if n_probes else 1.0,
            sample_times=sample_times, sample_values=sample_values,
            t=t, step=step, steps_since_reinit=since_reinit,
            next_probe_time=next_probe_time, budget=budget, t_target=float(t_end))

    @property
    def n_body(self) -> int:
        return int(np.count_nonzero(self.particles.kind == BODY))


#: fixed by OMP_NUM_THREADS or set_threads; otherwise chosen before each call of the
#: core from the cores other processes leave free (pysph_f.thread_policy)
THREADS = ThreadPolicy(most=int(_core.max_threads()), fixed="OMP_NUM_THREADS" in os.environ,
                       set_core_threads=lambda n: _core.set_threads(int(n)))


def threads() -> int:
    """The most OpenMP threads the core will use (all of them unless fewer cores are
    free, where the count is not fixed)."""
    return THREADS.most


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
