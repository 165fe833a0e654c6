"""Plane Poiseuille flow: the laminar viscous term between no-slip walls (Adami, Hu &
Adams 2012), driven from rest by a body force. The Morris, Fox & Zhu (1997) form is
held to the exact profile; the Monaghan-Cleary form to the profile of the viscosity
it has on the lattice (its shear viscosity there is nu times the lattice moment of
shear_lattice_moment, 0.886 at h/dx = 1.5), so that the test shows that this moment is
its whole error.

Channel of width L = 1e-3 m between walls at y = 0 and y = L, periodic in x,
kinematic viscosity nu = 1e-6 m^2/s, body force F = 1e-4 m/s^2 along x: Morris et al.
(1997), section 4.1 (Re = U_max L / nu = 0.0125). The steady profile is the parabola
u(y) = F / (2 nu) y (L - y), U_max = F L^2 / (8 nu) = 1.25e-5 m/s; the start-up from
rest is the series (Morris et al. 1997, eq. 21)

    u(y, t) = F / (2 nu) y (L - y)
              - sum_n 4 F L^2 / (nu pi^3 (2n+1)^3) sin((2n+1) pi y / L)
                      exp(-(2n+1)^2 pi^2 nu t / L^2).

Its slowest mode decays in L^2 / (pi^2 nu) = 0.101 s; at t = 1 s what is left of it is
5e-5 of U_max. The sound speed is 10 U_max; at these scales the viscous step limit
(0.125 h^2 / nu for Morris) is the one that holds (the acoustic one is 400 times longer
at 40 particles across), which the tests check.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from pysph_f import _core
from pysph_f.core.particles import WALL, ParticleSet
from pysph_f.core.probes import Probe
from pysph_f.core.scheme import KERNELS, VISCOUS_STEP_FACTOR, Scheme
from pysph_f.core.solver import Domain, Solver
from pysph_f.geometry.lattice import block
from pysph_f.geometry.particle_sets import walls
from pysph_f.theory.poiseuille import startup_velocity

WIDTH = 1e-3          # L [m]
NU = 1e-6             # [m^2/s]
FORCE = 1e-4          # body force per unit mass [m/s^2]
U_MAX = FORCE * WIDTH**2 / (8.0 * NU)
#: channel length along x, in particle spacings: the periodic cell grid needs at
#: least three stencils' worth
COLUMNS = 12


def exact_velocity(y: np.ndarray, t: float) -> np.ndarray:
    """Morris et al. (1997) eq. 21: the start-up of plane Poiseuille flow from rest."""
    return startup_velocity(y, t, WIDTH, NU, FORCE)


def channel(across: int, scheme: Scheme) -> Solver:
    """The channel at rest with ``across`` fluid particles between the walls."""
    dx = WIDTH / across
    length = COLUMNS * dx
    x, y = block(0.0, 0.0, length, WIDTH, dx)
    fluid = ParticleSet(x=x, y=y, u=np.zeros_like(x), v=np.zeros_like(x),
                        rho=np.full_like(x, scheme.rho0), p=np.zeros_like(x),
                        m=np.full_like(x, scheme.rho0 * dx * dx), kind=np.zeros(len(x), int))
    layers = scheme.wall_layers()
    depth = (np.arange(layers) + 0.5) * dx
    along = (np.arange(COLUMNS) + 0.5) * dx
    bed_x, bed_y = (a.ravel() for a in np.meshgrid(along, -depth))
    lid_x, lid_y = (a.ravel() for a in np.meshgrid(along, WIDTH + depth))
    n_wall = len(bed_x)
    wall_x = np.concatenate([bed_x, lid_x])
    wall_y = np.concatenate([bed_y, lid_y])
    normal_y = np.concatenate([np.ones(n_wall), -np.ones(n_wall)])
    wall = walls(wall_x, wall_y, np.zeros_like(wall_x), normal_y,
                 np.full(len(wall_x), dx * dx), scheme.rho0, kind=WALL)
    particles = ParticleSet.concatenate([fluid, wall])
    margin = (layers + 1) * dx
    domain = Domain((0.0, -margin), (length, WIDTH + margin), periodic=(True, False))
    return Solver(particles, scheme, dx, 10.0 * U_MAX, domain, gravity=(FORCE, 0.0))


def profile_error(solver: Solver, t: float) -> float:
    """Largest |u - u_exact(y, t)| over the fluid particles, over U_max."""
    ps = solver.particles
    fluid = ps.fluid
    return float(np.max(np.abs(ps.u[fluid] - exact_velocity(ps.y[fluid], t))) / U_MAX)


def poiseuille_scheme(**changes) -> Scheme:
    """No-slip walls, the Morris form, the default stabilising terms but no artificial
    viscosity."""
    return Scheme(**{"viscosity": NU, "walls": "no_slip", "alpha": 0.0,
                     "viscous_form": "morris", **changes})


def shear_lattice_moment(scheme: Scheme) -> float:
    """The Monaghan-Cleary form's shear viscosity on a square lattice over nu: its sum
    8 nu sum_j V_j F(r) dx^2 dy^2 / r^2 (u'' / 2) over the integral's 8 nu (-1/4)
    (u'' / 2), u = u(y), d = 2 (sph_rates_loop.inc)."""
    offsets = np.arange(-8, 9)
    dx, dy = (a.ravel().astype(float) for a in np.meshgrid(offsets, offsets))
    keep = (dx != 0) | (dy != 0)
    dx, dy = dx[keep], dy[keep]
    r = np.hypot(dx, dy)
    _, factor = _core.kernel_samples(KERNELS[scheme.kernel], scheme.h_ratio, r)
    return float(np.sum(factor * dx**2 * dy**2 / r**2) / -0.25)


#: instants of the start-up compared with the series [s]: the profile at 2 %, 16 %,
#: 37 %, 63 % and 99.6 % of its way from rest (the slowest mode's e-folding time is 0.1 s)
TRANSIENT_TIMES = (0.02, 0.05, 0.1, 0.2, 0.5)
#: the steady profile is read here: the series differs from the parabola by 5e-5 U_max
STEADY_TIME = 1.0


def start_up_errors(across: int, scheme: Scheme | None = None) -> tuple[list[float], float, Solver]:
    """Profile errors (over U_max) at TRANSIENT_TIMES against the series, and at
    STEADY_TIME against the parabola."""
    solver = channel(across, scheme or poiseuille_scheme())
    transient = []
    for t in TRANSIENT_TIMES:
        solver.advance_to(t)
        transient.append(profile_error(solver, t))
    solver.advance_to(STEADY_TIME)
    return transient, profile_error(solver, math.inf), solver


def test_start_up_and_steady_profile_at_20_across():
    """Reference: Morris et al. (1997) eq. 21 during the start-up, the parabola at
    t = 1 s. Tolerance: 1 % of U_max at every particle, the issue's criterion for 40
    particles across, met here at 20 with 0.70 % (start-up) and 0.72 % (steady) as
    measured; 10 across gives 2.2 %, and free-slip walls or a wrong factor in the
    viscous term give errors of order one. The time step is the viscous limit."""
    transient, steady, solver = start_up_errors(20)
    print(f"20 across: start-up error {max(transient):.4f} U_max "
          f"(at t = {', '.join(f'{e:.4f}' for e in transient)}), steady {steady:.4f} U_max")
    assert max(transient) < 0.01
    assert steady < 0.01
    viscous_dt = VISCOUS_STEP_FACTOR["morris"] * solver.h**2 / NU
    acoustic_dt = solver.scheme.cfl * solver.h / solver.c0
    print(f"dt = {solver.stats.dt_max:.4g} s: viscous limit {viscous_dt:.4g} s, acoustic "
          f"{acoustic_dt:.4g} s")
    assert solver.stats.dt_max == pytest.approx(viscous_dt, rel=1e-12)
    assert solver.stats.dt_min == solver.stats.dt_max and viscous_dt < acoustic_dt
    assert solver.scheme.time_step_bound(solver.h, solver.c0) == pytest.approx(viscous_dt)


def test_monaghan_cleary_profile_is_that_of_its_lattice_viscosity():
    """Reference: the parabola of the viscosity nu m, m = shear_lattice_moment (0.886 at
    the default h/dx = 1.5), at t = 1 s, 20 particles across, and the series of that
    viscosity during the start-up. Tolerance: 1 % of U_max at every particle, as for the
    Morris form; against the parabola of nu itself the steady error is about 13 %. A
    wrong factor in the form (2 (d + 2) = 8) would scale the profile by its error."""
    scheme = poiseuille_scheme(viscous_form="monaghan_cleary")
    moment = shear_lattice_moment(scheme)
    solver = channel(20, scheme)

    def error(t: float, viscosity_ratio: float) -> float:
        # the series of viscosity nu m: time scaled by m, amplitude by 1 / m
        ps = solver.particles
        fluid = ps.fluid
        exact = exact_velocity(ps.y[fluid], viscosity_ratio * t) / viscosity_ratio
        return float(np.max(np.abs(ps.u[fluid] - exact)) / U_MAX)

    transient = []
    for t in TRANSIENT_TIMES:
        solver.advance_to(t)
        transient.append(error(t, moment))
    solver.advance_to(STEADY_TIME)
    steady, plain = error(math.inf, moment), error(math.inf, 1.0)
    print(f"Monaghan-Cleary, lattice moment {moment:.4f}: start-up error {max(transient):.4f} "
          f"U_max, steady {steady:.4f} U_max (against the parabola of nu: {plain:.4f})")
    assert max(transient) < 0.01
    assert steady < 0.01
    viscous_dt = VISCOUS_STEP_FACTOR["monaghan_cleary"] * solver.h**2 / NU
    assert solver.stats.dt_max == pytest.approx(viscous_dt, rel=1e-12)


@pytest.mark.parametrize("form", ["morris", "monaghan_cleary"])
def test_laminar_dissipation_closes_the_energy_budget(form):
    """Reference: the energy balance of the fluid, W = dE_kin + dE_elastic + D over the
    start-up to t = 0.5 s at 20 across, W the work of the body force F sum m u
    (trapezoidal rule over 200 intervals) and D the viscous dissipation the core sums
    in its pair loop (the laminar term's power, fluid pairs and wall pairs). Tolerance:
    1e-3 of W; measured 1.6e-5 (the trapezoidal rule's error). A dissipation that
    missed the wall pairs would leave most of W unaccounted (the shear is largest there)."""
    base = channel(20, poiseuille_scheme(viscous_form=form))
    solver = Solver(base.particles, base.scheme, base.dx, base.c0, base.domain,
                    gravity=base.gravity, probes=Probe.energies() + Probe.dissipation(),
                    probe_interval=0.25)
    times = np.linspace(0.0, 0.5, 201)
    power = []
    for t in times:
        solver.advance_to(t)
        ps = solver.particles
        power.append(FORCE * np.sum(ps.m[ps.fluid] * ps.u[ps.fluid]))
    work = np.trapezoid(power, times)
    series = solver.series
    kinetic = np.asarray(series["kinetic_energy"])
    elastic = np.asarray(series["elastic_energy"])
    dissipation = np.asarray(series["viscous_dissipation"])
    residual = kinetic[-1] - kinetic[0] + elastic[-1] - elastic[0] + dissipation[-1] - work
    print(f"work {work:.4e} J/m, kinetic energy gained {kinetic[-1] - kinetic[0]:.4e}, "
          f"dissipated {dissipation[-1]:.4e}: residual {residual / work:.2e} of the work")
    assert abs(residual) < 1e-3 * work


@pytest.mark.slow
def test_poiseuille_at_40_across():
    """Reference: the parabola at t = 1 s and Morris et al. (1997) eq. 21 during the
    start-up, at 40 particles across. Tolerance: 1 % of U_max at every particle, the
    issue's criterion; measured 0.39 % (steady) and 0.38 % (start-up). Prints the
    observed order of the steady error from 10, 20 and 40 across."""
    errors = {}
    for across in (10, 20, 40):
        transient, steady, _ = start_up_errors(across)
        errors[across] = (max(transient), steady)
        print(f"{across} across: start-up error {max(transient):.4f} U_max, "
              f"steady {steady:.4f} U_max")
    orders = [math.log2(errors[a][1] / errors[2 * a][1]) for a in (10, 20)]
    print(f"observed order of the steady error: {orders[0]:.2f} (10 -> 20), "
          f"{orders[1]:.2f} (20 -> 40)")
    transient, steady = errors[40]
    assert steady < 0.01
    assert transient < 0.01
