"""Breaking events on a free surface (pysph_f.metrics.surface_topology), on drawn shapes whose
events are known: still water, a jet over air, the jet closed on the water ahead, and
spray."""

import numpy as np
import pytest

from pysph_f.metrics.surface_topology import (SurfaceGrid, breaking_events,
                                              find_breaking_events, surface_topology)

DX = 0.01
GRID = SurfaceGrid(0.0, -0.5, DX, 100, 100)     # y in [0, 1], z in [-0.5, 0.5]


def blocks(*boxes, jitter: float = 0.0, seed: int = 1):
    """Particles on a dx lattice filling the boxes (y0, y1, z0, z1), moved at random by
    up to jitter dx."""
    ys, zs = [], []
    for y0, y1, z0, z1 in boxes:
        y, z = np.meshgrid(np.arange(y0 + DX / 2, y1, DX), np.arange(z0 + DX / 2, z1, DX))
        ys.append(y.ravel())
        zs.append(z.ravel())
    y, z = np.concatenate(ys), np.concatenate(zs)
    noise = np.random.default_rng(seed).uniform(-jitter, jitter, (2, len(y))) * DX
    return y + noise[0], z + noise[1]


NO_HULL = np.zeros((GRID.n_y, GRID.n_z), bool)
STILL = (0.0, 1.0, -0.5, 0.0)
CREST = (0.3, 0.4, 0.0, 0.2)
JET = (0.4, 0.55, 0.15, 0.2)             # over air from z = 0 to 0.15
CLOSING_TIP = (0.55, 0.6, 0.0, 0.2)      # reaches the water: the air under the jet is trapped


@pytest.mark.parametrize("jitter", [0.0, 0.3])
def test_still_water_and_a_crest_have_no_events(jitter):
    for shape in ((STILL,), (STILL, CREST)):
        topology = surface_topology(GRID, *blocks(*shape, jitter=jitter), NO_HULL)
        assert topology.overhang_tip is None and topology.cavity_outer is None
    assert topology.crest == pytest.approx(0.2, abs=DX)


@pytest.mark.parametrize("jitter", [0.0, 0.3])
def test_a_jet_over_air_is_an_overhang_with_its_tip_at_the_jet_end(jitter):
    topology = surface_topology(GRID, *blocks(STILL, CREST, JET, jitter=jitter), NO_HULL)
    assert topology.cavity_outer is None
    y, z = topology.overhang_tip
    assert y == pytest.approx(0.545, abs=1.5 * DX)
    assert z == pytest.approx(0.15, abs=1.5 * DX)


def test_a_jet_closed_on_the_water_traps_air_at_its_plunge_point():
    topology = surface_topology(GRID, *blocks(STILL, CREST, JET, CLOSING_TIP), NO_HULL)
    y, z = topology.cavity_outer
    assert y == pytest.approx(0.55, abs=1.5 * DX)
    assert 0.0 < z < 0.15


def test_a_sheet_one_particle_thick_over_air_is_no_overhang():
    # the same jet as above, one particle thick: below what the particles resolve
    thin_jet = (0.4, 0.55, 0.15, 0.15 + DX)
    topology = surface_topology(GRID, *blocks(STILL, CREST, thin_jet), NO_HULL)
    assert topology.overhang_tip is None
    two_thick = (0.4, 0.55, 0.15, 0.15 + 2 * DX)
    assert surface_topology(GRID, *blocks(STILL, CREST, two_thick), NO_HULL).overhang_tip


def test_voids_at_the_grids_edges_are_no_plunge():
    # water missing in the bottom's far corner and along the centre plane below the
    # surface (a wall's corner, the void behind a sonar dome): closed off from the
    # atmosphere, but no wave trapped them
    y, z = blocks(STILL)
    corner = (y > 1.0 - 4 * DX) & (z < -0.5 + 4 * DX)
    centre_plane = (y < 4 * DX) & (z > -0.3) & (z < -0.2)
    keep = ~(corner | centre_plane)
    topology = surface_topology(GRID, y[keep], z[keep], NO_HULL)
    assert topology.cavity_outer is None
    inner = (np.abs(y - 0.5) < 2 * DX) & (np.abs(z + 0.25) < 2 * DX)   # away from the edges
    topology = surface_topology(GRID, y[~inner], z[~inner], NO_HULL)
    assert topology.cavity_outer[0] == pytest.approx(0.52, abs=1.5 * DX)


def test_a_void_behind_a_thin_layer_on_the_hull_is_ventilation_not_a_plunge():
    # two particle layers between the hull and a void below the surface
    hull = np.zeros_like(NO_HULL)
    y, z = GRID.centres()
    hull[y < 0.1] = True
    water_y, water_z = blocks((0.1, 1.0, -0.5, 0.0))
    void = (water_y > 0.12) & (water_y < 0.16) & (water_z > -0.3) & (water_z < -0.26)
    topology = surface_topology(GRID, water_y[~void], water_z[~void], hull)
    assert topology.cavity_outer is None and topology.ventilation is not None
    far = (water_y > 0.3) & (water_y < 0.34) & (water_z > -0.3) & (water_z < -0.26)
    assert surface_topology(GRID, water_y[~far], water_z[~far], hull).cavity_outer


def test_a_plunge_traps_air_that_was_atmosphere_a_void_in_the_water_is_none():
    # across outputs: the jet over air, then closed on the water (the air under it was
    # atmosphere); and, in another run, a void opening deep in still water
    def run(*frames):
        snapshots = [(0.1 * k, *blocks(*frame)) for k, frame in enumerate(frames)]
        return [event.kind for event in find_breaking_events(snapshots, GRID,
                                                             lambda t: NO_HULL)]
    assert run((STILL, CREST), (STILL, CREST, JET), (STILL, CREST, JET, CLOSING_TIP)) \
        == ["overturning", "plunge"]
    lower, upper = (0.0, 1.0, -0.5, -0.3), (0.0, 1.0, -0.26, 0.0)
    beside = (0.0, 0.5, -0.3, -0.26), (0.54, 1.0, -0.3, -0.26)
    assert run((STILL, CREST, JET), (lower, upper, *beside, CREST, JET)) == ["overturning"]


def test_spray_above_the_water_is_no_overhang():
    drops = [(0.5 + 0.05 * k, 0.5 + 0.05 * k + 2 * DX, 0.1, 0.1 + 2 * DX) for k in range(5)]
    topology = surface_topology(GRID, *blocks(STILL, *drops), NO_HULL)
    assert topology.overhang_tip is None and topology.cavity_outer is None


def test_the_hull_is_neither_water_nor_air():
    # the air under a hull's flare is not trapped, and water drawn inside the hull
    # does not count; a film up the side that turns into a jet away from it is an
    # overhang
    hull = np.zeros_like(NO_HULL)
    y, z = GRID.centres()
    hull[(y < 0.1) & (z > -0.2)] = True
    hull[(y < 0.2) & (z > 0.3)] = True                      # the flare
    film, jet = (0.1, 0.12, 0.0, 0.2), (0.0, 0.3, 0.15, 0.2)
    topology = surface_topology(GRID, *blocks(STILL, film, jet), hull)
    assert topology.cavity_outer is None
    assert topology.overhang_tip[0] == pytest.approx(0.295, abs=1.5 * DX)
    topology = surface_topology(GRID, *blocks(STILL), hull)
    assert topology.overhang_tip is None and topology.cavity_outer is None


def test_the_sequence_names_overturning_plunge_and_splash_ups():
    shapes = [(STILL,), (STILL, CREST), (STILL, CREST, JET), (STILL, CREST, JET, CLOSING_TIP),
              (STILL, CREST, JET, CLOSING_TIP),             # the same plunge: no new event
              (STILL, (0.55, 0.65, 0.0, 0.15), (0.65, 0.75, 0.1, 0.15)),   # splash ahead
              (STILL, (0.55, 0.65, 0.0, 0.15), (0.65, 0.76, 0.1, 0.15)),   # not beyond it
              (STILL, (0.75, 0.8, 0.0, 0.15), (0.8, 0.9, 0.1, 0.15))]      # a second one
    topologies = [surface_topology(GRID, *blocks(*shape), NO_HULL) for shape in shapes]
    events = breaking_events(np.arange(len(shapes)) * 0.1, topologies, DX)
    assert [event.kind for event in events] == ["overturning", "plunge", "splash-up",
                                                "splash-up"]
    assert [round(event.time, 6) for event in events] == [0.2, 0.3, 0.5, 0.7]
    assert events[1].y == pytest.approx(0.55, abs=1.5 * DX)
    assert events[3].y == pytest.approx(0.895, abs=1.5 * DX)


def test_air_between_the_hull_and_the_water_is_ventilation_not_breaking():
    # the water has left the hull's side below the surface, and closes on it above
    hull = np.zeros_like(NO_HULL)
    y, z = GRID.centres()
    hull[y < 0.1] = True
    water = [(0.15, 1.0, -0.5, 0.0), (0.1, 0.15, -0.5, -0.2), (0.1, 0.15, -0.05, 0.0)]
    topology = surface_topology(GRID, *blocks(*water), hull)
    assert topology.overhang_tip is None and topology.cavity_outer is None
    assert topology.ventilation[0] == pytest.approx(0.105, abs=1.5 * DX)
    assert topology.ventilation[1] == pytest.approx(-0.2, abs=1.5 * DX)
    events = breaking_events([0.0], [topology], DX)
    assert [event.kind for event in events] == ["ventilation"]
