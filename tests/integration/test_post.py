"""Post-processing operators on lattices with exact answers, and figures from files.

References: free surface of a rectangular block (Marrone et al. 2010: exactly the
outermost particle rows); vorticity of a rigid rotation u = Omega x (-y, x), which is
2 Omega everywhere (linear field: the renormalised curl is exact up to round-off);
MLS interpolation of a linear field (exact), Shepard of a constant (exact).
"""

import numpy as np
import pytest

from pysph_f.core.particles import FLUID, WALL
from pysph_f.geometry.lattice import block, box_walls
from pysph_f.io import Snapshot
from pysph_f.post import Grid, KernelSpec, detect_free_surface, interpolate, vorticity
from pysph_f.post.neighbours import pairs_within

DX = 0.05
KERNEL = KernelSpec("wendland_c2", 1.5 * DX)
WIDTH, DEPTH = 1.0, 0.5


def tank_snapshot(u_field=None, with_walls=True, jitter=0.0, rng=None):
    xf, yf = block(0.0, 0.0, WIDTH, DEPTH, DX)
    if jitter:
        xf = xf + rng.uniform(-jitter, jitter, xf.size) * DX
        yf = yf + rng.uniform(-jitter, jitter, yf.size) * DX
    xw, yw = box_walls(0.0, 0.0, WIDTH, 0.8, DX, 3)[:2] if with_walls else (np.zeros(0),) * 2
    x, y = np.concatenate([xf, xw]), np.concatenate([yf, yw])
    kind = np.concatenate([np.full(xf.size, FLUID), np.full(xw.size, WALL)])
    u, v = u_field(x, y) if u_field else (np.zeros(x.size), np.zeros(x.size))
    n = x.size
    return Snapshot(index=0, time=0.0, step=0, fields={
        "x": x, "y": y, "u": u, "v": v, "rho": np.full(n, 1000.0),
        "m": np.full(n, 1000.0 * DX * DX), "p": np.zeros(n), "kind": kind,
        "id": np.arange(n)})


def test_pairs_match_brute_force(rng):
    queries, sources = rng.random((300, 2)), rng.random((500, 2)) * 1.2 - 0.1
    pairs = pairs_within(queries[:, 0], queries[:, 1], sources[:, 0], sources[:, 1], 0.1)
    distance = np.hypot(*(queries[:, None, :] - sources[None, :, :]).transpose(2, 0, 1))
    expected = set(zip(*np.nonzero(distance < 0.1)))
    assert set(zip(pairs.i.tolist(), pairs.j.tolist())) == expected
    np.testing.assert_allclose(pairs.r, distance[pairs.i, pairs.j], rtol=1e-14)


def test_free_surface_of_water_in_a_tank_is_the_top_row():
    snapshot = tank_snapshot()
    surface = detect_free_surface(snapshot, KERNEL, DX).surface
    top = snapshot.fluid & (snapshot["y"] > DEPTH - DX)
    np.testing.assert_array_equal(surface, top)


def test_free_surface_of_a_free_block_is_its_perimeter():
    snapshot = tank_snapshot(with_walls=False)
    surface = detect_free_surface(snapshot, KERNEL, DX).surface
    x, y = snapshot["x"], snapshot["y"]
    edge = (x < DX) | (x > WIDTH - DX) | (y < DX) | (y > DEPTH - DX)
    np.testing.assert_array_equal(surface, edge)


def test_free_surface_normals_point_out_of_the_fluid():
    snapshot = tank_snapshot(with_walls=False)
    result = detect_free_surface(snapshot, KERNEL, DX)
    top_middle = result.surface & (snapshot["y"] > DEPTH - DX) & \
        (np.abs(snapshot["x"] - 0.5 * WIDTH) < 0.3)
    np.testing.assert_allclose(result.normal[top_middle], [[0.0, 1.0]] * top_middle.sum(),
                               atol=1e-6)


def test_free_surface_tolerates_disorder(rng):
    """Particles displaced by up to 10 % of dx: still only the top layer is found, and
    all of it."""
    snapshot = tank_snapshot(jitter=0.1, rng=rng)
    surface = detect_free_surface(snapshot, KERNEL, DX).surface
    top = snapshot.fluid & (snapshot["y"] > DEPTH - 1.2 * DX)
    assert np.all(surface[top])
    assert not np.any(surface & ~top)


def test_vorticity_of_a_rigid_rotation_is_twice_the_rate():
    omega = 0.7
    snapshot = tank_snapshot(lambda x, y: (-omega * (y - 0.25), omega * (x - 0.5)))
    result = vorticity(snapshot, KERNEL, DX)
    np.testing.assert_allclose(result[snapshot.fluid], 2 * omega, rtol=1e-12)
    assert np.all(np.isnan(result[~snapshot.fluid]))


def test_vorticity_of_a_shear_flow(rng):
    """u = (s y, 0): omega = -s, also with disordered particles (renormalised)."""
    shear = 1.3
    snapshot = tank_snapshot(lambda x, y: (shear * y, np.zeros_like(x)), jitter=0.15, rng=rng)
    result = vorticity(snapshot, KERNEL, DX)
    np.testing.assert_allclose(result[snapshot.fluid], -shear, rtol=1e-10)


def test_mls_reproduces_a_linear_field_and_shepard_a_constant():
    snapshot = tank_snapshot()
    grid = Grid.covering(snapshot["x"][snapshot.fluid], snapshot["y"][snapshot.fluid], DX / 3,
                         pad=0.5 * DX)
    gx, gy = grid.points()
    linear = 3.0 * snapshot["x"] - 2.0 * snapshot["y"] + 1.0
    mls = interpolate(snapshot, linear, grid, KERNEL, DX, method="mls")
    inside = np.isfinite(mls)
    assert inside.mean() > 0.9
    np.testing.assert_allclose(mls[inside], (3.0 * gx - 2.0 * gy + 1.0).reshape(grid.shape)[inside],
                               atol=1e-12)
    shepard = interpolate(snapshot, np.full(len(snapshot), 4.2), grid, KERNEL, DX,
                          method="shepard")
    np.testing.assert_allclose(shepard[np.isfinite(shepard)], 4.2, rtol=1e-14)


def test_grid_points_outside_the_fluid_are_masked():
    snapshot = tank_snapshot()
    grid = Grid(np.array([0.5]), np.array([0.25, DEPTH + 3 * DX, -2 * DX]))
    values = interpolate(snapshot, snapshot["y"], grid, KERNEL, DX)
    assert values[0, 0] == pytest.approx(0.25, abs=1e-12)
    assert np.isnan(values[1, 0]), "above the free surface"
    assert np.isnan(values[2, 0]), "inside the bed"


def test_unknown_interpolation_method_is_refused():
    with pytest.raises(ValueError, match="method"):
        interpolate(tank_snapshot(), np.zeros(1), Grid(np.zeros(1), np.zeros(1)), KERNEL, DX,
                    method="sph")
