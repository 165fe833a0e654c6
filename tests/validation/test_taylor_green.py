"""The Taylor-Green vortex at Re = 100 (pysph_f.scenes.TaylorGreen) against its exact
decay, exp(2 b t) for the kinetic energy and exp(b t) for the largest speed,
b = -8 pi^2 / Re in units of U / L (../shared/refdata/taylor_green_vortex_decay_analytic.csv).
validation/viscous_flows/taylor_green.py gives the table at 50^2, 100^2 and 200^2."""

from __future__ import annotations

import math

import pytest

from pysph_f.core.scheme import Scheme
from pysph_f.errors import CaseError
from pysph_f.scenes import TaylorGreen

REYNOLDS = 100.0


def vortex(resolution: int, shifting: str = "delta_plus", viscosity: float = 1 / REYNOLDS,
           h_ratio: float = 3.0) -> TaylorGreen:
    return TaylorGreen(resolution=resolution,
                       scheme=Scheme(viscosity=viscosity, alpha=0.0, h_ratio=h_ratio,
                                     shifting=shifting))


def errors_at(scene: TaylorGreen, t: float) -> dict:
    solver = scene.solver()
    initial = scene.particles()
    solver.advance_to(t * scene.time_scale)
    return scene.errors(solver.particles, t * scene.time_scale, initial)


def test_initial_state_is_the_exact_solution():
    """Reference: the exact field at t = 0: the kinetic energy rho U^2 / 4 per unit area
    (tolerance 1e-3: the density of the pressure field), the largest speed U (2.5 %:
    the lattice's cells miss the maximum by 2.4 % at 20^2), a mean pressure of 0 and
    the box's area (1e-12)."""
    scene = vortex(20)
    particles = scene.particles()
    energy, speed = scene.energy_and_speed(particles)
    assert energy == pytest.approx(0.25 * scene.scheme.rho0, rel=1e-3)
    assert speed == pytest.approx(scene.speed, rel=0.025)
    errors = scene.errors(particles, 0.0, particles)
    for name in ("energy", "speed", "velocity", "mean_pressure", "volume"):
        assert abs(errors[name]) < 1e-12, name


def test_early_decay_follows_the_viscosity():
    """Reference: exp(2 b t) at t U / L = 0.2, before the lattice is stretched. Tolerance:
    1 % at 20^2 (h/dx 3, shifting); measured +0.38 %. Without the viscous term the
    energy would stay 37 % above the exact value, with twice the viscosity 27 % below."""
    errors = errors_at(vortex(20), 0.2)
    print(f"20^2, t U/L = 0.2: kinetic energy {100 * errors['energy']:+.2f} %")
    assert abs(errors["energy"]) < 0.01


@pytest.mark.parametrize("changes, parameter", [
    (dict(side=0.0), "side"), (dict(speed=-1.0), "speed"), (dict(resolution=4), "resolution"),
    (dict(t_end_scaled=math.inf), "t_end_scaled"),
])
def test_bad_parameters_name_themselves(changes, parameter):
    with pytest.raises(CaseError) as error:
        TaylorGreen(**changes)
    assert error.value.parameter == parameter


@pytest.mark.slow
def test_kinetic_energy_within_two_percent_at_100_squared_with_shifting():
    """The issue's criterion. Reference: exp(2 b t) at t U / L = 1. Tolerance: 2 % at
    100^2 with delta-plus shifting (h/dx 3); measured +0.07 % (-6.7 % at 50^2; at h/dx 2
    -0.8 % at 100^2, -30 % at 50^2). Without shifting the lattice breaks into lines at
    the stagnation points: -3.8 % at 100^2, -53 % at 50^2
    (validation/viscous_flows/taylor_green.py).
    At h/dx 2 and 50^2 the stretched lattice's biased divergence drives the mean
    pressure to 1.1 rho U^2 by t U / L = 0.2 whatever the shifting."""
    errors = errors_at(vortex(100), 1.0)
    print(f"100^2, t U/L = 1: kinetic energy {100 * errors['energy']:+.2f} %, largest speed "
          f"{100 * errors['speed']:+.2f} %, mean pressure {errors['mean_pressure']:+.3f} rho U^2")
    assert abs(errors["energy"]) < 0.02


@pytest.mark.slow
def test_velocity_field_converges_with_shifting():
    """Reference: the exact velocity field at t U / L = 1, as a relative L2 norm over the
    particles (a norm: the kinetic energy's error changes sign between 50^2 and 100^2,
    so no order can be read from it). Delta-plus shifting, h/dx 3. Measured 3.68 / 0.26 /
    0.13 % at 50^2 / 100^2 / 200^2 (observed order 3.8, then 1.0; the 50^2 run is still
    recovering from the lattice's stretching, validation/viscous_flows/taylor_green.py).
    Tolerance: the error at least halves from 50^2 to 100^2 (first order at the least)
    and is below 1 % at 100^2."""
    coarse = errors_at(vortex(50), 1.0)["velocity"]
    fine = errors_at(vortex(100), 1.0)["velocity"]
    order = math.log2(coarse / fine)
    print(f"velocity field error at t U/L = 1: {100 * coarse:.2f} % at 50^2, "
          f"{100 * fine:.2f} % at 100^2, observed order {order:.2f}")
    assert fine < 0.01 and order > 1.0
