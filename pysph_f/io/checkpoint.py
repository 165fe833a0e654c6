"""Checkpoints: everything a restart needs to continue a run exactly.

The particles are stored in the order the core left them (cell order), with every
field including the body-frame positions, so that the continued run performs the
same floating-point operations in the same order as an uninterrupted one. The file
is written beside its final name and renamed into place: a crash while writing
leaves the previous checkpoint intact. HDF5 builds it in memory and Python writes the
bytes: a disk that fills during the write is then an OSError like any other, where an
HDF5 file left half-flushed on a full disk crashed the interpreter at exit.
"""

from __future__ import annotations

import io
import json
from dataclasses import dataclass
from pathlib import Path

import h5py
import numpy as np

from ..core.particles import INT_FIELDS, REAL_FIELDS, ParticleSet
from .atomic import replaced_atomically

CLOCK_KEYS = ("t", "step", "steps_since_reinit", "next_probe_time")
#: the energy budget's time integrals (Solver.budget); a checkpoint written before
#: they existed continues from zero
BUDGET_KEY = "budget"
#: the id the next particle the core creates gets; a checkpoint written before
#: particles could be created continues from the largest id in it
NEXT_ID_KEY = "next_id"


@dataclass
class Checkpoint:
    """particles in core order; clock as Solver.clock(); the probe samples so far;
    ``state``: whatever else the run driver must restore (a JSON-able dict)."""

    particles: ParticleSet
    clock: dict
    probe_times: np.ndarray
    probe_values: np.ndarray
    probe_names: list[str]
    state: dict


def write_checkpoint(path: Path, checkpoint: Checkpoint) -> None:
    image = io.BytesIO()
    with h5py.File(image, "w", locking=False) as file:
        particles = file.create_group("particles")
        for name, values in checkpoint.particles.fields().items():
            particles.create_dataset(name, data=values)
        for key in CLOCK_KEYS:
            file.attrs[key] = checkpoint.clock[key]
        file.attrs[BUDGET_KEY] = np.asarray(checkpoint.clock.get(BUDGET_KEY, np.zeros(4)),
                                            dtype=float)
        if NEXT_ID_KEY in checkpoint.clock:
            file.attrs[NEXT_ID_KEY] = int(checkpoint.clock[NEXT_ID_KEY])
        probes = file.create_group("probes")
        probes.create_dataset("time", data=checkpoint.probe_times)
        probes.create_dataset("values", data=checkpoint.probe_values)
        probes.attrs["names"] = json.dumps(checkpoint.probe_names)
        file.attrs["state"] = json.dumps(checkpoint.state)
    with replaced_atomically(path) as temporary:
        temporary.write_bytes(image.getbuffer())


def read_checkpoint(path: Path) -> Checkpoint:
    with h5py.File(path, "r", locking=False) as file:
        # a checkpoint written before runs had several bodies holds no `body`: the
        # particle set then puts every body particle on body 1
        particles = ParticleSet(**{name: file["particles"][name][...]
                                   for name in REAL_FIELDS + INT_FIELDS
                                   if name in file["particles"]})
        clock = {key: file.attrs[key].item() for key in CLOCK_KEYS}
        clock[BUDGET_KEY] = file.attrs[BUDGET_KEY].tolist() if BUDGET_KEY in file.attrs \
            else [0.0] * 4
        if NEXT_ID_KEY in file.attrs:
            clock[NEXT_ID_KEY] = int(file.attrs[NEXT_ID_KEY])
        probes = file["probes"]
        return Checkpoint(particles=particles, clock=clock,
                          probe_times=probes["time"][...], probe_values=probes["values"][...],
                          probe_names=json.loads(probes.attrs["names"]),
                          state=json.loads(file.attrs["state"]))
