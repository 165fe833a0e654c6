"""The scene lattices (pysph_f.geometry.lattice): a fitted block fills its box exactly, with
the wall gap of a half spacing on every side, whatever the box's size over dx, and
the scenes built on it hold the water they say.

Reference: the box itself (its edges and its area)."""

import numpy as np
import pytest

from pysph_f.geometry.lattice import block, fitted_block
from pysph_f.scenes.dam_break import DamBreak
from pysph_f.scenes.hydrostatic import HydrostaticTank
from pysph_f.scenes.sloshing import SloshingTank


@pytest.mark.parametrize("width, height", [(0.8, 0.8), (1.0, 0.35), (0.0313, 0.0127)])
def test_a_fitted_block_fills_its_box_exactly(width, height):
    dx = 0.01238661971830986          # DTMB 5415's T / 20: 0.8 m is 64.6 dx
    x, y, cell_area = fitted_block(0.2, -height, width, height, dx)
    columns, rows = len(np.unique(x)), len(np.unique(y))
    assert columns == max(1, round(width / dx)) and rows == max(1, round(height / dx))
    half_x, half_y = width / columns / 2, height / rows / 2
    assert x.min() - half_x == pytest.approx(0.2, abs=1e-12)
    assert x.max() + half_x == pytest.approx(0.2 + width, abs=1e-12)
    assert y.min() - half_y == pytest.approx(-height, abs=1e-12)
    assert y.max() + half_y == pytest.approx(0.0, abs=1e-12)
    assert cell_area * len(x) == pytest.approx(width * height, rel=1e-12)


def test_a_fitted_block_of_whole_spacings_is_the_plain_block():
    dx = 0.01
    x, y, cell_area = fitted_block(0.0, 0.0, 1.0, 0.35, dx)
    plain_x, plain_y = block(0.0, 0.0, 1.0, 0.35, dx)
    assert np.array_equal(x, plain_x) and np.array_equal(y, plain_y)
    assert cell_area == dx * dx


def test_an_empty_box_is_refused():
    with pytest.raises(ValueError, match="positive"):
        fitted_block(0.0, 0.0, 1.0, 0.0, 0.01)


def _water_volume(scene):
    particles = scene.particles()
    fluid = particles.fluid
    return float(np.sum(particles.m[fluid] / particles.rho[fluid])), particles.y[fluid]


@pytest.mark.parametrize("build, volume, surface", [
    # a 1.13 m x 0.57 m column at H/dx 25: L is 49.6 dx
    (lambda: DamBreak(column_height=0.57, column_length=1.13, resolution=25),
     1.13 * 0.57, 0.57),
    # 0.3 m deep in a 1.03 m tank at H/dx 12: 1.03 m is 41.2 dx
    (lambda: HydrostaticTank(width=1.03, depth=0.3, resolution=12), 1.03 * 0.3, 0.3),
    # h = 0.33 L at L/dx 50: h is 16.5 dx
    (lambda: SloshingTank(filling=0.33, resolution=50), 0.33, 0.33),
], ids=["dam_break", "hydrostatic", "sloshing"])
def test_each_scenes_water_is_the_size_it_says(build, volume, surface):
    """The water a scene builds holds the volume of its stated sizes (not the nearest
    whole number of spacings) and its top row sits half a spacing below the surface."""
    scene = build()
    built, y = _water_volume(scene)
    assert built == pytest.approx(volume, rel=1e-9)
    rows = np.unique(y)
    assert rows[-1] + (rows[-1] - rows[-2]) / 2 == pytest.approx(surface, abs=1e-12)
