"""A disk that fills during a run (issue 11): the next output is refused before any of
it is written, the run ends as "output failed" with one line (exit 3), the outputs
before it stay whole, and --restart continues once there is room. Before, the writes
failed half-way: tracebacks, a segfault and a snapshot file HDF5 could not open."""

import numpy as np

from pysph_f import run_size
from pysph_f.cases import load_case
from pysph_f.cli import main
from pysph_f.io import RunDirectory
from pysph_f.io.h5part import step_count
from pysph_f.run import restart_run, start_run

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
