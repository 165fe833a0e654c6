"""Closed doubly periodic box without walls: mass and linear momentum are conserved
to round-off by the symmetric pressure, viscosity and diffusion terms."""

import numpy as np
import pytest

from pysph_f import FLUID, Domain, ParticleSet, Scheme, Solver


def periodic_box(rng, scheme, side=24):
    dx = 1.0 / side
    xs = (np.arange(side) + 0.5) * dx
    x, y = (a.ravel() for a in np.meshgrid(xs, xs))
    x = x + 0.2 * dx * (rng.random(x.size) - 0.5)
    y = y + 0.2 * dx * (rng.random(x.size) - 0.5)
    rho = 1000.0 * (1 + 0.01 * (rng.random(x.size) - 0.5))
    particles = ParticleSet(x=x, y=y, u=rng.random(x.size) - 0.5, v=rng.random(x.size) - 0.5,
                            rho=rho, p=np.zeros(x.size), m=np.full(x.size, 1000.0 * dx * dx),
                            kind=np.full(x.size, FLUID))
    domain = Domain((0.0, 0.0), (1.0, 1.0), periodic=(True, True))
    return Solver(particles, scheme, dx, c0=10.0, domain=domain, gravity=(0.0, 0.0))


@pytest.mark.parametrize("scheme", [
    Scheme(alpha=0.0, diffusion="off"),
    Scheme(alpha=0.05, diffusion="molteni"),
    Scheme(alpha=0.05, diffusion="antuono", kernel="quintic_spline"),
    Scheme(alpha=0.02, diffusion="antuono", kernel="cubic_spline", reinit="shepard", reinit_every=5),
], ids=["plain", "av-molteni", "av-antuono-quintic", "cubic-shepard"])
def test_mass_and_momentum_conserved(rng, scheme):
    solver = periodic_box(rng, scheme)
    ps = solver.particles
    mass0 = ps.m.sum()
    momentum0 = np.array([np.sum(ps.m * ps.u), np.sum(ps.m * ps.v)])
    scale = np.sum(ps.m * np.hypot(ps.u, ps.v))
    solver.advance_to(0.05)
    assert solver.stats.steps > 20
    ps = solver.particles
    momentum = np.array([np.sum(ps.m * ps.u), np.sum(ps.m * ps.v)])
    assert ps.m.sum() == pytest.approx(mass0, rel=1e-15)
    assert np.max(np.abs(momentum - momentum0)) / scale < 1e-12
    # particles stayed in the periodic box and were wrapped, not lost
    assert np.all((ps.x >= 0) & (ps.x <= 1) & (ps.y >= 0) & (ps.y <= 1))


def test_ids_survive_the_sort(rng):
    solver = periodic_box(rng, Scheme())
    before = solver.particles.by_id()
    solver.advance_to(0.01)
    after = solver.particles.by_id()
    np.testing.assert_array_equal(after.id, before.id)
    np.testing.assert_array_equal(after.m, before.m)
    # particles moved by about u t, so each id still labels the same particle
    moved = np.hypot(after.x - before.x, after.y - before.y)
    moved = np.minimum(moved, 1 - moved)
    assert np.max(moved) < 0.02
