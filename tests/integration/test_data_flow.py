"""Data flows one way: a run records what its figures need (the scene's record in the
snapshot file's metadata, the breaking events in summary.json, found by the scene at
each output), and post-processing draws from those files alone, in a process where the
scenes and the case machinery cannot even be imported. A run folder written before
runs kept the record is still plotted by the command line, which rebuilds it from the
recorded case; a restarted ship run finds the same breaking events as one that never
stopped."""

from __future__ import annotations

import json
import subprocess
import sys

import h5py
import numpy as np
import pytest

from pysph_f.cases import load_case
from pysph_f.cli import main
from pysph_f.core.motion import HarmonicMotion, TabulatedMotion, motion_from_record, motion_record
from pysph_f.errors import CaseError
from pysph_f.post import figures
from pysph_f.post.run_view import RunView
from pysph_f.run import restart_run, start_run

#: a ship plane whose hull ventilates (at x/LPP 0.075) within a few seconds of running:
#: the wedge bow at T/dx 10 to x/LPP 0.1
WEDGE = ["scene.resolution=10", "scene.xi_end=0.1", "output.checkpoint_every=2"]

#: post-processing in a process where the scenes and the case machinery are blocked;
#: the figures every run gets read no record and are left out (other tests draw them)
FIGURES_WITHOUT_SCENES = """
import sys
for blocked in ("pysph_f.scenes", "pysph_f.cases", "pysph_f.run", "pysph_f.studies"):
    sys.modules[blocked] = None          # any import of them raises ImportError
from pysph_f.post import figures
figures.GENERIC_FIGURES = {}
for folder in sys.argv[1:]:
    print(folder, *(path.name for path in figures.make_figures(folder)))
"""


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """Tiny runs of the scenes whose figures read their records (the sloshing figures,
    the costliest to draw, are drawn by test_post_sloshing.py)."""
    folder = tmp_path_factory.mktemp("runs")
    cases = {"sloshing": ["scene.resolution=20", "scene.t_end_periods=1",
                          "scene.settle_periods=0", "scheme.h_ratio=1.5"],
             "dam-break": ["scene.resolution=10", "run.t_end=0.2"],
             "ship-2dt-wedge": ["scene.resolution=6", "scene.xi_end=0.03"]}
    for name, overrides in cases.items():
        assert start_run(load_case(name, overrides), folder / name).ok
    return folder


#: the scene figures of each run, besides the generic ones
EXPECTED = {"dam-break": {"front.png", "wall_pressure.png"},
            "ship-2dt-wedge": {"profiles.png", "wave_pattern.png", "wave_pattern.vts"}}


def test_figures_are_drawn_from_the_files_without_the_scenes(runs):
    folders = [str(runs / name) for name in EXPECTED]
    result = subprocess.run([sys.executable, "-c", FIGURES_WITHOUT_SCENES, *folders],
                            capture_output=True, text=True, env={"MPLBACKEND": "Agg",
                                                                "OMP_NUM_THREADS": "1",
                                                                "PATH": ""})
    assert result.returncode == 0, result.stderr[-2000:]
    drawn = {line.split()[0]: set(line.split()[1:]) for line in result.stdout.splitlines()}
    for name, expected in EXPECTED.items():
        assert expected <= drawn[str(runs / name)], name


def test_a_run_without_a_record_is_plotted_from_its_recorded_case(runs, tmp_path,
                                                                 monkeypatch):
    """A run folder from before the record: RunView says what is missing, and
    `pysph-f plot` rebuilds the record from the recorded case and draws the scene's
    figures (the generic ones, which read no record, are left out)."""
    monkeypatch.setattr(figures, "GENERIC_FIGURES", {})
    old = tmp_path / "old"
    subprocess.run(["cp", "-r", str(runs / "dam-break"), str(old)], check=True)
    with h5py.File(old / "snapshots.h5part", "a") as file:
        del file.attrs["scene_record"]
    with pytest.raises(CaseError, match="no scene record"):
        RunView(old).record
    assert main(["plot", str(old)]) == 0
    assert (old / "figures" / "front.png").is_file()


def test_the_record_holds_the_motion_law_that_post_rebuilds(runs):
    record = RunView(runs / "sloshing").record
    law = motion_from_record(record.motion)
    case = load_case("sloshing", ["scene.resolution=20", "scene.t_end_periods=1",
                                  "scene.settle_periods=0", "scheme.h_ratio=1.5"])
    times = np.linspace(0.0, 2.0, 41)
    np.testing.assert_array_equal(law.acceleration(times),
                                  case.scene.motion_law().acceleration(times))


@pytest.mark.parametrize("law", [
    HarmonicMotion.sway(0.05, 1.2345678901234567, 1.2345678901234567, pivot=(0.5, 0.0)),
    HarmonicMotion.roll(0.07, 1.1, (0.45, 0.0), 1.1, "half_cosine"),
    TabulatedMotion(times=(0.0, 0.3, 1.0), values=((0, 0, 0), (0.1, 0.0, 0.01), (0, 0, 0)),
                    pivot=(0.5, 0.1))])
def test_a_motion_law_survives_its_record_exactly(law):
    assert motion_from_record(json.loads(json.dumps(motion_record(law)))) == law


def test_a_restarted_ship_run_finds_the_same_breaking_events(tmp_path):
    """The scene finds the breaking events at each output; a restart replays the
    snapshots it keeps to a new finder, so the events are those of a run never stopped
    (the first run stops after the ventilation: a finder that starts afresh finds it
    again at the restart)."""
    whole = start_run(load_case("ship-2dt-wedge", WEDGE), tmp_path / "whole")
    events = whole.summary["breaking"]["events"]
    assert [event["kind"] for event in events] == ["ventilation"], events
    stop = 0.5 * (events[0]["t"] + whole.case.run.t_end)
    first = start_run(load_case("ship-2dt-wedge", WEDGE + [f"run.t_end={stop}"]),
                      tmp_path / "resumed")
    assert first.ok and first.summary["breaking"]["events"] == events
    resumed = restart_run(tmp_path / "resumed", [f"run.t_end={whole.case.run.t_end}"])
    assert resumed.summary["breaking"] == whole.summary["breaking"]
    # and the running summaries at checkpoints held the events found so far
    assert json.loads((tmp_path / "resumed" / "summary.json").read_text())["breaking"] \
        == whole.summary["breaking"]
