"""Sloshing tank: the scene, its motion laws (Python against the core), probes fixed in
the moving tank, loads, the energy budget and the start-up ramp. Fast checks; the
validation against linear theory is in test_sloshing_validation.py (slow)."""

import io
import math

import numpy as np
import pytest

from pysph_f import (BODY, FLUID, CaseError, Domain, HarmonicMotion, ParticleSet, Scheme,
                     Solver, TabulatedMotion, _core)
from pysph_f.cases import load_case
from pysph_f.core.particles import BODY as BODY_KIND
from pysph_f.core.probes import Probe
from pysph_f.geometry.lattice import block, box_walls
from pysph_f.geometry.particle_sets import still_water, walls
from pysph_f.metrics.signals import fit_damped_oscillation
from pysph_f.post.sph import KernelSpec, kernel_pairs
from pysph_f.progress import ProgressDisplay
from pysph_f.run import start_run
from pysph_f.scenes import SloshingTank


def core_motion(motion, times):
    """(q, dq, ddq) of the core's evaluation of a motion law, shape (n, 3) each."""
    arguments = motion.core_arguments()
    q, dq, ddq, status = _core.motion_samples(
        arguments["motion_law"], arguments["motion_params"], arguments["ramp_shape"],
        arguments["table_t"], arguments["table_q"], np.asarray(times, dtype=float))
    assert status == 0
    return q.reshape(-1, 3), dq.reshape(-1, 3), ddq.reshape(-1, 3)


# --- the scene -------------------------------------------------------------------------

def test_built_in_case_is_the_source_papers():
    case = load_case("sloshing")
    tank = case.scene
    assert (tank.breadth, tank.tank_height, tank.lid) == (1.0, 1.0, True)
    assert tank.depth == pytest.approx(0.35) and tank.sway_amplitude == pytest.approx(0.05)
    # T1 sqrt(g / L) = 3.9625 for h = 0.35 L (refdata, linear theory)
    assert tank.natural_period * math.sqrt(9.81 / 1.0) == pytest.approx(3.9625, abs=5e-5)
    assert tank.forcing_period == pytest.approx(0.945 * tank.natural_period)
    assert case.output.interval == pytest.approx(tank.forcing_period / 8)
    assert tank.summary()["natural_period_T1"] == pytest.approx(tank.natural_period)


def test_period_given_in_seconds_wins_over_the_ratio():
    tank = SloshingTank(resolution=40, period=1.5, period_ratio=0.5)
    assert tank.forcing_period == 1.5


@pytest.mark.parametrize("key, value, message", [
    ("filling", 1.2, "full"), ("filling", -0.1, "positive"), ("resolution", 8, "coarse"),
    ("forcing", "heave", "not one of"), ("ramp_shape", "linear", "not one of"),
    ("ramp_periods", -1.0, ">= 0"), ("period", 0.0, "positive"),
    ("wall_probe_distance", 0.6, "half breadth"), ("elevation_probes", [1.5], "inside"),
    ("pressure_probes", [1.2], "side walls"), ("initial_tilt", 0.5, "dry"),
    ("roll_amplitude", 75.0, "60"), ("table_angle_unit", "grad", "rad or deg"),
])
def test_bad_parameters_name_the_key(key, value, message):
    with pytest.raises(CaseError, match=message) as error:
        load_case("sloshing", [f"scene.{key}={value!r}".replace("'", '"')])
    assert error.value.parameter == f"scene.{key}"


def test_table_forcing_needs_a_readable_table(tmp_path):
    with pytest.raises(CaseError, match="CSV"):
        SloshingTank(resolution=40, forcing="table")
    with pytest.raises(CaseError, match="no such file"):
        SloshingTank(resolution=40, forcing="table", motion_table=str(tmp_path / "none.csv"))
    bad = tmp_path / "bad.csv"
    bad.write_text("time,x,y,roll\n0,0,0,0\n1,0,0,0\n")
    with pytest.raises(CaseError, match="header"):
        SloshingTank(resolution=40, forcing="table", motion_table=str(bad))


def test_domain_holds_the_tank_over_its_whole_motion():
    for tank in (SloshingTank(resolution=40, sway_amplitude=0.3),
                 SloshingTank(resolution=40, forcing="roll", roll_amplitude=30.0,
                              roll_axis=(0.5, 0.8))):
        law, domain, particles = tank.motion_law(), tank.domain(), tank.particles()
        body = particles.kind == BODY_KIND
        for q in law.excursion(tank.ramp_periods * tank.forcing_period + 3 * tank.forcing_period,
                               samples=777):
            x, y = law.to_world(q, particles.x_ref[body], particles.y_ref[body])
            assert x.min() > domain.lo[0] and x.max() < domain.hi[0]
            assert y.min() > domain.lo[1] and y.max() < domain.hi[1]


def test_initial_tilt_is_the_first_mode_with_its_mass():
    tank = SloshingTank(resolution=40, forcing="none", initial_tilt=0.02, settle_periods=0)
    particles = tank.initial_particles()
    fluid = particles.kind == FLUID
    assert particles.m[fluid].sum() == pytest.approx(
        tank.scheme.rho0 * tank.breadth * tank.depth, rel=2e-3)
    top = particles.y[fluid].max()
    assert top == pytest.approx(tank.depth + 0.02, abs=tank.dx)


# --- motion laws: Python mirrors the core ---------------------------------------------

def test_harmonic_motion_matches_the_core_and_its_ramp_is_c2():
    times = np.linspace(-0.2, 3.0, 1601)
    for motion in (HarmonicMotion.sway(0.05, 1.2, ramp_time=1.3),
                   HarmonicMotion.sway(0.05, 1.2, ramp_time=1.3, ramp_shape="half_cosine"),
                   HarmonicMotion.roll(0.1, 0.9, pivot=(0.4, 0.1), ramp_time=0.7),
                   HarmonicMotion(amplitude=(0.01, 0.02, 0.03), period=(1.0, 1.5, 2.0),
                                  phase=(0.3, 1.0, 2.0), pivot=(0.2, 0.3))):
        for python, core in zip(motion.evaluate(times), core_motion(motion, times)):
            np.testing.assert_allclose(python, core, rtol=0, atol=1e-12)
    # the smoothstep ramp: displacement, velocity and acceleration continuous at its
    # end (and zero at the start); the half-cosine ramp's acceleration jumps there
    ramp_end = 1.3
    for shape, jumps in (("smoothstep", False), ("half_cosine", True)):
        motion = HarmonicMotion.sway(0.05, 1.2, ramp_time=ramp_end, ramp_shape=shape)
        q, dq, ddq = core_motion(motion, [ramp_end - 1e-9, ramp_end + 1e-9, 0.0])
        assert abs(q[0, 0] - q[1, 0]) < 1e-9 and abs(dq[0, 0] - dq[1, 0]) < 1e-8
        assert np.all(q[2] == 0) and np.all(dq[2] == 0) and np.all(ddq[2] == 0)
        jump = abs(ddq[0, 0] - ddq[1, 0])
        expected = 0.5 * (math.pi / ramp_end) ** 2 * abs(0.05 * math.sin(2 * math.pi * ramp_end
                                                                           / 1.2))
        if jumps:
            assert jump == pytest.approx(expected, rel=1e-6)
        else:
            assert jump < 1e-6 * expected


def test_tabulated_motion_is_the_same_spline_in_python_and_the_core(rng):
    times = np.cumsum(rng.uniform(0.01, 0.05, 60))
    values = np.column_stack([0.02 * np.sin(3 * times), 0.01 * np.cos(2 * times),
                              0.05 * np.sin(times)])
    motion = TabulatedMotion(times=tuple(times), values=tuple(map(tuple, values)),
                             pivot=(0.3, 0.0))
    samples = np.linspace(times[0] - 0.1, times[-1] + 0.1, 3001)
    for python, core in zip(motion.evaluate(samples), core_motion(motion, samples)):
        np.testing.assert_allclose(python, core, rtol=0, atol=1e-12)
    # through the table's points, and C2: the acceleration is continuous at the knots
    np.testing.assert_allclose(motion.position(times[1:-1]), values[1:-1], atol=1e-15)
    knot = times[30]
    before, after = motion.acceleration(np.array([knot - 1e-9, knot + 1e-9]))
    assert np.max(np.abs(before - after)) < 1e-6


def test_motion_table_from_csv_in_degrees(tmp_path):
    table = tmp_path / "roll.csv"
    table.write_text("# measured roll\nt,x,y,theta\n0,0,0,0\n0.5,0,0,2\n1.0,0,0,4\n1.5,0,0,0\n")
    motion = TabulatedMotion.from_csv(table, pivot=(0.45, 0.0), angle_unit="deg")
    assert motion.position(1.0)[2] == pytest.approx(math.radians(4.0))
    tank = SloshingTank(breadth=0.9, resolution=45, forcing="table", motion_table=str(table),
                        table_angle_unit="deg")
    assert tank.motion_law().position(0.5)[2] == pytest.approx(math.radians(2.0))


# --- probes fixed in the tank ---------------------------------------------------------

def tilted_tank(angle, lid=True):
    """Water 0.3 deep in a 1 x 0.6 tank, the whole set rotated by `angle` about the
    bed's centre and held there by a constant table law (x_ref: the tank frame)."""
    dx, rho0, c0, g = 0.02, 1000.0, 30.0, 9.81
    scheme = Scheme()
    fluid = still_water(*block(0.0, 0.0, 1.0, 0.3, dx), 0.3, dx * dx, rho0, c0, scheme.gamma, g)
    tank = walls(*box_walls(0.0, 0.0, 1.0, 0.6, dx, scheme.wall_layers(), top=lid), rho0,
                 kind=BODY)
    particles = ParticleSet.concatenate([fluid, tank])
    motion = TabulatedMotion(times=(-1.0, 10.0), values=((0.0, 0.0, angle), (0.0, 0.0, angle)),
                             pivot=(0.5, 0.0))
    q = motion.position(0.0)
    particles.x, particles.y = (np.ascontiguousarray(c) for c in
                                motion.to_world(q, particles.x_ref, particles.y_ref))
    return particles, motion, scheme, dx, c0


def test_probes_fixed_in_a_tilted_tank_tilt_with_it():
    angle = math.radians(20.0)
    particles, motion, scheme, dx, c0 = tilted_tank(angle)
    probes = [Probe.body_elevation("eta_left", 0.05, 0.0, 0.6),
              Probe.body_elevation("eta_right", 0.95, 0.0, 0.6),
              Probe.body_runup("runup_left", 0.0, 2 * dx),
              Probe.body_pressure("p_left_bed", 0.05, 0.0),
              Probe.elevation("eta_world", 0.5, -0.2, 0.8),
              *Probe.body_motion()]
    solver = Solver(particles, scheme, dx, c0, Domain((-0.6, -0.6), (1.6, 1.4)),
                    motion=motion, probes=probes, probe_interval=1e-3)
    solver.advance_to(2e-3)          # a few steps: the water has not moved yet
    s = solver.series
    # in the tank frame the water is still 0.3 deep at both walls; a line that did not
    # tilt would read (L/2 - 0.05) sin(20 deg) = 0.15 m higher or lower
    np.testing.assert_allclose(s["eta_left"], 0.3, atol=0.6 * dx)
    np.testing.assert_allclose(s["eta_right"], 0.3, atol=0.6 * dx)
    np.testing.assert_allclose(s["runup_left"], 0.3 - 0.5 * dx, atol=0.1 * dx)
    # the bed pressure under 0.3 m of water tilted by 20 degrees: rho g 0.3 cos(20 deg)
    # plus the world-vertical offset of the point from the surface's tilt
    assert s["p_left_bed"][0] > 1500.0
    np.testing.assert_allclose(s["body_theta"], angle, rtol=1e-12)
    np.testing.assert_allclose(s["body_x"], 0.0)


def test_loads_of_still_water_are_its_weight_and_do_no_work():
    """Reference: the still water's weight, and no work from a tank at rest. Measured
    from the lattice as built (no settling): a mean 5e-5 and at most 0.7 % off the
    weight."""
    tank = SloshingTank(resolution=40, forcing="none", t_end_periods=0.2, settle_periods=0.0)
    solver = tank.solver()
    solver.advance_to(tank.default_t_end)
    s = solver.series
    weight = solver.particles.m[solver.particles.kind == FLUID].sum() * tank.gravity
    # the start is in equilibrium only to the discretisation error: it rings acoustically
    # about the weight by under 1 %
    assert np.mean(s["force_y"]) == pytest.approx(-weight, rel=2e-3)
    np.testing.assert_allclose(s["force_y"], -weight, rtol=1e-2)
    assert np.max(np.abs(s["force_x"])) < 2e-3 * weight
    assert np.max(np.abs(s["power"])) == 0.0 and np.max(np.abs(s["work"])) == 0.0


def test_loads_need_every_boundary_particle_on_the_body():
    tank = SloshingTank(resolution=40)
    particles = tank.particles()
    walls = np.flatnonzero(particles.kind == BODY_KIND)[:10]
    particles.kind[walls], particles.body[walls] = 1, 0     # fixed walls
    with pytest.raises(CaseError, match="fixed walls"):
        Solver(particles, tank.scheme, tank.dx, tank.c0, tank.domain(), motion=tank.motion(),
               probes=tank.probes(), probe_interval=0.01)


# --- a short violent run ----------------------------------------------------------------

def test_violent_case_runs_clean_and_its_energy_budget_closes():
    """The source paper's case at L/dx = 30 for two periods: the energy budget (work of
    the tank against the change of the fluid's energy and the two dissipations) closes
    to within 2 % of the work."""
    tank = SloshingTank(resolution=30, t_end_periods=2.0)
    solver = tank.solver()
    solver.advance_to(tank.default_t_end)
    s = solver.series
    fluid = solver.particles.kind == FLUID
    x, y = solver.particles.x[fluid], solver.particles.y[fluid]
    q = tank.motion_law().position(solver.t)
    xb, yb = tank.motion_law().to_body(q, x, y)
    assert xb.min() > 0 and xb.max() < tank.breadth and yb.min() > 0
    energy = s["kinetic_energy"] + s["potential_energy"] + s["elastic_energy"]
    residual = energy - energy[0] - s["work"] + s["viscous_dissipation"] \
        + s["diffusive_dissipation"]
    work = np.max(np.abs(s["work"]))
    assert work > 50.0
    assert np.max(np.abs(residual)) < 0.02 * work
    assert s["viscous_dissipation"][-1] > 0
    np.testing.assert_allclose(s["body_x"], tank.motion_law().position(s.times)[:, 0],
                               atol=1e-12)


def ringing(times, values, lo, hi, half_window):
    """RMS over (lo, hi) of the signal about its local cubic (least squares over
    +-half_window): the sloshing load is smooth on that scale, acoustic ringing is not."""
    residuals = []
    for k in np.flatnonzero((times > lo) & (times < hi)):
        window = np.abs(times - times[k]) <= half_window
        residuals.append(values[k] - np.polyfit(times[window] - times[k], values[window], 3)[-1])
    return float(np.sqrt(np.mean(np.square(residuals))))


def test_ramp_end_spike_only_with_the_half_cosine_ramp():
    """The Adami wall pressure takes the wall's acceleration: where the half-cosine ramp
    ends a quarter period off a zero of sin, the tank acceleration jumps by
    (pi / T_r)^2 A / 2 and the wall pressure rings acoustically; with the smoothstep it
    does not. Measured on the horizontal force (the wall pressure integrated over the
    walls, free of the vertical acoustic mode of the water column) as its ringing about
    a local cubic over 0.04 T, in the quarter period after the ramp's end, against the
    rigid-body force jump M (pi / T_r)^2 A / 2 = 107 N/m (measured: half-cosine 8.0,
    smoothstep 0.66 N/m)."""
    after, settled = {}, None
    for shape in ("smoothstep", "half_cosine"):
        tank = SloshingTank(resolution=30, ramp_periods=0.75, ramp_shape=shape,
                            t_end_periods=1.0)
        # the water settles in the tank at rest, the same for both ramps: once
        settled = tank.initial_particles() if settled is None else settled
        solver = tank.solver(probe_interval=tank.forcing_period / 2000,
                             particles=settled.copy())
        solver.advance_to(tank.default_t_end)
        period = tank.forcing_period
        ramp_end, half = 0.75 * period, 0.02 * period
        after[shape] = ringing(solver.series.times, solver.series["force_x"], ramp_end,
                               ramp_end + 0.25 * period - half, half)
    mass = tank.scheme.rho0 * tank.breadth * tank.depth
    jump = mass * 0.5 * (math.pi / ramp_end) ** 2 * tank.sway_amplitude
    assert after["half_cosine"] > 0.05 * jump
    assert after["smoothstep"] < 0.01 * jump
    assert after["half_cosine"] > 5 * after["smoothstep"]


def test_wall_pressure_carries_the_wall_acceleration():
    """Adami, Hu & Adams (2012): the pressure of a wall particle is extrapolated from the
    fluid with the wall's own acceleration, p_w = sum_f W [p_f + rho_f (g - a_w) .
    (x_w - x_f)] / sum_f W. Recomputed here from the returned state of a tank
    accelerating uniformly (a = 0.1 g, its water tilted to the matching equilibrium):
    the core's wall pressures equal it to round-off. Left out, a_w would change them
    by rho a (x_w - x_f), up to 2 dx rho a. The force of the water on the tank is
    -M a on average."""
    dx, rho0, g, a = 0.02, 1000.0, 9.81, 0.1 * 9.81
    L, h, H = 1.0, 0.35, 0.8
    scheme, c0 = Scheme(), 40.0
    x, y = block(0.0, 0.0, L, h, dx)
    surface = h - (a / g) * (x - 0.5 * L)
    y = y * surface / h
    p = rho0 * g * (surface - y)
    rho = rho0 * (1 + scheme.gamma * p / (rho0 * c0**2)) ** (1 / scheme.gamma)
    zeros = np.zeros(len(x))
    fluid = ParticleSet(x=x, y=y, u=zeros, v=zeros.copy(), rho=rho, p=p,
                        m=rho * dx * dx * surface / h, kind=np.full(len(x), FLUID))
    tank = walls(*box_walls(0.0, 0.0, L, H, dx, scheme.wall_layers(), top=True), rho0,
                 kind=BODY)
    times = np.arange(-1.0, 1.0 + 1e-9, 0.005)
    motion = TabulatedMotion(times=tuple(times),
                             values=tuple((0.5 * a * t * t, 0.0, 0.0) for t in times))
    solver = Solver(ParticleSet.concatenate([fluid, tank]), scheme, dx, c0,
                    Domain((-0.2, -0.2), (2.0, 1.2)), motion=motion,
                    probes=Probe.body_loads(), probe_interval=0.005)
    solver.advance_to(0.2)
    ps = solver.particles
    wet = (ps.kind == BODY) & (ps.p != 0)        # dry wall particles take p = 0
    pairs = kernel_pairs(ps.x[wet], ps.y[wet], ps.x[ps.kind == FLUID], ps.y[ps.kind == FLUID],
                         np.ones(ps.n_fluid), KernelSpec(scheme.kernel, scheme.h_ratio * dx))
    j = pairs.pairs.j
    rho_f, p_f = ps.rho[ps.kind == FLUID][j], ps.p[ps.kind == FLUID][j]
    extrapolated = p_f + rho_f * (-a * pairs.pairs.dx - g * pairs.pairs.dy)
    expected = pairs.sum(pairs.w * extrapolated) / pairs.sum(pairs.w)
    assert wet.sum() > 100
    np.testing.assert_allclose(ps.p[wet], expected, rtol=1e-9, atol=1e-9 * rho0 * g * h)
    mass = ps.m[ps.kind == FLUID].sum()
    assert np.mean(solver.series["force_x"]) == pytest.approx(-mass * a, rel=3e-2)


def test_roll_case_runs_and_its_probes_follow_the_tank():
    """The built-in rolling tank (SPHERIC Test 10 geometry, 4 degrees at T1) for one
    period at L/dx = 30: it runs, the recorded roll is the law's, the water stays in the
    tank, and the wall elevations, read along lines that tilt with the tank, stay
    within the tank."""
    case = load_case("sloshing-roll", ["scene.resolution=30", "scene.t_end_periods=1",
                                       "scene.settle_periods=0.5"])
    tank = case.scene
    solver = tank.solver()
    solver.advance_to(case.run.t_end)
    s = solver.series
    law = tank.motion_law()
    np.testing.assert_allclose(s["body_theta"], law.position(s.times)[:, 2], atol=1e-12)
    assert np.degrees(np.max(np.abs(s["body_theta"]))) > 3.0      # through the ramp
    fluid = solver.particles.kind == FLUID
    x, y = law.to_body(law.position(solver.t), solver.particles.x[fluid],
                       solver.particles.y[fluid])
    assert x.min() > 0 and x.max() < tank.breadth and 0 < y.min() and y.max() < tank.tank_height
    for wall in ("eta_left", "eta_right"):
        assert np.all((s[wall] > 0) & (s[wall] <= tank.tank_height))


def test_damped_oscillation_fit_recovers_frequency_and_decay(rng):
    """The free-decay fit (pysph_f.metrics.signals) on a decaying cosine about a drifting level,
    with noise: frequency to 1e-4, decay rate to 2 %."""
    t = np.linspace(0.0, 8.0, 1601)
    omega, lam = 4.9, 0.03
    signal = 0.002 - 0.0001 * t + 0.01 * np.exp(-lam * t) * np.cos(omega * t + 0.3) \
        + 1e-5 * rng.standard_normal(t.size)
    fit = fit_damped_oscillation(t, signal, 5.0)
    assert fit["omega"] == pytest.approx(omega, rel=1e-4)
    assert fit["lam"] == pytest.approx(lam, rel=2e-2)
    assert fit["amplitude"] == pytest.approx(0.01, rel=1e-2)


def test_wall_penetration_counts_particles_past_the_walls():
    """A fluid particle half a spacing past the left wall's surface is inside the wall; one
    beyond the wall's particle layers is out of the tank; in a swayed tank the check is
    made in the tank's frame."""
    tank = SloshingTank(resolution=40, sway_amplitude=0.2)
    particles = tank.particles()
    fluid = np.flatnonzero(particles.kind == FLUID)
    x, y = particles.x.copy(), particles.y.copy()
    assert tank.wall_penetration(x, y, particles.kind, 0.0) == \
        {"inside_wall": 0, "deepest_dx": 0.0, "escaped": 0}
    x[fluid[0]] = -0.5 * tank.dx
    x[fluid[1]] = -(tank.scheme.wall_layers() + 0.5) * tank.dx
    found = tank.wall_penetration(x, y, particles.kind, 0.0)
    assert found["inside_wall"] == 2 and found["escaped"] == 1
    assert found["deepest_dx"] == pytest.approx(tank.scheme.wall_layers() + 0.5)
    # the same particles, carried by the tank's displacement at a later time
    t = tank.ramp_periods * tank.forcing_period + 0.25 * tank.forcing_period
    shift = tank.motion_law().position(t)[0]
    assert abs(shift) > 0.1
    moved = tank.wall_penetration(x + shift, y, particles.kind, t)
    assert moved["inside_wall"] == 2 and moved["escaped"] == 1


def test_settling_is_shown_on_the_run_progress(tmp_path):
    """The still water's settling runs before t = 0 (minutes at L/dx = 200): a run with a
    progress display shows it, to 100 %, before the run's own progress."""
    case = load_case("sloshing", ["scene.resolution=24", "scene.settle_periods=0.2",
                                  "scene.t_end_periods=0.05"])
    stream = io.StringIO()
    start_run(case, tmp_path / "run", ProgressDisplay("tank", case.run.t_end,
                                                      case.scene.time_scale, stream=stream,
                                                      log_interval=0.0))
    lines = stream.getvalue().splitlines()
    settling = [line for line in lines if line.startswith("tank (preparing t = 0)")]
    assert settling and "100.0 %" in settling[-1]
    assert lines.index(settling[-1]) < len(lines) - 1
    assert lines[-1].startswith("tank: ")
