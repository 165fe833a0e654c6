"""Several bodies in one run, each with its own law (issue 14): the particles of
body b follow the b-th motion, whatever the others do. The check: a 2D+t wedge
section (a deforming body, which creates and retires its particles) beside a rigid
wave-maker paddle swaying harmonically near the far wall, in one run. The paddle's
particles must sit where its law puts them (the law evaluated in Python, exactly), and
the section's where it puts them alone; particles the section creates belong to it.
"""

import math

import numpy as np
import pytest

from pysph_f import CaseError
from pysph_f.core.motion import HarmonicMotion
from pysph_f.core.particles import BODY, ParticleSet
from pysph_f.core.probes import Probe
from pysph_f.core.solver import Solver
from pysph_f.geometry.particle_sets import walls
from pysph_f.scenes.ship_section import ShipSection

PADDLE_X = 0.7          # [m], the paddle's face, between the hull and the far wall
SWAY = HarmonicMotion.sway(amplitude=0.01, period=0.2, ramp_time=0.05)


def wedge_and_paddle():
    """The wedge's plane (T/dx = 8) with a rigid paddle, three layers thick, from the
    bottom to above the surface; the water it stands in removed."""
    scene = ShipSection(hull="wedge", resolution=8, xi_end=0.05)
    dx, layers = scene.dx, scene.scheme.wall_layers()
    particles = scene.particles()
    across = PADDLE_X + (np.arange(layers) + 0.5) * dx
    up = -scene.depth + (np.arange(int(round((scene.depth + 0.1) / dx))) + 0.5) * dx
    x, y = (a.ravel() for a in np.meshgrid(across, up))
    paddle = walls(x, y, np.full(len(x), -1.0), np.zeros(len(x)), np.full(len(x), dx * dx),
                   scene.scheme.rho0, kind=BODY)
    paddle.body[:] = 2
    clear = ~(particles.fluid & (particles.x > PADDLE_X - 0.5 * dx)
              & (particles.x < PADDLE_X + (layers + 0.5) * dx))
    kept = ParticleSet(**{name: values[clear] for name, values in particles.fields().items()})
    joined = ParticleSet.concatenate([kept, paddle])
    return scene, joined


def solver_of(scene, particles, motions, probes=()):
    return Solver(particles, scene.scheme, scene.dx, scene.c0, scene.domain(),
                  gravity=(0.0, -scene.gravity), motion=motions, probes=list(probes),
                  probe_interval=0.01 if probes else 0.0,
                  capacity=scene.particle_capacity(particles))


def test_each_body_follows_its_own_law():
    scene, particles = wedge_and_paddle()
    paddle_ids = particles.id[particles.body == 2]
    paddle_start = dict(zip(paddle_ids, particles.x[particles.body == 2]))
    solver = solver_of(scene, particles, [scene.motion(), SWAY])
    alone = scene.solver()
    t_end = scene.default_t_end
    for t in np.linspace(0.0, t_end, 5)[1:]:
        solver.advance_to(t)
        alone.advance_to(t)
        run = solver.particles
        paddle = run.body == 2
        X = SWAY.position(t)[0]
        moved = run.x[paddle] - np.array([paddle_start[i] for i in run.id[paddle]])
        np.testing.assert_allclose(moved, X, atol=1e-12)
        assert sorted(run.id[paddle]) == sorted(paddle_ids)
        # the section: the same slots, hence the same particles, as in its run alone
        section = run.kind == BODY
        section &= run.body == 1
        mine = np.column_stack([run.x_ref, run.y_ref, run.x, run.y])[section]
        theirs = alone.particles
        theirs = np.column_stack([theirs.x_ref, theirs.y_ref, theirs.x, theirs.y]
                                 )[theirs.kind == BODY]
        order = lambda a: a[np.lexsort((a[:, 1], a[:, 0]))]
        np.testing.assert_allclose(order(mine), order(theirs), atol=1e-12)
    assert np.count_nonzero(solver.particles.body == 1) > 0
    # the paddle has pushed the water beside it: the run is not the section's alone
    assert not np.allclose(np.sort(solver.particles.u[solver.particles.fluid])[-5:],
                           np.sort(alone.particles.u[alone.particles.fluid])[-5:])


def test_a_body_probe_follows_its_body():
    scene, particles = wedge_and_paddle()
    x_of = Probe.body_motion()[0]
    probes = [x_of.of_body(2), Probe("section_x", x_of.kind, unit="m"),
              Probe.body_pressure("paddle_face", PADDLE_X - 2 * scene.dx, -0.1).of_body(2),
              Probe.pressure("fixed_at_start", PADDLE_X - 2 * scene.dx, -0.1)]
    solver = solver_of(scene, particles, [scene.motion(), SWAY], probes)
    solver.advance_to(0.05)
    series = solver.series
    np.testing.assert_allclose(series["body_x"], SWAY.position(series.times)[:, 0], atol=1e-15)
    assert np.all(series["section_x"] == 0.0)     # a deforming section has no (X, Y, theta)
    # at t = 0 the paddle's frame point is the fixed point: the same pressure
    assert series["paddle_face"][0] == series["fixed_at_start"][0]
    assert series["paddle_face"][-1] != series["fixed_at_start"][-1]


def test_bad_bodies_are_refused_with_the_key():
    scene, particles = wedge_and_paddle()
    with pytest.raises(CaseError, match="particles: particle id .* has body 2"):
        solver_of(scene, particles, [scene.motion()])
    with pytest.raises(CaseError, match="probes: probe 'p' follows body 3"):
        solver_of(scene, particles, [scene.motion(), SWAY],
                  [Probe.body_pressure("p", 0.0, 0.0).of_body(3)])
    with pytest.raises(CaseError, match="need a run with one body"):
        solver_of(scene, particles, [scene.motion(), SWAY], Probe.body_loads())
    with pytest.raises(CaseError, match="motion"):
        solver_of(scene, particles, [])
    assert math.isfinite(scene.dx)
