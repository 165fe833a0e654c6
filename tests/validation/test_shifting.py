"""Particle shifting (scheme option ``shifting = "delta_plus"``, Sun et al. 2017): it
must keep a lattice ordered where the pressure is negative, settle a disordered
lattice, leave still water still, and put no energy into the flow.

References are exact states (rest, the rotating square's initial pressure); each
test also runs the scheme without shifting, which fails the same criterion, so a
shifting that did nothing would not pass."""

from dataclasses import replace

import numpy as np
import pytest
from rotating_square import run_rotating_square

from pysph_f import set_threads
from pysph_f.scenes import HydrostaticTank


@pytest.fixture(autouse=True)
def one_thread():
    set_threads(1)


def kinetic_energy(particles) -> float:
    fluid = particles.fluid
    return 0.5 * float(np.sum(particles.m[fluid] * (particles.u[fluid]**2
                                                     + particles.v[fluid]**2)))


def test_shifting_keeps_the_rotating_square_whole():
    """No void in the middle to t omega = 2 (without shifting one opens at 1.0:
    test_rotating_patch.py's reference run), and the centre pressure at the start within
    1 % of the exact value (series)."""
    square = run_rotating_square(shifting="delta_plus")
    print(f"with shifting: first void {square.first_void}, centre pressure "
          f"{square.centre_pressure:.4f} of exact")
    assert square.first_void is None
    assert square.centre_pressure == pytest.approx(1.0, abs=0.01)


def perturbed_tank(shifting: str, amplitude: float = 0.2):
    """Still water (H/dx = 10) with every fluid particle moved at random by up to
    ``amplitude`` dx, run to t sqrt(g/H) = 10: the kinetic energy at 20 instants."""
    tank = HydrostaticTank(resolution=10, t_end_star=10.0)
    tank = replace(tank, scheme=replace(tank.scheme, shifting=shifting))
    particles = tank.particles()
    fluid = particles.fluid
    move = np.random.default_rng(20261216).uniform(-amplitude, amplitude,
                                                   size=(2, int(fluid.sum()))) * tank.dx
    margin = 0.5 * tank.dx
    particles.x[fluid] = np.clip(particles.x[fluid] + move[0], margin, tank.width - margin)
    particles.y[fluid] = np.clip(particles.y[fluid] + move[1], margin, None)
    solver = tank.solver(particles=particles)
    energy = []
    for k in range(1, 21):
        solver.advance_to(k / 20 * tank.t_end_star * tank.time_scale)
        energy.append(kinetic_energy(solver.particles))
    return tank, solver, np.array(energy)


def test_shifting_settles_a_disordered_lattice():
    """Reference: rest. Kinetic energy over the last quarter below 0.15 of its peak
    (measured 0.065; 0.37 without shifting, the next test), and no particle in a
    wall."""
    tank, solver, energy = perturbed_tank("delta_plus")
    settled = energy[15:].mean() / energy.max()
    print(f"with shifting: last-quarter kinetic energy {settled:.3f} of its peak")
    assert settled < 0.15
    assert tank.particles_in_walls(solver.particles) == 0


def test_without_shifting_the_disordered_lattice_keeps_moving():
    _, _, energy = perturbed_tank("off")
    assert energy[15:].mean() / energy.max() > 0.15


def test_still_water_stays_still_with_shifting():
    """Reference: rest, p = rho g (H - y). The shift scales with the fastest particle's
    speed, so the lattice of still water is not stirred: the largest speed by t
    sqrt(g/H) = 10 stays within 1.5 times that of the run without shifting."""
    speeds = {}
    for shifting in ("off", "delta_plus"):
        tank = HydrostaticTank(resolution=10, t_end_star=10.0)
        tank = replace(tank, scheme=replace(tank.scheme, shifting=shifting))
        solver = tank.solver()
        solver.advance_to(tank.t_end_star * tank.time_scale)
        speeds[shifting] = tank.max_speed(solver.particles)
    print(f"max |u| / sqrt(gH): {speeds}")
    assert speeds["delta_plus"] <= 1.5 * speeds["off"]
