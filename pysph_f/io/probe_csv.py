"""Probe series as CSV: one row per sample, time first, a header with the units."""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np

from ..core.probes import ProbeSeries
from .atomic import write_text_atomically


def write_probe_csv(path: Path, series: ProbeSeries) -> None:
    header = ",".join(["t [s]"] + [f"{p.name} [{p.unit}]" if p.unit else p.name
                                  for p in series.probes])
    table = np.column_stack([series.times, series.values]) if len(series) else \
        np.zeros((0, 1 + len(series.probes)))
    text = io.StringIO()
    # repr precision, so that the CSV holds the same numbers as the HDF5 file
    np.savetxt(text, table, delimiter=",", header=header, comments="", fmt="%.17g")
    write_text_atomically(path, text.getvalue())


def read_probe_csv(path: Path) -> tuple[list[str], np.ndarray]:
    """Column headers and the table (n_samples, 1 + n_probes)."""
    with open(path) as file:
        header = file.readline().strip().split(",")
    table = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return header, table.reshape(-1, len(header))
