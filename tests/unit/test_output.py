"""Output files: the H5Part snapshots round-trip exactly, the XDMF index names only
datasets that exist, checkpoints are atomic, the resolved case re-reads to itself."""

import json
import shutil
import subprocess
import tomllib
import xml.etree.ElementTree as ET

import h5py
import numpy as np
import pytest

from pysph_f import FLUID, WALL, ParticleSet, Probe, ProbeSeries
from pysph_f.io import (Checkpoint, SnapshotWriter, read_checkpoint, read_metadata,
                        read_probes, read_step, step_times, write_checkpoint, write_xdmf)
from pysph_f.io.h5part import FIELDS
from pysph_f.io.probe_csv import read_probe_csv, write_probe_csv
from pysph_f.io.toml_writer import toml_text
from pysph_f.io.xdmf import XdmfIndex, xdmf_text


def random_particles(rng, n=57):
    """Particles in a scrambled order (as the core leaves them), ids a permutation."""
    return ParticleSet(x=rng.normal(size=n), y=rng.normal(size=n), u=rng.normal(size=n),
                       v=rng.normal(size=n), rho=1000 + rng.normal(size=n),
                       p=rng.normal(size=n) * 1e4, m=rng.random(n),
                       kind=rng.choice([FLUID, WALL], size=n), id=rng.permutation(n) + 100)


def probe_series(rng, n_samples=23):
    series = ProbeSeries([Probe.pressure("p_wall", 1.0, 0.2),
                          Probe.elevation("eta", 0.5, 0.0, 2.0), *Probe.energies()])
    values = rng.normal(size=(n_samples, 5))
    values[3, 1] = -1e308  # an elevation probe over dry ground: no value
    series.append(np.cumsum(rng.random(n_samples)), values)
    return series


def test_h5part_round_trip(tmp_path, rng):
    path = tmp_path / "snapshots.h5part"
    writer = SnapshotWriter(path)
    metadata = {"case_name": "test", "dx": 0.01, "case": {"scene": {"depth": 1.0}}}
    writer.create(metadata)
    written = [random_particles(rng) for _ in range(3)]
    for index, particles in enumerate(written):
        assert writer.write_step(particles, time=0.1 * index, step=10 * index) == index
    series = probe_series(rng)
    writer.write_probes(series)

    np.testing.assert_array_equal(step_times(path), [0.0, 0.1, 0.2])
    for index, particles in enumerate(written):
        snapshot = read_step(path, index)
        expected = particles.by_id()
        assert snapshot.time == 0.1 * index and snapshot.step == 10 * index
        for name in FIELDS:
            np.testing.assert_array_equal(snapshot[name], getattr(expected, name))
            assert snapshot[name].dtype == getattr(expected, name).dtype
    probes = read_probes(path)
    assert probes.names == series.names
    np.testing.assert_array_equal(probes.times, series.times)
    for column, name in enumerate(series.names):
        np.testing.assert_array_equal(probes[name], series.values[:, column])
    assert probes.units["p_wall"] == "Pa" and probes.definitions["p_wall"]["kind"] == "pressure"
    assert np.isnan(probes["eta"][3])
    assert read_metadata(path) == metadata


def test_h5part_layout_is_what_paraview_and_visit_read(tmp_path, rng):
    path = tmp_path / "snapshots.h5part"
    writer = SnapshotWriter(path)
    writer.create({})
    particles = random_particles(rng)
    writer.write_step(particles, time=0.5, step=3)
    with h5py.File(path, "r") as file:
        group = file["Step#0"]
        assert group.attrs["TimeValue"] == 0.5
        assert set(FIELDS) <= set(group)
        ordered = particles.by_id()
        # every dataset directly in a step is a (n,) particle array (H5Part readers)
        assert all(group[name].shape == (len(particles),) for name in group
                   if isinstance(group[name], h5py.Dataset))
        np.testing.assert_array_equal(group["z"][...], 0.0)
        vectors = group["vectors"]
        np.testing.assert_array_equal(vectors["position"][...],
                                      np.column_stack([ordered.x, ordered.y]))
        np.testing.assert_array_equal(vectors["velocity"][...],
                                      np.column_stack([ordered.u, ordered.v]))


def test_declared_fields_only_plus_geometry_and_identity(tmp_path, rng):
    path = tmp_path / "snapshots.h5part"
    writer = SnapshotWriter(path, fields=("p",))
    writer.create({})
    writer.write_step(random_particles(rng), time=0.0, step=0)
    with h5py.File(path, "r") as file:
        assert set(file["Step#0"]) == {"x", "y", "z", "p", "id", "kind", "vectors"}
        assert set(file["Step#0/vectors"]) == {"position"}


def test_incomplete_step_is_ignored_and_rewritten(tmp_path, rng):
    """A crash between creating a step and writing its TimeValue (written last) leaves
    a group that readers skip and the next write replaces."""
    path = tmp_path / "snapshots.h5part"
    writer = SnapshotWriter(path)
    writer.create({})
    writer.write_step(random_particles(rng), time=0.0, step=0)
    with h5py.File(path, "a") as file:
        file.create_group("Step#1").create_dataset("x", data=np.zeros(3))
    assert len(step_times(path)) == 1
    assert writer.write_step(random_particles(rng), time=1.0, step=5) == 1
    np.testing.assert_array_equal(step_times(path), [0.0, 1.0])


def test_xdmf_parses_and_names_only_existing_datasets(tmp_path, rng):
    path = tmp_path / "snapshots.h5part"
    writer = SnapshotWriter(path)
    writer.create({})
    for index in range(3):
        writer.write_step(random_particles(rng), time=0.25 * index, step=index)
    xdmf = tmp_path / "snapshots.xdmf"
    write_xdmf(path, xdmf)

    root = ET.parse(xdmf).getroot()
    collection = root.find("Domain/Grid")
    assert collection.get("CollectionType") == "Temporal"
    steps = collection.findall("Grid")
    assert [float(grid.find("Time").get("Value")) for grid in steps] == [0.0, 0.25, 0.5]
    items = root.iter("DataItem")
    checked = 0
    with h5py.File(path, "r") as file:
        for grid in steps:
            assert grid.find("Topology").get("TopologyType") == "Polyvertex"
            assert grid.find("Geometry").get("GeometryType") == "XY"
        for item in items:
            file_name, dataset_path = item.text.strip().split(":", 1)
            assert file_name == path.name
            assert dataset_path in file, f"XDMF names a missing dataset {dataset_path}"
            dataset = file[dataset_path]
            assert tuple(int(d) for d in item.get("Dimensions").split()) == dataset.shape
            assert int(item.get("Precision")) == dataset.dtype.itemsize
            checked += 1
    # per step: position, velocity and every field but x and y (inside position)
    assert checked == 3 * (2 + len(FIELDS) - 2)


def test_incremental_xdmf_index_equals_a_full_rewrite(tmp_path, rng):
    path, xdmf = tmp_path / "snapshots.h5part", tmp_path / "snapshots.xdmf"
    writer = SnapshotWriter(path)
    writer.create({})
    index = XdmfIndex(path, xdmf)
    for step in range(3):
        writer.write_step(random_particles(rng), time=float(step), step=step)
        index.update()
        assert xdmf.read_text() == xdmf_text(path)
    writer.truncate(1)  # a restart drops the outputs after its checkpoint
    index.update()
    assert xdmf.read_text() == xdmf_text(path) and xdmf.read_text().count("<Time ") == 1


def test_checkpoint_round_trip_keeps_core_order(tmp_path, rng):
    path = tmp_path / "checkpoint.h5"
    particles = random_particles(rng)
    series = probe_series(rng)
    clock = {"t": 0.123456789012345, "step": 77, "steps_since_reinit": 5,
             "next_probe_time": 0.13, "budget": [1.5, 0.25, 0.125, -0.0625]}
    state = {"n_snapshots": 4, "stats": {"dt_min": float("inf")}}
    write_checkpoint(path, Checkpoint(particles, clock, series.times, series.values,
                                      series.names, state))
    back = read_checkpoint(path)
    for name, values in particles.fields().items():
        np.testing.assert_array_equal(getattr(back.particles, name), values)  # same order
    assert back.clock == clock and back.state == state
    np.testing.assert_array_equal(back.probe_values, series.values)
    assert back.probe_names == series.names
    assert list(tmp_path.iterdir()) == [path]  # no temporary file left behind


def test_failed_checkpoint_write_leaves_the_previous_one(tmp_path, rng):
    path = tmp_path / "checkpoint.h5"
    series = probe_series(rng)
    clock = {"t": 1.0, "step": 1, "steps_since_reinit": 0, "next_probe_time": 1.0}
    good = Checkpoint(random_particles(rng), clock, series.times, series.values,
                      series.names, {"n": 1})
    write_checkpoint(path, good)
    broken = Checkpoint(random_particles(rng), clock, series.times, series.values,
                        series.names, {"not json": object()})
    with pytest.raises(TypeError):
        write_checkpoint(path, broken)
    assert read_checkpoint(path).state == {"n": 1}
    assert list(tmp_path.iterdir()) == [path]


def test_probe_csv_holds_the_same_numbers(tmp_path, rng):
    series = probe_series(rng)
    path = tmp_path / "probes.csv"
    write_probe_csv(path, series)
    header, table = read_probe_csv(path)
    assert header == ["t [s]", "p_wall [Pa]", "eta [m]", "kinetic_energy [J/m]",
                      "potential_energy [J/m]", "elastic_energy [J/m]"]
    np.testing.assert_array_equal(table[:, 0], series.times)
    np.testing.assert_array_equal(table[:, 1:], series.values)


def test_resolved_case_toml_reads_back_identically():
    from pysph_f.cases import load_case

    resolved = load_case("hydrostatic").resolved()
    assert tomllib.loads(toml_text(resolved, "header\nlines")) == resolved
    assert json.loads(json.dumps(resolved)) == resolved


def test_toml_writer_quotes_keys_that_are_not_bare():
    # before, "a b = 1" was written, which no TOML reader accepts
    document = {"scene": {"a b": 1, "p.q": 2.5, 'say "x"': "y", "é": [1, 2],
                          "sub table": {"k": True}}, "odd name": {"ok-key_1": -3}}
    assert tomllib.loads(toml_text(document)) == document


PARAVIEW_CHECK = """
import sys
from paraview.simple import OpenDataFile, servermanager
for path in sys.argv[1:]:
    reader = OpenDataFile(path)
    times = list(reader.TimestepValues)
    reader.UpdatePipeline(times[-1])
    data = servermanager.Fetch(reader)
    if data.IsA("vtkMultiBlockDataSet"):
        data = data.GetBlock(0)
    arrays = data.GetPointData()
    names = sorted(arrays.GetArrayName(i) for i in range(arrays.GetNumberOfArrays()))
    print(reader.GetXMLName(), len(times), times[-1], data.GetNumberOfPoints(),
          data.GetBounds()[5], ",".join(names))
"""


@pytest.mark.skipif(shutil.which("pvpython") is None, reason="ParaView (pvpython) not installed")
def test_paraview_opens_both_files(tmp_path, rng):
    """The real client: ParaView's default readers for .xdmf (XDMF3) and .h5part (H5Part)
    see every step, every particle and the fields, in the z = 0 plane."""
    h5 = tmp_path / "snapshots.h5part"
    writer = SnapshotWriter(h5)
    writer.create({})
    for index in range(3):
        writer.write_step(random_particles(rng), time=0.5 * index, step=index)
    write_xdmf(h5, tmp_path / "snapshots.xdmf")
    script = tmp_path / "check.py"
    script.write_text(PARAVIEW_CHECK)
    result = subprocess.run(["pvpython", "--force-offscreen-rendering", str(script),
                             str(tmp_path / "snapshots.xdmf"), str(h5)],
                            capture_output=True, text=True, timeout=120)
    lines = [line.split() for line in result.stdout.splitlines()]
    assert [line[0] for line in lines] == ["Xdmf3ReaderS", "H5PartReader"], result.stderr[-2000:]
    for reader, steps, last_time, points, z_max, names in lines:
        assert (int(steps), float(last_time), int(points), float(z_max)) == (3, 1.0, 57, 0.0)
        assert {"p", "rho", "u", "v", "m", "id", "kind"} <= set(names.split(","))
