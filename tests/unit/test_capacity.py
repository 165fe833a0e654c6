"""The core's state has room for more particles than are in use (a capacity and an
active count), so that body laws can create and retire particles inside the step
loop; the Fortran test driver checks creation, retirement and the sort that drops the
retired (fortran/tests/test_driver.f90, `meson test`). Here: room that is not used
changes nothing, and the count and the next id travel through a restart."""

import numpy as np
import pytest

from pysph_f import CaseError, set_threads
from pysph_f.core.solver import Solver
from pysph_f.scenes import DamBreak


@pytest.fixture(autouse=True)
def one_thread():
    set_threads(1)


def short_dam_break(capacity_room: int):
    scene = DamBreak(resolution=10)
    particles = scene.particles()
    solver = Solver(particles, scene.scheme, scene.dx, scene.c0, scene.domain(),
                    gravity=(0.0, -scene.gravity), motion=scene.motion(),
                    probes=scene.probes(), probe_interval=scene.default_probe_interval,
                    capacity=len(particles.x) + capacity_room)
    solver.advance_to(0.3)
    return solver


def test_room_that_is_not_used_changes_nothing():
    """Reference: the same run with no room to spare; bit for bit."""
    tight, roomy = short_dam_break(0), short_dam_break(700)
    assert roomy.capacity == tight.capacity + 700
    for name in ("x", "y", "u", "v", "rho", "p", "id", "kind"):
        np.testing.assert_array_equal(getattr(tight.particles, name),
                                      getattr(roomy.particles, name))
    np.testing.assert_array_equal(tight.series.values, roomy.series.values)
    assert roomy.next_id == tight.next_id == len(tight.particles.x)


def test_capacity_below_the_particles_is_refused():
    scene = DamBreak(resolution=10)
    particles = scene.particles()
    with pytest.raises(CaseError, match="capacity"):
        Solver(particles, scene.scheme, scene.dx, scene.c0, scene.domain(),
               capacity=len(particles.x) - 1)


def test_next_id_is_in_the_clock():
    """A restart continues the ids where the run left them, never below the largest
    id in use (a checkpoint from before the count could change has no next id)."""
    solver = short_dam_break(0)
    clock = solver.clock()
    assert clock["next_id"] == solver.next_id
    clock["next_id"] = solver.next_id + 40
    solver.set_clock(**clock)
    assert solver.next_id == len(solver.particles.x) + 40
    del clock["next_id"]
    solver.set_clock(**clock)
    assert solver.next_id == len(solver.particles.x) + 40
