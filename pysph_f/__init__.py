"""pysph_f: fast, validated weakly compressible SPH for naval hydrodynamics.

The numerics (neighbour search, rates, time stepping) run in a Fortran core with
OpenMP; this package builds scenes, runs them and reads their output.
"""

from .core.motion import HarmonicMotion, Motion, TabulatedMotion
from .core.particles import BODY, FLUID, WALL, ParticleSet
from .core.probes import Probe, ProbeSeries
from .core.scheme import Scheme
from .core.solver import AbsorbingLayer, Domain, Solver, set_threads, threads
from .errors import (CaseError, NonFiniteStateError, ParticleLeftDomainError, SimulationError,
                     StopRequested, TimeStepCollapseError)

__version__ = "0.1.0"

__all__ = [
    "AbsorbingLayer", "BODY", "FLUID", "WALL", "CaseError", "Domain", "HarmonicMotion", "Motion",
    "NonFiniteStateError", "ParticleLeftDomainError", "ParticleSet", "Probe", "ProbeSeries",
    "Scheme", "SimulationError", "Solver", "StopRequested", "TabulatedMotion",
    "TimeStepCollapseError",
    "set_threads", "threads", "__version__",
]
