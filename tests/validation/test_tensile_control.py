"""Tensile-instability control (scheme option ``tensile_control = "sun2018"``, Sun et
al. 2018): where the water is in tension, away from the free surface, the pressure
gradient takes p_j - p_i, so it does not pull particles into pairs and open voids.

The reference is the rotating square's exact start (Colagrossi 2005) and its known
failure: at L/dx = 50 and h/dx = 1.5, without shifting, tension breaks the middle up
at t omega = 1.0. Each test also runs the scheme without the control, which fails the
same criterion, so a control that did nothing would not pass."""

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
    at t omega = 1.0 and 56 cells are empty at the end."""
    square = run_rotating_square(tensile_control="sun2018")
    print(f"with the control: first void {square.first_void}, {square.voids_at_end} at the "
          f"end, centre pressure {square.centre_pressure:.4f} of exact")
    assert square.first_void is None and square.voids_at_end == 0
    assert square.centre_pressure == pytest.approx(1.0, abs=0.01)


def test_without_tensile_control_the_rotating_square_breaks_up():
    """The reference run of the test above: it must fail where the control holds."""
    square = run_rotating_square(tensile_control="off")
    assert square.first_void is not None and square.first_void <= 1.5
    assert square.voids_at_end > 0


def test_an_unknown_tensile_control_is_refused_by_name():
    with pytest.raises(CaseError, match="tensile_control"):
        Scheme(tensile_control="monaghan")
