"""The absorbing layer (pysph_f.AbsorbingLayer, fortran/core/sph_absorbing_layer.f90).

A closed tank of still water (the hydrostatic scene), W = 1 m wide and D = 0.5 m deep,
with a pressure pulse let go near its left wall: a Gaussian bump of density (1 % of
rho0, radius 0.05 m) at 0.25 m from the wall and 0.25 m above the bed. The sound crosses
the tank in W / c0 = 0.045 s (c0 = 10 sqrt(g D) = 22 m/s). The walls reflect all of it and the free surface all of it (with the sign turned), so without a layer
the sound stays in the tank but for what the artificial viscosity takes.

The reference is the impedance of the layer (pysph_f.core.solver.AbsorbingLayer.matched): a
layer whose mean rate times its width is c0 presents the water's own impedance rho0 c0
to sound longer than itself, so a wave that reaches it is taken up, not reflected; a
shorter wave meets a slow rise in damping and is taken up on its way in and out. The
sound reaches the layer along the right wall or the bottom at every crossing, so after
two crossings little of it should be left. The measure is the pulse's kinetic energy
(that of the run less that of the same tank without the pulse, which settles from its
lattice by itself), on average over t = 0.1 to 0.3 s (2 to 7 crossings), against its
peak in the first crossing without the layer. The tolerances: with the layer, below
5 %; without it, above 10 % (the run without is the test's negative: the same tank,
the same pulse). A static part of the pulse's energy stays: the bump, let go, lifts
the water a little for good; the kinetic energy leaves it out.

Still water must stay still with the layer on: its hydrostatic density is the one the
layer relaxes to, so it puts no flow into water at rest.
"""

from __future__ import annotations

import numpy as np
import pytest

from pysph_f import AbsorbingLayer, CaseError, Probe, Scheme, Solver
from pysph_f.core.particles import FLUID
from pysph_f.scenes import HydrostaticTank

WIDTH, DEPTH, DX = 1.0, 0.5, 0.02
LAYER_WIDTH = 0.2
PULSE_AT, PULSE_RADIUS, PULSE_SIZE = (0.25, 0.25), 0.05, 0.01
#: bed at y = 0, still water up to DEPTH
SCENE = HydrostaticTank(depth=DEPTH, width=WIDTH, resolution=round(DEPTH / DX),
                        wall_height=DEPTH + 0.3, scheme=Scheme(alpha=0.01))


def tank(layer: AbsorbingLayer | None, pulse: bool = True, probes=None) -> Solver:
    particles = SCENE.particles()
    if pulse:
        fluid = particles.kind == FLUID
        r2 = (particles.x[fluid] - PULSE_AT[0]) ** 2 + (particles.y[fluid] - PULSE_AT[1]) ** 2
        particles.rho[fluid] *= 1.0 + PULSE_SIZE * np.exp(-r2 / PULSE_RADIUS**2)
    return Solver(particles, SCENE.scheme, SCENE.dx, SCENE.c0, SCENE.domain(),
                  gravity=(0.0, -SCENE.gravity), probes=probes or Probe.energies(),
                  probe_interval=0.005, absorbing_layer=layer)


def along_right_wall_and_bottom() -> AbsorbingLayer:
    return AbsorbingLayer.matched(LAYER_WIDTH, SCENE.c0, x=(WIDTH - LAYER_WIDTH, WIDTH),
                                  y=(LAYER_WIDTH, 0.0), surface=DEPTH)


def pulse_kinetic_energy(solver: Solver, still: Solver) -> np.ndarray:
    """The pulse's kinetic energy at each sample: the run's less the still tank's."""
    return solver.series["kinetic_energy"] - still.series["kinetic_energy"]


@pytest.fixture(scope="module")
def runs():
    solvers = {"still": tank(None, pulse=False), "reflecting": tank(None),
               "absorbing": tank(along_right_wall_and_bottom()),
               "still_absorbing": tank(along_right_wall_and_bottom(), pulse=False)}
    for solver in solvers.values():
        solver.advance_to(0.3)
    return solvers


def test_the_layer_takes_the_sound_out_of_a_closed_tank(runs):
    times = runs["reflecting"].series.times
    reflecting = pulse_kinetic_energy(runs["reflecting"], runs["still"])
    absorbing = pulse_kinetic_energy(runs["absorbing"], runs["still_absorbing"])
    peak = reflecting[times <= WIDTH / SCENE.c0].max()
    later = times >= 0.1
    left_reflecting = reflecting[later].mean() / peak
    left_absorbing = absorbing[later].mean() / peak
    assert left_reflecting > 0.10, f"without the layer {left_reflecting:.3f} of the peak is left"
    assert left_absorbing < 0.05, f"with the layer {left_absorbing:.3f} of the peak is left"


def test_still_water_stays_still_with_the_layer_on(runs):
    still, layer = runs["still"].particles, runs["still_absorbing"].particles
    fluid, fluid_still = layer.kind == FLUID, still.kind == FLUID
    # the still tank settles by itself (its lattice is not SPH's equilibrium): the
    # layer adds nothing to that
    speed = np.hypot(layer.u[fluid], layer.v[fluid]).max()
    speed_without = np.hypot(still.u[fluid_still], still.v[fluid_still]).max()
    assert speed <= speed_without, f"{speed:.2e} m/s with the layer, {speed_without:.2e} without"
    assert abs(layer.y[fluid].max() - still.y[fluid_still].max()) < 0.1 * DX


@pytest.mark.parametrize("arguments, reason", [
    (dict(rate=0.0, x=(0.0, 1.0)), "rate must be positive"),
    (dict(rate=float("nan"), x=(0.0, 1.0)), "rate must be positive"),
    (dict(rate=10.0), "along x, along y, or both"),
    (dict(rate=10.0, x=(1.0, 1.0)), "two different finite"),
    (dict(rate=10.0, y=(0.0, float("inf"))), "two different finite"),
    (dict(rate=10.0, x=(0.0, 1.0), surface=float("nan")), "surface must be finite"),
    (dict(rate="fast", x=(0.0, 1.0)), "rate must be positive"),
    (dict(rate=10.0, x=0.5), "two different finite"),
    (dict(rate=10.0, x=(0.0, "wall")), "two different finite"),
    (dict(rate=10.0, y=(0.0, 1.0, 2.0)), "two different finite"),
    (dict(rate=10.0, x=(0.0, 1.0), surface=None), "surface must be finite"),
])
def test_a_bad_layer_is_refused_with_its_reason(arguments, reason):
    with pytest.raises(CaseError, match=reason):
        AbsorbingLayer(**arguments)


def test_the_energy_budget_is_refused_with_a_layer():
    with pytest.raises(CaseError, match="no term for the absorbing layer"):
        tank(along_right_wall_and_bottom(), probes=Probe.dissipation())
