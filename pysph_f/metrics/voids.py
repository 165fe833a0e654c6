"""Voids inside a body of fluid: the holes that tensile instability opens."""

from __future__ import annotations

import numpy as np


def interior_voids(x: np.ndarray, y: np.ndarray, dx: float, side: float) -> int:
    """Empty 2 dx x 2 dx cells within the inner half of a square patch of side ``side``
    centred on the origin (a disc of radius side / 4 about the centre, which stays
    inside the fluid), from the fluid's positions: each cell would hold four particles."""
    size = 2.0 * dx
    count = int(0.5 * side // size)
    edges = (np.arange(count + 1) - 0.5 * count) * size
    cells, _, _ = np.histogram2d(x, y, bins=[edges, edges])
    centres = 0.5 * (edges[1:] + edges[:-1])
    inside = np.hypot(*np.meshgrid(centres, centres, indexing="ij")) < 0.25 * side - size
    return int(np.count_nonzero((cells == 0) & inside))
