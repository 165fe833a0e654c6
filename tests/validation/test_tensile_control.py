"""Tensile-instability control (scheme option ``tensile_control = "sun2018"``, Sun et
al. 2018): where the water is in tension, away from the free surface, the pressure
gradient takes p_j - p_i, so it does not pull particles into pairs and open voids.

The reference is the rotating square's exact start (Colagrossi 2005) and its known
failure: at L/dx = 50 and h/dx = 1.5, without shifting, tension breaks the middle up
at t omega = 1.0. Each test is held against the scheme without the control, which fails the
same criterion, so a control that did nothing would not pass (the reference run of
both is test_rotating_patch.py's)."""

import subprocess
import sys

import numpy as np
import pytest
from rotating_square import run_rotating_square

from pysph_f import set_threads
from pysph_f.core.scheme import Scheme
from pysph_f.errors import CaseError


@pytest.fixture(autouse=True)
def one_thread():
    set_threads(1)


def test_tensile_control_keeps_the_rotating_square_whole():
    """No void in the middle to t omega = 2, and the centre pressure at the start within
    1 % of the exact value (measured: no void, 1.003). Without the control a void opens
    at t omega = 1.0 and 56 cells are empty at the end (test_rotating_patch.py's reference
    run)."""
    square = run_rotating_square(tensile_control="sun2018")
    print(f"with the control: first void {square.first_void}, {square.voids_at_end} at the "
          f"end, centre pressure {square.centre_pressure:.4f} of exact")
    assert square.first_void is None and square.voids_at_end == 0
    assert square.centre_pressure == pytest.approx(1.0, abs=0.01)


def test_an_unknown_tensile_control_is_refused_by_name():
    with pytest.raises(CaseError, match="tensile_control"):
        Scheme(tensile_control="monaghan")


#: the rotating square with the control, in a process of its own, after a dam break run
#: in the same process or not: the control's free-surface pass must read the volumes
#: of the sorted state, not what memory held before (it did: 2e-3 apart after 3 calls)
SQUARE_AFTER = """
import sys
import numpy as np
from pysph_f import set_threads
from pysph_f.cases import load_case
set_threads(1)
if sys.argv[2] == "after":
    load_case("dam-break", ["scene.resolution=12"]).scene.solver().advance_to(0.05)
scene = load_case("rotating-patch", ["scene.resolution=20",
                                     'scheme.tensile_control="sun2018"']).scene
solver = scene.solver()
for k in range(1, 4):
    solver.advance_to(0.1 * k * scene.time_scale)
p = solver.particles.by_id()
np.save(sys.argv[1], np.stack([p.x, p.y, p.u, p.v, p.rho, p.p]))
"""


def test_a_run_with_the_control_does_not_depend_on_what_ran_before(tmp_path):
    states = {}
    for before in ("alone", "after"):
        path = tmp_path / f"{before}.npy"
        subprocess.run([sys.executable, "-c", SQUARE_AFTER, str(path), before], check=True)
        states[before] = np.load(path)
    np.testing.assert_array_equal(states["alone"], states["after"])
