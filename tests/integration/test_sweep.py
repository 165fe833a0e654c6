"""Parameter sweeps on Dask (pysph_f.studies.sweep): the grid and its checks before anything
runs, and a LocalCluster of 2 workers running 4 points of a coarse sloshing tank (a
few tenths of a second each), one of which fails on purpose; running the sweep again
skips the finished points and continues an interrupted one from its checkpoint."""

import json
import math

import numpy as np
import pytest

from pysph_f.cli import commands as cli
from pysph_f.io.sweep_files import read_table
from pysph_f.scenes import DamBreak
from pysph_f.studies import sweep as sweep_module
from pysph_f.studies.sweep import Sweep, parse_vary, point_state

# L/dx = 27 (the shallowest water, h = 0.3 L, two kernel supports deep), no settling,
# 0.3 s; T = 0.002 T1 shakes the tank at 8 x 10^5 g: a particle leaves the tank within
# fifty steps
COARSE = ["scene.resolution=27", "scene.settle_periods=0", "run.t_end=0.3"]
RATIOS = "scene.period_ratio=0.9,1.0,1.1,0.002"
FAILING = "period_ratio=0.002"


def test_ranges_and_lists():
    assert parse_vary("scene.period_ratio=0.8:1.2:9").values == (
        0.8, 0.85, 0.9, 0.95, 1.0, 1.05, 1.1, 1.15, 1.2)
    assert parse_vary("scene.resolution=20:40:3").values == (20, 30, 40)
    assert parse_vary("scene.resolution=20:40:4").values[1] == pytest.approx(20 + 20 / 3)
    assert parse_vary("scheme.kernel=wendland_c2,cubic_spline").values == (
        "wendland_c2", "cubic_spline")
    assert parse_vary(" scene.filling = 0.3, 0.35 ").values == (0.3, 0.35)


def test_grid_of_two_keys():
    sweep = Sweep("sloshing", [RATIOS, "scene.filling=0.3,0.35"], "unused", COARSE)
    assert len(sweep.points) == 8
    assert sweep.points[1].name == "period_ratio=0.9,filling=0.35"
    assert sweep.points[1].case.scene.filling == 0.35
    assert sweep.points[1].case.scene.period_ratio == 0.9


@pytest.mark.parametrize("arguments, message", [
    (["--vary", "scene.fillng=0.3"], "--vary scene.fillng=0.3: unknown key; did you mean filling?"),
    (["--vary", "scene.filling=0.3,1.2"], "--vary scene.filling=1.2: the water depth 1.2 m "
                                          "reaches the tank height"),
    (["--vary", "scene.filling=0.3:0.4"], "--vary scene.filling: the range '0.3:0.4' is not a:b:n"),
    (["--vary", "scene.filling=0.3:0.4:1"], "n = 1 must be a whole number from 2"),
    (["--vary", "scene.filling=0.3:x:3"], "b = 'x' is not a finite number"),
    (["--vary", "scene.filling=0.3,,0.4"], "has an empty value"),
    (["--vary", "scene.filling=0.3,0.30"], "repeats the value 0.3"),
    (["--vary", "scene.filling"], "expected KEY=SPEC"),
    (["--vary", "filling=0.3"], "KEY as section.key"),
    (["--vary", "solver.cfl=0.2"], "unknown table 'solver'"),
    (["--vary", "case.name=a,b"], "cannot be swept"),
    (["--vary", "scene.filling=0.3", "--vary", "scene.filling=0.35"], "is given twice"),
    (["--vary", "scene.filling=0.3", "--set", "scene.filling=0.35"], "also given with --set"),
    (["--vary", "scene.motion_table=a/b.csv"], "cannot be part of a folder name"),
    (["--vary", "scene.filling=0.2,0.35"], "scene.resolution: 27 is too coarse: the water is "
                                           "5.4 particles deep"),
    (["--vary", "scene.filling=0.35", "--workers", "0"], "--workers: must be a whole number"),
])
def test_bad_sweeps_are_one_line_before_anything_runs(arguments, message, tmp_path, capsys):
    out = tmp_path / "sweep"
    argv = ["sweep", "sloshing", *arguments, "--out", str(out)]
    for text in COARSE:
        if not any(text.startswith(a.partition("=")[0] + "=") for a in arguments):
            argv += ["--set", text]
    assert cli.main(argv) == cli.EXIT_BAD_CASE
    error = capsys.readouterr().err
    assert error.count("\n") == 1 and message in error, error
    assert not out.exists()


def test_progress_line():
    import io

    from pysph_f.progress import SweepProgress

    progress = SweepProgress("sweep", 10, stream=io.StringIO())
    progress.start(finished_before=2)
    assert progress.line(done=2, running=2, failed=0).endswith("ETA ?")  # no rate yet
    line = progress.line(done=5, running=2, failed=1)
    assert "sweep: 5 of 10 done, 2 running, 1 failed |" in line and "ETA 0:00:00" in line


def test_dam_break_key_results():
    scene = DamBreak(resolution=20)
    t_star = np.linspace(0.0, 4.0, 801)
    times = t_star * scene.time_scale
    front = np.minimum(scene.column_length + 2.0 * t_star * scene.column_height,
                       scene.tank_length)
    p_star = np.where(t_star > 2.5, 1.2, 0.0)
    probes = {"front": front, scene.probe_name(scene.pressure_probes[0]):
              p_star * scene.scheme.rho0 * scene.gravity * scene.column_height}
    results = scene.key_results(times, probes)
    arrival = (scene.tank_length - scene.dx - scene.column_length) / (2 * scene.column_height)
    assert results["front_arrival_t*"] == pytest.approx(arrival, abs=0.006)
    assert results["P1_peak_p*"] == pytest.approx(1.2)
    assert results["P1_impact_t*"] == pytest.approx(2.5, abs=0.03)


@pytest.fixture(scope="module")
def swept(tmp_path_factory):
    """The 4 points on a LocalCluster of 2 worker processes."""
    out = tmp_path_factory.mktemp("sweep") / "ratios"
    sweep = Sweep("sloshing", [RATIOS], out, COARSE)
    return sweep, sweep.run(workers=2, threads=1)


def test_every_point_is_a_run_and_a_row(swept):
    sweep, rows = swept
    assert [row["point"] for row in rows] == [point.name for point in sweep.points]
    by_point = {row["point"]: row for row in rows}
    failing = by_point.pop(FAILING)
    assert failing["status"] == "failed"
    assert "a fluid particle left the domain" in failing["error"]
    for name, row in by_point.items():
        assert row["status"] == "ok" and row["error"] == "", row
        assert row["t"] == pytest.approx(0.3) and row["threads"] == 1 and row["wall_s"] > 0
        summary = json.loads((sweep.out / name / "summary.json").read_text())
        assert summary["status"] == "ok"
        # the key results are the run's probe extremes
        probes = summary["probes"]
        assert row["eta_left_max_m"] == pytest.approx(probes["eta_left"]["max"] - 0.35)
        assert row["force_x_max_N/m"] == pytest.approx(max(probes["force_x"]["max"],
                                                           -probes["force_x"]["min"]))
        assert row["eta_last_2T_max_m"] <= max(row["eta_left_max_m"], row["eta_right_max_m"])
        assert row["p_wall_max_Pa"] == pytest.approx(max(
            v["max"] for k, v in probes.items() if k.startswith("p_")))
    table = read_table(sweep.out)
    assert [row["status"] for row in table] == [row["status"] for row in rows]
    assert table[0]["T/T1"] == pytest.approx(0.9) and table[0]["scene.period_ratio"] == 0.9
    assert math.isfinite(table[0]["eta_right_max_m"])


def test_plot_draws_the_response(swept, capsys):
    sweep, _ = swept
    assert cli.main(["plot", str(sweep.out)]) == cli.EXIT_OK
    assert (sweep.out / "figures" / "response.png").stat().st_size > 10_000


def test_running_again_skips_finished_and_continues_interrupted(swept):
    sweep, rows = swept
    resumed = sweep.points[1].directory
    summary_file = resumed / "summary.json"
    summary = json.loads(summary_file.read_text())
    summary["status"] = "interrupted"  # as Ctrl-C leaves it, its checkpoint at the end
    summary_file.write_text(json.dumps(summary))
    assert point_state(resumed) == "resume"
    before = {point.name: (point.directory / "summary.json").read_text()
              for point in sweep.points if point.directory != resumed}

    again = Sweep("sloshing", [RATIOS], sweep.out, COARSE).run(workers=2, threads=1)

    assert [row["status"] for row in again] == [row["status"] for row in rows]
    after = json.loads(summary_file.read_text())
    assert after["status"] == "ok" and after["restarts"] == 1
    for name, text in before.items():  # finished and failed runs are not run again
        assert (sweep.out / name / "summary.json").read_text() == text


def test_another_sweep_is_refused_in_the_folder(swept, capsys):
    sweep, _ = swept
    argv = ["sweep", "sloshing", "--vary", RATIOS, "--out", str(sweep.out),
            "--set", "scene.resolution=30", "--set", "scene.settle_periods=0"]
    assert cli.main(argv) == cli.EXIT_BAD_CASE
    assert "holds a sweep of another case or other --set keys" in capsys.readouterr().err


# --- faults of a sweep run from the command line, as a user would -----------------------

LONGER = ["--set", "scene.resolution=27", "--set", "scene.settle_periods=0",
          "--set", "run.t_end=2.0", "--quiet"]


def _start_sweep(out):
    """``pysph-f sweep`` of 2 points of 2 s in a session of its own (a terminal's
    process group), and once both runs are under way (each has its first checkpoint):
    the process and its 2 worker processes."""
    import os
    import subprocess
    import sys
    import time

    import psutil

    env = dict(os.environ, OMP_NUM_THREADS="1", MPLBACKEND="Agg")
    process = subprocess.Popen(
        [sys.executable, "-m", "pysph_f", "sweep", "sloshing", "--vary",
         "scene.period_ratio=0.9,1.1", *LONGER, "--out", str(out)], env=env,
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True)
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        states = [point_state(path) for path in out.glob("period_ratio=*")]
        if states.count("resume") == 2:
            break
        assert process.poll() is None, process.communicate()
        time.sleep(0.05)
    workers = [child for child in psutil.Process(process.pid).children()
               if "spawn_main" in " ".join(child.cmdline())
               and "resource_tracker" not in " ".join(child.cmdline())]
    assert len(workers) == 2
    return process, workers


def _summaries(out):
    return {path.name: json.loads((path / "summary.json").read_text())
            for path in sorted(out.glob("period_ratio=*"))}


def test_ctrl_c_checkpoints_the_runs_in_flight_and_the_same_command_continues(tmp_path):
    import os
    import signal

    out = tmp_path / "stopped"
    process, _ = _start_sweep(out)
    os.killpg(process.pid, signal.SIGINT)  # Ctrl-C: the whole process group
    _, error = process.communicate(timeout=60)
    assert process.returncode == cli.EXIT_INTERRUPTED, error
    assert "interrupted, 0 of 2 points finished" in error and "Traceback" not in error
    stopped = _summaries(out)
    assert [summary["status"] for summary in stopped.values()] == ["interrupted"] * 2
    assert all(0 <= summary["t"] < 2.0 for summary in stopped.values())
    assert [row["status"] for row in read_table(out)] == ["interrupted"] * 2

    argv = ["sweep", "sloshing", "--vary", "scene.period_ratio=0.9,1.1", *LONGER,
            "--out", str(out)]
    assert cli.main(argv) == cli.EXIT_OK
    for summary in _summaries(out).values():
        assert summary["status"] == "ok" and summary["restarts"] == 1


def test_points_stopped_before_the_sweep_saw_the_ctrl_c_still_end_it_interrupted(
        tmp_path, capsys, monkeypatch):
    """The Ctrl-C reaches the workers too: on a loaded machine they stopped their runs
    and returned before the sweep's own process had it, and the sweep ended as if its
    points had failed (exit 3; seen once in CI on a machine running seven jobs)."""
    def stopped_by_the_workers(self, **_):
        return [dict(row, status="interrupted") for row in self.table()]

    monkeypatch.setattr(Sweep, "run", stopped_by_the_workers)
    argv = ["sweep", "sloshing", "--vary", "scene.period_ratio=0.9,1.1", "--out",
            str(tmp_path / "stopped"), "--quiet"]
    assert cli.main(argv) == cli.EXIT_INTERRUPTED
    assert "interrupted, 0 of 2 points finished" in capsys.readouterr().err


def test_a_killed_worker_costs_only_its_run_which_continues(tmp_path):
    out = tmp_path / "killed"
    process, workers = _start_sweep(out)
    workers[0].kill()  # kill -9
    _, error = process.communicate(timeout=120)
    assert process.returncode == cli.EXIT_OK, error
    summaries = _summaries(out)
    assert [summary["status"] for summary in summaries.values()] == ["ok"] * 2
    # the killed worker's run continued from its checkpoint, the other ran through
    assert sorted(summary["restarts"] for summary in summaries.values()) == [0, 1]


# --- a cluster that is already running (--scheduler) -------------------------------------

def test_a_running_cluster_takes_the_sweep_by_its_address(tmp_path, capsys):
    """``--scheduler ADDRESS`` sends the points to a cluster started elsewhere (here a
    LocalCluster of one single-threaded worker process, as ``dask worker --nthreads 1``
    would be): its scheduler sees the tasks, every point runs with the host's CPUs over
    the cluster's Dask threads there (all of them: a LocalCluster of our own would give
    each of the 2 points half), and the cluster outlives the sweep."""
    import distributed

    from pysph_f.core.thread_policy import available_cpus

    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=True,
                                  dashboard_address=":0") as cluster:
        out = tmp_path / "remote"
        argv = ["sweep", "sloshing", "--vary", "scene.period_ratio=0.9,1.1",
                *[item for text in COARSE for item in ("--set", text)],
                "--out", str(out), "--scheduler", cluster.scheduler_address, "--quiet"]
        assert cli.main(argv) == cli.EXIT_OK, capsys.readouterr().err
        rows = read_table(out)
        assert [row["status"] for row in rows] == ["ok", "ok"]
        assert {row["threads"] for row in rows} == {len(available_cpus())}
        with distributed.Client(cluster) as client:
            assert len(client.scheduler_info()["workers"]) == 1
            assert client.run_on_scheduler(
                lambda dask_scheduler: dask_scheduler.transition_counter) > 0


def test_a_scheduler_that_does_not_answer_is_one_line(tmp_path, capsys, monkeypatch):
    """After a bounded wait (here 2 s, in use 10 s)."""
    monkeypatch.setattr(sweep_module, "SCHEDULER_TIMEOUT_S", 2)
    argv = ["sweep", "sloshing", "--vary", "scene.period_ratio=0.9,1.1",
            *[item for text in COARSE for item in ("--set", text)],
            "--out", str(tmp_path / "nowhere"), "--scheduler", "tcp://127.0.0.1:9"]
    assert cli.main(argv) == cli.EXIT_BAD_CASE
    error = capsys.readouterr().err
    assert error.count("\n") == 1 and "--scheduler" in error and "no Dask scheduler" in error
