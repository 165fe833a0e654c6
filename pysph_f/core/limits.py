"""What the core and this machine can hold: the core's 32-bit counters, the memory a
particle takes, and the machine's physical memory; the check that a scene's particles
fit, made before they are built (pysph_f.run.size estimates the rest of a run)."""

from __future__ import annotations

import math
import os

from ..errors import CaseError

#: the core counts particles, cells, steps and probe samples in C ints
INT32_MAX = 2**31 - 1
#: peak memory of a run per particle [B]: the growth of the peak resident memory of a
#: run over its particle count (hydrostatic tank at H/dx = 300, 1.8e5 particles: 430 B,
#: for the Python arrays, the core's state and neighbour list, and the copies made to
#: write a snapshot and a checkpoint), rounded up
BYTES_PER_PARTICLE = 600


def format_bytes(value: float) -> str:
    for unit, scale in (("TB", 1e12), ("GB", 1e9), ("MB", 1e6), ("kB", 1e3)):
        if value >= scale:
            return f"{value / scale:.3g} {unit}"
    return f"{value:.0f} B"


def physical_memory() -> float:
    """Bytes of physical memory (os.sysconf); inf where the system does not say."""
    try:
        return float(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES"))
    except (ValueError, OSError, AttributeError):
        return math.inf


def check_particle_memory(scene) -> None:
    """Refuse a scene whose particles alone cannot be built on this machine (what
    ``Scene.solver()`` checks before it builds them)."""
    particles = scene.estimated_particles()
    particles = particles if math.isfinite(particles) else math.inf
    check_particles(particles, particles * BYTES_PER_PARTICLE, physical_memory())


def check_particles(particles: float, memory: float, limit: float) -> None:
    """Refuse (CaseError on scene.resolution) more particles than the core counts, or
    than ``limit`` bytes of memory hold."""
    if particles > INT32_MAX:
        raise CaseError("scene.resolution", f"the scene would hold about {particles:.3g} "
                                            f"particles; the core counts at most "
                                            f"{INT32_MAX:,} (32-bit)")
    if memory > limit:
        raise CaseError("scene.resolution", f"the scene's {particles:.3g} particles need about "
                                            f"{format_bytes(memory)} of memory; this machine has "
                                            f"{format_bytes(limit)}")
