"""The deforming body of the 2D+t model (issue 14): its table, the particles the core
creates and retires as the section changes, and the vertical-sided wedge, whose
section is a plate of constant draft moving sideways at U tan(half-angle), run both
as a deforming section and as a rigid plate with prescribed motion.

References: the hull's own half-breadth (analytic for the wedge), the fluid's volume
at t = 0, and the rigid-plate run of the same flow. The wedge: half-angle 10 degrees,
draft 0.2 m, LPP 5.72 m, Fr 0.41 (U = 3.07 m/s, the side at 0.54 m/s), sections to
x / LPP = 0.2, in water 0.6 m deep and 1 m across.

Measured (2026-12-17, the contour's keel and bottom as sph_section.f90 now draws
them), deforming against rigid at 8 outputs: the free-surface profiles within 0.44 dx
at T/dx = 10 and 0.10 dx at 20; the crest height within +2.16 % at 10 and 0.96 % at 20
(the issue asks 2 %, met at 20: the slow test); the hull pressure's noise 1.14-1.15x
and 1.04-1.06x the plate's, its mean within 0.5 % at 20; the fluid volume within 0.2 %
of its start. The hull's side stands 2 T above the
waterline (the default freeboard).
"""

import json
import math

import numpy as np
import pytest

from pysph_f import CaseError, set_threads
from pysph_f.core.particles import BODY
from pysph_f.geometry.deforming_section import DeformingSection
from pysph_f.geometry.hulls import OffsetsHull, WedgeBow, WigleyHull
from pysph_f.scenes.ship_section import ShipSection
from pysph_f.studies.stability import pressure_noise


@pytest.fixture(autouse=True)
def one_thread():
    set_threads(1)


def test_table_holds_the_hull_and_its_time_derivatives():
    """b, b_t, b_tt of the Wigley hull's sections at U = 2 m/s, against the hull's own
    (analytic) values and differences of b in time."""
    hull = WigleyHull()
    table = DeformingSection.from_hull(hull, 2.0, 0.5, 0.01, 0.05)
    rate = 2.0 / hull.lpp
    k = len(table.times) // 2
    b, b_xi, b_xixi = hull.section(rate * table.times[k], table.levels)
    np.testing.assert_allclose(table.b[k], b)
    np.testing.assert_allclose(table.b_t[k], rate * b_xi)
    np.testing.assert_allclose(table.b_tt[k], rate**2 * b_xixi)
    dt = table.times[k + 1] - table.times[k - 1]
    np.testing.assert_allclose((table.b[k + 1] - table.b[k - 1]) / dt, table.b_t[k],
                               atol=1e-3 * np.abs(table.b_t[k]).max())
    assert table.levels[0] < -hull.draft and table.levels[-1] >= 0.05 - 1e-12


def test_the_table_reaches_below_the_keel_at_each_of_its_times():
    """DTMB 5415 to x/LPP 0.4 at T/dx 80: between the 64 sections that first set the
    heights, the keel sank more than the two steps of margin below the deepest of them,
    and the built-in case was refused ("section.keel: ... between the lowest and the
    top level")."""
    hull = OffsetsHull.dtmb5415()
    spacing = hull.draft / 80
    speed = 0.41 * math.sqrt(9.81 * hull.lpp)
    t_end = 0.4 * hull.lpp / speed
    table = DeformingSection.from_hull(hull, speed, t_end, spacing, hull.draft)
    assert table.levels[0] < np.min(table.keel) - spacing / 4


def test_bad_tables_are_refused():
    good = DeformingSection.from_hull(WedgeBow(), 3.0, 0.1, 0.01, 0.1)
    fields = dict(times=good.times, levels=good.levels, keel=good.keel, keel_t=good.keel_t,
                  keel_tt=good.keel_tt, b=good.b, b_t=good.b_t, b_tt=good.b_tt, spacing=good.spacing, layers=good.layers,
                  particle_mass=good.particle_mass, rest_density=good.rest_density)
    for change, key in (({"times": good.times[::-1]}, "section.times"),
                        ({"b": -good.b}, "section.b"),
                        ({"b_t": good.b_t[:, :-1]}, "section.b_t"),
                        ({"layers": 0}, "section.layers"),
                        ({"keel": good.keel[:-1]}, "section.keel"),
                        ({"keel": np.full_like(good.keel, good.levels[-1])}, "section.keel"),
                        ({"keel_t": good.keel_t * np.nan}, "section.keel_t")):
        with pytest.raises(CaseError, match=key):
            DeformingSection(**{**fields, **change})


def wedge(body: str, resolution: int = 10, xi_end: float = 0.2) -> ShipSection:
    return ShipSection(hull="wedge", half_angle=10.0, draft=0.2, froude=0.41,
                       xi_end=xi_end, half_width=1.0, depth=0.6, resolution=resolution,
                       body=body)


def run_with_outputs(scene: ShipSection, outputs: int = 8):
    solver = scene.solver()
    states = []
    for k in range(1, outputs + 1):
        solver.advance_to(k / outputs * scene.default_t_end)
        states.append((solver.t, solver.particles.by_id()))   # a copy
    return solver, states


def test_the_section_grows_by_creating_particles():
    """The wedge's section widens from nothing at the stem: body particles appear
    (none at t = 0), each with a new id; the outermost layer stands half a spacing
    inside the analytic side b(t) = U t tan(half-angle); the fluid's volume stays
    within 1 % of its initial value (the issue's criterion)."""
    scene = wedge("deforming")
    solver, states = run_with_outputs(scene)
    initial = scene.particles()
    volume0 = np.sum(initial.m[initial.fluid] / initial.rho[initial.fluid])
    counts = [int(np.count_nonzero(p.kind == BODY)) for _, p in states]
    print(f"body particles at the outputs: {counts}")
    assert np.count_nonzero(initial.kind == BODY) == 0
    assert counts[-1] > counts[0] > 0 and all(np.diff(counts) >= 0)
    t, particles = states[-1]
    assert len(np.unique(particles.id)) == len(particles.id)
    body = particles.kind == BODY
    side = body & (particles.y > -0.5 * scene.draft) & (particles.y < 0.0)
    b = scene.speed * t * math.tan(math.radians(scene.half_angle))
    outer = particles.x[side].max()
    assert outer == pytest.approx(b - 0.5 * scene.dx, abs=1e-9)
    for _, p in states:
        volume = np.sum(p.m[p.fluid] / p.rho[p.fluid])
        assert abs(volume / volume0 - 1) < 0.01


def profiles(scene: ShipSection, outputs: int = 8):
    """zeta(y) beside the hull at each output with the plate's position, and the hull
    pressure probes' series."""
    solver, states = run_with_outputs(scene, outputs)
    result = []
    for t, particles in states:
        y, zeta = scene.surface_profile(particles)
        side = scene.speed * t * math.tan(math.radians(scene.half_angle))
        result.append((t, y, zeta, side))
    hull = {name: (solver.series.times, solver.series[name]) for name in solver.series.names
            if name.startswith("p_hull")}
    return result, hull


def hull_noise(times: np.ndarray, series: np.ndarray, samples: int = 9) -> float:
    """The stress suite's pressure noise (the signal's standard deviation about its
    running mean) over `samples` probe intervals, the run's ends left out."""
    window = samples * (times[1] - times[0])
    return pressure_noise(times, series, window, span=(times[samples], times[-samples - 1]))


def compare_with_rigid_plate(resolution: int):
    """Largest profile difference (in dx) and crest-height difference (relative) at
    each output, over the columns more than 2 dx beside the plate; and per hull probe,
    the pressure noise of the deforming run over the rigid one's and the ratio of their
    mean pressures."""
    deforming, hull_deforming = profiles(wedge("deforming", resolution))
    rigid, hull_rigid = profiles(wedge("rigid_plate", resolution))
    dx = wedge("deforming", resolution).dx
    rows = []
    for (t, y, z_deforming, side), (_, _, z_rigid, _) in zip(deforming, rigid):
        wet = (y > side + 2 * dx) & np.isfinite(z_deforming) & np.isfinite(z_rigid)
        rows.append((t, float(np.max(np.abs(z_deforming[wet] - z_rigid[wet]))) / dx,
                     float(np.max(z_deforming[wet]) / np.max(z_rigid[wet]) - 1.0)))
        print(f"t = {t:.4f} s: profiles within {rows[-1][1]:.2f} dx, crest "
              f"{100 * rows[-1][2]:+.2f} %")
    pressures = {}
    for name in hull_deforming:
        noise = hull_noise(*hull_deforming[name]) / hull_noise(*hull_rigid[name])
        mean = float(np.mean(hull_deforming[name][1]) / np.mean(hull_rigid[name][1]))
        pressures[name] = (noise, mean)
        print(f"{name}: pressure noise {noise:.2f} of the rigid plate's, mean {mean:.4f} of it")
    return rows, pressures


def test_wedge_as_deforming_section_and_as_rigid_plate():
    """Reference: the rigid-plate run, which creates and retires nothing. At T/dx = 10
    the profiles agree within one particle spacing at every output (the issue's
    criterion; measured 0.45 dx at most), and the hull pressure at a quarter, half and
    three quarters of the draft (Shepard over the fluid on the contour) is no noisier
    than the plate's by more than 30 % (measured 1.13 to 1.15x): created and retired
    particles put no shock into it. The crest's 2 % is held at T/dx = 20 (slow test)."""
    rows, pressures = compare_with_rigid_plate(10)
    assert all(difference < 1.0 for _, difference, _ in rows)
    assert all(noise < 1.3 for noise, _ in pressures.values())


@pytest.mark.slow
def test_wedge_crest_as_deforming_section_and_as_rigid_plate():
    """Reference: the rigid-plate run, T/dx = 20 (about 2 minutes): profiles within one
    spacing and the crest height within 2 % at every output (the issue's criteria);
    hull pressure noise within 1.3x of the plate's (measured 1.14 to 1.23x) and its
    mean within 2 % (measured 0.1 to 0.6 %)."""
    rows, pressures = compare_with_rigid_plate(20)
    assert all(difference < 1.0 for _, difference, _ in rows)
    assert all(abs(crest) < 0.02 for _, _, crest in rows)
    assert all(noise < 1.3 and abs(mean - 1) < 0.02 for noise, mean in pressures.values())


def test_built_in_wedge_case_end_to_end(tmp_path):
    """`ship-2dt-wedge` coarse, run and plotted: the profiles, the wave-pattern figure
    and its structured surface for ParaView (a VTK grid of one point per snapshot and
    column, its heights those of the profiles)."""
    import xml.etree.ElementTree as ElementTree

    from pysph_f.cases import load_case
    from pysph_f.io import RunDirectory
    from pysph_f.post.figures import make_figures
    from pysph_f.post.run_view import RunView
    from pysph_f.post.ship_section import wave_pattern
    from pysph_f.run import start_run

    case = load_case("ship-2dt-wedge", ["scene.resolution=8", "scene.xi_end=0.05"])
    assert start_run(case, tmp_path / "wedge").ok
    made = {path.name for path in make_figures(tmp_path / "wedge")}
    assert {"profiles.png", "wave_pattern.png", "wave_pattern.vts"} <= made
    x, y, zeta = wave_pattern(RunView(RunDirectory(tmp_path / "wedge")))
    grid = ElementTree.parse(tmp_path / "wedge" / "figures" / "wave_pattern.vts").getroot()
    heights = [array for array in grid.iter("DataArray") if array.get("Name") == "zeta"][0]
    values = np.array(heights.text.split(), dtype=float)
    assert values.size == len(x) * len(y)
    np.testing.assert_allclose(values.reshape(len(y), len(x)).T,
                               np.where(np.isfinite(zeta), zeta, 0.0), rtol=1e-5, atol=1e-9)
    assert np.nanmax(zeta) > 0.0      # the bow wave rose
    # the breaking events are in the summary (none at this resolution and length)
    summary = json.loads((tmp_path / "wedge" / "summary.json").read_text())
    assert summary["breaking"]["events"] == [] and "results_error" not in summary


@pytest.mark.parametrize("key, value, message", [
    ("hull", "kayak", "is not one of"),
    ("body", "rigid_plate", "only for the wedge"),
    ("half_width", 0.3, "reflected by the far wall"),
    ("depth", 0.22, "under the keel"),
    ("xi_end", 1.5, "beyond the hull"),
    ("absorbing_width", -0.1, ">= 0"),
    ("absorbing_width", float("nan"), "finite"),
    ("absorbing_width", 0.03, "less than 4 dx"),
    ("absorbing_width", 0.9, "widest section"),
    ("absorbing_width", 0.45, "keel"),
])
def test_bad_parameters_name_themselves(key, value, message):
    changes = {key: value}
    if key == "body":
        changes["hull"] = "wigley"
    with pytest.raises(CaseError, match=message) as error:
        ShipSection(**changes)
    assert key in str(error.value)


@pytest.mark.parametrize("resolution", [10, 14, 20, 40])
def test_the_still_surface_is_the_waterline_at_every_resolution(resolution):
    """DTMB 5415's plane, 0.8 m deep: 0.8 m is 32.3 / 45.2 / 64.6 / 129.2 spacings at
    these resolutions. Its lattice fills the plane exactly, so the still
    surface (the top row plus half a spacing) is z = 0, the waterline the crests are
    read from, and the water's volume is the plane's. The plain lattice it replaced put
    it at -0.029 / -0.015 / +0.021 / -0.004 T."""
    scene = ShipSection(hull="dtmb5415", half_width=0.8, depth=0.8, xi_end=0.04,
                        resolution=resolution)
    particles = scene.particles()
    fluid_y = particles.y[particles.fluid]
    rows = np.unique(fluid_y)
    top = rows[-1] + (rows[-1] - rows[-2]) / 2
    assert abs(top) < 1e-9 * scene.hull_shape.draft
    bottom = rows[0] - (rows[1] - rows[0]) / 2
    assert bottom == pytest.approx(-0.8, abs=1e-12)
    volume = np.sum(particles.m[particles.fluid] / particles.rho[particles.fluid])
    assert volume == pytest.approx(0.8 * 0.8, rel=1e-9)


def test_the_absorbing_layer_lines_the_far_wall_and_the_bottom():
    assert ShipSection().absorbing_layer() is None
    scene = ShipSection(absorbing_width=0.2)
    layer = scene.absorbing_layer()
    assert layer.x == (0.8, 1.0) and layer.y == pytest.approx((-0.4, -0.6))
    assert layer.rate == pytest.approx(2 * scene.c0 / 0.2) and layer.surface == 0.0
    assert scene.summary()["absorbing_rate"] == layer.rate
    assert scene.solver().absorbing_layer == layer


def test_fluid_behind_the_hulls_layers_is_retired_and_counted():
    """A fluid particle behind the centre plane's wall (where the dome's plunge pushes a
    few) is retired at the next step and counted in the summary's figure; the water
    in front of the hull is not touched."""
    from pysph_f.core.particles import FLUID, ParticleSet
    from pysph_f.core.solver import Solver
    from pysph_f.run.summary import run_summary

    scene = wedge("deforming", resolution=8, xi_end=0.05)
    particles = scene.particles()
    behind = (scene.scheme.wall_layers() + 0.6) * scene.dx
    stray = ParticleSet(x=np.array([-behind]), y=np.array([-0.1]), u=np.zeros(1),
                        v=np.zeros(1), rho=np.full(1, 1000.0), p=np.zeros(1),
                        m=np.full(1, 1000.0 * scene.dx**2), kind=np.array([FLUID]))
    joined = ParticleSet.concatenate([particles, stray])
    stray_id = joined.id[-1]
    solver = Solver(joined, scene.scheme, scene.dx, scene.c0, scene.domain(),
                    gravity=(0.0, -scene.gravity), motion=scene.motion(),
                    capacity=scene.particle_capacity(joined))
    solver.advance_to(0.01)
    assert solver.stats.fluid_captured == 1
    assert stray_id not in solver.particles.id
    assert solver.particles.n_fluid == particles.n_fluid
    summary = run_summary("c", scene.name, solver, 0.01, "ok", 1.0, {})
    assert summary["fluid_captured_by_bodies"] == 1


def test_fluid_past_the_first_body_layer_is_retired():
    """Fluid among the body's layers is retired at the next step, not left for the body
    particles to crush: at DTMB 5415's stem (T/dx 80) such particles, inside the
    contour by about 3 dx but not behind all its layers, reached -4 to +6 MPa and were
    thrown out at up to 65 m/s. Reference: the wedge's side, a vertical plate at
    b = U t tan(10 degrees). Inside by 2 dx along the normal it is retired (the rule
    before kept fluid until it was behind every layer, 3 dx here); by 0.5 dx, as an
    impact may press fluid past a wall face, it is kept."""
    from pysph_f.core.particles import FLUID, ParticleSet

    scene = wedge("deforming", resolution=8, xi_end=0.15)
    solver = scene.solver()
    t_wide = 0.14 * scene.time_scale        # b = 0.14 LPP tan(10 deg) = 5.6 dx
    solver.advance_to(t_wide)
    side = scene.hull_shape.half_breadth(solver.t / scene.time_scale, [-0.1])[0]
    assert side > 4.0 * scene.dx
    depths = np.array([2.0, 0.5])
    strays = ParticleSet(x=side - depths * scene.dx, y=np.full(2, -0.1), u=np.zeros(2),
                         v=np.zeros(2), rho=np.full(2, 1000.0), p=np.zeros(2),
                         m=np.full(2, 1000.0 * scene.dx**2), kind=np.full(2, FLUID))
    strays.id = np.arange(2) + solver.next_id
    joined = ParticleSet.concatenate([solver.particles, strays])
    resumed = scene.solver(particles=joined)
    resumed.set_clock(t=solver.t, step=solver.step, steps_since_reinit=0,
                      next_probe_time=solver.t, next_id=solver.next_id + 2)
    captured = resumed.stats.fluid_captured
    resumed.advance_to(solver.t + 1e-4)
    assert resumed.stats.fluid_captured == captured + 1
    assert strays.id[0] not in resumed.particles.id
    assert strays.id[1] in resumed.particles.id
