"""The size of a run, estimated from its parameters before anything is built
(pysph_f.run.size): the particle count is exact, the disk an upper bound of what a
run writes, and the check refuses what does not fit, naming the key to change."""

import math

import pytest

from pysph_f import CaseError
from pysph_f.cases import builtin_cases, load_case
from pysph_f.core import limits
from pysph_f.run import size as run_size, start_run

#: scenes without a lid: another change of geometry in its place
LIDLESS = {"hydrostatic": ["scene.width=3.3", "scene.wall_height=1.71"],
           "rotating-patch": ["scene.side=1.37"],
           "ship-2dt-wedge": ["scene.half_width=1.33", "scene.freeboard=0.27"],
           "ship-2dt": ["scene.half_width=1.7", "scene.freeboard=0.4"]}


@pytest.mark.parametrize("name", sorted(builtin_cases()))
@pytest.mark.parametrize("overrides", [[], ["scene.resolution=50"], ["scene.lid=false"]],
                         ids=["default", "resolution 50", "open tank"])
def test_particle_estimate_is_the_count_built(name, overrides):
    if overrides == ["scene.lid=false"] and name in LIDLESS:
        overrides = LIDLESS[name]
    scene = load_case(name, overrides).scene
    assert scene.estimated_particles() == len(scene.particles())


def test_estimate_bounds_what_a_tiny_run_writes(tmp_path):
    case = load_case("hydrostatic", ["scene.resolution=10", "run.t_end=0.1",
                                     "output.interval=0.02"])
    size = run_size.estimate_run(case)
    assert start_run(case, tmp_path).ok
    written = sum(path.stat().st_size for path in tmp_path.iterdir() if path.is_file())
    assert size.snapshots >= 6 and written <= size.disk_bytes
    assert size.steps <= start_run(case, tmp_path).summary["steps"]  # a lower bound


def test_check_names_what_to_change():
    case = load_case("hydrostatic", ["scene.resolution=200"])
    size = run_size.estimate_run(case)
    assert run_size.check_size(size, memory_limit=math.inf, disk_limit=math.inf) == []
    with pytest.raises(CaseError, match="scene.resolution.*this machine has 10 MB"):
        run_size.check_size(size, memory_limit=1e7, disk_limit=math.inf)
    with pytest.raises(CaseError, match="output.interval.*are free there"):
        run_size.check_size(size, memory_limit=math.inf, disk_limit=1e6)


def test_a_run_of_days_is_a_warning():
    case = load_case("hydrostatic", ["scene.resolution=1000"])
    warnings = run_size.check_size(run_size.estimate_run(case), memory_limit=math.inf,
                                   disk_limit=math.inf)
    assert len(warnings) == 1
    assert "particle-steps" in warnings[0] and " h on one core" in warnings[0]


def test_machine_limits_are_known(tmp_path):
    assert 0 < limits.physical_memory() < math.inf
    assert 0 < run_size.free_disk(tmp_path / "not" / "yet") < math.inf
