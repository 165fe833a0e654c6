"""The run driver (pysph_f.run) through its Python API: declared output, summary,
failures that keep the last good state, interruption and restart."""

from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np
import pytest

from pysph_f import FLUID, CaseError, ParticleSet, Scheme
from pysph_f.cases import Case, OutputSettings, RunSettings, load_case
from pysph_f.core.probes import Probe
from pysph_f.core.solver import Domain
from pysph_f.geometry.lattice import block
from pysph_f.io import RunDirectory, read_checkpoint
from pysph_f.io.probe_csv import read_probe_csv
from pysph_f.post import make_figures
from pysph_f.run import Schedule, restart_run, start_run
from pysph_f.scenes.base import Scene

TINY_TANK = ["scene.resolution=10"]


@dataclass
class MovingBlock(Scene):
    """A block of water thrown at 2 m/s towards the edge of its box: it must leave."""

    name: ClassVar[str] = "moving-block"
    description: ClassVar[str] = "test scene that fails"
    speed: float = 2.0
    gravity: float = 0.0
    scheme: Scheme = field(default_factory=Scheme)

    dx = 0.01
    reference_speed = 2.0
    time_scale = 0.05
    default_t_end = 1.0

    def particles(self) -> ParticleSet:
        x, y = block(0.0, 0.0, 0.1, 0.1, self.dx)
        n = x.size
        return ParticleSet(x=x, y=y, u=np.full(n, self.speed), v=np.zeros(n),
                           rho=np.full(n, 1000.0), p=np.zeros(n),
                           m=np.full(n, 1000.0 * self.dx**2), kind=np.full(n, FLUID))

    def domain(self) -> Domain:
        return Domain((-0.05, -0.05), (0.2, 0.2))

    def probes(self) -> list[Probe]:
        return Probe.energies()


def test_schedule_lands_on_multiples_of_the_interval():
    schedule = Schedule(origin=0.0, interval=0.1, t_end=0.45)
    times, t = [], 0.0
    while t < schedule.t_end:
        t = schedule.next_time(t)
        times.append(t)
    assert times == [0.1, 0.2, 0.30000000000000004, 0.4, 0.45]
    assert schedule.next_time(0.1 * 3) == pytest.approx(0.4)  # round-off below a multiple


def test_failure_writes_the_last_good_state_and_names_the_cause(tmp_path):
    scene = MovingBlock()
    case = Case("thrown", "test", scene, RunSettings(t_end=1.0, probe_interval=0.01),
                OutputSettings(interval=0.02))
    result = start_run(case, tmp_path)
    assert result.status == "a fluid particle left the domain" and not result.ok
    summary = result.summary
    assert summary["status"] == result.status
    assert summary["failure"]["particle_id"] >= 0 and 0 < summary["failure"]["time"] < 1.0
    directory = RunDirectory(tmp_path)
    last = directory.snapshot(-1)
    assert last.time == summary["failure"]["time"] == summary["t"]
    assert "left the domain" in last.attributes["failure"]
    assert last["x"].max() <= 0.2, "the kept state is the last good one, inside the box"
    assert np.all(np.diff(directory.times()) > 0)
    # the checkpoint stays at the last good output, not at the failure
    assert read_checkpoint(directory.checkpoint).clock["t"] < summary["t"]


def test_declared_fields_and_interval_are_what_is_written(tmp_path):
    case = load_case("hydrostatic", TINY_TANK + ["run.t_end=0.25", "output.interval=0.1",
                                                 'output.fields=["p"]'])
    assert case.output.fields == ("x", "y", "p", "id", "kind")
    start_run(case, tmp_path)
    directory = RunDirectory(tmp_path)
    np.testing.assert_allclose(directory.times(), [0.0, 0.1, 0.2, 0.25], atol=1e-15)
    assert set(directory.snapshot(-1).fields) == {"x", "y", "p", "id", "kind"}
    names = {path.name for path in make_figures(directory)}
    assert names == {"particles_pressure.png", "probes.png", "energy.png"}


def test_summary_probes_match_the_files(tmp_path):
    case = load_case("hydrostatic", TINY_TANK + ["run.t_end=0.3"])
    summary = start_run(case, tmp_path).summary
    directory = RunDirectory(tmp_path)
    table = directory.probes()
    header, csv = read_probe_csv(directory.probe_csv)
    np.testing.assert_array_equal(csv[:, 0], table.times)
    for column, name in enumerate(table.names, start=1):
        np.testing.assert_array_equal(csv[:, column], table[name])
        assert summary["probes"][name]["max"] == np.nanmax(table[name])
        assert summary["probes"][name]["min"] == np.nanmin(table[name])
    assert summary["probes"]["p_bed_centre"]["unit"] == "Pa"
    assert summary["steps"] == read_checkpoint(directory.checkpoint).clock["step"]


class InterruptAfter:
    """A progress display that presses Ctrl-C after a number of outputs."""

    def __init__(self, outputs: int):
        self.remaining = outputs

    def start(self, t, steps):
        pass

    def update(self, t, steps, final=False):
        if final:
            return
        self.remaining -= 1
        if self.remaining == 0:
            raise KeyboardInterrupt


def test_interrupted_run_restarts_from_its_last_checkpoint(tmp_path):
    """Checkpoints every third output; interrupted after the fifth: the restart drops
    the two outputs written after the checkpoint and redoes them identically."""
    overrides = TINY_TANK + ["run.t_end=0.8", "output.interval=0.1",
                             "output.checkpoint_every=3"]
    whole = start_run(load_case("hydrostatic", overrides), tmp_path / "whole")
    interrupted = start_run(load_case("hydrostatic", overrides), tmp_path / "cut",
                            progress=InterruptAfter(5))
    assert interrupted.status == "interrupted"
    cut = RunDirectory(tmp_path / "cut")
    assert len(cut.times()) == 6 and read_checkpoint(cut.checkpoint).clock["t"] == \
        pytest.approx(0.3)
    resumed = restart_run(cut.path)
    assert resumed.ok and resumed.summary["steps"] == whole.summary["steps"]
    np.testing.assert_array_equal(cut.times(), RunDirectory(tmp_path / "whole").times())
    final_whole = RunDirectory(tmp_path / "whole").snapshot(-1)
    final_cut = cut.snapshot(-1)
    for name in ("x", "y", "u", "v", "rho", "p"):
        np.testing.assert_array_equal(final_cut[name], final_whole[name])


def test_restart_with_a_new_output_interval_counts_from_the_restart(tmp_path):
    start_run(load_case("hydrostatic", TINY_TANK + ["run.t_end=0.2", "output.interval=0.1"]),
              tmp_path)
    restart_run(tmp_path, ["run.t_end=0.35", "output.interval=0.05"])
    np.testing.assert_allclose(RunDirectory(tmp_path).times(),
                               [0.0, 0.1, 0.2, 0.25, 0.3, 0.35], atol=1e-15)


def test_restart_refuses_physics_changes_and_missing_checkpoints(tmp_path):
    with pytest.raises(CaseError, match="no checkpoint"):
        restart_run(tmp_path)
    start_run(load_case("hydrostatic", TINY_TANK + ["run.t_end=0.05"]), tmp_path)
    for override in ("scheme.cfl=0.2", "scene.resolution=12", "run.probe_interval=0.01"):
        with pytest.raises(CaseError, match="cannot change on restart"):
            restart_run(tmp_path, [override])
