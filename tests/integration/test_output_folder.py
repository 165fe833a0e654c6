"""What a new run may write over: a run (with --overwrite), never the user's files.
The refusals are generated in test_bad_inputs.py; here the runs that go ahead."""

import json

from pysph_f.cases import load_case
from pysph_f.cli import main
from pysph_f.io.run_directory import RunDirectory
from pysph_f.run import FIGURE_LIST, RUN_FILES, start_run

TINY = ["--set", "scene.resolution=10", "--set", "run.t_end=0.05", "--quiet"]


def run_cli(capsys, *argv) -> int:
    capsys.readouterr()
    rc = main([str(a) for a in argv])
    capsys.readouterr()
    return rc


def test_overwrite_replaces_the_run_and_keeps_the_users_files(capsys, tmp_path):
    folder = tmp_path / "tank"
    assert run_cli(capsys, "run", "hydrostatic", *TINY, "--no-plot", "--out", folder) == 0
    (folder / "notes.txt").write_text("mine")
    (folder / "figures").mkdir()
    (folder / "figures" / "sketch.png").write_bytes(b"mine")
    (folder / "figures" / "old_made.png").write_bytes(b"made by the old run")
    (folder / "figures" / FIGURE_LIST).write_text("old_made.png\n../notes.txt\n")
    assert run_cli(capsys, "run", "hydrostatic", *TINY, "--set", "run.t_end=0.1", "--no-plot",
                   "--out", folder, "--overwrite") == 0
    assert (folder / "notes.txt").read_text() == "mine"
    assert (folder / "figures" / "sketch.png").read_bytes() == b"mine"
    assert not (folder / "figures" / "old_made.png").exists()  # listed: the run's own
    summary = json.loads((folder / "summary.json").read_text())
    assert summary["t"] == 0.1 and summary["status"] == "ok"  # the new run's
    assert all((folder / name).is_file() for name in RUN_FILES)


def test_a_run_goes_beside_other_files_with_overwrite(capsys, tmp_path):
    folder = tmp_path / "mine"
    folder.mkdir()
    (folder / "notes.txt").write_text("mine")
    assert run_cli(capsys, "run", "hydrostatic", *TINY, "--no-plot", "--out", folder) == 2
    assert sorted(path.name for path in folder.iterdir()) == ["notes.txt"]
    assert run_cli(capsys, "run", "hydrostatic", *TINY, "--no-plot", "--out", folder,
                   "--overwrite") == 0
    assert (folder / "notes.txt").read_text() == "mine"
    assert RunDirectory(folder).holds_run()


def test_figures_made_are_listed_and_only_they_are_replaced(capsys, tmp_path):
    folder = tmp_path / "tank"
    assert run_cli(capsys, "run", "hydrostatic", *TINY, "--out", folder) == 0
    listed = (folder / "figures" / FIGURE_LIST).read_text().split()
    made = sorted(path.name for path in (folder / "figures").glob("*.png"))
    assert listed == made and made
    (folder / "figures" / "sketch.png").write_bytes(b"mine")
    assert run_cli(capsys, "run", "hydrostatic", *TINY, "--no-plot", "--out", folder,
                   "--overwrite") == 0
    assert sorted(path.name for path in (folder / "figures").iterdir()) == ["sketch.png"]


def test_the_api_still_replaces_a_run_in_its_folder(tmp_path):
    case = load_case("hydrostatic", ["scene.resolution=10", "run.t_end=0.05"])
    assert start_run(case, tmp_path).ok
    assert start_run(case, tmp_path).ok  # overwrite=True is the API's default
