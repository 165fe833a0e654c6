"""The rotating square patch (Colagrossi 2005): the exact initial pressure field, the
centre pressure of an SPH run against it, conservation, and the scene end to end.
When the interior breaks up (tensile instability) is measured by the stress suite
(`pysph-f stability --only rotating_patch`)."""

import numpy as np
import pytest
from rotating_square import run_rotating_square

from pysph_f import CaseError, set_threads
from pysph_f.cases import load_case
from pysph_f.io import RunDirectory
from pysph_f.run import start_run
from pysph_f.scenes import RotatingPatch
from pysph_f.theory.rotating_square import rotating_square_pressure


def test_initial_pressure_solves_the_poisson_problem():
    """laplacian(p0) = 2 rho omega^2 inside, p0 = 0 on the sides (5-point differences)."""
    side, rho, omega, step = 2.0, 1000.0, 1.5, 1e-3
    x = np.array([0.3, 1.0, 1.6, 0.8])
    y = np.array([0.5, 1.0, 0.4, 1.7])
    centre = rotating_square_pressure(x, y, side, rho, omega)
    around = sum(rotating_square_pressure(x + dx, y + dy, side, rho, omega)
                 for dx, dy in ((step, 0), (-step, 0), (0, step), (0, -step)))
    laplacian = (around - 4 * centre) / step**2
    # the truncated series' Laplacian is that of the series of a constant, which
    # converges like 1 / terms: 0.6 % at 200 terms; p0 itself like 1 / terms^3
    np.testing.assert_allclose(laplacian, 2 * rho * omega**2, rtol=1e-2)
    on_sides = rotating_square_pressure(np.array([0.0, side, 0.7, 1.3]),
                                        np.array([0.9, 0.2, 0.0, side]), side, rho, omega)
    np.testing.assert_allclose(on_sides, 0.0, atol=1e-9 * rho * omega**2 * side**2)
    assert np.all(centre < 0)  # the centrifugal pull is held by tension


def test_centre_pressure_and_conservation_at_the_start():
    """Reference: the exact p0 at the centre (series). Over t omega <= 0.1 it moves by
    about 0.1 % (second order in t) and the weakly compressible start rings by about
    0.5 %: tolerance 1 %. The pairwise central forces keep the angular momentum and
    the modified-Euler step nearly so (measured 2e-9 relative; tolerance 1e-7)."""
    set_threads(1)
    patch = load_case("rotating-patch", ["scene.resolution=50"]).scene
    solver = patch.solver(probe_interval=0.002)
    start = patch.angular_momentum(solver.particles)
    solver.advance_to(0.1 / patch.omega)
    centre = np.mean(solver.series["p_centre"])
    assert centre == pytest.approx(patch.centre_pressure, rel=0.01)
    assert patch.angular_momentum(solver.particles) == pytest.approx(start, rel=1e-7)
    assert patch.interior_voids(solver.particles) == 0


def test_voids_are_found_in_the_middle():
    patch = RotatingPatch(resolution=40)
    particles = patch.particles()
    assert patch.interior_voids(particles) == 0
    # a hole of 3 dx x 3 dx next to the centre: its particles thrown far away
    hole = (np.abs(particles.x - 0.05) < 1.5 * patch.dx) & (np.abs(particles.y) < 1.5 * patch.dx)
    particles.x[hole] = 10.0
    assert patch.interior_voids(particles) >= 1


@pytest.mark.parametrize("key, value, message", [
    ("omega", 0.0, "must be positive"),
    ("side", float("nan"), "finite"),
    ("resolution", 6, "L/dx"),
])
def test_bad_parameters_name_themselves(key, value, message):
    with pytest.raises(CaseError, match=message) as error:
        RotatingPatch(**{key: value})
    assert key in str(error.value)


def test_built_in_case_runs_to_its_figures(tmp_path):
    case = load_case("rotating-patch", ["scene.resolution=20", "scene.t_end_omega=0.2",
                                        "output.interval=0.05"])
    set_threads(1)
    result = start_run(case, tmp_path / "patch")
    assert result.ok
    directory = RunDirectory(tmp_path / "patch")
    summary = directory.summary()
    assert summary["scene_summary"]["centre_pressure_exact"] == pytest.approx(-0.14734 * 1000.0,
                                                                               rel=1e-4)
    from pysph_f.post.figures import make_figures

    made = {path.name for path in make_figures(directory.path)}
    assert {"shape.png", "centre_pressure.png"} <= made


def test_the_default_scheme_lets_the_rotating_square_break_up():
    """The reference run of the shifting and tensile-control tests (test_shifting.py,
    test_tensile_control.py): the square at L/dx 50 and h/dx 1.5 with neither, which
    they must hold whole. A void opens by t omega = 1.5 (measured 1.0) and cells are
    still empty at t omega = 2 (56 measured)."""
    set_threads(1)      # as the tests it serves run it
    square = run_rotating_square()
    assert square.first_void is not None and square.first_void <= 1.5
    assert square.voids_at_end > 0
