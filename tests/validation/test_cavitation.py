"""The cavitation pressure (scheme option ``cavitation_pressure``): water holds no
gauge pressure below it, and neither do the walls' dummy particles that continue it.

References: the Tait equation of state (the pressure above the limit is unchanged),
and the rotating square's exact start (Colagrossi 2005), whose centre pressure under
the tensile control is within 1 % of the exact value (test_tensile_control.py); with
the limit at half that value the centre holds the limit instead. Each test also runs
the scheme without the limit, which must break it, so a limit that did nothing would
not pass."""

import pytest
from rotating_square import centre_pressure_at_the_start

from pysph_f import set_threads
from pysph_f.cases import load_case
from pysph_f.core.particles import FLUID, WALL
from pysph_f.core.scheme import WATER_CAVITATION_PRESSURE, Scheme
from pysph_f.core.solver import Solver
from pysph_f.errors import CaseError
from pysph_f.scenes import HydrostaticTank

#: the water in the tank is stretched by 2 % in density: Tait gives -9.3 kPa (c0 22 m/s)
STRETCH = 0.98
LIMIT = -5000.0    # [Pa]


@pytest.fixture(autouse=True)
def one_thread():
    set_threads(1)


def stretched_tank(cavitation_pressure) -> Solver:
    """Water in a 0.5 m tank with its density 2 % below rho0 throughout, under gravity
    turned upward, a few steps on: the bottom wall's dummy particles then continue
    the water's pressure downward, below the water's own."""
    tank = HydrostaticTank(depth=0.5, width=0.5, resolution=20,
                           scheme=Scheme(cavitation_pressure=cavitation_pressure))
    particles = tank.initial_particles()
    particles.rho[particles.kind == FLUID] = STRETCH * tank.scheme.rho0
    solver = Solver(particles, tank.scheme, tank.dx, tank.c0, tank.domain(),
                    gravity=(0.0, tank.gravity))
    solver.advance_to(2 * tank.scheme.time_step_bound(tank.scheme.h_ratio * tank.dx, tank.c0))
    return solver


def test_no_water_or_wall_pressure_below_the_cavitation_pressure():
    solver = stretched_tank(LIMIT)
    ps = solver.particles
    fluid, wall = ps.kind == FLUID, ps.kind == WALL
    print(f"fluid {ps.p[fluid].min():.1f} .. {ps.p[fluid].max():.1f} Pa, "
          f"walls from {ps.p[wall].min():.1f} Pa")
    # all the water is stretched beyond the limit, so all of it holds the limit
    assert ps.p[fluid] == pytest.approx(LIMIT, abs=1e-6)
    # the walls beside the water add gravity's upward term, those below it take it
    # away: these hold the limit, and none is below it (dry corners keep 0)
    below = wall & (ps.y < ps.y[fluid].min()) & (ps.p != 0)
    assert ps.p[below] == pytest.approx(LIMIT, abs=1e-6)
    assert ps.p[wall].min() >= LIMIT


def test_without_the_cavitation_pressure_the_stretched_tank_goes_below_it():
    """The reference run of the test above: -8.5 to -9.3 kPa in the water (Tait's, less
    what the first steps gave back), and lower in the bottom wall."""
    solver = stretched_tank("off")
    ps = solver.particles
    fluid, wall = ps.kind == FLUID, ps.kind == WALL
    assert ps.p[fluid].max() < 1.6 * LIMIT
    below = wall & (ps.y < ps.y[fluid].min()) & (ps.p != 0)
    assert ps.p[below].max() < ps.p[fluid].min()


def test_the_rotating_square_centre_holds_the_cavitation_pressure():
    """Under the tensile control, with the limit at half the exact centre pressure: the
    centre's pressure over t omega <= 0.1 is the limit, within 2 % of the exact value
    (measured: 0.500 of exact), where without the limit it is 1.003 of exact."""
    square = load_case("rotating-patch", ["scene.resolution=50", "scheme.h_ratio=1.5"]).scene
    limit = 0.5 * square.centre_pressure
    centre = centre_pressure_at_the_start(tensile_control="sun2018", cavitation_pressure=limit)
    print(f"centre pressure {centre:.4f} of exact")
    assert centre == pytest.approx(0.5, abs=0.02)


def test_water_at_one_atmosphere_cavitates_at_its_vapour_pressure():
    # 2339 Pa at 20 C, less the 101325 Pa of the atmosphere
    assert WATER_CAVITATION_PRESSURE == pytest.approx(2339.0 - 101325.0)


@pytest.mark.parametrize("value", [1.0, float("nan"), float("-inf"), "vapour", True])
def test_a_bad_cavitation_pressure_is_refused_by_name(value):
    with pytest.raises(CaseError, match="cavitation_pressure"):
        Scheme(cavitation_pressure=value)
