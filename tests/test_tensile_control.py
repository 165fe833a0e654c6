"""Tensile-instability control (scheme option ``tensile_control = "sun2018"``, Sun et
al. 2018): where the water is in tension, away from the free surface, the pressure
gradient takes p_j - p_i, so it does not pull particles into pairs and open voids.

The reference is the rotating square's exact start (Colagrossi 2005) and its known
failure: at L/dx = 50 and h/dx = 1.5, without shifting, tension breaks the middle up
at t omega = 1.0. Each test also runs the scheme without the control, which fails the
same criterion, so a control that did nothing would not pass."""

import numpy as np
import pytest

from pysph_f import set_threads
from pysph_f.cases import load_case
from pysph_f.errors import CaseError
from pysph_f.scheme import Scheme


@pytest.fixture(autouse=True)
def one_thread():
    set_threads(1)


def rotating_square(tensile_control: str):
    """The rotating square (L/dx = 50, h/dx = 1.5, no shifting) to t omega = 2: the
    first t omega (in steps of 0.1) with an empty cell in the middle, the empty cells
    at the end, and the mean centre pressure over t omega <= 0.1 over the exact one."""
    patch = load_case("rotating-patch", ["scene.resolution=50", "scheme.h_ratio=1.5",
                                         f'scheme.tensile_control="{tensile_control}"']).scene
    solver = patch.solver(probe_interval=0.005 * patch.time_scale)
    first_void = None
    for k in range(1, 21):
        solver.advance_to(k / 20 * patch.default_t_end)
        if first_void is None and patch.interior_voids(solver.particles) > 0:
            first_void = k / 20 * patch.t_end_omega
    early = solver.series.times <= 0.1 * patch.time_scale
    centre = float(np.mean(solver.series["p_centre"][early]))
    return first_void, patch.interior_voids(solver.particles), centre / patch.centre_pressure


def test_tensile_control_keeps_the_rotating_square_whole():
    """No void in the middle to t omega = 2, and the centre pressure at the start within
    1 % of the exact value (measured: no void, 1.003). Without the control a void opens
    at t omega = 1.0 and 56 cells are empty at the end."""
    first_void, voids, centre = rotating_square("sun2018")
    print(f"with the control: first void {first_void}, {voids} at the end, centre "
          f"pressure {centre:.4f} of exact")
    assert first_void is None and voids == 0
    assert centre == pytest.approx(1.0, abs=0.01)


def test_without_tensile_control_the_rotating_square_breaks_up():
    """The reference run of the test above: it must fail where the control holds."""
    first_void, voids, _ = rotating_square("off")
    assert first_void is not None and first_void <= 1.5 and voids > 0


def test_an_unknown_tensile_control_is_refused_by_name():
    with pytest.raises(CaseError, match="tensile_control"):
        Scheme(tensile_control="monaghan")
