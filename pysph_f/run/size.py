"""The size of a run, estimated before anything is allocated or written: particles,
cells of the neighbour grid, time steps, snapshots, probe samples, memory and disk;
and the check of that estimate against this machine.

    estimate = estimate_run(case)          # a RunSize, from the parameters alone
    check_run(case, "runs/tank")           # CaseError naming the key, or warnings

A run that cannot fit is refused with its estimate and the machine's limit: physical
memory (``os.sysconf``), the free space of the output folder's file system
(``shutil.disk_usage``), the 32-bit counters of the Fortran core (particles, cells,
steps, probe samples) and a bound on the snapshot count (each output rewrites the
XDMF index, so a million of them never end). A run that fits but would take days is
accepted with a warning that says so.

The byte counts are measured, not guessed: BYTES_PER_PARTICLE (pysph_f.core.limits) is
the growth of the peak resident memory of a run over its particle count; a snapshot
took 88 B per particle on disk and 13 kB besides (HDF5 headers, the XDMF entry), a
checkpoint 92 B per particle (FIELD_BYTES, BYTES_PER_SNAPSHOT and
CHECKPOINT_BYTES_PER_PARTICLE are above each).
"""

from __future__ import annotations

import math
import os
import shutil
from dataclasses import dataclass
from pathlib import Path

from ..core import limits
from ..core.limits import BYTES_PER_PARTICLE, INT32_MAX, check_particles, format_bytes
from ..errors import CaseError

#: outputs of one run: each rewrites the XDMF index, so the cost grows as the square
MAX_SNAPSHOTS = 100_000
#: memory per cell of the neighbour grid (start and count, C ints) [B]
BYTES_PER_CELL = 8
#: bytes per probe value held in memory: Python's buffer and the core's, the series
#: kept so far and the copy made when it is written
BYTES_PER_PROBE_VALUE_BUFFER = 16
BYTES_PER_PROBE_VALUE_SERIES = 24
#: on disk: per snapshot and particle, by field (float64, int32), plus the position
#: and velocity vectors ParaView reads; per snapshot, the HDF5 group and the XDMF entry
FIELD_BYTES = {"x": 8, "y": 8, "u": 8, "v": 8, "rho": 8, "p": 8, "m": 8, "id": 4, "kind": 4}
BYTES_PER_SNAPSHOT = 16384
#: a probe value on disk: HDF5 float64 and about 24 characters of CSV
BYTES_PER_PROBE_VALUE_DISK = 32
#: a checkpoint per particle (every field), written beside the old one, then renamed;
#: and what a run writes whatever its size (checkpoint and probe file headers, chunks)
CHECKPOINT_BYTES_PER_PARTICLE = 2 * 120
FIXED_DISK_BYTES = 128 << 10
#: a run longer than this many particle-steps gets a warning (about a day at the
#: 10^6 particle-steps/s of one core)
WARN_PARTICLE_STEPS = 1e11
TYPICAL_PARTICLE_STEPS_PER_S = 1e6


@dataclass(frozen=True)
class RunSize:
    """What a run needs. Counts are floats: an absurd case must not overflow them."""

    particles: float
    cells: float
    steps: float
    snapshots: float
    probes: int
    probe_samples: float         # over the whole run
    probe_buffer_samples: float  # per output interval (the core's sample buffer)
    memory_bytes: float
    particle_memory_bytes: float
    probe_memory_bytes: float
    disk_bytes: float
    snapshot_disk_bytes: float
    probe_disk_bytes: float

    @property
    def particle_steps(self) -> float:
        return self.particles * self.steps

    def describe(self) -> str:
        return (f"{self.particles:.3g} particles, {self.steps:.3g} steps, "
                f"{self.snapshots:.3g} snapshots, {format_bytes(self.memory_bytes)} of memory, "
                f"{format_bytes(self.disk_bytes)} on disk")


def _finite(value: float) -> float:
    return value if math.isfinite(value) else math.inf


def estimate_scene(scene, t_end: float, probe_interval: float | None = None,
                   output_interval: float | None = None, fields=tuple(FIELD_BYTES),
                   t_start: float = 0.0) -> RunSize:
    """The size of running ``scene`` from ``t_start`` to ``t_end`` with probes every
    ``probe_interval`` and snapshots every ``output_interval`` (None: none)."""
    h = scene.scheme.h_ratio * scene.dx
    particles = _finite(scene.estimated_particles())
    domain = scene.domain()
    radius = scene.scheme.support_factor * h
    cells = _finite((2 * (domain.hi[0] - domain.lo[0]) / radius + 3)
                    * (2 * (domain.hi[1] - domain.lo[1]) / radius + 3))
    # the acoustic (and viscous) limit alone: the flow's own speed only shortens the
    # steps further
    dt = scene.scheme.time_step_bound(h, scene.c0)
    preparation = scene.preparation_time if t_start == 0.0 else 0.0
    steps = _finite((t_end - t_start + preparation) / dt)
    span = max(t_end - t_start, 0.0)
    outputs = _finite(span / output_interval) if output_interval else 0.0
    snapshots = math.ceil(outputs) + 2.0 if math.isfinite(outputs) else math.inf
    n_probes = len(scene.probes())
    if n_probes and probe_interval:
        # the core samples at most once a step, but sizes its buffer by the interval
        samples = _finite(min(span / probe_interval, steps) + 2)
        buffer = _finite((output_interval or span) / probe_interval + 2)
    else:
        samples = buffer = 0.0
    values = 1 + n_probes
    particle_memory = particles * BYTES_PER_PARTICLE + cells * BYTES_PER_CELL
    probe_memory = values * (buffer * BYTES_PER_PROBE_VALUE_BUFFER
                             + samples * BYTES_PER_PROBE_VALUE_SERIES)
    snapshot_disk = snapshots * snapshot_bytes(particles, fields)
    probe_disk = values * samples * BYTES_PER_PROBE_VALUE_DISK
    disk = snapshot_disk + probe_disk + particles * CHECKPOINT_BYTES_PER_PARTICLE \
        + FIXED_DISK_BYTES
    return RunSize(particles=particles, cells=cells, steps=steps, snapshots=snapshots,
                   probes=n_probes, probe_samples=samples, probe_buffer_samples=buffer,
                   memory_bytes=_finite(particle_memory + probe_memory),
                   particle_memory_bytes=_finite(particle_memory),
                   probe_memory_bytes=_finite(probe_memory), disk_bytes=_finite(disk),
                   snapshot_disk_bytes=_finite(snapshot_disk), probe_disk_bytes=_finite(probe_disk))


def snapshot_bytes(particles: float, fields=tuple(FIELD_BYTES)) -> float:
    """Bytes one snapshot of ``particles`` particles adds to the snapshot file."""
    per_particle = sum(FIELD_BYTES.get(name, 8) for name in fields) + 16 \
        + (16 if {"u", "v"} <= set(fields) else 0)
    return particles * per_particle + BYTES_PER_SNAPSHOT


def output_bytes(particles: int, probe_values: int, fields=tuple(FIELD_BYTES),
                 checkpoint: bool = True) -> float:
    """Bytes the next output may need on disk: a snapshot, the probe series so far
    rewritten (HDF5 and CSV), and a checkpoint written beside the old one."""
    needed = snapshot_bytes(particles, fields) + 2 * probe_values * BYTES_PER_PROBE_VALUE_DISK
    if checkpoint:
        needed += particles * CHECKPOINT_BYTES_PER_PARTICLE
    return needed + FIXED_DISK_BYTES


def estimate_run(case, t_start: float = 0.0) -> RunSize:
    """The size of a validated :class:`~pysph_f.cases.Case` from ``t_start``."""
    return estimate_scene(case.scene, case.run.t_end, case.run.probe_interval,
                          case.output.interval, case.output.fields, t_start)


# --- this machine ----------------------------------------------------------------------

def free_disk(path) -> float:
    """Free bytes on the file system that holds ``path`` (or its nearest existing parent)."""
    path = Path(os.path.abspath(path))
    for candidate in (path, *path.parents):
        try:
            return float(shutil.disk_usage(candidate).free)
        except OSError:
            continue
    return math.inf


# --- the check -------------------------------------------------------------------------

def check_size(size: RunSize, out_dir=None, memory_limit: float | None = None,
               disk_limit: float | None = None) -> list[str]:
    """Refuse (CaseError naming the key to change) a run that cannot fit; return
    warnings for one that fits but is very long. The limits default to this
    machine's memory and the free space where ``out_dir`` is."""
    memory_limit = limits.physical_memory() if memory_limit is None else memory_limit
    if disk_limit is None:
        disk_limit = free_disk(out_dir) if out_dir is not None else math.inf
    check_particles(size.particles, size.particle_memory_bytes, memory_limit)
    if size.cells > INT32_MAX:
        raise CaseError("scene", f"the neighbour grid over the scene's domain would hold "
                                 f"{size.cells:.3g} cells; the core counts at most "
                                 f"{INT32_MAX:,}: the domain is too large for the spacing")
    if size.steps > INT32_MAX:
        raise CaseError("run.t_end", f"the run would take about {size.steps:.3g} time steps; "
                                     f"the core counts at most {INT32_MAX:,}")
    if size.snapshots > MAX_SNAPSHOTS:
        raise CaseError("output.interval", f"the run would write {size.snapshots:.3g} "
                                           f"snapshots; at most {MAX_SNAPSHOTS:,}")
    if size.probe_buffer_samples > INT32_MAX or size.probe_samples > INT32_MAX:
        samples = max(size.probe_samples, size.probe_buffer_samples)
        raise CaseError("run.probe_interval", f"the probes would take {samples:.3g} samples; "
                                              f"the core counts at most {INT32_MAX:,}")
    if size.memory_bytes > memory_limit:
        key = "run.probe_interval" if size.probe_memory_bytes > size.particle_memory_bytes \
            else "scene.resolution"
        raise CaseError(key, f"the run needs about {format_bytes(size.memory_bytes)} of memory "
                             f"({size.particles:.3g} particles, {size.probe_samples:.3g} probe "
                             f"samples); this machine has {format_bytes(memory_limit)}")
    if size.disk_bytes > disk_limit:
        key = "run.probe_interval" if size.probe_disk_bytes > size.snapshot_disk_bytes \
            else "output.interval"
        raise CaseError(key, f"the run would write about {format_bytes(size.disk_bytes)} "
                             f"({size.snapshots:.3g} snapshots of {size.particles:.3g} "
                             f"particles); {format_bytes(disk_limit)} are free there")
    warnings = []
    if size.particle_steps > WARN_PARTICLE_STEPS:
        hours = size.particle_steps / TYPICAL_PARTICLE_STEPS_PER_S / 3600
        warnings.append(f"about {size.steps:.3g} steps of {size.particles:.3g} particles "
                        f"({size.particle_steps:.3g} particle-steps): some {hours:.3g} h on "
                        f"one core")
    return warnings


def check_run(case, out_dir=None, t_start: float = 0.0) -> list[str]:
    """Estimate ``case`` from ``t_start`` and check it against this machine."""
    return check_size(estimate_run(case, t_start), out_dir)
