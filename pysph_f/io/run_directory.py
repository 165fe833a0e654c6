"""The files of one run, and reading them back (for post-processing, info, restart).

    case.toml        the resolved case: every parameter, defaults included
    snapshots.h5part H5Part snapshots every [output] interval, and the probe series
    snapshots.xdmf   XDMF index of the snapshots, for ParaView
    probes.csv       the probe series as a table
    checkpoint.h5    the state at the last checkpoint: where a restart continues
    summary.json     counts, timings, dt, probe extremes and the status
    figures/         the figures of ``pysph-f plot``
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from .h5part import ProbeTable, Snapshot, read_metadata, read_probes, read_step, step_times


class RunDirectory:
    """Paths and readers of a run's output folder."""

    def __init__(self, path: Path):
        self.path = Path(path)

    case_file = property(lambda self: self.path / "case.toml")
    snapshots = property(lambda self: self.path / "snapshots.h5part")
    xdmf = property(lambda self: self.path / "snapshots.xdmf")
    probe_csv = property(lambda self: self.path / "probes.csv")
    checkpoint = property(lambda self: self.path / "checkpoint.h5")
    summary_file = property(lambda self: self.path / "summary.json")
    figures = property(lambda self: self.path / "figures")

    def holds_run(self) -> bool:
        return self.snapshots.exists() or self.checkpoint.exists()

    def summary(self) -> dict | None:
        """summary.json, or None if the run never wrote one."""
        if not self.summary_file.exists():
            return None
        return json.loads(self.summary_file.read_text())

    def metadata(self) -> dict:
        """Root attributes of the snapshot file: resolved case, scheme, scales, version."""
        return read_metadata(self.snapshots)

    def times(self) -> np.ndarray:
        return step_times(self.snapshots)

    def snapshot(self, index: int) -> Snapshot:
        return read_step(self.snapshots, index)

    def probes(self) -> ProbeTable:
        return read_probes(self.snapshots)
