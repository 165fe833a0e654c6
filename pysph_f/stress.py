"""The stress suite (issue 11): runs that push the scheme where it may fail, each with
its criterion stated, and a report of what each gave.

    pysph-f stress [--quick] [--only NAME ...] [--out DIR]

Built so far:

- ``long_hydrostatic``: still water to t sqrt(g/H) = 200: the kinetic energy bounded
  and not growing, no void, no particle through a wall, the free surface flat.
- ``perturbed_start_0.1``, ``perturbed_start_0.2``: the still-water lattice moved at
  random by up to 0.1 and 0.2 dx: it settles back.
- ``cfl_sweep``: the dam break at CFL 0.1 to the validated bound 0.5, with and without
  density diffusion: the largest stable CFL of each, and every unstable run stopped by
  a typed error with a finite last state (never NaN).
- ``cfl_sweep_sloshing``: the same on the source paper's violent sloshing case.
- ``unstable_on_purpose``: the dam break stripped of its stabilising terms at the
  largest steps the scheme accepts, run as ``pysph-f run`` runs it: the error's message
  and the last good state it saved.

Not yet built (issue 11): the violent impact at c0 = 10 and 20 sqrt(gH), the rotating
square patch, the resolution ladder of the built-in cases.

``--quick`` runs each case small and short (a minute in all), for the tests.
"""

from __future__ import annotations

import csv
import dataclasses
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .errors import SimulationError
from .scenes import DamBreak, HydrostaticTank

#: kinetic energy of still water over M g H that counts as bounded: an RMS speed of
#: 0.014 sqrt(gH), ten times the spurious speeds of the hydrostatic validation
STILL_KINETIC_BOUND = 1e-4
#: a perturbed lattice has settled when its kinetic energy is below this share of its peak
SETTLED_SHARE = 0.1
#: CFL numbers of the sweep, up to the bound the scheme accepts
CFL_VALUES = (0.1, 0.2, 0.25, 0.3, 0.4, 0.5)


@dataclass
class StressResult:
    case: str
    criterion: str
    passed: bool
    measured: str
    wall_s: float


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


def long_hydrostatic(quick: bool) -> StressResult:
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
    return StressResult(
        "long_hydrostatic",
        f"still water, H/dx = {tank.resolution}, to t* = {t_end_star:g}: KE / (M g H) below "
        f"{STILL_KINETIC_BOUND:g} and its mean over the last quarter at most twice that over "
        f"the second; no void (empty 2 dx cell in the bulk); no particle in a wall; every "
        f"surface column within 0.5 dx of their median",
        bool(passed),
        f"KE / (M g H) max {kinetic.max():.3g}, second quarter {kinetic[10:20].mean():.3g}, "
        f"last {kinetic[30:].mean():.3g}; voids {worst['voids']}; in walls "
        f"{worst['in_walls']}; surface within {worst['flatness']:.2f} dx",
        solver.stats.wall_seconds)


def perturbed_start(amplitude: float, quick: bool) -> StressResult:
    t_end_star = 5.0 if quick else 20.0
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
    try:
        for k in range(1, 41):
            solver.advance_to(k / 40 * t_end_star * tank.time_scale)
            kinetic.append(_kinetic(solver.particles))
            in_walls = max(in_walls, tank.particles_in_walls(solver.particles))
    except SimulationError as error:
        failure = str(error)
    kinetic = np.array(kinetic or [np.nan])
    settled = failure is None and kinetic[-1] < SETTLED_SHARE * kinetic.max()
    speed = tank.max_speed(solver.particles)
    return StressResult(
        f"perturbed_start_{amplitude:g}",
        f"still-water lattice (H/dx = {tank.resolution}) moved at random by up to "
        f"{amplitude:g} dx, to t* = {t_end_star:g}: no failure, no particle in a wall, the "
        f"kinetic energy at the end below {SETTLED_SHARE:g} of its peak",
        bool(settled and in_walls == 0),
        (failure or f"KE at the end {kinetic[-1] / kinetic.max():.3g} of its peak (at t* = "
                    f"{(np.argmax(kinetic) + 1) / 40 * t_end_star:.2g}); max |u| / sqrt(gH) "
                    f"at the end {speed:.3g}; in walls {in_walls}"),
        solver.stats.wall_seconds)


def _sweep(name: str, describe: str, base, values) -> StressResult:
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
                finite = all(np.all(np.isfinite(getattr(solver.particles, field)))
                             for field in ("x", "y", "u", "v", "rho", "p"))
                clean &= finite
                outcome = f"stopped: {error.cause}{'' if finite else ' (NON-FINITE STATE)'}"
            rows.append(f"{diffusion} CFL {cfl:g}: {outcome}")
    summary = ", ".join(f"{form} {largest.get(form, 'none')}" for form in ("antuono", "off"))
    return StressResult(
        name, f"{describe}, CFL {', '.join(f'{v:g}' for v in values)} with Antuono diffusion "
              f"and without: every run stable or stopped by a typed error with a finite last "
              f"state", bool(clean), f"largest stable CFL: {summary}; " + "; ".join(rows),
        time.perf_counter() - started)


def cfl_sweep(quick: bool) -> StressResult:
    resolution, t_end_star = (10, 2.0) if quick else (20, 8.0)
    return _sweep("cfl_sweep", f"dam break, H/dx = {resolution}, to t* = {t_end_star:g}",
                  DamBreak(resolution=resolution, t_end_star=t_end_star),
                  CFL_VALUES[::2] if quick else CFL_VALUES)


def cfl_sweep_sloshing(quick: bool) -> StressResult:
    """The source paper's violent sloshing case with its own scheme (h/dx = 2,
    alpha = 0.01), the still water settled first."""
    from .cases import load_case

    resolution, periods = (24, 1.0) if quick else (50, 3.0)
    base = load_case("sloshing", [f"scene.resolution={resolution}",
                                  f"scene.t_end_periods={periods}"]).scene
    return _sweep("cfl_sweep_sloshing",
                  f"violent sloshing (A = 0.05 L, T = 0.945 T1), L/dx = {resolution}, "
                  f"{periods:g} periods", base, CFL_VALUES[::2] if quick else CFL_VALUES)


#: a scheme left without its stabilising terms, at the largest steps it accepts
UNSTABLE_SCHEME = ["scheme.diffusion=\"off\"", "scheme.alpha=0.0", "scheme.cfl=0.5",
                   "scheme.force_cfl=0.5"]


def unstable_on_purpose(quick: bool, out: Path) -> StressResult:
    """The dam break without density diffusion or artificial viscosity at CFL 0.5 and
    force CFL 0.5, run as `pysph-f run` runs it: it must stop with a typed error that
    names the time, step and particle, and keep its last good state as the final
    snapshot, with nothing non-finite on disk."""
    from .cases import load_case
    from .io.run_directory import RunDirectory
    from .run import start_run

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
    return StressResult(
        "unstable_on_purpose",
        "the dam break (H/dx = 20) without density diffusion or artificial viscosity at CFL "
        "and force CFL 0.5: the run stops with a typed error naming time, step and particle; "
        "its last good state is the final snapshot, finite, at the summary's time",
        bool(passed),
        (f"{result.failure}; final snapshot at t = {final.time:.6g} s "
         f"({'finite' if finite else 'NON-FINITE'}), summary status {summary['status']!r}"
         if result.failure is not None else "the run did not fail"),
        time.perf_counter() - started)


CASES = {
    "long_hydrostatic": long_hydrostatic,
    "perturbed_start_0.1": lambda quick: perturbed_start(0.1, quick),
    "perturbed_start_0.2": lambda quick: perturbed_start(0.2, quick),
    "cfl_sweep": cfl_sweep,
    "cfl_sweep_sloshing": cfl_sweep_sloshing,
    "unstable_on_purpose": unstable_on_purpose,
}
#: the cases that write run folders of their own under the stress folder
WRITES_RUNS = {"unstable_on_purpose"}


def run_stress(out: Path, quick: bool = False, only: list[str] | None = None,
               echo=print) -> list[StressResult]:
    """Run the cases (``only`` a subset), writing ``stress.csv`` and ``report.txt``
    under ``out`` as each finishes."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    results = []
    for name, case in CASES.items():
        if only and name not in only:
            continue
        result = case(quick, out) if name in WRITES_RUNS else case(quick)
        results.append(result)
        echo(f"{result.case}: {'PASS' if result.passed else 'FAIL'} ({result.wall_s:.0f} s): "
             f"{result.measured}")
        _write(out, results, quick)
    return results


def _write(out: Path, results: list[StressResult], quick: bool) -> None:
    with open(out / "stress.csv", "w", newline="", encoding="utf-8") as file:
        writer = csv.writer(file)
        writer.writerow([field.name for field in dataclasses.fields(StressResult)])
        for result in results:
            writer.writerow([getattr(result, field.name) for field in
                             dataclasses.fields(StressResult)])
    lines = [f"# pysph-f stress{' --quick' if quick else ''}", ""]
    for result in results:
        lines += [f"{result.case}: {'PASS' if result.passed else 'FAIL'} "
                  f"({result.wall_s:.0f} s)", f"  criterion: {result.criterion}",
                  f"  measured: {result.measured}"]
    (out / "report.txt").write_text("\n".join(lines) + "\n", encoding="utf-8")


def all_names() -> list[str]:
    return list(CASES)

