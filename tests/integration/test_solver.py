"""Solver contract: validated options, typed failures that keep the last good state,
thread control and prescribed body motion."""

import numpy as np
import pytest

from pysph_f import (BODY, FLUID, WALL, CaseError, Domain, HarmonicMotion, NonFiniteStateError,
                     ParticleLeftDomainError, ParticleSet, Probe, Scheme, Solver, set_threads,
                     threads)
from pysph_f.geometry.lattice import block


@pytest.mark.parametrize("option, value", [
    ("kernel", "gaussian"), ("h_ratio", 0.9), ("h_ratio", 3.5), ("c_factor", 1.0),
    ("alpha", -0.1), ("diffusion", "fick"), ("delta", 2.0), ("reinit", "always"),
    ("reinit_every", 0), ("reinit_every", 2.5), ("cfl", 0.0), ("cfl", 0.9),
    ("force_cfl", -1.0), ("gamma", 0.0), ("rho0", -1000.0), ("h_ratio", "wide"),
    ("viscosity", -1e-6), ("walls", "sticky"),
])
def test_invalid_scheme_option_names_the_option(option, value):
    with pytest.raises(ValueError, match=option):
        Scheme(**{option: value})


def test_unknown_scheme_option_is_rejected():
    with pytest.raises(CaseError, match="surface_tension"):
        Scheme.from_dict({"surface_tension": 0.07})


def small_block(u=0.0, v=0.0, n=10, dx=0.01):
    x, y = block(0.0, 0.0, n * dx, n * dx, dx)
    return ParticleSet(x=x, y=y, u=np.full(x.size, u), v=np.full(x.size, v),
                       rho=np.full(x.size, 1000.0), p=np.zeros(x.size),
                       m=np.full(x.size, 1000.0 * dx * dx), kind=np.full(x.size, FLUID))


def test_particle_leaving_domain_raises_and_keeps_last_good_state():
    particles = small_block(u=2.0)
    solver = Solver(particles, Scheme(), dx=0.01, c0=20.0,
                    domain=Domain((-0.05, -0.05), (0.2, 0.2)), gravity=(0.0, 0.0))
    with pytest.raises(ParticleLeftDomainError) as failure:
        solver.advance_to(1.0)
    error = failure.value
    assert 0 < error.time < 1.0 and error.step > 0
    assert error.particle_id in set(particles.id.tolist())
    assert error.time == solver.t
    # the kept state is the last good one: everything still inside the box
    assert particles.x.max() <= 0.2 and np.all(np.isfinite(particles.x))


def test_non_finite_state_raises():
    """A NaN that appears in the state between two calls (set through the API) stops
    the core's next step."""
    particles = small_block()
    solver = Solver(particles, Scheme(), dx=0.01, c0=20.0,
                    domain=Domain((-0.05, -0.05), (0.2, 0.2)), gravity=(0.0, 0.0))
    solver.particles.rho[3] = np.nan
    with pytest.raises((NonFiniteStateError,)):
        solver.advance_to(0.1)


@pytest.mark.parametrize("field", ["x", "u", "rho", "m"])
def test_non_finite_particles_are_refused_before_running(field):
    particles = small_block()
    getattr(particles, field)[3] = np.nan
    with pytest.raises(CaseError, match=f"{field} of particle id"):
        Solver(particles, Scheme(), dx=0.01, c0=20.0,
               domain=Domain((-0.05, -0.05), (0.2, 0.2)), gravity=(0.0, 0.0))


@pytest.mark.parametrize("coordinate", [1e30, -1e30, 1e8, np.inf])
def test_particle_set_far_outside_the_box_stops_the_core_cleanly(coordinate):
    """A coordinate far outside the box, set through the API between two calls, once
    overflowed the cell count and crashed the core; now the sort refuses it."""
    solver = Solver(small_block(), Scheme(), dx=0.01, c0=20.0,
                    domain=Domain((-0.05, -0.05), (0.2, 0.2)), gravity=(0.0, 0.0))
    solver.advance_to(0.001)
    solver.particles.x[5] = coordinate
    with pytest.raises(ParticleLeftDomainError):
        solver.advance_to(0.002)


def test_merged_particles_keep_the_state_finite():
    """Two fluid particles at one position (as the tensile instability leaves them in
    violent sloshing): the artificial viscosity's (u_ij . x_ij) / r^2 is 0 / 0 for the
    pair; it must add nothing rather than a NaN."""
    particles = small_block()
    particles.x[1], particles.y[1] = particles.x[0], particles.y[0]
    particles.u[1], particles.v[1] = particles.u[0], particles.v[0]
    solver = Solver(particles, Scheme(alpha=0.05), dx=0.01, c0=20.0,
                    domain=Domain((-0.05, -0.05), (0.2, 0.2)), gravity=(0.0, 0.0))
    solver.advance_to(0.005)
    assert solver.stats.steps > 5
    assert np.all(np.isfinite(solver.particles.x)) and np.all(np.isfinite(solver.particles.u))


def test_particles_outside_domain_rejected_before_running():
    with pytest.raises(CaseError, match="domain"):
        Solver(small_block(), Scheme(), dx=0.01, c0=20.0,
               domain=Domain((0.05, 0.0), (0.2, 0.2)))


def test_thread_count_is_honoured():
    try:
        set_threads(1)
        assert threads() == 1
        set_threads(2)
        assert threads() == 2
    finally:
        set_threads(None)


@pytest.mark.parametrize("count", [0, -1, 100_000])
def test_impossible_thread_counts_are_refused(count):
    with pytest.raises(CaseError, match="threads"):
        set_threads(count)


def test_body_particles_follow_the_prescribed_motion():
    """Body particles are placed by the core at x_ref + X(t) at every sub-step."""
    fluid = small_block(n=6)
    xb, yb = block(-0.03, -0.03, 0.12, 0.03, 0.01)
    body = ParticleSet(x=xb, y=yb, u=np.zeros(xb.size), v=np.zeros(xb.size),
                       rho=np.full(xb.size, 1000.0), p=np.zeros(xb.size),
                       m=np.full(xb.size, 0.1), kind=np.full(xb.size, BODY))
    particles = ParticleSet.concatenate([fluid, body])
    motion = HarmonicMotion.sway(amplitude=0.01, period=0.2)
    solver = Solver(particles, Scheme(), dx=0.01, c0=20.0,
                    domain=Domain((-0.2, -0.2), (0.3, 0.3)), gravity=(0.0, 0.0), motion=motion)
    solver.advance_to(0.037)
    ps = solver.particles
    is_body = ps.kind == BODY
    shift = motion.position(0.037)[0]
    np.testing.assert_allclose(ps.x[is_body], ps.x_ref[is_body] + shift, atol=1e-14)
    np.testing.assert_allclose(ps.y[is_body], ps.y_ref[is_body], atol=1e-14)
    velocity = 0.01 * 2 * np.pi / 0.2 * np.cos(2 * np.pi * 0.037 / 0.2)
    np.testing.assert_allclose(ps.u[is_body], velocity, rtol=1e-12)


def test_bodies_follow_their_law_from_the_first_step():
    """The core, not the uploaded arrays, sets where bodies are and how they move, from
    the first evaluation of a call on: a swaying bed uploaded at rest and one uploaded
    with the law's velocity give the same fluid after one step."""
    motion = HarmonicMotion.sway(amplitude=0.01, period=0.2)
    xb, yb = block(-0.03, -0.03, 0.16, 0.03, 0.01)

    def one_step(body_speed: float) -> np.ndarray:
        fluid = small_block(n=10)
        body = ParticleSet(x=xb, y=yb, u=np.full(xb.size, body_speed), v=np.zeros(xb.size),
                           rho=np.full(xb.size, 1000.0), p=np.zeros(xb.size),
                           m=np.full(xb.size, 0.1), kind=np.full(xb.size, BODY))
        solver = Solver(ParticleSet.concatenate([fluid, body]), Scheme(), dx=0.01, c0=20.0,
                        domain=Domain((-0.2, -0.2), (0.4, 0.4)), gravity=(0.0, -9.81),
                        motion=motion)
        solver.advance_to(1e-5)
        assert solver.stats.steps == 1
        after = solver.particles.by_id()
        return np.concatenate([after.u[after.kind == FLUID], after.rho[after.kind == FLUID]])

    law_speed = 0.01 * 2 * np.pi / 0.2
    np.testing.assert_array_equal(one_step(0.0), one_step(law_speed))


def test_fixed_walls_never_move():
    from pysph_f.scenes import HydrostaticTank
    tank = HydrostaticTank(resolution=10)
    solver = tank.solver()
    walls_before = solver.particles.by_id()
    solver.advance_to(0.05)
    after = solver.particles.by_id()
    wall = after.kind == WALL
    np.testing.assert_array_equal(after.x[wall], walls_before.x[wall])
    np.testing.assert_array_equal(after.u[wall], 0.0)


def test_probe_interval_below_the_clock_resolution_is_refused_not_a_hang():
    """At t = 1e6 s an interval of 5e-11 s is below half the spacing of double
    precision times (1.2e-10 s): adding it never moves the next sample time, and the
    core's step loop never ended. The core refuses it instead."""
    from pysph_f.errors import CoreInputError

    solver = Solver(small_block(), Scheme(), dx=0.01, c0=20.0,
                    domain=Domain((-0.05, -0.05), (0.2, 0.2)), gravity=(0.0, 0.0),
                    probes=[Probe.energies()[0]], probe_interval=5e-11)
    solver.t = solver.next_probe_time = 1e6
    with pytest.raises(CoreInputError):
        solver.advance_to(1e6 + 1e-7)
