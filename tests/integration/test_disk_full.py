"""A disk that fills during a run (issue 11): the next output is refused before any of
it is written, the run ends as "output failed" with one line (exit 3), the outputs
before it stay whole, and --restart continues once there is room. Before, the writes
failed half-way: tracebacks, a segfault and a snapshot file HDF5 could not open."""

import subprocess
import sys

import numpy as np
import pytest

from pysph_f.cases import load_case
from pysph_f.cli import main
from pysph_f.io import RunDirectory
from pysph_f.io.h5part import step_count
from pysph_f.run import restart_run, size as run_size, start_run

TANK = ["scene.resolution=10", "run.t_end=0.5", "output.interval=0.05"]


class FillingDisk:
    """Free space that runs out after ``outputs`` checks of the run driver."""

    def __init__(self, outputs: int):
        self.left = outputs

    def __call__(self, path) -> float:
        self.left -= 1
        return 1e12 if self.left >= 0 else 1e4


def test_full_disk_stops_cleanly_and_the_run_restarts(tmp_path, monkeypatch):
    monkeypatch.setattr(run_size, "free_disk", FillingDisk(outputs=4))
    result = start_run(load_case("hydrostatic", TANK), tmp_path / "run")
    assert result.status == "output failed"
    assert "the disk is full" in str(result.output_error)
    directory = RunDirectory(tmp_path / "run")
    # every snapshot the summary counts is whole, and nothing more was written
    summary = directory.summary()
    assert summary["status"] == "output failed"
    assert step_count(directory.snapshots) == summary["snapshots"] > 1

    monkeypatch.undo()
    resumed = restart_run(directory.path)
    whole = start_run(load_case("hydrostatic", TANK), tmp_path / "whole")
    assert resumed.ok and whole.ok
    np.testing.assert_array_equal(directory.times(), RunDirectory(tmp_path / "whole").times())
    for name in ("x", "y", "u", "v", "rho", "p"):
        np.testing.assert_array_equal(directory.snapshot(-1)[name],
                                      RunDirectory(tmp_path / "whole").snapshot(-1)[name])


def test_full_disk_is_one_line_on_the_command_line(tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(run_size, "free_disk", FillingDisk(outputs=2))
    code = main(["run", "hydrostatic", "--out", str(tmp_path / "run"), "--no-plot", "--quiet",
                 *[arg for key in TANK for arg in ("--set", key)]])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 3
    assert len(err) == 1 and "output failed" in err[0] and "the disk is full" in err[0]
    assert "--restart" in err[0]


# --- a real disk that fills while a file is written --------------------------------
# The guard above refuses an output the free space cannot hold; another process can
# still fill the disk during a write. Here the guard is blinded and a small tmpfs
# fills: the run must end as "output failed" with the process exiting normally (an
# HDF5 checkpoint half flushed to a full disk crashed the interpreter at exit, rc 139),
# every counted snapshot readable, and --restart must finish the run once there is room.

WRITE_UNTIL_FULL = """
import sys
from pysph_f import set_threads
from pysph_f.cases import load_case
from pysph_f.run import size as run_size, start_run
set_threads(1)
run_size.free_disk = lambda path: 1e12
case = load_case("hydrostatic", ["scene.resolution=20", "run.t_end=1.0",
                                 "output.interval=0.05"])
result = start_run(case, sys.argv[1])
print(result.status)
print(result.output_error)
"""


@pytest.fixture
def small_disk(tmp_path):
    mount_point = tmp_path / "disk"
    mount_point.mkdir()
    mounted = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=700k", "tmpfs",
                              str(mount_point)], capture_output=True)
    if mounted.returncode != 0:
        pytest.skip("cannot mount a small tmpfs here (needs root)")
    yield mount_point
    subprocess.run(["umount", "-l", str(mount_point)], capture_output=True)


@pytest.mark.parametrize("size_kb", [700, 1300])  # the checkpoint, then a snapshot fails
def test_disk_that_fills_during_a_write(small_disk, tmp_path, size_kb):
    subprocess.run(["mount", "-o", f"remount,size={size_kb}k", str(small_disk)], check=True)
    run = small_disk / "run"
    result = subprocess.run([sys.executable, "-c", WRITE_UNTIL_FULL, str(run)],
                            capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr[-2000:]
    status, error = result.stdout.strip().splitlines()[-2:]
    assert status == "output failed" and "No space left on device" in error
    assert "Traceback" not in result.stderr
    directory = RunDirectory(run)
    assert step_count(directory.snapshots) >= directory.summary()["snapshots"] > 0
    directory.times()  # readable

    subprocess.run(["mount", "-o", "remount,size=20m", str(small_disk)], check=True)
    assert restart_run(directory.path).ok
    whole = start_run(load_case("hydrostatic", ["scene.resolution=20", "run.t_end=1.0",
                                                "output.interval=0.05"]), tmp_path / "whole")
    np.testing.assert_array_equal(directory.times(), RunDirectory(whole.directory.path).times())
    for name in ("x", "y", "u", "v", "rho", "p"):
        np.testing.assert_array_equal(directory.snapshot(-1)[name],
                                      RunDirectory(whole.directory.path).snapshot(-1)[name])
