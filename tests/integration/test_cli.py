"""The pysph-f command line: bad cases are refused before anything runs (exit status 2,
one line naming the key and the reason, no traceback); good runs, failed runs, the
case list, info and plot."""

import json
import shutil
import subprocess

import h5py
import pytest
from cli_helpers import TINY, pysph_f

from pysph_f.cli import main

BAD_FILES = {
    "unknown_key.toml": '[case]\nscene = "hydrostatic"\n[scene]\ndept = 1.0\n',
    "unknown_table.toml": '[case]\nscene = "hydrostatic"\n[solver]\ncfl = 0.2\n',
    "top_level_key.toml": 'resolution = 20\n[case]\nscene = "hydrostatic"\n',
    "wrong_type.toml": '[case]\nscene = "hydrostatic"\n[scene]\ndepth = "deep"\n',
    "invalid_syntax.toml": '[case]\nscene = "hydrostatic"\n[scene\n',
    "unknown_scene.toml": '[case]\nscene = "sloshing-tank"\n',
    "no_scene.toml": '[scene]\ndepth = 1.0\n',
}

# (id, arguments after `run`, key the message must name, words of the reason)
BAD_CASES = [
    ("unknown key", ["unknown_key.toml"], "scene.dept", "unknown key; did you mean depth"),
    ("unknown table", ["unknown_table.toml"], "solver", "unknown table"),
    ("key outside a table", ["top_level_key.toml"], "resolution", "unknown top-level key"),
    ("wrong type in the file", ["wrong_type.toml"], "scene.depth",
     "expected a number, got string 'deep'"),
    ("wrong type from --set", ["hydrostatic", "--set", "scene.resolution=fine"],
     "scene.resolution", "expected an integer, got string 'fine'"),
    ("float for an integer", ["hydrostatic", "--set", "scene.resolution=20.5"],
     "scene.resolution", "expected an integer, got float 20.5"),
    ("scheme value out of range", ["hydrostatic", "--set", "scheme.h_ratio=3.5"],
     "scheme.h_ratio", "outside [1.2, 3.0]"),
    ("scene value out of range", ["hydrostatic", "--set", "scene.depth=-1"],
     "scene.depth", "must be positive"),
    ("unknown scheme choice", ["hydrostatic", "--set", "scheme.kernel=gaussian"],
     "scheme.kernel", "'gaussian' is not one of"),
    ("fluid outside the tank", ["hydrostatic", "--set", "scene.wall_height=0.5"],
     "scene.wall_height", "outside the tank"),
    ("resolution too coarse for the geometry", ["hydrostatic", "--set", "scene.width=0.2"],
     "scene.resolution", "too coarse"),
    ("resolution below the minimum", ["hydrostatic", "--set", "scene.resolution=2"],
     "scene.resolution", "H/dx >= 4"),
    ("invalid TOML", ["invalid_syntax.toml"], "invalid_syntax.toml", "invalid TOML"),
    ("unknown scene", ["unknown_scene.toml"], "case.scene", "unknown scene 'sloshing-tank'"),
    ("no scene named", ["no_scene.toml"], "case.scene", "missing"),
    ("unknown built-in case", ["hydrostatik"], "hydrostatik", "not a built-in case"),
    ("missing case file", ["nothere.toml"], "nothere.toml", "no such case file"),
    ("malformed --set", ["hydrostatic", "--set", "resolution=40"], "--set resolution=40",
     "expected section.key=value"),
    ("unknown output field", ["hydrostatic", "--set", 'output.fields=["x", "vorticity"]'],
     "output.fields", "unknown field 'vorticity'"),
    ("negative output interval", ["hydrostatic", "--set", "output.interval=-0.1"],
     "output.interval", "must be a positive"),
    ("zero end time", ["hydrostatic", "--set", "run.t_end=0"], "run.t_end",
     "must be a positive"),
    ("zero checkpoint spacing", ["hydrostatic", "--set", "output.checkpoint_every=0"],
     "output.checkpoint_every", "must be >= 1"),
    ("no threads", ["hydrostatic", "--threads", "0"], "--threads",
     "must be a whole number from 1"),
    ("more threads than CPUs", ["hydrostatic", "--threads", "100000"], "--threads",
     "the CPUs this process may use"),
    ("restart without a checkpoint", ["--restart", "empty_folder"], "empty_folder",
     "no checkpoint.h5"),
]


@pytest.fixture
def bad_case_folder(tmp_path):
    for name, text in BAD_FILES.items():
        (tmp_path / name).write_text(text)
    (tmp_path / "empty_folder").mkdir()
    return tmp_path


def assert_one_line_error(result, key, reason):
    assert result.returncode == 2, result.stderr
    assert "Traceback" not in result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr
    assert lines[0].startswith("pysph-f: error: ")
    assert key in lines[0] and reason in lines[0], lines[0]
    assert result.stdout == ""


def run_in_process(arguments, capsys) -> subprocess.CompletedProcess:
    """``pysph-f ARGUMENTS`` in this process (the command line's own code, without a
    Python start for each case), as a CompletedProcess."""
    try:
        returncode = main(list(arguments))
    except SystemExit as stop:      # argparse's usage errors
        returncode = stop.code
    captured = capsys.readouterr()
    return subprocess.CompletedProcess(arguments, returncode, captured.out, captured.err)


@pytest.mark.parametrize("arguments, key, reason",
                         [case[1:] for case in BAD_CASES], ids=[case[0] for case in BAD_CASES])
def test_bad_case_is_refused_before_running(bad_case_folder, arguments, key, reason, capsys,
                                            monkeypatch):
    monkeypatch.chdir(bad_case_folder)
    result = run_in_process(["run", *arguments], capsys)
    assert_one_line_error(result, key, reason)
    assert not (bad_case_folder / "runs").exists(), "nothing may be written for a bad case"


def test_a_bad_case_ends_the_process_with_one_line(bad_case_folder):
    """The same through a real process: exit status 2, one line, nothing written."""
    result = pysph_f("run", "unknown_key.toml", cwd=bad_case_folder)
    assert_one_line_error(result, "scene.dept", "unknown key; did you mean depth")
    assert not (bad_case_folder / "runs").exists()


def test_bad_command_line_is_one_line(tmp_path):
    result = pysph_f("run", "hydrostatic", "--frobnicate", cwd=tmp_path)
    assert result.returncode == 2 and "Traceback" not in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
    assert "unrecognized arguments: --frobnicate" in result.stderr


def test_low_sound_speed_is_a_warning_not_an_error(tmp_path):
    result = pysph_f("run", "hydrostatic", *TINY, "--set", "scheme.c_factor=5",
                     "--set", "run.t_end=0.05", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    warnings = [line for line in result.stderr.splitlines() if "warning" in line]
    assert len(warnings) == 1 and "scheme.c_factor" in warnings[0] and "Mach" in warnings[0]
    assert (tmp_path / "runs" / "hydrostatic" / "summary.json").exists()


@pytest.fixture(scope="module")
def finished_run(tmp_path_factory):
    folder = tmp_path_factory.mktemp("cli")
    result = pysph_f("run", "hydrostatic", "--out", "tank", "--set", "scene.resolution=10",
                     "--set", "run.t_end=0.6", "--set", "output.interval=0.1", "--quiet",
                     cwd=folder)
    assert result.returncode == 0, result.stderr
    return folder, folder / "tank", result


def test_run_writes_the_declared_output(finished_run):
    folder, run, result = finished_run
    for name in ("case.toml", "snapshots.h5part", "snapshots.xdmf", "probes.csv", "checkpoint.h5",
                 "summary.json"):
        assert (run / name).is_file(), name
    summary = json.loads((run / "summary.json").read_text())
    assert summary["status"] == "ok" and summary["case"] == "hydrostatic"
    assert summary["n_fluid"] == 200 and summary["n_wall"] > 0 and summary["steps"] > 0
    assert summary["t"] == pytest.approx(0.6) and summary["snapshots"] == 7
    # the mean counts the steps shortened to land on output times; min and max do not
    assert 0 < summary["dt_min"] <= summary["dt_max"]
    assert 0 < summary["dt_mean"] <= summary["dt_max"]
    assert summary["particle_steps_per_s"] > 0 and summary["wall_s"] > 0
    assert set(summary["probes"]) == {"p_bed_centre", "eta_centre", "kinetic_energy",
                                      "potential_energy", "elastic_energy"}
    with h5py.File(run / "snapshots.h5part", "r") as file:
        steps = sorted((name for name in file if name.startswith("Step#")),
                       key=lambda name: int(name[5:]))
        times = [file[name].attrs["TimeValue"] for name in steps]
        assert times == pytest.approx([0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6], abs=1e-12)
        assert "case_toml" in file.attrs and "git_revision" in file.attrs
        assert json.loads(file.attrs["case"])["scene"]["resolution"] == 10
        assert json.loads(file.attrs["scheme"])["kernel"] == "wendland_c2"
    assert "figures in" in result.stderr
    assert {path.name for path in (run / "figures").iterdir()} >= {
        "particles_pressure.png", "flow_final.png", "probes.png", "energy.png",
        "pressure_vs_depth.png", "equilibrium.png"}


def test_existing_run_is_not_overwritten_by_accident(finished_run):
    folder, run, _ = finished_run
    result = pysph_f("run", "hydrostatic", "--out", "tank", *TINY, cwd=folder)
    assert_one_line_error(result, "tank", "holds a run already")


def test_restart_may_not_change_the_physics(finished_run):
    folder, run, _ = finished_run
    result = pysph_f("run", "--restart", run, "--set", "scene.depth=2.0", cwd=folder)
    assert_one_line_error(result, "scene.depth", "cannot change on restart")


def test_info_summarises_a_run(finished_run):
    folder, run, _ = finished_run
    result = pysph_f("info", run, cwd=folder, check_rc=0)
    assert "status     ok" in result.stdout
    assert "200 fluid" in result.stdout and "snapshots  7" in result.stdout
    assert "p_bed_centre" in result.stdout


def test_plot_makes_figures_and_a_gif_animation(finished_run, tmp_path):
    folder, run, _ = finished_run
    copy = tmp_path / "copy"
    shutil.copytree(run, copy)
    shutil.rmtree(copy / "figures")
    result = pysph_f("plot", copy, "--animation", cwd=folder, check_rc=0)
    made = [line for line in result.stdout.splitlines() if line]
    assert len(made) == 7
    animation = next(path for path in made if "particles." in path)
    assert animation.endswith(".mp4" if shutil.which("ffmpeg") else ".gif")
    assert all((copy / "figures" / name.split("/")[-1]).stat().st_size > 5000 for name in made)


def test_info_and_plot_refuse_a_folder_without_a_run(tmp_path):
    for command in ("info", "plot"):
        assert_one_line_error(pysph_f(command, tmp_path, cwd=tmp_path), str(tmp_path),
                              "holds no run")


def test_cases_lists_built_in_cases_with_parameters(tmp_path):
    result = pysph_f("cases", cwd=tmp_path, check_rc=0)
    assert "hydrostatic" in result.stdout
    assert "still water in a tank" in result.stdout
    assert "resolution=20" in result.stdout and "t_end_star=50" in result.stdout


def test_failed_run_keeps_the_last_good_state_and_names_the_cause(tmp_path):
    """Still water with c0 = 3 sqrt(gH), the largest Courant numbers and no dissipation
    is unstable: a particle leaves the tank within about 3 s."""
    unstable = ["--set", "scheme.c_factor=3", "--set", "scheme.cfl=0.5",
                "--set", "scheme.force_cfl=0.5", "--set", "scheme.alpha=0",
                "--set", "scheme.diffusion=off", "--set", "run.t_end=20"]
    result = pysph_f("run", "hydrostatic", "--out", "blown", *TINY, *unstable, cwd=tmp_path)
    assert result.returncode not in (0, 2), result.stderr
    assert "Traceback" not in result.stderr and "FAILED" in result.stderr
    summary = json.loads((tmp_path / "blown" / "summary.json").read_text())
    assert summary["status"] != "ok"
    assert summary["status"] in summary["failure"]["message"]
    with h5py.File(tmp_path / "blown" / "snapshots.h5part", "r") as file:
        last = max((name for name in file if name.startswith("Step#")),
                   key=lambda name: int(name[5:]))
        assert file[last].attrs["TimeValue"] == pytest.approx(summary["failure"]["time"])
        assert "failure" in file[last].attrs


def test_console_script_is_installed(tmp_path):
    executable = shutil.which("pysph-f")
    assert executable, "pysph-f is not on PATH: reinstall the package (bash .ci/setup)"
    result = subprocess.run([executable, "--version"], capture_output=True, text=True,
                            cwd=tmp_path)
    assert result.returncode == 0 and "pysph_f" in result.stdout
