"""Hull descriptions for the 2D+t ship sections (pysph_f.geometry.hulls): the half-breadth and
its derivatives in xi (the deforming section's velocity and acceleration) against the
analytic hulls, and the DTMB 5415 offsets against the independent waterline cut of the
same STL (cases/reference, both with their source headers)."""

import math

import numpy as np
import pytest

from pysph_f.errors import CaseError
from pysph_f.geometry.hulls import (DTMB5415_DRAFT, DTMB5415_LPP, DTMB5415_SECTIONS,
                                    DTMB5415_WATERLINE, OffsetsHull, WedgeBow, WigleyHull)
from pysph_f.io.reference import load_reference


def test_wigley_volume_is_the_analytic_one():
    """Reference: the Wigley hull displaces 4/9 L B T (both halves). Tolerance 0.1 %:
    the midpoint rule on 400 x 200 cells."""
    hull = WigleyHull(lpp=2.5, beam=0.25, draft=0.15625)
    xi = (np.arange(400) + 0.5) / 400
    z = -hull.draft * (np.arange(200) + 0.5) / 200
    area = [2 * np.sum(hull.half_breadth(x, z)) * hull.draft / 200 for x in xi]
    volume = np.sum(area) * hull.lpp / 400
    assert volume == pytest.approx(4 / 9 * hull.lpp * hull.beam * hull.draft, rel=1e-3)


@pytest.mark.parametrize("hull", [WigleyHull(), WedgeBow(half_angle=12.0),
                                  OffsetsHull.dtmb5415()], ids=["wigley", "wedge", "dtmb5415"])
def test_xi_derivatives_are_those_of_the_half_breadth(hull):
    """db/dxi and d2b/dxi2 against central differences of b, between the stations of
    an offsets table. Tolerance 1e-5 of the largest half-breadth (per unit xi, and per
    unit xi squared): the differences' own error is below 1e-7 of it at these steps."""
    z = np.linspace(-0.9 * hull.draft, 0.3 * hull.draft, 9)
    for xi in (0.0437, 0.1113, 0.2871, 0.4129):
        b, rate, rate2 = hull.section(xi, z)
        tolerance = 1e-5 * max(np.max(b), 1e-9)
        step = 1e-6
        slope = (hull.half_breadth(xi + step, z) - hull.half_breadth(xi - step, z)) / (2 * step)
        np.testing.assert_allclose(rate, slope, rtol=0, atol=tolerance)
        step = 1e-4
        curvature = (hull.half_breadth(xi + step, z) - 2 * b
                     + hull.half_breadth(xi - step, z)) / step**2
        np.testing.assert_allclose(rate2, curvature, rtol=1e-5, atol=tolerance)


def test_wedge_section_is_a_plate_moving_at_u_tan_alpha():
    hull = WedgeBow(half_angle=15.0, draft=0.2, lpp=5.0)
    z = np.array([-0.25, -0.2, -0.1, 0.0, 0.1])
    b, rate, rate2 = hull.section(0.1, z)
    slope = 5.0 * math.tan(math.radians(15.0))
    np.testing.assert_allclose(b, [0.0, 0.1 * slope, 0.1 * slope, 0.1 * slope, 0.1 * slope])
    # d b / d t = (U / LPP) d b / d xi = U tan(alpha) on the wetted plate
    np.testing.assert_allclose(rate / hull.lpp, [0.0] + [math.tan(math.radians(15.0))] * 4)
    assert np.all(rate2 == 0.0)


def test_dtmb5415_reproduces_its_stations():
    rows = load_reference(DTMB5415_SECTIONS)
    hull = OffsetsHull.dtmb5415(lpp=DTMB5415_LPP)
    given = (rows[:, 2] >= 0) & np.isfinite(rows[:, 4])
    for xi, z_base, b in rows[given][:, [0, 3, 4]]:
        assert hull.half_breadth(xi, z_base - DTMB5415_DRAFT) == pytest.approx(b, abs=1e-9)


def test_dtmb5415_waterline_between_stations():
    """Reference: the design-waterline half-breadth cut every 0.005 LPP from the same
    STL (its 101 stations in the forward half), against the spline through the 15
    sections. Tolerance: draft / 40, one particle spacing at the resolution the 2D+t
    case is to run (measured: 0.048 m at most, 0.019 m RMS, at full scale)."""
    hull = OffsetsHull.dtmb5415(lpp=DTMB5415_LPP)
    waterline = load_reference(DTMB5415_WATERLINE)
    forward = waterline[:, 0] <= hull.xi_max
    errors = np.array([hull.half_breadth(xi, 0.0) - b for xi, b in waterline[forward][:, [0, 2]]])
    assert np.max(np.abs(errors)) < DTMB5415_DRAFT / 40


def test_dtmb5415_forefoot_has_no_breadth_below_its_keel_and_none_appearing_at_once():
    """Between the stem and the first full station (xi 0.0125) the keel line falls from
    the waterline to the dome's bottom. No level of the table holds breadth before the
    keel has come down to it (between the keel and the level below it b is linear in
    z, as everywhere), and at every height the breadth grows continuously as the
    sections pass: within 1 mm per 1e-5 of xi (at U = 3.07 m/s, 1e-5 of xi passes in
    19 microseconds). Before, the levels held up to 45 mm of breadth above a keel that
    had not reached them, and just below the lowest level 29 to 50 mm appeared within
    one such step."""
    hull = OffsetsHull.dtmb5415()
    z = np.linspace(-0.39, 0.0, 391)
    previous = None
    for xi in np.arange(0.0, 0.0125, 1e-5):
        b = hull.half_breadth(xi, z)
        unreached = hull.z_levels < hull.keel(xi)[0]
        assert np.all(hull.half_breadth(xi, hull.z_levels[unreached]) == 0.0)
        if previous is not None:
            assert np.max(np.abs(b - previous)) < 1e-3
        previous = b


def test_dtmb5415_scales_to_the_insean_model():
    full = OffsetsHull.dtmb5415(lpp=DTMB5415_LPP)
    model = OffsetsHull.dtmb5415()
    scale = model.lpp / DTMB5415_LPP
    assert model.draft == pytest.approx(DTMB5415_DRAFT * scale)
    z = np.linspace(-full.draft, 0.5 * full.draft, 7)
    np.testing.assert_allclose(model.half_breadth(0.2, z * scale), full.half_breadth(0.2, z) * scale)
    # the sonar dome reaches below the keel near the bow
    assert model.keel(0.05)[0] < -model.draft


def test_sections_outside_the_description_are_refused():
    with pytest.raises(CaseError, match="outside the hull description"):
        OffsetsHull.dtmb5415().section(0.6, np.zeros(1))
    with pytest.raises(CaseError, match="half_angle"):
        WedgeBow(half_angle=50.0)
