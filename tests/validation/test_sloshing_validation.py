"""Validation of the sloshing tank against potential theory (slow: minutes each; run with
``python -m pytest -m slow``). Each test names its reference and its tolerance; the
full resolution ladder (L/dx = 50, 100, 200) is validation/sloshing/sloshing_validation.py.

Reference: potential theory of a rectangular tank: linear (pysph_f.theory.linear_sloshing,
checked against cases/reference/sloshing_linear_natural_frequencies.csv), natural
periods and the odd modes driven from rest by the tank acceleration the run applied;
second order (pysph_f.theory.second_order_sloshing, checked against Tadjbakhsh & Keller's
standing wave), the even modes those drive.
The cases use the built-in files' schemes (delta-SPH: h/dx = 2.5 without artificial
viscosity in sloshing-linear, h/dx = 2 with alpha = 0.01 in the violent sloshing case)
and settle the still water for 2 T1 first.
"""

import numpy as np
import pytest

from pysph_f import set_threads
from pysph_f.cases import load_case
from pysph_f.metrics import sloshing as compare
from pysph_f.metrics.energy import energy_residual

pytestmark = pytest.mark.slow


@pytest.fixture(autouse=True)
def two_threads():
    set_threads(2)


def run_case(name: str, overrides: list[str]):
    case = load_case(name, overrides)
    solver = case.scene.solver()
    solver.advance_to(case.run.t_end)
    probes = {probe: solver.series[probe] for probe in solver.series.names}
    return case.scene, solver, probes


def test_natural_period_of_the_first_mode():
    """Free first mode (tilt 0.01 L, h = 0.35 L, L/dx = 100, 6 periods, the linear case's
    scheme: alpha = 0): the period of the wall elevation (fit of a decaying cosine)
    within 1 % of T1 (linear theory; the amplitude correction at 0.01 L is far smaller);
    measured -0.32 % (h/dx = 2.5; -0.52 % at h/dx = 2). The amplitude lost per period
    stays under 3 % (0.13 to 0.17 % measured; the project's default scheme, alpha = 0.01
    at h/dx = 1.5, loses 6.6 %)."""
    scene, solver, probes = run_case("sloshing-linear", ["scene.resolution=100",
                                                         'scene.forcing="none"',
                                                         "scene.initial_tilt=0.01",
                                                         "scene.t_end_periods=6"])
    decay = compare.free_decay(solver.series.times, probes["eta_left"], scene.depth,
                               scene.natural_period)
    print(f"period {decay['period']:.5f} s, T1 {decay['natural_period']:.5f} s, error "
          f"{100 * decay['period_error']:+.3f} %, damping "
          f"{100 * decay['damping_per_period']:.2f} % per period")
    assert decay["periods_measured"] >= 5
    assert abs(decay["period_error"]) < 0.01
    assert decay["damping_per_period"] < 0.03


#: another tank, filling and period: L = 0.8 m, h = 0.2 L (hard-spring), T = 0.8 T1
SECOND_TANK = ["scene.breadth=0.8", "scene.tank_height=0.8", "scene.filling=0.2",
               "scene.sway_amplitude=0.004", "scene.period_ratio=0.8"]


#: measured (validation/sloshing/reference_output/sloshing_validation.txt): issue 10's tolerances
#: are not met in the shallower tank, and a pass must be noticed (strict)
NOT_MET_H020 = ("issue 10 not met at h = 0.2 L, L/dx = 100: force 0.105 RMS of linear "
                "theory's, energy residual 3.6 % of the tank's work (0.106 and 1.4 % at "
                "h/dx = 2; both met at L/dx = 200: 0.047 and 0.39 %, "
                "validation/sloshing/sloshing_validation.py)")


@pytest.mark.parametrize("overrides", [
    pytest.param([], id="h0.35L_T1.3T1"),
    pytest.param(SECOND_TANK, id="L0.8_h0.2L_T0.8T1",
                 marks=pytest.mark.xfail(strict=True, reason=NOT_MET_H020)),
])
def test_forced_sway_against_potential_theory(overrides):
    """A = 0.005 L from rest with a two-period ramp, 10 periods, L/dx = 100: no fluid
    particle leaves the tank; the energy budget closes to 1e-5 of the tank's work once
    the wall condition's work, summed by the core, is taken out; the residual with the
    wall condition's work in it under 2 % of the tank's work; the horizontal force
    (smoothed over T/20) within 10 % RMS of linear theory's (-M a plus the modes' part;
    second-order theory adds none). The wall elevations, read as wave gauges are (from
    their value on the settled water at t = 0), within 10 % RMS of the steady linear
    amplitude of potential theory to second order (pysph_f.theory.second_order_sloshing: the
    linear odd modes and the even modes they drive, near resonance at h = 0.35 L, where
    2 omega = 0.985 omega_2); their antisymmetric part, (left - right) / 2, within 10 %
    of the odd modes and their symmetric part within 10 % of the even modes. Measured
    at h = 0.35 L: residual 0.0199, force 0.082, elevations 0.094 / 0.096 (0.106 / 0.109
    read from h; 0.150 against linear theory alone), antisymmetric part 0.089,
    symmetric part 0.034."""
    scene, solver, probes = run_case("sloshing-linear", ["scene.resolution=100", *overrides])
    times = solver.series.times
    theory = scene.tank_theory()
    elevation = compare.elevation_errors(theory, times, probes, order=2, zeroed=True)
    from_depth = compare.elevation_errors(theory, times, probes, order=2)
    odd = compare.antisymmetric_error(theory, times, probes)
    even = compare.symmetric_error(theory, times, probes, zeroed=True)
    force = compare.force_error(theory, times, probes["force_x"])
    work = np.max(np.abs(probes["work"]))
    residual = np.max(np.abs(energy_residual(probes))) / work
    stepping = np.max(np.abs(energy_residual(probes, with_wall_work=True))) / work
    print(f"elevation RMS / amplitude {elevation} ({from_depth} read from h), antisymmetric "
          f"part {odd:.4f}, symmetric part {even:.4f}, force {force:.4f}, residual "
          f"{residual:.4f} of the work ({stepping:.2e} without the wall condition's)")
    particles = solver.particles
    assert scene.wall_penetration(particles.x, particles.y, particles.kind,
                                  solver.t)["escaped"] == 0
    assert stepping < 1e-5
    assert residual < 0.02
    assert force < 0.10
    assert odd < 0.10
    assert even < 0.10
    assert max(elevation.values()) < 0.10


def test_violent_case_runs_clean():
    """The source paper's case (h = 0.35 L, A = 0.05 L, T = 0.945 T1) at L/dx = 50 for 10
    periods, checked every quarter period: no failure, no fluid particle out of the tank
    (beyond the wall's particle layers), the run-up reaches the lid (breaking), and the
    energy budget closes to within 1e-4 of the tank's work once the wall condition's
    work is counted (the time stepping's error: 1.4e-5 measured; 1e-2 with alpha = 0,
    whose impacts throw particles off). Then, expected to fail: no fluid particle past a
    wall surface (thin films running down the walls carry no pressure to hold them off:
    up to 6 particles 1.05 dx deep measured)."""
    case = load_case("sloshing", ["scene.resolution=50", "scene.t_end_periods=10"])
    scene = case.scene
    solver = scene.solver()
    worst = {"inside_wall": 0, "deepest_dx": 0.0, "escaped": 0}
    for quarter in range(1, 41):
        solver.advance_to(quarter * scene.forcing_period / 4)
        particles = solver.particles
        found = scene.wall_penetration(particles.x, particles.y, particles.kind, solver.t)
        worst = {key: max(worst[key], found[key]) for key in worst}
    probes = {probe: solver.series[probe] for probe in solver.series.names}
    print(f"wall penetration {worst}")
    assert solver.t == pytest.approx(10 * scene.forcing_period)
    assert worst["escaped"] == 0
    assert np.nanmax(probes["runup_right"]) > 0.9 * scene.tank_height
    work = np.max(np.abs(probes["work"]))
    assert np.max(np.abs(energy_residual(probes, with_wall_work=True))) < 1e-4 * work
    if worst["inside_wall"]:
        pytest.xfail(f"{worst['inside_wall']} fluid particles past a wall surface, the "
                     f"deepest {worst['deepest_dx']:.2f} dx (thin films along the walls)")
