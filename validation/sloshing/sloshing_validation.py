"""Validation runs of the sloshing tank, and their report.

    python validation/sloshing/sloshing_validation.py                 # every run, then the report
    python validation/sloshing/sloshing_validation.py --only natural  # runs whose name starts so
    python validation/sloshing/sloshing_validation.py --report-only   # report from finished runs
    python validation/sloshing/sloshing_validation.py --quick [--out DIR]

Each run is a `pysph-f run` folder under --runs (default runs/sloshing_validation), so
its figures come from `pysph-f plot`; a finished run is not run again. The runs:

- natural_<L/dx>: free decay of a first-mode tilt of 0.01 L, h = 0.35 L, 6 periods, at
  L/dx = 50, 100, 200: the period and decay rate of the wall elevations (least-squares
  fit of a decaying cosine) against T1 of linear theory; which term took the energy
  (the budget's viscous and diffusive dissipation and the wall condition's work).
- natural_50_h<h/dx>, natural_100_h2.0, natural_50_tilt<a>: the same with h/dx = 1.5,
  2 and 3, and with tilts of 0.005 L and 0.02 L: how the period error depends on the
  number of neighbours, on dx at fixed h/dx, and on the amplitude.
- linear_<L/dx>: the built-in sloshing-linear case (A = 0.005 L, T = 1.3 T1, h = 0.35 L,
  10 periods from rest, two-period ramp) at L/dx = 50, 100, 200: RMS of the wall
  elevations against the linear modal solution and against linear plus second-order
  theory (pysph_f.theory.second_order_sloshing), over the steady linear amplitude, read from h
  and from the gauge's own value at rest; the antisymmetric part against the odd modes,
  the symmetric part against the even ones; the horizontal force against linear theory
  (RMS over RMS); the energy residual.
- linear_50_A<A>: the same with A = 0.0025 L and 0.01 L: the symmetric (second-order)
  part of the response grows with A, the linear error does not.
- linear_<L/dx>_h2.0: the same on h/dx = 2 (the linear case's scheme before
  2026-12-16) at L/dx = 50 and 100.
- second_<L/dx>: another tank, filling and period: L = 0.8 m, h = 0.2 L (below the
  critical depth, hard-spring), A = 0.005 L, T = 0.8 T1 (above resonance), 10 periods,
  at L/dx = 50, 100 and 200.
- violent_<L/dx>: the source paper's case (h = 0.35 L, A = 0.05 L, T = 0.945 T1) at
  L/dx = 50 and 100 for 30 periods and L/dx = 200 for 10 (and for 30: violent_200_30,
  the stress suite's ladder): failures, particles through a wall, the energy residual
  over the first 10 periods, run-up events at both walls.
- roll_90: the sloshing-roll case (SPHERIC Test 10 geometry, 4 degrees at T1).

The runs use the built-in cases' schemes (delta-SPH: h/dx = 2.5 without artificial
viscosity in the linear and free runs, h/dx = 2 with alpha = 0.01 in the violent and
rolling ones) and let the still water settle for 2 T1 first. Run costs (2 cores):
natural 200 ~65 min, linear 200 ~85 min, violent 200 ~60 min; the whole set about 5
hours. Timings in the report are from
these runs, on a machine that was doing other work too: benchmarks/sloshing_cost.py
measures the cost alone.

--quick makes one tiny run of the natural, linear, violent and roll families (h/dx 1.5
at L/dx = 18, one and a half or two periods from the unsettled lattice; seconds), anew,
in DIR/runs and writes their report to DIR/sloshing_validation.txt (default DIR
runs/validation/sloshing_validation): it shows that the script works, not how close the
runs are.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from pysph_f import set_threads
from pysph_f.cases import load_case, recorded_case
from pysph_f.core.particles import FLUID
from pysph_f.io.run_directory import RunDirectory
from pysph_f.metrics import sloshing as compare
from pysph_f.metrics.energy import energy_residual, fluid_energy
from pysph_f.metrics.signals import moving_average
from pysph_f.post.neighbours import pairs_within
from pysph_f.post.run_view import RunView
from pysph_f.post.sloshing import alternation, runup_events, wall_events
from pysph_f.progress import ProgressDisplay
from pysph_f.run import start_run

SECOND = ["scene.breadth=0.8", "scene.tank_height=0.8", "scene.filling=0.2",
          "scene.sway_amplitude=0.004", "scene.period_ratio=0.8"]

#: name -> (built-in case, overrides)
FREE_DECAY = ['scene.forcing="none"', "scene.initial_tilt=0.01", "scene.t_end_periods=6"]
RUNS = {
    # with the linear case's scheme (pure delta-SPH, alpha = 0, h/dx = 2.5)
    **{f"natural_{n}": ("sloshing-linear", [f"scene.resolution={n}", *FREE_DECAY])
       for n in (50, 100, 200)},
    # the period error at L/dx = 50 against h/dx and the tilt: a discretisation error of
    # the particles (it falls with more neighbours, not with dx at fixed h/dx)
    **{f"natural_{n}_h{ratio}": ("sloshing-linear", [f"scene.resolution={n}", *FREE_DECAY,
                                                     f"scheme.h_ratio={ratio}"])
       for n, ratio in ((50, "1.5"), (50, "2.0"), (50, "3.0"), (100, "2.0"))},
    **{f"natural_50_tilt{tilt}": ("sloshing-linear", ["scene.resolution=50", *FREE_DECAY,
                                                      f"scene.initial_tilt={tilt}"])
       for tilt in ("0.005", "0.02")},
    **{f"linear_{n}": ("sloshing-linear", [f"scene.resolution={n}"]) for n in (50, 100, 200)},
    # the second-order (symmetric) response against the sway amplitude
    **{f"linear_50_A{a}": ("sloshing-linear", ["scene.resolution=50",
                                               f"scene.sway_amplitude={a}"])
       for a in ("0.0025", "0.01")},
    # the scheme before h/dx = 2.5 (2026-12-16)
    **{f"linear_{n}_h2.0": ("sloshing-linear", [f"scene.resolution={n}", "scheme.h_ratio=2.0"])
       for n in (50, 100)},
    **{f"second_{n}": ("sloshing-linear", [f"scene.resolution={n}", *SECOND])
       for n in (50, 100, 200)},
    "violent_50": ("sloshing", ["scene.resolution=50", "scene.t_end_periods=30"]),
    "violent_100": ("sloshing", ["scene.resolution=100", "scene.t_end_periods=30"]),
    "violent_200": ("sloshing", ["scene.resolution=200", "scene.t_end_periods=10"]),
    # the stress suite's resolution ladder at 2x, all 30 periods (about 4 h on 2 cores)
    "violent_200_30": ("sloshing", ["scene.resolution=200", "scene.t_end_periods=30"]),
    "roll_90": ("sloshing-roll", []),
}
#: the quick mode's runs, one a branch of describe (which reads it from the name; second
#: shares linear's): h/dx 1.5 at the coarsest resolution it takes (two kernel supports
#: across the depth), from the unsettled lattice, two periods of the free and the linear
#: tank for their fits, one and a half of the violent and the rolling one
QUICK_SIZE = ["scheme.h_ratio=1.5", "scene.resolution=18", "scene.settle_periods=0",
              "output.figures=false"]
QUICK_RUNS = {
    "natural_18_h1.5": ("sloshing-linear", [*FREE_DECAY, *QUICK_SIZE, "scene.t_end_periods=2"]),
    "linear_18_h1.5": ("sloshing-linear", [*QUICK_SIZE, "scene.t_end_periods=2"]),
    "violent_18_h1.5": ("sloshing", [*QUICK_SIZE, "scene.t_end_periods=1.5"]),
    "roll_18_h1.5": ("sloshing-roll", [*QUICK_SIZE, "scene.t_end_periods=1.5"]),
}


def run_all(folder: Path, names: list[str], runs: dict = RUNS, again: bool = False) -> None:
    """Make the runs of names that folder does not hold finished (all of them, again)."""
    for name in names:
        directory = RunDirectory(folder / name)
        summary = directory.summary() if directory.summary_file.exists() else None
        if summary and summary["status"] == "ok" and not again:
            continue
        case_name, overrides = runs[name]
        case = load_case(case_name, overrides)
        print(f"{name}: {case.scene.name}, {len(case.scene.particles())} particles, "
              f"t_end {case.run.t_end:.4g} s", file=sys.stderr)
        start_run(case, directory.path, ProgressDisplay(name, case.run.t_end,
                                                        case.scene.time_scale))


def cost_line(run: RunView) -> str:
    summary = run.directory.summary()
    periods = summary["t"] / run.record.forcing_period
    share = (summary["body_motion_s"] + summary["probes_s"]) / summary["solver_wall_s"]
    return (f"  cost: {summary['n_fluid'] + summary['n_body']} particles, "
            f"{summary['steps']:,} steps, {summary['wall_s']:.0f} s wall "
            f"({summary['wall_s'] / periods:.1f} s per period), "
            f"{summary['particle_steps_per_s'] / 1e6:.2f} M particle-steps/s, "
            f"tank motion + probes {100 * share:.1f} % of the step loop")


def merged(snapshot, dx: float) -> int:
    """Fluid particles within dx / 10 of another: pairs the tensile instability merged."""
    fluid = snapshot["kind"] == FLUID
    x, y = snapshot["x"][fluid], snapshot["y"][fluid]
    pairs = pairs_within(x, y, x, y, 0.1 * dx)
    return int(np.unique(pairs.i[pairs.i != pairs.j]).size)


def penetration(run: RunView, scene) -> dict:
    """Fluid particles past the tank's wall surfaces over the run's snapshots: the most
    in one snapshot, the deepest (spacings), how many snapshots had any, and the most
    beyond the wall's particle layers (out of the tank); and the most merged particles.
    ``scene``: the run's, rebuilt from its recorded case (its wall_penetration)."""
    worst = {"inside_wall": 0, "deepest_dx": 0.0, "escaped": 0, "snapshots": 0,
             "of": len(run.times), "merged": 0}
    for index in range(len(run.times)):
        snapshot = run.directory.snapshot(index)
        found = scene.wall_penetration(snapshot["x"], snapshot["y"], snapshot["kind"],
                                       snapshot.time)
        found["merged"] = merged(snapshot, run.dx)
        worst["snapshots"] += found["inside_wall"] > 0
        for key in ("inside_wall", "deepest_dx", "escaped", "merged"):
            worst[key] = max(worst[key], found[key])
    return worst


def penetration_line(run: RunView, scene) -> str:
    found = penetration(run, scene)
    return (f"  fluid particles out of the tank (beyond the wall layers): {found['escaped']}; "
            f"past a wall surface: up to {found['inside_wall']} at once, in "
            f"{found['snapshots']} of {found['of']} snapshots, the deepest "
            f"{found['deepest_dx']:.2f} dx; merged (within dx/10 of another): up to "
            f"{found['merged']}")


def events_lines(run: RunView) -> list[str]:
    scene = run.record
    period = scene.forcing_period
    left, right, threshold = wall_events(run)
    # the linear response from rest beats at the difference of forcing and natural
    # frequency: period T T1 / |T1 - T|
    beat = scene.natural_period / abs(scene.natural_period - period)
    lines = [f"  breaking events (maxima of the elevation {scene.wall_probe_distance:.3g} m "
             f"from each wall above h + (H - h)/2 = {threshold:.3f} m, at least T/2 apart), "
             f"in periods: {alternation(left, right, period).describe()}; "
             f"linear theory's beat period {beat:.1f} T"]
    energy = fluid_energy(run.probes)
    peaks = runup_events(run.probes.times, moving_average(run.probes.times, energy, period),
                         -np.inf, 3.0 * period).times / period
    # the running mean is one-sided within T/2 of the ends
    peaks = peaks[(peaks > 1.0) & (peaks < run.probes.times[-1] / period - 1.0)]
    if len(peaks) > 1:
        lines.append(f"  the fluid's energy (running mean over T) peaks at t/T = "
                     f"{', '.join(f'{t:.1f}' for t in peaks)}: every "
                     f"{np.mean(np.diff(peaks)):.2f} T (maxima at least 3 T apart)")
    for wall, events in (("left", left), ("right", right)):
        pairs = ", ".join(f"{t / period:.2f}:{z:.2f}" for t, z in
                          zip(events.times, events.heights))
        lines.append(f"    {wall} (t/T:height m) {pairs}")
    return lines


def residual_share(probes, t_max: float | None = None) -> float:
    keep = np.ones(len(probes.times), dtype=bool) if t_max is None else probes.times <= t_max
    values = {name: probes[name][keep] for name in probes.names}
    residual = energy_residual(values)
    return float(np.max(np.abs(residual)) / np.max(np.abs(values["work"])))


def first_periods_error(scene, probes, periods: float) -> float:
    keep = probes.times <= periods * scene.forcing_period + 1e-9
    values = {name: probes[name][keep] for name in ("eta_left", "eta_right")}
    return compare.elevation_errors(scene.tank_theory(), probes.times[keep], values,
                                    order=2)["eta_left"]


def describe(folder: Path, name: str) -> list[str]:
    directory = folder / name
    if not (directory / "summary.json").exists():
        return [f"{name}: not run"]
    # the scene's own methods (tank_theory, wall_penetration) from the run's recorded case;
    # its record too, for a run from before runs kept one
    scene = recorded_case(directory).scene
    run = RunView(directory)
    if "scene_record" not in run.metadata:
        run = RunView(directory, record=scene.recorded_values())
    probes, summary = run.probes, run.directory.summary()
    lines = [f"{name}: L/dx = {scene.resolution}, h/dx = {scene.scheme.h_ratio:g}, "
             f"h/L = {scene.filling:g}, "
             f"T/T1 = {scene.forcing_period / scene.natural_period:.4g}, status "
             f"{summary['status']}, t = {summary['t'] / scene.forcing_period:.3g} periods",
             cost_line(run)]
    if name.startswith("natural"):
        decays = [compare.free_decay(probes.times, probes[wall], scene.depth,
                                     scene.natural_period) for wall in ("eta_left", "eta_right")]
        periods = decays[0]["periods_measured"]
        energy = fluid_energy(probes)
        # the mode's energy at rest: rho g a^2 L / 4 for a cos(pi x / L)
        mode = scene.scheme.rho0 * scene.gravity * scene.initial_tilt**2 * scene.breadth / 4
        lost = (energy[0] - energy[-1]) / mode / periods
        lines += [f"  period (fit of a decaying cosine, left / right wall) "
                  f"{decays[0]['period']:.5f} / {decays[1]['period']:.5f} s over "
                  f"{periods:.1f} periods, T1 = {decays[0]['natural_period']:.5f} s: "
                  f"{100 * decays[0]['period_error']:+.3f} / "
                  f"{100 * decays[1]['period_error']:+.3f} %",
                  f"  amplitude lost per period {100 * decays[0]['damping_per_period']:.2f} / "
                  f"{100 * decays[1]['damping_per_period']:.2f} %; the fluid's energy fell by "
                  f"{100 * lost:.2f} % of the mode's per period: artificial viscosity took "
                  f"{probes['viscous_dissipation'][-1]:.4g} J/m, density diffusion "
                  f"{probes['diffusive_dissipation'][-1]:.4g} J/m, the wall condition did "
                  f"{probes['wall_work'][-1]:+.4g} J/m (mode energy {mode:.4g} J/m)"]
    elif name.startswith(("linear", "second")):
        walls = {wall: probes[wall] for wall in ("eta_left", "eta_right")}
        theory = scene.tank_theory()
        errors = {(order, zeroed): compare.elevation_errors(theory, probes.times, walls, order,
                                                            zeroed)
                  for order in (1, 2) for zeroed in (False, True)}
        amplitudes = theory.steady_amplitudes()
        force = compare.force_error(theory, probes.times, probes["force_x"])
        odd = compare.antisymmetric_error(theory, probes.times, walls)
        even = [compare.symmetric_error(theory, probes.times, walls, zeroed)
                for zeroed in (False, True)]
        symmetric = 0.5 * (probes["eta_left"] + probes["eta_right"]) - scene.depth

        def pair(key):
            return f"left {errors[key]['eta_left']:.4f}, right {errors[key]['eta_right']:.4f}"

        lines += [f"  steady linear amplitude {amplitudes['eta_left'] * 1e3:.3f} mm at the "
                  f"probes; RMS difference / amplitude against linear theory: {pair((1, False))}"
                  f"; their antisymmetric part {odd:.4f} (the symmetric part reaches "
                  f"{np.max(np.abs(symmetric)) / amplitudes['eta_left']:.3f} of the amplitude)",
                  f"  against second-order theory: {pair((2, False))}; its symmetric part "
                  f"against the even modes {even[0]:.4f}",
                  f"  gauges zeroed at t = 0 (settled level {1e3 * symmetric[0]:+.3f} mm = "
                  f"{symmetric[0] / scene.dx:+.3f} dx): linear {pair((1, True))}; second "
                  f"order {pair((2, True))}; symmetric part {even[1]:.4f}",
                  f"  first 4 periods, against second-order theory: RMS difference / "
                  f"amplitude left "
                  f"{first_periods_error(scene, probes, 4):.4f}",
                  f"  horizontal force: RMS difference / RMS of linear theory {force:.4f} "
                  f"(second-order theory adds none)",
                  f"  energy residual max|R| / max|W| = {residual_share(probes):.4f}"]
    elif name.startswith("violent"):
        ten = 10 * scene.forcing_period + 1e-9
        lines += [penetration_line(run, scene), *events_lines(run),
                  f"  energy residual max|R| / max|W|: {residual_share(probes, ten):.4f} over "
                  f"the first 10 periods, {residual_share(probes):.4f} over the run"]
    elif name.startswith("roll"):
        theta = np.degrees(probes["body_theta"])
        lines += [f"  roll {theta.min():.3f} .. {theta.max():.3f} degrees",
                  penetration_line(run, scene),
                  f"  energy residual max|R| / max|W| = {residual_share(probes):.4f}"]
    return lines


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", type=Path, default=Path("runs/sloshing_validation"))
    parser.add_argument("--only", nargs="*", default=[], help="run-name prefixes")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--report-only", action="store_true")
    parser.add_argument("--report", type=Path,
                        default=Path(__file__).parent / "reference_output"
                        / "sloshing_validation.txt")
    parser.add_argument("--quick", action="store_true",
                        help="one tiny run a family (seconds), then the report")
    parser.add_argument("--out", type=Path, default=None,
                        help="folder for the runs (DIR/runs) and the report, instead of --runs "
                             "and --report (quick: default runs/validation/sloshing_validation)")
    args = parser.parse_args(argv)
    runs = RUNS
    if args.quick:
        runs, args.threads = QUICK_RUNS, 1
        args.out = args.out or Path("runs/validation/sloshing_validation")
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
        args.runs, args.report = args.out / "runs", args.out / "sloshing_validation.txt"
    names = [name for name in runs if not args.only or name.startswith(tuple(args.only))]
    set_threads(args.threads)
    if not args.report_only:
        run_all(args.runs, names, runs, again=args.quick)
    lines = ["# Sloshing validation (validation/sloshing/sloshing_validation.py)", ""]
    for name in runs:
        lines += describe(args.runs, name)
    text = "\n".join(lines) + "\n"
    print(text)
    if not args.only:
        args.report.write_text(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
