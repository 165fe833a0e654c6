"""SPH sums over particles read from a file: kernel values, the renormalisation
matrix and renormalised gradients.

Conventions as in the core: grad_i W_ij = F(r_ij) (x_i - x_j), F = (dW/dr) / r, and
the renormalised gradient of a field f at particle i (first-order consistent)

    <grad f>_i = B_i sum_j (f_j - f_i) grad_i W_ij V_j,
    B_i = M_i^-1,  M_i = sum_j grad_i W_ij (x) (x_j - x_i) V_j

(M = identity for a full kernel support; Marrone et al. 2010 use its smallest
eigenvalue to find the free surface).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import _core
from ..core.scheme import KERNEL_SUPPORT, KERNELS
from ..io.h5part import Snapshot
from .neighbours import Pairs, pairs_within


@dataclass
class KernelPairs:
    """Neighbour pairs with their kernel value w, gradient factor f and the source
    volume; n_query is the number of query points."""

    pairs: Pairs
    w: np.ndarray
    f: np.ndarray
    volume: np.ndarray
    n_query: int

    def sum(self, values: np.ndarray) -> np.ndarray:
        """sum over each query point's pairs of ``values`` (one per pair)."""
        return np.bincount(self.pairs.i, weights=values, minlength=self.n_query)


@dataclass(frozen=True)
class KernelSpec:
    """The kernel a run used, read from its file's metadata."""

    name: str
    h: float

    @property
    def radius(self) -> float:
        return KERNEL_SUPPORT[self.name] * self.h

    @classmethod
    def from_metadata(cls, metadata: dict) -> "KernelSpec":
        return cls(metadata["kernel"], float(metadata["h"]))


def volumes(snapshot: Snapshot, dx: float) -> np.ndarray:
    """V = m / rho, or dx^2 when the snapshot holds no mass or density."""
    if "m" in snapshot and "rho" in snapshot:
        return snapshot["m"] / snapshot["rho"]
    return np.full(len(snapshot), dx * dx)


def kernel_pairs(query_x, query_y, source_x, source_y, source_volume,
                 kernel: KernelSpec) -> KernelPairs:
    pairs = pairs_within(query_x, query_y, source_x, source_y, kernel.radius)
    w, f = _core.kernel_samples(KERNELS[kernel.name], kernel.h, pairs.r)
    return KernelPairs(pairs, w, f, np.asarray(source_volume)[pairs.j], len(query_x))


def particle_pairs(x, y, volume, sources: np.ndarray, kernel: KernelSpec) -> KernelPairs:
    """Pairs between every particle (query) and the particles selected by the boolean
    mask ``sources``; pair.j indexes all particles."""
    source_index = np.flatnonzero(sources)
    pairs = kernel_pairs(x, y, x[source_index], y[source_index], volume[source_index], kernel)
    pairs.pairs.j = source_index[pairs.pairs.j]
    return pairs


def moment_matrix(kp: KernelPairs) -> np.ndarray:
    """M_i = sum_j grad_i W_ij (x) (x_j - x_i) V_j, shape (n, 2, 2)."""
    p = kp.pairs
    gx, gy = kp.f * p.dx * kp.volume, kp.f * p.dy * kp.volume   # grad_i W_ij V_j
    rx, ry = -p.dx, -p.dy                                        # x_j - x_i
    matrix = np.empty((kp.n_query, 2, 2))
    matrix[:, 0, 0] = kp.sum(gx * rx)
    matrix[:, 0, 1] = kp.sum(gx * ry)
    matrix[:, 1, 0] = kp.sum(gy * rx)
    matrix[:, 1, 1] = kp.sum(gy * ry)
    return matrix


def smallest_eigenvalue(matrix: np.ndarray) -> np.ndarray:
    """Smallest eigenvalue of the symmetric part of each 2 x 2 matrix."""
    symmetric = 0.5 * (matrix + np.swapaxes(matrix, 1, 2))
    return np.linalg.eigvalsh(symmetric)[:, 0]


def renormalisation(matrix: np.ndarray, min_eigenvalue: float = 1e-3) -> np.ndarray:
    """B = M^-1, and NaN where M is near singular (isolated particles)."""
    singular = smallest_eigenvalue(matrix) < min_eigenvalue
    safe = np.where(singular[:, None, None], np.eye(2), matrix)
    inverse = np.linalg.inv(safe)
    inverse[singular] = np.nan
    return inverse


def renormalised_gradient(kp: KernelPairs, values: np.ndarray, inverse: np.ndarray) -> np.ndarray:
    """<grad f>_i, shape (n, 2), for ``values`` given at every particle."""
    p = kp.pairs
    difference = (values[p.j] - values[p.i]) * kp.f * kp.volume
    raw = np.column_stack([kp.sum(difference * p.dx), kp.sum(difference * p.dy)])
    return np.einsum("nab,nb->na", inverse, raw)
