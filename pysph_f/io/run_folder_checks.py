"""Checks of a run folder's own files before ``info``, ``plot`` or ``--restart`` read
them: a damaged, empty or foreign snapshots.h5part, summary.json or checkpoint.h5 is
refused with one line naming the file and what is wrong (CaseError), never read into
a traceback, a wrong report ("status ok" for an empty file) or a continued run."""

from __future__ import annotations

import dataclasses
import json
import math

import h5py
import numpy as np

from ..core import limits
from ..core.particles import INT_FIELDS, KIND_NAMES, REAL_FIELDS
from ..core.solver import StepStats
from ..errors import CaseError
from . import checkpoint as checkpoint_file, user_files
from .checkpoint import CLOCK_KEYS, Checkpoint
from .h5part import PROBE_GROUP, STEP_PREFIX
from .run_directory import RunDirectory

#: what every step of a snapshot file holds, and the metadata info and plot read
STEP_DATASETS = ("x", "y", "id", "kind")
METADATA_NUMBERS = ("dx", "h", "c0", "time_scale")


def _finite_number(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) \
        and math.isfinite(value)


# --- snapshots.h5part ----------------------------------------------------------------------

def check_snapshots(path) -> int:
    """The number of complete snapshots in a pysph_f snapshot file, at least one."""
    user_files.check_hdf5(path, "snapshot file")
    name = user_files.shown(path)
    try:
        with h5py.File(path, "r", locking=False) as file:
            for key in METADATA_NUMBERS:
                value = file.attrs.get(key)
                if not _finite_number(getattr(value, "item", lambda: value)()):
                    raise CaseError(name, f"is not a pysph_f snapshot file, or is damaged: "
                                          f"its run metadata {key} is missing")
            complete = 0
            for key, group in file.items():
                if not key.startswith(STEP_PREFIX) or "TimeValue" not in group.attrs:
                    continue
                if not key[len(STEP_PREFIX):].isdigit():
                    raise CaseError(name, f"is damaged: a step is named {key[:40]!r}")
                lengths = set()
                for dataset in STEP_DATASETS:
                    item = group.get(dataset)
                    if not isinstance(item, h5py.Dataset) or item.ndim != 1:
                        raise CaseError(name, f"is damaged: {key}/{dataset} is missing")
                    lengths.add(item.shape[0])
                if len(lengths) != 1:
                    raise CaseError(name, f"is damaged: the arrays of {key} differ in length")
                complete += 1
            if complete == 0:
                raise CaseError(name, "holds no complete snapshot: the run wrote none, or the "
                                      "file is damaged")
            _check_probe_group(file, name)
            return complete
    except CaseError:
        raise
    except (OSError, KeyError, ValueError, TypeError) as error:
        raise CaseError(name, f"is damaged ({user_files.first_line(error)})") from None


def _check_probe_group(file: h5py.File, name: str) -> None:
    if PROBE_GROUP not in file:
        return
    group = file[PROBE_GROUP]
    try:
        names = json.loads(group.attrs["names"])
    except (KeyError, ValueError, TypeError):
        raise CaseError(name, "is damaged: the probe names are missing") from None
    if not (isinstance(names, list) and all(isinstance(n, str) for n in names)):
        raise CaseError(name, "is damaged: the probe names are not a list of names")
    time = group.get("time")
    if not isinstance(time, h5py.Dataset) or time.ndim != 1:
        raise CaseError(name, "is damaged: the probe times are missing")
    for probe in names:
        item = group.get(probe)
        if not isinstance(item, h5py.Dataset) or item.shape != time.shape:
            raise CaseError(name, f"is damaged: the series of probe {probe[:40]!r} is missing "
                                  f"or of another length than the times")


# --- summary.json --------------------------------------------------------------------------

#: the keys of summary.json that info reads, and what each holds
SUMMARY_KEYS = {
    "case": str, "scene": str, "status": str, "n_fluid": int, "n_wall": int, "n_body": int,
    "steps": int, "t": float, "t_end": float, "wall_s": float, "particle_steps_per_s": float,
    "threads": int, "restarts": int, "snapshots": int, "dt_min": (float, None),
    "dt_mean": (float, None), "dt_max": (float, None), "probes": dict,
    "pysph_f_version": str, "git_revision": (str, None),
}
PROBE_KEYS = ("min", "t_min", "max", "t_max")


def _holds(value, kind) -> bool:
    kinds = kind if isinstance(kind, tuple) else (kind,)
    for option in kinds:
        if option is None and value is None:
            return True
        if option is float and _finite_number(value):
            return True
        if option is int and isinstance(value, int) and not isinstance(value, bool):
            return True
        if option in (str, dict) and isinstance(value, option):
            return True
    return False


def check_summary(directory: RunDirectory, snapshots: int | None = None) -> dict:
    """summary.json, whole, and consistent with a snapshot file of ``snapshots`` steps."""
    path = directory.summary_file
    name = user_files.shown(path)
    summary = user_files.read_json_object(path, "summary.json")
    for key, kind in SUMMARY_KEYS.items():
        if key not in summary:
            raise CaseError(name, f"is damaged or incomplete: {key} is missing")
        if not _holds(summary[key], kind):
            raise CaseError(name, f"is damaged: {key} is {user_files.shown(repr(summary[key]))}")
    for probe, entry in summary["probes"].items():
        if not (isinstance(entry, dict) and isinstance(entry.get("unit"), str)
                and all(_holds(entry.get(key), (float, None)) for key in PROBE_KEYS)
                and (entry.get("min") is None) == (entry.get("t_min") is None)
                and (entry.get("max") is None) == (entry.get("t_max") is None)):
            raise CaseError(name, f"is damaged: the entry of probe {probe[:40]!r}")
    failure = summary.get("failure")
    if failure is not None and not (isinstance(failure, dict)
                                    and isinstance(failure.get("message"), str)):
        raise CaseError(name, "is damaged: its failure entry holds no message")
    if snapshots is not None and summary["snapshots"] > snapshots:
        raise CaseError(user_files.shown(directory.snapshots),
                        f"holds {snapshots} complete snapshots, but summary.json counts "
                        f"{summary['snapshots']}: the snapshot file is damaged")
    return summary


# --- checkpoint.h5 -------------------------------------------------------------------------

def damaged(path, reason: str) -> CaseError:
    return CaseError(user_files.shown(path), f"is damaged or not a pysph_f checkpoint: {reason}")


#: fields that checkpoints of earlier versions do not hold (read_checkpoint fills them)
OPTIONAL_CHECKPOINT_FIELDS = ("body",)


def check_checkpoint(path) -> None:
    """Datasets and attributes a checkpoint must hold, with their shapes, before any
    array is read (a damaged file must not make the reader allocate at random)."""
    user_files.check_hdf5(path, "checkpoint")
    try:
        with h5py.File(path, "r", locking=False) as file:
            particles = file.get("particles")
            if not isinstance(particles, h5py.Group):
                raise damaged(path, "no particles group")
            shapes = set()
            for name in REAL_FIELDS + INT_FIELDS:
                dataset = particles.get(name)
                if dataset is None and name in OPTIONAL_CHECKPOINT_FIELDS:
                    continue
                if not isinstance(dataset, h5py.Dataset) or dataset.ndim != 1 \
                        or dataset.dtype.kind not in "fiu":
                    raise damaged(path, f"particles/{name} is missing or not a 1-D number array")
                shapes.add(dataset.shape)
            if len(shapes) != 1:
                raise damaged(path, "the particle arrays differ in length")
            n = shapes.pop()[0]
            if not 0 < n <= limits.INT32_MAX:
                raise damaged(path, f"it holds {n} particles")
            if n * limits.BYTES_PER_PARTICLE > limits.physical_memory():
                raise damaged(path, f"{n:,} particles cannot be held in this machine's memory")
            for key in CLOCK_KEYS + ("state",):
                if key not in file.attrs:
                    raise damaged(path, f"the attribute {key} is missing")
            probes = file.get("probes")
            if not isinstance(probes, h5py.Group) or not {"time", "values"} <= set(probes) \
                    or "names" not in probes.attrs:
                raise damaged(path, "the probe series is missing")
    except CaseError:
        raise
    except (OSError, KeyError, ValueError, TypeError) as error:
        raise damaged(path, user_files.first_line(error)) from None


def read_checkpoint(path) -> Checkpoint:
    """The checkpoint at ``path``, refused with one line if it is damaged: a missing or
    malformed part, a non-finite or unknown value in the state it would continue."""
    check_checkpoint(path)
    try:
        checkpoint = checkpoint_file.read_checkpoint(path)
    except (OSError, KeyError, ValueError, TypeError, AttributeError) as error:
        raise damaged(path, user_files.first_line(error)) from None
    particles = checkpoint.particles
    for name in REAL_FIELDS:
        if not np.all(np.isfinite(getattr(particles, name))):
            raise damaged(path, f"particles/{name} holds a value that is not finite")
    if not np.all(np.isin(particles.kind, list(KIND_NAMES))):
        raise damaged(path, "particles/kind holds an unknown particle kind")
    clock = checkpoint.clock
    if not all(_finite_number(clock[key]) for key in CLOCK_KEYS) or clock["t"] < 0 \
            or not 0 <= clock["step"] <= limits.INT32_MAX:
        raise damaged(path, "its clock (t, step, next probe time) is not a finite state")
    if not (isinstance(checkpoint.probe_names, list)
            and all(isinstance(name, str) for name in checkpoint.probe_names)):
        raise damaged(path, "the probe names are not a list of names")
    times, values = checkpoint.probe_times, checkpoint.probe_values
    if times.ndim != 1 or values.shape != (len(times), len(checkpoint.probe_names)) \
            and not (len(times) == 0 and values.size == 0):
        raise damaged(path, "the probe series' times and values do not match")
    state = checkpoint.state
    if not isinstance(state, dict):
        raise damaged(path, "its state is not a JSON object")
    schedule, stats = state.get("schedule"), state.get("stats")
    case = state.get("case")
    if not (isinstance(case, dict) and isinstance(case.get("case"), dict)
            and isinstance(case["case"].get("name"), str)):
        raise damaged(path, "its state holds no resolved case")
    if not (isinstance(schedule, dict) and set(schedule) == {"origin", "interval", "t_end"}
            and all(_finite_number(v) for v in schedule.values()) and schedule["interval"] > 0):
        raise damaged(path, "its output schedule is missing or not finite")
    known_stats = {f.name for f in dataclasses.fields(StepStats)}
    if not (isinstance(stats, dict) and set(stats) <= known_stats
            and all(_finite_number(v) or v == math.inf for v in stats.values()
                    if not isinstance(v, bool))):
        raise damaged(path, "its step statistics are missing or malformed")
    for key in ("n_snapshots", "restarts"):
        if not (isinstance(state.get(key), int) and 0 <= state[key] <= limits.INT32_MAX):
            raise damaged(path, f"its state's {key} is not a count")
    if not _finite_number(state.get("wall_s")):
        raise damaged(path, "its state's wall_s is not a number")
    return checkpoint
