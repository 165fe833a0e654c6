"""Scenes: each owns its geometry, its probes and its comparison with references."""

from .base import Scene
from .hydrostatic import HydrostaticTank

__all__ = ["HydrostaticTank", "Scene"]
