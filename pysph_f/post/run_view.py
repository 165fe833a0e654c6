"""A finished (or interrupted) run as post-processing sees it: files only.

Wraps a run directory with the scales and the kernel recorded in its metadata, and
with the scene's record (Scene.recorded_values, written when the run started): the
numbers that scene-specific figures need (sizes, probe places, the motion law).
Nothing here builds a scene or touches a solver.
"""

from __future__ import annotations

from functools import cached_property
from types import SimpleNamespace

import numpy as np

from ..errors import CaseError
from ..io.h5part import ProbeTable, Snapshot
from ..io.run_directory import RunDirectory
from .sph import KernelSpec


class RunView:
    """``record``: the scene's record, for a run folder written before runs kept it in
    their metadata (the command line rebuilds it from the recorded case)."""

    def __init__(self, directory: RunDirectory | str, record: dict | None = None):
        self.directory = directory if isinstance(directory, RunDirectory) \
            else RunDirectory(directory)
        self._record = record
        self._snapshots: dict[int, Snapshot] = {}

    @cached_property
    def metadata(self) -> dict:
        return self.directory.metadata()

    @property
    def name(self) -> str:
        return self.metadata["case_name"]

    @property
    def scene_name(self) -> str:
        return self.metadata["scene"]

    @property
    def dx(self) -> float:
        return float(self.metadata["dx"])

    @property
    def time_scale(self) -> float:
        return float(self.metadata["time_scale"])

    @property
    def kernel(self) -> KernelSpec:
        return KernelSpec.from_metadata(self.metadata)

    @cached_property
    def record(self) -> SimpleNamespace:
        """The scene's record as attributes (``run.record.depth``)."""
        record = self._record if self._record is not None else self.metadata.get("scene_record")
        if record is None:
            raise CaseError(str(self.directory.snapshots),
                            "holds no scene record (a run from before pysph_f kept one): "
                            "plot it with pysph-f plot, which rebuilds it from the case")
        return SimpleNamespace(**record)

    @cached_property
    def times(self) -> np.ndarray:
        return self.directory.times()

    @cached_property
    def probes(self) -> ProbeTable:
        return self.directory.probes()

    @cached_property
    def summary(self) -> dict:
        """summary.json ({} when the run has none yet)."""
        try:
            return self.directory.summary() or {}
        except (OSError, ValueError):
            return {}

    def snapshot(self, index: int) -> Snapshot:
        """Snapshot ``index`` (negative from the end), read once and kept."""
        number = range(len(self.times))[index]
        if number not in self._snapshots:
            self._snapshots[number] = self.directory.snapshot(number)
        return self._snapshots[number]
