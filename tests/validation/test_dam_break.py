"""Dam-break scene: geometry, parameter checks, and validation against experiments.

References (copies in cases/reference, with their source headers):
- Martin & Moyce (1952) Table 2, front Z = x/a against T = t sqrt(2g/a), n^2 = 2;
- Koshizuka & Oka (1996), same aspect ratio;
- Buchner (2002) pressure at P1 on the downstream wall, Zhou set-up;
- De Courcy et al. (2024), a published delta-SPH solution of the Zhou set-up at H/dx = 400:
  the pressure on the downstream wall at four heights.
"""


import numpy as np
import pytest

from pysph_f import CaseError
from pysph_f.core.particles import FLUID, WALL
from pysph_f.core.scheme import Scheme
from pysph_f.io.reference import load_reference
from pysph_f.metrics.dam_break import front_error, impact_time, pressure_metrics
from pysph_f.metrics.signals import moving_average
from pysph_f.scenes import DamBreak, MartinMoyce

MM_FRONT = "dambreak_front_MM1952_n2-2_a2.25in_table2.csv"
KO_FRONT = "dambreak_front_koshizuka_oka_1996.csv"


def test_column_is_hydrostatic_and_walls_fill_the_support():
    scene = DamBreak(resolution=20)
    ps = scene.particles()
    fluid = ps.kind == FLUID
    assert fluid.sum() == 40 * 20
    assert ps.x[fluid].max() < scene.column_length and ps.y[fluid].max() < scene.column_height
    expected = scene.scheme.rho0 * scene.gravity * (scene.column_height - ps.y[fluid])
    np.testing.assert_allclose(ps.p[fluid], expected, rtol=1e-12)
    wall = ps.kind == WALL
    depth = scene.scheme.wall_layers() * scene.dx
    assert ps.y[wall].min() == pytest.approx(-depth + 0.5 * scene.dx)
    assert ps.x[wall].max() == pytest.approx(scene.tank_length + depth - 0.5 * scene.dx)
    # normals point into the tank
    bed = wall & (ps.x > 0) & (ps.x < scene.tank_length) & (ps.y < 0)
    np.testing.assert_allclose(ps.normal_y[bed], 1.0)
    lid = wall & (ps.x > 0) & (ps.x < scene.tank_length) & (ps.y > scene.tank_height)
    assert lid.sum() == scene.scheme.wall_layers() * round(scene.tank_length / scene.dx)
    np.testing.assert_allclose(ps.normal_y[lid], -1.0)


@pytest.mark.parametrize("changes, parameter", [
    (dict(column_length=4.0), "column_length"),
    (dict(column_height=2.0), "column_height"),
    (dict(resolution=3), "resolution"),
    (dict(pressure_probes=(2.5,)), "pressure_probes"),
    (dict(tank_length=-1.0), "tank_length"),
])
def test_invalid_geometry_names_the_parameter(changes, parameter):
    with pytest.raises(CaseError, match=parameter):
        DamBreak(**changes)


def test_front_and_pressure_metrics_on_synthetic_signals():
    t = np.linspace(0, 10, 2001)
    p = np.where(t > 2.5, 0.6, 0.0)
    assert impact_time(t, p) == pytest.approx(2.5, abs=0.01)
    assert np.allclose(moving_average(t, np.ones_like(t), 0.05), 1.0)
    reference = np.column_stack([t[::10], p[::10]])
    metrics = pressure_metrics(t, p, reference)
    # the running mean over 0.05 moves a step's crossing of 0.2 by at most half the window
    assert metrics["mean_abs_difference"] < 0.02 and abs(metrics["impact_delay"]) < 0.03
    mm = load_reference(MM_FRONT)
    assert front_error(mm[:, 0], mm[:, 1], mm) == 0.0


def run_martin_moyce(resolution, t_end_star=2.0, scheme=None):
    scene = MartinMoyce(resolution=resolution, t_end_star=t_end_star,
                        **({"scheme": scheme} if scheme else {}))
    solver = scene.solver()
    solver.advance_to(scene.default_t_end)
    return scene, solver.series


#: the laminar viscosity of water and no-slip walls (issue 13): the same tolerances hold
WATER = Scheme(viscosity=1e-6, walls="no_slip")


@pytest.mark.parametrize("scheme", [None, WATER], ids=["inviscid", "water_no_slip"])
def test_martin_moyce_coarse(scheme):
    """H/dx = 20 (a/dx = 10), to t sqrt(g/H) = 2, with the default scheme and with the
    viscosity of water and no-slip walls.

    - Energy: kinetic + potential + elastic never exceeds its initial value by more
      than 0.1 % (the scheme only dissipates).
    - Front: between the experiment (after the first sample, T > 0.5, where the
      resolved column has not yet started to spread) and the shallow-water (Ritter)
      front Z = 1 + 2 T, the fastest an ideal dam-break front can run; its RMS relative
      difference from Martin & Moyce Table 2 is below 15 % (the inviscid front is
      known to run about 10 % ahead of the experiments: gate lift and bed friction).
    """
    scene, series = run_martin_moyce(20, scheme=scheme)
    total = series["kinetic_energy"] + series["potential_energy"] + series["elastic_energy"]
    assert np.max(total) <= total[0] * (1 + 1e-3)
    assert series["potential_energy"][-1] < 0.8 * series["potential_energy"][0]  # it collapsed
    T, Z = scene.front_series(series.times, series["front"])
    reference = load_reference(MM_FRONT)
    measured = np.interp(reference[:, 0], T, Z)
    inside = (reference[:, 0] > 0.5) & (reference[:, 0] <= T.max())
    assert np.all(measured[inside] >= reference[inside, 1] * 0.97)
    assert np.all(Z <= 1 + 2 * T + 0.1)
    assert front_error(T, Z, reference) < 0.15


@pytest.mark.slow
def test_dam_break_p1_impact_time():
    """Zhou / Buchner set-up at H/dx = 80: P1 at 0.2H first exceeds p* = 0.2 within
    0.1 in t sqrt(g/H) of the Buchner experiment (issue 4).

    Fragile, and known to be: the low-passed signal crosses 0.2 at H/dx = 80 on the
    positive acoustic spike of the jet's first contact (t* = 2.43); at H/dx = 160 that
    spike is negative and the crossing comes with the sustained rise, 0.19 late, as
    at H/dx = 40 (0.20 late)."""
    scene = DamBreak(resolution=80, t_end_star=3.5)
    solver = scene.solver()
    solver.advance_to(scene.default_t_end)
    series = solver.series
    t_star = series.times / scene.time_scale
    p_star = scene.pressure_star(series[scene.probe_name(0.12)])
    reference = load_reference("dambreak_pressure_buchner2002_P1_digitised_jaxsph.csv")
    metrics = pressure_metrics(t_star, p_star, reference)
    assert abs(metrics["impact_delay"]) < 0.1


@pytest.mark.slow
def test_wall_pressure_follows_a_published_delta_sph_solution():
    """Zhou / Buchner set-up at H/dx = 40 against De Courcy et al. (2024), delta-SPH at
    H/dx = 400 (cases/reference/dambreak_wall_pressure_decourcy2024.csv, digitised by
    TrixiParticles): on the downstream wall at 6, 30, 60 and 160 mm, the signal low-passed
    over 0.05 in t sqrt(g/H) is within 0.10 of theirs on average over t sqrt(g/H) in [3, 6],
    after the impact's first rise (issue 12). Measured 0.078 / 0.062 / 0.050 / 0.027 at
    H/dx = 40 and 0.045 / 0.035 / 0.034 / 0.017 at 80
    (validation/dam_break/wall_pressure_profile.py);
    the source's two interleaved curves differ from their own running mean by 0.013 to
    0.020. Broken on purpose, it fails: with the pressure force 20 % weak (p_i + p_j
    scaled by 0.8) at every height (0.227 / 0.239 / 0.216 / 0.115), with p_j - p_i the
    run leaves the domain."""
    heights = (0.006, 0.030, 0.060, 0.160)
    scene = DamBreak(resolution=40, t_end_star=6.0, pressure_probes=heights)
    solver = scene.solver()
    solver.advance_to(scene.default_t_end)
    series = solver.series
    t_star = series.times / scene.time_scale
    published = load_reference("dambreak_wall_pressure_decourcy2024.csv")
    differences = {}
    for y in heights:
        p_star = scene.pressure_star(series[scene.probe_name(y)])
        reference = published[np.isclose(published[:, 0], y)][:, 1:]
        differences[y] = pressure_metrics(t_star, p_star, reference,
                                          span=(3.0, 6.0))["mean_abs_difference"]
    print("mean |difference| from De Courcy et al. over [3, 6]:", differences)
    assert all(mad < 0.10 for mad in differences.values()), differences


def test_martin_moyce_front_converges_to_the_converged_run():
    """Numerical error of the front, against our converged run (cases/reference/
    converged_front_martin_moyce.csv, a/dx = 80, made by validation/converged_references.py):
    the RMS relative difference in Z (Z <= 3.5) is below 5 % at a/dx = 20 (H/dx = 40) and
    at most 0.6 times its value at a/dx = 10: the front converges at about first order or
    better. The difference from the experiments is a separate matter (see above)."""
    from pysph_f.core.scheme import Scheme
    from pysph_f.studies.error_vs_time.measures import run_measure

    coarse = run_measure("front", 20, Scheme())["error"]
    fine = run_measure("front", 40, Scheme())["error"]
    assert fine < 0.05
    assert fine < 0.6 * coarse
