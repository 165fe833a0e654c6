"""Neighbour pairs for post-processing: vectorised cell binning in numpy.

Post-processing runs only at output times, on particles read from a file, so a
simple O(n) binning suffices: sources are sorted by cell, and every query point
looks into its own and the eight surrounding cells of side ``radius``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass
class Pairs:
    """Query-source pairs closer than the radius: query index i, source index j,
    separation (dx, dy) = query - source and distance r."""

    i: np.ndarray
    j: np.ndarray
    dx: np.ndarray
    dy: np.ndarray
    r: np.ndarray


def pairs_within(query_x: np.ndarray, query_y: np.ndarray, source_x: np.ndarray,
                 source_y: np.ndarray, radius: float) -> Pairs:
    """Every pair (query i, source j) with |q_i - s_j| < radius (i == j included
    when queries and sources are the same points)."""
    query_x, query_y = np.asarray(query_x, float), np.asarray(query_y, float)
    source_x, source_y = np.asarray(source_x, float), np.asarray(source_y, float)
    empty = np.zeros(0, dtype=np.int64)
    if len(query_x) == 0 or len(source_x) == 0:
        return Pairs(empty, empty, np.zeros(0), np.zeros(0), np.zeros(0))
    x0 = min(query_x.min(), source_x.min())
    y0 = min(query_y.min(), source_y.min())
    source_cx = ((source_x - x0) // radius).astype(np.int64)
    source_cy = ((source_y - y0) // radius).astype(np.int64)
    query_cx = ((query_x - x0) // radius).astype(np.int64)
    query_cy = ((query_y - y0) // radius).astype(np.int64)
    rows = int(max(source_cy.max(), query_cy.max())) + 3  # room for the -1 / +1 offsets
    source_key = (source_cx + 1) * rows + (source_cy + 1)
    order = np.argsort(source_key, kind="stable")
    sorted_key = source_key[order]

    found_i, found_j = [], []
    queries = np.arange(len(query_x))
    for offset_x in (-1, 0, 1):
        for offset_y in (-1, 0, 1):
            key = (query_cx + offset_x + 1) * rows + (query_cy + offset_y + 1)
            start = np.searchsorted(sorted_key, key, side="left")
            count = np.searchsorted(sorted_key, key, side="right") - start
            total = int(count.sum())
            if total == 0:
                continue
            i = np.repeat(queries, count)
            first = np.repeat(start - (np.cumsum(count) - count), count)
            j = order[first + np.arange(total)]
            close = (query_x[i] - source_x[j]) ** 2 + (query_y[i] - source_y[j]) ** 2 \
                < radius * radius
            found_i.append(i[close])
            found_j.append(j[close])
    if not found_i:
        return Pairs(empty, empty, np.zeros(0), np.zeros(0), np.zeros(0))
    i, j = np.concatenate(found_i), np.concatenate(found_j)
    dx, dy = query_x[i] - source_x[j], query_y[i] - source_y[j]
    return Pairs(i, j, dx, dy, np.hypot(dx, dy))
