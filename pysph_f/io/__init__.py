"""Output files: H5Part snapshots with their XDMF index, checkpoints, probe tables."""

from .checkpoint import Checkpoint, read_checkpoint, write_checkpoint
from .h5part import (FIELDS, REQUIRED_FIELDS, ProbeTable, Snapshot, SnapshotWriter,
                     read_metadata, read_probes, read_step, step_times)
from .run_directory import RunDirectory
from .xdmf import write_xdmf, xdmf_text

__all__ = ["FIELDS", "REQUIRED_FIELDS", "Checkpoint", "ProbeTable", "RunDirectory", "Snapshot",
           "SnapshotWriter", "read_checkpoint", "read_metadata", "read_probes", "read_step",
           "step_times", "write_checkpoint", "write_xdmf", "xdmf_text"]
