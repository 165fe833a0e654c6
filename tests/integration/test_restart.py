"""Crash safety and restart, through the command line.

Output times are fixed multiples of [output] interval, and the step loop stops at
each of them (its last step shortened to land on it): an uninterrupted run and a run
restarted at an output time stop at the same times, so they perform the same
arithmetic. The checkpoint keeps the particles in the core's order, so even the
order of the neighbour sums is the same. Tolerance: 1e-12 relative (issue 3).
"""

import time

import h5py
import numpy as np
import pytest
from cli_helpers import TINY, popen_pysph_f, pysph_f

from pysph_f.io import RunDirectory, read_checkpoint

INTERVAL = 0.25
T = 1.5  # restart time; the runs end at 2T
FIELDS_COMPARED = ("x", "y", "u", "v", "rho", "p")


def relative_difference(a, b):
    scale = np.maximum(np.abs(a), np.abs(b))
    scale[scale == 0] = 1.0
    return float(np.max(np.abs(a - b) / scale))


def assert_same_state(run_a, run_b, tolerance=1e-12):
    """Final particles (all fields, core order), clocks, probe series and snapshots."""
    a, b = read_checkpoint(run_a.checkpoint), read_checkpoint(run_b.checkpoint)
    assert a.clock == b.clock
    for name in a.particles.fields():
        assert relative_difference(getattr(a.particles, name),
                                   getattr(b.particles, name)) <= tolerance, name
    np.testing.assert_array_equal(a.probe_times, b.probe_times)
    assert relative_difference(a.probe_values, b.probe_values) <= tolerance
    np.testing.assert_array_equal(run_a.times(), run_b.times())
    for index in range(len(run_a.times())):
        snapshot_a, snapshot_b = run_a.snapshot(index), run_b.snapshot(index)
        for name in FIELDS_COMPARED:
            assert relative_difference(snapshot_a[name], snapshot_b[name]) <= tolerance


@pytest.fixture(scope="module")
def uninterrupted(tmp_path_factory):
    """The reference: 0 to 2T in one go."""
    folder = tmp_path_factory.mktemp("restart")
    pysph_f("run", "hydrostatic", "--out", "whole", *TINY, "--set", f"run.t_end={2 * T}",
            "--set", f"output.interval={INTERVAL}", cwd=folder, check_rc=0)
    return RunDirectory(folder / "whole")


def test_restart_matches_an_uninterrupted_run(uninterrupted, tmp_path):
    pysph_f("run", "hydrostatic", "--out", "split", *TINY, "--set", f"run.t_end={T}",
            "--set", f"output.interval={INTERVAL}", cwd=tmp_path, check_rc=0)
    pysph_f("run", "--restart", "split", "--set", f"run.t_end={2 * T}", "--quiet", "--no-plot",
            cwd=tmp_path, check_rc=0)
    split = RunDirectory(tmp_path / "split")
    assert_same_state(uninterrupted, split)
    summary = split.summary()
    assert summary["restarts"] == 1 and summary["steps"] == uninterrupted.summary()["steps"]
    assert summary["snapshots"] == 13 and summary["t"] == 2 * T


def test_killed_run_leaves_every_completed_snapshot_readable(uninterrupted, tmp_path):
    """SIGKILL between outputs (the step loop runs in Fortran nearly all the time), then
    open the file with plain h5py, then restart and compare with the reference."""
    run = RunDirectory(tmp_path / "killed")
    process = popen_pysph_f("run", "hydrostatic", "--out", run.path, *TINY,
                            "--set", f"run.t_end={2 * T}",
                            "--set", f"output.interval={INTERVAL}", cwd=tmp_path)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline:
        if run.xdmf.exists() and run.xdmf.read_text().count("<Time Value") >= 4:
            break
        time.sleep(0.005)
    process.kill()  # SIGKILL
    process.wait()
    assert process.returncode == -9

    with h5py.File(run.snapshots, "r") as file:
        steps = [name for name in file if name.startswith("Step#")]
        complete = [name for name in steps if "TimeValue" in file[name].attrs]
        assert len(complete) >= 4
        for name in complete:
            assert {"x", "y", "u", "v", "rho", "p", "m", "id", "kind", "vectors"} <= set(file[name])
            assert file[name]["x"].shape == file[name]["id"].shape
        times = sorted(file[name].attrs["TimeValue"] for name in complete)
        np.testing.assert_allclose(times, INTERVAL * np.arange(len(times)), atol=1e-12)

    assert read_checkpoint(run.checkpoint).clock["t"] < 2 * T
    info = pysph_f("info", run.path, cwd=tmp_path, check_rc=0)
    assert "running, or killed before it could finish" in info.stdout
    pysph_f("run", "--restart", run.path, "--quiet", "--no-plot", cwd=tmp_path, check_rc=0)
    assert_same_state(uninterrupted, run)
