"""The stability suite: runs that push the scheme where it may fail, each with
its criterion stated, and a report of what each gave.

    pysph-f stability [--quick] [--only NAME ...] [--out DIR]

- ``long_hydrostatic``: still water to t sqrt(g/H) = 200: the kinetic energy bounded
  and not growing, no void, no particle through a wall, the free surface flat.
- ``perturbed_start_0.1``, ``perturbed_start_0.2``: the still-water lattice moved at
  random by up to 0.1 and 0.2 dx: it settles back, and the time it takes.
- ``cfl_sweep``: the dam break at CFL 0.1 to the validated bound 0.5, with and without
  density diffusion: the largest stable CFL of each, and every unstable run stopped by
  a typed error with a finite last state (never NaN).
- ``cfl_sweep_sloshing``: the same on the source paper's violent sloshing case.
- ``violent_impact``: the dam break with a soft (c0 = 10 sqrt(gH)) and the standard
  (20 sqrt(gH)) sound speed: no particle through a wall or out of the tank, nothing
  non-finite, and the pressure noise at P1.
- ``rotating_patch``: a square of fluid in rigid rotation without gravity, with
  particle shifting (and, for comparison, without it, with and without density
  diffusion): the centre pressure against the exact value and no void opening in the
  middle (tensile instability).
- ``ladder_<case>``: each built-in case at 1/2, 1 and 2 times its resolution, to its end.
- ``unstable_on_purpose``: the dam break stripped of its stabilising terms at the
  largest steps the scheme accepts, run as ``pysph-f run`` runs it: the error's message
  and the last good state it saved.

``--quick`` runs each case small and short (a minute or two in all), for the tests.
Figures go to ``figures/`` beside the report.
"""

from __future__ import annotations

import csv
import dataclasses
import functools
import math
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..cases import builtin_cases, load_case
from ..errors import SimulationError
from ..io.reference import load_reference
from ..metrics.signals import moving_average
from ..scenes import DamBreak, HydrostaticTank

#: kinetic energy of still water over M g H that counts as bounded: an RMS speed of
#: 0.014 sqrt(gH), ten times the spurious speeds of the hydrostatic validation
STILL_KINETIC_BOUND = 1e-4
#: a perturbed lattice has settled when its kinetic energy is below this share of its peak
SETTLED_SHARE = 0.1
#: how long a perturbed lattice is watched, in t sqrt(g/H): about four times the
#: default scheme's measured e-folding time of the lattice's kinetic energy (12.4 at a
#: 0.1 dx perturbation, 8.1 at 0.2), which is lattice motion, not standing waves
PERTURBED_T_END_STAR = 60.0
#: CFL numbers of the sweep, up to the bound the scheme accepts
CFL_VALUES = (0.1, 0.2, 0.25, 0.3, 0.4, 0.5)


@dataclass
class StabilityResult:
    case: str
    criterion: str
    passed: bool
    measured: str
    wall_s: float
    #: the case's figure, relative to the report's folder ("" when it has none)
    figure: str = ""


def _figure_path(out: Path, name: str) -> Path:
    folder = Path(out) / "figures"
    folder.mkdir(parents=True, exist_ok=True)
    return folder / f"{name}.png"


def _relative(figure: Path, out: Path) -> str:
    return str(Path(figure).relative_to(out))


def _finite(particles) -> bool:
    return all(np.all(np.isfinite(getattr(particles, name)))
               for name in ("x", "y", "u", "v", "rho", "p"))


def _kinetic(particles) -> float:
    fluid = particles.fluid
    return float(0.5 * np.sum(particles.m[fluid] * (particles.u[fluid] ** 2
                                                    + particles.v[fluid] ** 2)))


def _voids(tank: HydrostaticTank, particles) -> int:
    """Empty 2 dx x 2 dx cells in the bulk (2 dx and more from the walls, the bed and
    the surface): each would hold four particles."""
    fluid = particles.fluid
    x, y = particles.x[fluid], particles.y[fluid]
    size = 2.0 * tank.dx
    top = tank.mean_surface_level(particles) - size
    nx, ny = int((tank.width - 2 * size) // size), int((top - size) // size)
    if nx < 1 or ny < 1:
        return 0
    counts, _, _ = np.histogram2d(x, y, bins=[nx, ny],
                                  range=[[size, size + nx * size], [size, size + ny * size]])
    return int(np.count_nonzero(counts == 0))


def _surface_flatness(tank: HydrostaticTank, particles) -> float:
    """Largest distance of a column's highest fluid particle from their median [dx]."""
    tops = tank.surface_tops(particles)
    return float(np.max(np.abs(tops - np.median(tops))) / tank.dx)


def long_hydrostatic(quick: bool, out: Path) -> StabilityResult:
    t_end_star = 20.0 if quick else 200.0
    tank = HydrostaticTank(resolution=10 if quick else 20, t_end_star=t_end_star)
    solver = tank.solver(probe_interval=tank.time_scale)
    mass = float(np.sum(solver.particles.m[solver.particles.fluid]))
    scale = mass * tank.gravity * tank.depth
    samples, worst = [], {"in_walls": 0, "voids": 0, "flatness": 0.0}
    for k in range(1, 41):
        solver.advance_to(k / 40 * t_end_star * tank.time_scale)
        particles = solver.particles
        samples.append(_kinetic(particles) / scale)
        worst["in_walls"] = max(worst["in_walls"], tank.particles_in_walls(particles))
        worst["voids"] = max(worst["voids"], _voids(tank, particles))
        worst["flatness"] = max(worst["flatness"], _surface_flatness(tank, particles))
    kinetic = np.array(samples)
    growing = kinetic[30:].mean() > 2.0 * kinetic[10:20].mean()
    passed = (kinetic.max() < STILL_KINETIC_BOUND and not growing and worst["in_walls"] == 0
              and worst["voids"] == 0 and worst["flatness"] <= 0.5)
    t_star = np.arange(1, 41) / 40 * t_end_star
    figure = _figures().histories(
        _figure_path(out, "long_hydrostatic"), f"still water, H/dx = {tank.resolution}",
        {"kinetic energy / (M g H)": (t_star, kinetic)}, r"$t \sqrt{g / H}$",
        "KE / (M g H)", {"bound": STILL_KINETIC_BOUND})
    return StabilityResult(
        "long_hydrostatic",
        f"still water, H/dx = {tank.resolution}, to t* = {t_end_star:g}: KE / (M g H) below "
        f"{STILL_KINETIC_BOUND:g} and its mean over the last quarter at most twice that over "
        f"the second; no void (empty 2 dx cell in the bulk); no particle in a wall; every "
        f"surface column within 0.5 dx of their median",
        bool(passed),
        f"KE / (M g H) max {kinetic.max():.3g}, second quarter {kinetic[10:20].mean():.3g}, "
        f"last {kinetic[30:].mean():.3g}; voids {worst['voids']}; in walls "
        f"{worst['in_walls']}; surface within {worst['flatness']:.2f} dx",
        solver.stats.wall_seconds, _relative(figure, out))


def perturbed_start(amplitude: float, quick: bool, out: Path) -> StabilityResult:
    t_end_star = 5.0 if quick else PERTURBED_T_END_STAR
    tank = HydrostaticTank(resolution=10 if quick else 20, t_end_star=t_end_star)
    particles = tank.particles()
    fluid = particles.fluid
    random = np.random.default_rng(20261216)
    shift = random.uniform(-amplitude, amplitude, size=(2, int(fluid.sum()))) * tank.dx
    # keep half a spacing from the walls and the bed
    margin = 0.5 * tank.dx
    particles.x[fluid] = np.clip(particles.x[fluid] + shift[0], margin, tank.width - margin)
    particles.y[fluid] = np.clip(particles.y[fluid] + shift[1], margin, None)
    solver = tank.solver(particles=particles)
    kinetic, in_walls, failure = [], 0, None
    # sampled every half t* at most, so that the peak (near t* = 1) is seen
    samples = max(40, round(2 * t_end_star))
    try:
        for k in range(1, samples + 1):
            solver.advance_to(k / samples * t_end_star * tank.time_scale)
            kinetic.append(_kinetic(solver.particles))
            in_walls = max(in_walls, tank.particles_in_walls(solver.particles))
    except SimulationError as error:
        failure = str(error)
    kinetic = np.array(kinetic or [np.nan])
    settled = failure is None and kinetic[-1] < SETTLED_SHARE * kinetic.max()
    speed = tank.max_speed(solver.particles)
    name = f"perturbed_start_{amplitude:g}"
    t_star = np.arange(1, len(kinetic) + 1) / samples * t_end_star
    decay = _e_folding_time(t_star, kinetic)
    figure = _figures().histories(
        _figure_path(out, name), f"still water moved by up to {amplitude:g} dx, "
                                 f"H/dx = {tank.resolution}",
        {"kinetic energy / its peak": (t_star, kinetic / np.nanmax(kinetic))},
        r"$t \sqrt{g / H}$", "KE / peak KE", {"settled": SETTLED_SHARE})
    return StabilityResult(
        name,
        f"still-water lattice (H/dx = {tank.resolution}) moved at random by up to "
        f"{amplitude:g} dx, to t* = {t_end_star:g}: no failure, no particle in a wall, the "
        f"kinetic energy at the end below {SETTLED_SHARE:g} of its peak",
        bool(settled and in_walls == 0),
        (failure or f"KE at the end {kinetic[-1] / kinetic.max():.3g} of its peak (at t* = "
                    f"{t_star[np.argmax(kinetic)]:.2g}); e-folding time of "
                    f"the kinetic energy after its peak {decay:.3g} t*; max |u| / sqrt(gH) "
                    f"at the end {speed:.3g}; in walls {in_walls}"),
        solver.stats.wall_seconds, _relative(figure, out))


def _e_folding_time(t_star: np.ndarray, kinetic: np.ndarray) -> float:
    """The time over which the kinetic energy falls by e after its peak: the slope of a
    least-squares line through log KE (nan without a decay to fit)."""
    after = slice(int(np.nanargmax(kinetic)), None)
    t, energy = t_star[after], kinetic[after]
    keep = np.isfinite(energy) & (energy > 0)
    if keep.sum() < 3:
        return math.nan
    slope = np.polyfit(t[keep], np.log(energy[keep]), 1)[0]
    return -1.0 / slope if slope < 0 else math.inf


def _sweep(name: str, describe: str, base, values) -> StabilityResult:
    """Run the scene ``base`` to its end for every CFL in ``values``, with Antuono
    diffusion and without."""
    rows, clean, started = [], True, time.perf_counter()
    largest = {}
    for diffusion in ("antuono", "off"):
        for cfl in values:
            scene = dataclasses.replace(base, scheme=base.scheme.replace(cfl=cfl,
                                                                         diffusion=diffusion))
            solver = scene.solver()
            try:
                solver.advance_to(scene.default_t_end)
                outcome = "stable"
                largest[diffusion] = max(largest.get(diffusion, 0.0), cfl)
            except SimulationError as error:
                finite = _finite(solver.particles)
                clean &= finite
                outcome = f"stopped: {error.cause}{'' if finite else ' (NON-FINITE STATE)'}"
            rows.append(f"{diffusion} CFL {cfl:g}: {outcome}")
    summary = ", ".join(f"{form} {largest.get(form, 'none')}" for form in ("antuono", "off"))
    return StabilityResult(
        name, f"{describe}, CFL {', '.join(f'{v:g}' for v in values)} with Antuono diffusion "
              f"and without: every run stable or stopped by a typed error with a finite last "
              f"state", bool(clean), f"largest stable CFL: {summary}; " + "; ".join(rows),
        time.perf_counter() - started)


def cfl_sweep(quick: bool, out: Path) -> StabilityResult:
    resolution, t_end_star = (10, 2.0) if quick else (20, 8.0)
    return _sweep("cfl_sweep", f"dam break, H/dx = {resolution}, to t* = {t_end_star:g}",
                  DamBreak(resolution=resolution, t_end_star=t_end_star),
                  CFL_VALUES[::2] if quick else CFL_VALUES)


def cfl_sweep_sloshing(quick: bool, out: Path) -> StabilityResult:
    """The source paper's violent sloshing case with its own scheme (h/dx = 2,
    alpha = 0.01), the still water settled first."""
    resolution, periods = (24, 1.0) if quick else (50, 3.0)
    base = load_case("sloshing", [f"scene.resolution={resolution}",
                                  f"scene.t_end_periods={periods}"]).scene
    return _sweep("cfl_sweep_sloshing",
                  f"violent sloshing (A = 0.05 L, T = 0.945 T1), L/dx = {resolution}, "
                  f"{periods:g} periods", base, CFL_VALUES[::2] if quick else CFL_VALUES)


#: sound speeds of the violent impact, in units of sqrt(g H) (the dam break's default is 20)
IMPACT_SOUND_SPEEDS = (10.0, 20.0)
#: where the pressure noise at P1 is measured, in t sqrt(g/H) (after the first impact)
NOISE_SPAN = (3.0, 5.0)
BUCHNER_P1 = "dambreak_pressure_buchner2002_P1_digitised_jaxsph.csv"


def _wall_depths(scene: DamBreak, particles) -> np.ndarray:
    """How far each fluid particle's centre is beyond the nearest wall face, the bed or
    (closed tank) the lid [dx]; zero or less inside the tank. A particle is through a
    wall once past its dummy layers (scheme.wall_layers() spacings): it has left the
    tank. Short of that it is reported: the Adami wall has no repulsive force, and a
    thin jet driven into a corner gets a fraction of a spacing past the face."""
    fluid = particles.fluid
    x, y = particles.x[fluid], particles.y[fluid]
    depth = np.maximum.reduce([-x, x - scene.tank_length, -y])
    if scene.lid:
        depth = np.maximum(depth, y - scene.tank_height)
    return depth / scene.dx


def pressure_noise(t_star: np.ndarray, p_star: np.ndarray, window: float = 0.05,
                   span: tuple[float, float] = NOISE_SPAN) -> float:
    """Standard deviation over ``span`` of the signal minus its centred running mean
    over ``window`` (both in t sqrt(g/H)): the high-frequency part of a wall pressure."""
    inside = (t_star >= span[0]) & (t_star <= span[1])
    return float(np.std((p_star - moving_average(t_star, p_star, window))[inside]))


def violent_impact(quick: bool, out: Path) -> StabilityResult:
    """The dam break at c0 = 10 and 20 sqrt(gH) to t* = 8: the soft sound speed lets the
    impact compress the fluid ten times more (Mach 0.2 at the front)."""
    resolution, t_end_star = (20, 5.5) if quick else (40, 8.0)
    rows, signals, clean, started = [], {}, True, time.perf_counter()
    for sound_speed in IMPACT_SOUND_SPEEDS:
        # the scheme's c_factor is in units of the front speed 2 sqrt(gH)
        case = load_case("dam-break", [f"scene.resolution={resolution}",
                                       f"scene.t_end_star={t_end_star}",
                                       f"scheme.c_factor={sound_speed / 2.0}"])
        scene = case.scene
        solver = scene.solver()
        past_face, deepest, failure = 0, 0.0, None
        try:
            for k in range(1, 81):
                solver.advance_to(k / 80 * scene.default_t_end)
                depths = _wall_depths(scene, solver.particles)
                past_face = max(past_face, int(np.count_nonzero(depths > 0)))
                deepest = max(deepest, float(depths.max()))
        except SimulationError as error:
            failure = f"stopped: {error}"
        finite = _finite(solver.particles)
        t_star = solver.series.times / scene.time_scale
        p_star = scene.pressure_star(solver.series[scene.probe_name(scene.pressure_probes[0])])
        noise = pressure_noise(t_star, p_star) if t_star.max() >= NOISE_SPAN[1] else math.nan
        clean &= failure is None and finite and deepest < scene.scheme.wall_layers()
        label = f"c0 = {sound_speed:g} sqrt(gH)"
        signals[f"{label}, noise {noise:.3f}"] = (t_star, p_star,
                                                  moving_average(t_star, p_star, 0.05))
        rows.append(f"{label}: {failure or 'ran to the end, none left the domain'}; "
                    f"deepest fluid centre beyond a wall face {max(deepest, 0.0):.2f} dx "
                    f"(at most {past_face} particles beyond a face at once); "
                    f"{'finite' if finite else 'NON-FINITE'}; P1 noise {noise:.3f} "
                    f"(std of p* minus its 0.05 low-pass over t* in "
                    f"[{NOISE_SPAN[0]:g}, {NOISE_SPAN[1]:g}])")
    reference = load_reference(BUCHNER_P1)
    figure = _figures().wall_pressures(
        _figure_path(out, "violent_impact"),
        f"dam break, H/dx = {resolution}: P1 at {scene.pressure_probes[0]:g} m "
        f"(thin: raw, thick: 0.05 low-pass)", signals, (reference[:, 0], reference[:, 1]))
    return StabilityResult(
        "violent_impact",
        f"dam break (H/dx = {resolution}) with c0 = "
        f"{' and '.join(f'{c:g}' for c in IMPACT_SOUND_SPEEDS)} sqrt(gH), to t* = "
        f"{t_end_star:g}: runs to the end; no fluid particle through a wall or the lid (its "
        f"centre past the wall's {scene.scheme.wall_layers()} dummy layers, sampled 80 times; "
        f"the deepest centre past a face reported); none out of the domain; nothing "
        f"non-finite; the P1 noise reported",
        bool(clean), "; ".join(rows), time.perf_counter() - started, _relative(figure, out))


#: the patch is held to be intact while no 2 dx cell in its middle is empty
PATCH_VOIDS_ALLOWED = 0
#: the centre pressure over t omega in [0, 0.1] within this share of the exact p0: the
#: exact value moves by about 0.1 % there (second order in t), the acoustic ringing
#: of the weakly compressible start by about 0.5 %
PATCH_PRESSURE_TOLERANCE = 0.01


def rotating_patch(quick: bool, out: Path) -> StabilityResult:
    """The rotating square (its built-in case, h/dx = 2) with delta-plus shifting, held
    to the criterion; and for comparison without shifting, with and without density
    diffusion, and at the dam break's h/dx = 1.5 with and without shifting."""
    resolution = 24 if quick else 100
    own = load_case("rotating-patch").scene.scheme.h_ratio
    # (diffusion, h/dx, shifting, held to the criterion)
    variants = [("antuono", own, "delta_plus", True), ("antuono", own, "off", False),
                ("off", own, "off", False), ("antuono", 1.5, "delta_plus", False),
                ("antuono", 1.5, "off", False)]
    rows, shapes, passed, started = [], {}, True, time.perf_counter()
    for diffusion, h_ratio, shifting, in_criterion in variants:
        case = load_case("rotating-patch", [f"scene.resolution={resolution}",
                                            f"scheme.diffusion=\"{diffusion}\"",
                                            f"scheme.h_ratio={h_ratio}",
                                            f"scheme.shifting=\"{shifting}\""])
        patch = case.scene
        solver = patch.solver(probe_interval=0.005 * patch.time_scale)
        first_void, failure = None, None
        try:
            for k in range(1, 41):
                solver.advance_to(k / 40 * patch.default_t_end)
                if first_void is None and \
                        patch.interior_voids(solver.particles) > PATCH_VOIDS_ALLOWED:
                    first_void = k / 40 * patch.t_end_omega
        except SimulationError as error:
            failure = str(error)
        omega_t = solver.series.times / patch.time_scale
        centre = float(np.mean(solver.series["p_centre"][omega_t <= 0.1]))
        late = float(np.mean(solver.series["p_centre"][omega_t >= omega_t[-1] - 0.2]))
        error = centre / patch.centre_pressure - 1.0
        kinetic = solver.series["kinetic_energy"]
        variant = f"shifting {shifting}, diffusion {diffusion}, h/dx = {h_ratio:g}"
        if in_criterion:
            passed &= (failure is None and first_void is None
                       and abs(error) <= PATCH_PRESSURE_TOLERANCE)
        rows.append(f"{variant}{'' if in_criterion else ' (for comparison)'}: "
                    f"{failure or 'ran to the end'}; centre pressure over t omega <= 0.1 "
                    f"{centre / patch.pressure_scale:.4f} (exact "
                    f"{patch.centre_pressure / patch.pressure_scale:.4f}, {100 * error:+.2f} %); "
                    f"first void at t omega = "
                    f"{'none' if first_void is None else f'{first_void:.2f}'}; kinetic energy "
                    f"at the end {kinetic[-1] / kinetic[0]:.4f} of its initial value; centre "
                    f"pressure over the last 0.2 of t omega {late / patch.pressure_scale:.4f}")
        shapes[f"shifting {shifting}, diffusion {diffusion}\nh/dx = {h_ratio:g}, t omega = "
               f"{omega_t[-1]:.2f}, voids "
               f"{patch.interior_voids(solver.particles)}"] = (solver.particles, patch.dx)
    figure = _figures().patch_shapes(
        _figure_path(out, "rotating_patch"), f"rotating square, L/dx = {resolution}",
        shapes, patch.pressure_scale, 0.18)
    return StabilityResult(
        "rotating_patch",
        f"rotating square (L/dx = {resolution}, h/dx = {own:g}, no gravity) to t omega = "
        f"{patch.t_end_omega:g}, with delta-plus shifting and Antuono diffusion: no "
        f"failure; no empty 2 dx cell within L/4 of the centre; the centre pressure over t omega <= 0.1 "
        f"within {100 * PATCH_PRESSURE_TOLERANCE:g} % of the exact "
        f"{patch.centre_pressure / patch.pressure_scale:.4f} rho omega^2 L^2",
        bool(passed), "; ".join(rows), time.perf_counter() - started, _relative(figure, out))


#: resolutions of the ladder, as multiples of each built-in case's own
LADDER_FACTORS = (0.5, 1.0, 2.0)
#: the cases the quick ladder runs, at a quarter and half their resolution and a tenth
#: of their duration (the full ladder runs every built-in case)
QUICK_LADDER = ("hydrostatic", "rotating-patch")


def resolution_ladder(name: str, quick: bool, out: Path) -> StabilityResult:
    """The built-in case ``name`` at 1/2, 1 and 2 times its resolution, to its end."""
    base = load_case(name).scene
    factors = (0.25, 0.5) if quick else LADDER_FACTORS
    rows, clean, started = [], True, time.perf_counter()
    for factor in factors:
        resolution = max(1, round(base.resolution * factor))
        scene = load_case(name, [f"scene.resolution={resolution}"]).scene
        t_end = scene.default_t_end * (0.1 if quick else 1.0)
        solver = scene.solver()
        try:
            solver.advance_to(t_end)
            outcome = (f"ran to t = {t_end:.4g} s, {solver.stats.steps} steps, "
                       f"{len(solver.particles.x)} particles")
        except SimulationError as error:
            outcome = f"stopped: {error}"
            clean = False
        finite = _finite(solver.particles)
        clean &= finite
        rows.append(f"resolution {resolution} (x{factor:g}): {outcome}"
                    f"{'' if finite else ' (NON-FINITE STATE)'} in {solver.stats.wall_seconds:.0f} s")
    return StabilityResult(
        f"ladder_{name}",
        f"the built-in case {name} at {', '.join(f'{f:g}' for f in factors)} times its "
        f"resolution {base.resolution}, to {'a tenth of ' if quick else ''}its end: every "
        f"run ends without a failure, with a finite state",
        bool(clean), "; ".join(rows), time.perf_counter() - started)


#: a scheme left without its stabilising terms, at the largest steps it accepts
UNSTABLE_SCHEME = ["scheme.diffusion=\"off\"", "scheme.alpha=0.0", "scheme.cfl=0.5",
                   "scheme.force_cfl=0.5"]


def unstable_on_purpose(quick: bool, out: Path) -> StabilityResult:
    """The dam break without density diffusion or artificial viscosity at CFL 0.5 and
    force CFL 0.5, run as `pysph-f run` runs it: it must stop with a typed error that
    names the time, step and particle, and keep its last good state as the final
    snapshot, with nothing non-finite on disk."""
    from ..io.run_directory import RunDirectory
    from ..run.driver import start_run

    case = load_case("dam-break", ["scene.resolution=20", *UNSTABLE_SCHEME])
    folder = out / "unstable_on_purpose"
    started = time.perf_counter()
    result = start_run(case, folder)
    directory = RunDirectory(folder)
    final = directory.snapshot(-1)
    finite = all(np.all(np.isfinite(final[name])) for name in ("x", "y", "u", "v", "rho", "p"))
    summary = directory.summary()
    passed = (result.failure is not None and finite and summary["status"] == result.status
              and final.time == summary["t"])
    return StabilityResult(
        "unstable_on_purpose",
        "the dam break (H/dx = 20) without density diffusion or artificial viscosity at CFL "
        "and force CFL 0.5: the run stops with a typed error naming time, step and particle; "
        "its last good state is the final snapshot, finite, at the summary's time",
        bool(passed),
        (f"{result.failure}; final snapshot at t = {final.time:.6g} s "
         f"({'finite' if finite else 'NON-FINITE'}), summary status {summary['status']!r}"
         if result.failure is not None else "the run did not fail"),
        time.perf_counter() - started)


def _cases() -> dict:
    cases = {
        "long_hydrostatic": long_hydrostatic,
        "perturbed_start_0.1": functools.partial(perturbed_start, 0.1),
        "perturbed_start_0.2": functools.partial(perturbed_start, 0.2),
        "cfl_sweep": cfl_sweep,
        "cfl_sweep_sloshing": cfl_sweep_sloshing,
        "violent_impact": violent_impact,
        "rotating_patch": rotating_patch,
    }
    for name in builtin_cases():
        cases[f"ladder_{name}"] = functools.partial(resolution_ladder, name)
    cases["unstable_on_purpose"] = unstable_on_purpose
    return cases


#: name -> function(quick, out) -> StabilityResult
CASES = _cases()


def run_stability(out: Path, quick: bool = False, only: list[str] | None = None,
               echo=print) -> list[StabilityResult]:
    """Run the cases (``only`` a subset), writing ``stability.csv`` and ``report.txt``
    under ``out`` as each finishes. A subset updates its rows of a report of the same
    kind (full or quick) already there and keeps the others."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    kept = _earlier_results(out, quick) if only else {}
    results = []
    for name in case_names(quick):
        if only and name not in only:
            continue
        result = CASES[name](quick, out)
        results.append(result)
        echo(f"{result.case}: {'PASS' if result.passed else 'FAIL'} ({result.wall_s:.0f} s): "
             f"{result.measured}")
        kept[result.case] = result
        _write(out, [kept[case] for case in case_names(quick) if case in kept], quick)
    return results


def _header(quick: bool) -> str:
    return f"# pysph-f stability{' --quick' if quick else ''}"


def _figures():
    """The suite's figures; imported when a case draws, so that the command line, which
    lists the cases, does not load matplotlib."""
    from ..post import stability_figures
    return stability_figures


def _earlier_results(out: Path, quick: bool) -> dict[str, StabilityResult]:
    """The results of an earlier report in ``out`` of the same kind, by case."""
    try:
        with open(out / "report.txt", encoding="utf-8") as file:
            if file.readline().rstrip("\n") != _header(quick):
                return {}
        with open(out / "stability.csv", newline="", encoding="utf-8") as file:
            rows = list(csv.DictReader(file))
        return {row["case"]: StabilityResult(row["case"], row["criterion"], row["passed"] == "True",
                                          row["measured"], float(row["wall_s"]),
                                          row.get("figure") or "")
                for row in rows if row.get("case") in CASES}
    except (OSError, KeyError, TypeError, ValueError, csv.Error):
        return {}  # none, or not one this suite wrote: start a new report


def _write(out: Path, results: list[StabilityResult], quick: bool) -> None:
    with open(out / "stability.csv", "w", newline="", encoding="utf-8") as file:
        writer = csv.writer(file)
        writer.writerow([field.name for field in dataclasses.fields(StabilityResult)])
        for result in results:
            writer.writerow([getattr(result, field.name) for field in
                             dataclasses.fields(StabilityResult)])
    lines = [_header(quick), ""]
    for result in results:
        lines += [f"{result.case}: {'PASS' if result.passed else 'FAIL'} "
                  f"({result.wall_s:.0f} s)", f"  criterion: {result.criterion}",
                  f"  measured: {result.measured}"]
        if result.figure:
            lines.append(f"  figure: {result.figure}")
    (out / "report.txt").write_text("\n".join(lines) + "\n", encoding="utf-8")


def all_names() -> list[str]:
    return list(CASES)


def case_names(quick: bool = False) -> list[str]:
    """The cases a run of the suite takes: all of them, or with ``quick`` all but the
    ladders of the costly cases."""
    return [name for name in CASES if not (quick and name.startswith("ladder_")
                                           and name[len("ladder_"):] not in QUICK_LADDER)]

