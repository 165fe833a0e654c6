"""A finished (or interrupted) run as post-processing sees it: files only.

Wraps a run directory with the scales and the kernel recorded in its metadata, and
rebuilds the scene object from the recorded case for scene-specific comparisons
(exact solutions, reference data). Nothing here touches a solver.
"""

from __future__ import annotations

from functools import cached_property

import numpy as np

from ..io.h5part import ProbeTable, Snapshot
from ..io.run_directory import RunDirectory
from ..scenes.base import Scene
from .sph import KernelSpec


class RunView:
    def __init__(self, directory: RunDirectory | str):
        self.directory = directory if isinstance(directory, RunDirectory) \
            else RunDirectory(directory)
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
    def times(self) -> np.ndarray:
        return self.directory.times()

    @cached_property
    def probes(self) -> ProbeTable:
        return self.directory.probes()

    def snapshot(self, index: int) -> Snapshot:
        """Snapshot ``index`` (negative from the end), read once and kept."""
        number = range(len(self.times))[index]
        if number not in self._snapshots:
            self._snapshots[number] = self.directory.snapshot(number)
        return self._snapshots[number]

    @cached_property
    def scene(self) -> Scene:
        """The scene as the run's case resolved it (geometry and references only)."""
        from ..cases import case_from_document  # the case machinery needs the scenes

        case = self.metadata["case"]
        return case_from_document(case, case["case"]["name"]).scene
