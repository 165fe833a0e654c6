"""Scenes: each owns its geometry, its probes and its comparison with references."""

from .hydrostatic import HydrostaticTank

__all__ = ["HydrostaticTank"]
