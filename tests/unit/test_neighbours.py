"""The cell-linked list finds exactly the brute-force neighbours."""

import numpy as np
import pytest

from pysph_f import _core


def brute_force(x, y, radius, box, periodic):
    dx = x[:, None] - x[None, :]
    dy = y[:, None] - y[None, :]
    if periodic:
        dx -= box[0] * np.round(dx / box[0])
        dy -= box[1] * np.round(dy / box[1])
    near = dx**2 + dy**2 < radius**2
    np.fill_diagonal(near, False)
    index = np.arange(1, len(x) + 1, dtype=float)
    return near.sum(axis=1), near @ index


@pytest.mark.parametrize("periodic", [False, True])
@pytest.mark.parametrize("radius", [0.031, 0.12, 0.3])
def test_cell_list_matches_brute_force(rng, periodic, radius):
    box = (1.3, 0.95)
    n = 1500
    x = rng.uniform(0, box[0], n)
    y = rng.uniform(0, box[1], n)
    counts, sums, status = _core.neighbour_census(x, y, radius, 0.0, 0.0, *box,
                                                  int(periodic), int(periodic))
    assert status == 0
    expected_counts, expected_sums = brute_force(x, y, radius, box, periodic)
    np.testing.assert_array_equal(counts, expected_counts)
    np.testing.assert_array_equal(sums, expected_sums)


def test_clustered_particles(rng):
    """Many particles in few cells and empty cells between clusters."""
    centres = rng.uniform(0, 2.0, (5, 2))
    pts = np.concatenate([c + 0.01 * rng.standard_normal((300, 2)) for c in centres])
    x, y = pts[:, 0], pts[:, 1]
    counts, sums, status = _core.neighbour_census(x, y, 0.02, -1.0, -1.0, 3.0, 3.0, 0, 0)
    assert status == 0
    expected_counts, expected_sums = brute_force(x, y, 0.02, None, False)
    np.testing.assert_array_equal(counts, expected_counts)
    np.testing.assert_array_equal(sums, expected_sums)


def test_periodic_box_too_small_is_rejected():
    x = np.array([0.1, 0.2])
    *_, status = _core.neighbour_census(x, x, 0.5, 0.0, 0.0, 1.0, 1.0, 1, 1)
    assert status != 0
