"""Still water in a tank against the exact hydrostatic solution p = rho0 g (H - y).

Tolerances (issue 2): relative L2 error of p / (rho0 g H) below 1 %, max |u| / sqrt(gH)
below 0.005 at t sqrt(g/H) = 50, no fluid particle in or beyond a wall, and the mean
free-surface level within 0.5 dx of where it started.
"""

import pytest

from pysph_f.core.scheme import Scheme
from pysph_f.scenes import HydrostaticTank


def run_tank(resolution, t_star, scheme=None):
    tank = HydrostaticTank(depth=1.0, width=2.0, resolution=resolution,
                           **({} if scheme is None else {"scheme": scheme}))
    solver = tank.solver()
    level0 = tank.mean_surface_level(solver.particles)
    solver.advance_to(t_star * tank.time_scale)
    return tank, solver, level0


def check_still_water(tank, solver, level0):
    ps = solver.particles
    assert tank.pressure_error(ps) < 0.01
    assert tank.max_speed(ps) < 0.005
    assert tank.particles_in_walls(ps) == 0
    assert abs(tank.mean_surface_level(ps) - level0) < 0.5 * tank.dx


def test_initial_state_is_hydrostatic():
    tank = HydrostaticTank(resolution=20)
    ps = tank.particles()
    assert tank.pressure_error(ps) < 1e-12


def test_hydrostatic_tank_coarse():
    """H/dx = 20 to t sqrt(g/H) = 50: the issue's tolerances at half its resolution."""
    check_still_water(*run_tank(20, 50.0))


@pytest.mark.slow
def test_hydrostatic_tank_coarse_with_water_viscosity_and_no_slip_walls():
    """The same with the laminar viscosity of water (nu = 1e-6 m^2/s) and no-slip
    walls (issue 13): the same tolerances. Measured: pressure error 0.91 %, max |u|
    1.1e-3 sqrt(gH), as inviscid with free-slip walls (2.5e-3 while the artificial
    viscosity saw the no-slip walls too). Marked slow for its 45 s."""
    tank, solver, level0 = run_tank(20, 50.0, Scheme(viscosity=1e-6, walls="no_slip"))
    print(f"pressure error {tank.pressure_error(solver.particles):.4f}, "
          f"max speed {tank.max_speed(solver.particles):.2e} sqrt(gH)")
    check_still_water(tank, solver, level0)


@pytest.mark.slow
def test_hydrostatic_tank_issue_case():
    """The issue's case: H = 1 m, width 2H, H/dx = 40, default scheme, t sqrt(g/H) = 50."""
    check_still_water(*run_tank(40, 50.0))
