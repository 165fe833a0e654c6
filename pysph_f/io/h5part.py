"""Particle snapshots in the H5Part layout, which ParaView and VisIt read.

Layout of a snapshot file (``.h5part``, the extension ParaView and VisIt recognise)::

    /                       attributes: the run's metadata (resolved case, scheme,
                            package version, git revision, dx, h, c0, ...)
    /Step#N                 one group per output, N = 0, 1, 2, ...
        @TimeValue          simulated time [s], written last: a group without it is an
                            output cut short by a crash and readers skip it
        @step               solver step count
        x y u v rho p m     float64 (n,), the declared fields, ordered by particle id
        id kind             int32 (n,); kind 0 fluid, 1 fixed wall, 2 moving body
        z                   zeros (compressed): H5Part readers build 3-D points
        vectors/position    float64 (n, 2), x and y side by side, for ParaView's XDMF3
                            reader, which cannot join separate x and y datasets
        vectors/velocity    float64 (n, 2), u and v side by side (when both are declared)
    /probes
        time                float64 (n_samples,) [s]
        <probe name>        float64 (n_samples,), @unit and the probe's definition
        @names              JSON list of the probe names in their order

The (n, 2) datasets sit in a subgroup because H5Part readers take every dataset of a
step for a particle array of shape (n,) and fail on others. Checked with ParaView
5.11: its H5Part reader opens the .h5part file and its default XDMF3 reader the
.xdmf file (xdmf.py), both with every step and field.

The file is opened, appended to and closed for every output, so a run killed at any
moment between outputs leaves a complete, readable file. File locking is off on
both sides: a reader (ParaView, ``pysph-f info``) must never stop a running job.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import h5py
import numpy as np

from ..core.particles import FLUID, ParticleSet
from ..core.probes import KIND_NAMES as PROBE_KIND_NAMES, ProbeSeries

FIELDS = ("x", "y", "u", "v", "rho", "p", "m", "id", "kind")
#: always written: geometry and identity, without which no reader can use a step
REQUIRED_FIELDS = ("x", "y", "id", "kind")
STEP_PREFIX = "Step#"
VECTOR_GROUP = "vectors"
PROBE_GROUP = "probes"


def _open(path: Path, mode: str) -> h5py.File:
    return h5py.File(path, mode, locking=False)


def _attribute_value(value):
    """HDF5 attributes hold numbers and strings; anything nested is stored as JSON."""
    if isinstance(value, (dict, list, tuple)) or value is None:
        return json.dumps(value)
    return value


def _python_value(value):
    if isinstance(value, bytes):
        value = value.decode()
    if isinstance(value, np.generic):
        return value.item()
    return value


@dataclass
class Snapshot:
    """One output step: its time and the fields that were written, by particle id."""

    index: int
    time: float
    step: int
    fields: dict[str, np.ndarray]
    attributes: dict = field(default_factory=dict)

    def __getitem__(self, name: str) -> np.ndarray:
        return self.fields[name]

    def __contains__(self, name: str) -> bool:
        return name in self.fields

    def __len__(self) -> int:
        return len(self.fields["x"])

    @property
    def fluid(self) -> np.ndarray:
        """Boolean mask of fluid particles."""
        return self.fields["kind"] == FLUID

    def particle_set(self) -> ParticleSet:
        """The snapshot as a ParticleSet, for the scenes' comparison methods; a field
        the run did not write is zero (density: one)."""
        zeros = np.zeros(len(self))
        get = self.fields.get
        return ParticleSet(x=self["x"], y=self["y"], u=get("u", zeros), v=get("v", zeros),
                           rho=get("rho", zeros + 1.0), p=get("p", zeros), m=get("m", zeros),
                           kind=self["kind"], id=self["id"])


@dataclass
class ProbeTable:
    """Probe time series read back from a file."""

    times: np.ndarray
    values: dict[str, np.ndarray]
    units: dict[str, str]
    definitions: dict[str, dict]

    @property
    def names(self) -> list[str]:
        return list(self.values)

    def __getitem__(self, name: str) -> np.ndarray:
        return self.values[name]

    def __len__(self) -> int:
        return len(self.times)


class SnapshotWriter:
    """Appends output steps and probe series to an H5Part file."""

    def __init__(self, path: Path, fields: tuple[str, ...] = FIELDS):
        unknown = set(fields) - set(FIELDS)
        if unknown:
            raise ValueError(f"unknown snapshot fields {sorted(unknown)}; known: {FIELDS}")
        self.path = Path(path)
        self.fields = tuple(name for name in FIELDS if name in set(fields) | set(REQUIRED_FIELDS))

    def create(self, metadata: dict) -> None:
        """Start a new file (replacing any old one) holding the run's metadata."""
        with _open(self.path, "w") as file:
            for key, value in metadata.items():
                file.attrs[key] = _attribute_value(value)

    def update_metadata(self, metadata: dict) -> None:
        with _open(self.path, "a") as file:
            for key, value in metadata.items():
                file.attrs[key] = _attribute_value(value)

    def write_step(self, particles: ParticleSet, time: float, step: int,
                   attributes: dict | None = None) -> int:
        """Append the particles (in id order) as the next step; returns its index."""
        ordered = particles.by_id()
        with _open(self.path, "a") as file:
            index = len(_complete_steps(file))
            name = f"{STEP_PREFIX}{index}"
            if name in file:           # left incomplete by a crash: write it again
                del file[name]
            group = file.create_group(name)
            for field_name in self.fields:
                group.create_dataset(field_name, data=getattr(ordered, field_name))
            group.create_dataset("z", data=np.zeros(len(ordered)), compression="gzip")
            vectors = group.create_group(VECTOR_GROUP)
            vectors.create_dataset("position", data=np.column_stack([ordered.x, ordered.y]))
            if "u" in self.fields and "v" in self.fields:
                vectors.create_dataset("velocity", data=np.column_stack([ordered.u, ordered.v]))
            group.attrs["step"] = int(step)
            for key, value in (attributes or {}).items():
                group.attrs[key] = _attribute_value(value)
            group.attrs["TimeValue"] = float(time)
        return index

    def write_probes(self, series: ProbeSeries) -> None:
        """Store the whole probe series so far (the datasets grow in place)."""
        times, values = series.times, series.values
        with _open(self.path, "a") as file:
            group = file.require_group(PROBE_GROUP)
            group.attrs["names"] = json.dumps(series.names)  # h5py lists names sorted
            _write_growing(group, "time", times, {"unit": "s"})
            for column, probe in enumerate(series.probes):
                if "/" in probe.name:
                    raise ValueError(f"probe name {probe.name!r} may not contain '/'")
                _write_growing(group, probe.name, values[:, column],
                               {"unit": probe.unit, "kind": PROBE_KIND_NAMES[probe.kind],
                                "x": probe.x, "y": probe.y, "param": probe.param})

    def truncate(self, n_steps: int) -> None:
        """Drop the steps from index n_steps on (outputs written after a checkpoint that
        a restart is about to redo)."""
        with _open(self.path, "a") as file:
            for name in list(file):
                if name.startswith(STEP_PREFIX) and int(name[len(STEP_PREFIX):]) >= n_steps:
                    del file[name]


def _write_growing(group: h5py.Group, name: str, data: np.ndarray, attributes: dict) -> None:
    if name not in group:
        group.create_dataset(name, shape=(0,), maxshape=(None,), dtype="f8", chunks=(1024,))
        for key, value in attributes.items():
            group[name].attrs[key] = value
    dataset = group[name]
    dataset.resize((len(data),))
    dataset[...] = data


def _complete_steps(file: h5py.File) -> list[int]:
    indices = [int(name[len(STEP_PREFIX):]) for name in file if name.startswith(STEP_PREFIX)
               and "TimeValue" in file[name].attrs]
    return sorted(indices)


def read_metadata(path: Path) -> dict:
    """The run's metadata; JSON-encoded attributes come back decoded."""
    with _open(path, "r") as file:
        metadata = {}
        for key, value in file.attrs.items():
            value = _python_value(value)
            if isinstance(value, str) and (value[:1] in "{[" or value == "null"):
                try:
                    value = json.loads(value)
                except json.JSONDecodeError:
                    pass
            metadata[key] = value
        return metadata


def step_times(path: Path) -> np.ndarray:
    """TimeValue of every complete step, in step order."""
    with _open(path, "r") as file:
        return np.array([file[f"{STEP_PREFIX}{i}"].attrs["TimeValue"]
                         for i in _complete_steps(file)], dtype=float)


def step_count(path: Path) -> int:
    with _open(path, "r") as file:
        return len(_complete_steps(file))


def read_step(path: Path, index: int) -> Snapshot:
    """Step ``index`` (negative counts from the last complete step)."""
    with _open(path, "r") as file:
        steps = _complete_steps(file)
        if not steps:
            raise IndexError(f"{path} holds no complete step")
        number = steps[index]
        group = file[f"{STEP_PREFIX}{number}"]
        fields = {name: group[name][...] for name in FIELDS if name in group}
        attributes = {key: _python_value(value) for key, value in group.attrs.items()}
        return Snapshot(index=number, time=float(attributes.pop("TimeValue")),
                        step=int(attributes.pop("step", -1)), fields=fields,
                        attributes=attributes)


def step_structure(path: Path, known: dict[str, dict] | None = None) -> list[dict]:
    """For each complete step: its name, time, particle count and its datasets (paths
    within the step, such as ``p`` or ``vectors/position``) with shapes and dtypes:
    what an XDMF description needs. Steps in ``known`` (by name) are not read again."""
    known = known or {}
    with _open(path, "r") as file:
        structure = []
        for number in _complete_steps(file):
            name = f"{STEP_PREFIX}{number}"
            if name in known:
                structure.append(known[name])
                continue
            group = file[name]
            datasets = {}
            group.visititems(lambda name, item: datasets.update(
                {name: (item.shape, item.dtype)}) if isinstance(item, h5py.Dataset) else None)
            structure.append({"name": group.name.lstrip("/"),
                              "time": float(group.attrs["TimeValue"]),
                              "n": group["x"].shape[0], "datasets": datasets})
        return structure


def read_probes(path: Path) -> ProbeTable:
    """The probe series stored under /probes (empty when the run had no probes)."""
    with _open(path, "r") as file:
        if PROBE_GROUP not in file:
            return ProbeTable(np.zeros(0), {}, {}, {})
        group = file[PROBE_GROUP]
        times = group["time"][...]
        values, units, definitions = {}, {}, {}
        for name in json.loads(group.attrs["names"]):
            dataset = group[name]
            values[name] = dataset[...]
            attributes = {key: _python_value(value) for key, value in dataset.attrs.items()}
            units[name] = attributes.pop("unit", "")
            definitions[name] = attributes
        return ProbeTable(times, values, units, definitions)
