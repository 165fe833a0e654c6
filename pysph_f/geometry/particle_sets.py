"""Particle sets that scenes assemble: fluid at rest in hydrostatic equilibrium and
dummy wall particles."""

from __future__ import annotations

import numpy as np

from ..core.particles import FLUID, WALL, ParticleSet


def hydrostatic_density(depth_below_surface: np.ndarray, rho0: float, c0: float,
                        gamma: float, g: float) -> np.ndarray:
    """Tait-consistent density of still water: p(rho) = rho0 g (H - y) exactly."""
    return rho0 * (1.0 + gamma * g * depth_below_surface / c0**2) ** (1.0 / gamma)


def still_water(x: np.ndarray, y: np.ndarray, surface: float, cell_area: float, rho0: float,
                c0: float, gamma: float, g: float) -> ParticleSet:
    """Fluid particles at rest under a free surface at height ``surface``, with the
    hydrostatic pressure and its Tait density; each particle carries the volume of its
    lattice cell, ``cell_area`` (lattice.fitted_block gives it)."""
    depth = surface - y
    rho = hydrostatic_density(depth, rho0, c0, gamma, g)
    zeros = np.zeros(len(x))
    return ParticleSet(x=x, y=y, u=zeros, v=zeros.copy(), rho=rho, p=rho0 * g * depth,
                       m=rho * cell_area, kind=np.full(len(x), FLUID))


def walls(x: np.ndarray, y: np.ndarray, normal_x: np.ndarray, normal_y: np.ndarray,
          area: np.ndarray, rho0: float, kind: int = WALL) -> ParticleSet:
    """Dummy particles of mass rho0 * area; pressure and density are set by the core."""
    zeros = np.zeros(len(x))
    return ParticleSet(x=x, y=y, u=zeros, v=zeros.copy(), rho=np.full(len(x), rho0),
                       p=zeros.copy(), m=rho0 * np.asarray(area, dtype=float),
                       kind=np.full(len(x), kind), normal_x=normal_x, normal_y=normal_y)
