"""The dam break's validation table from finished dam-break runs (`pysph-f run` folders).

    pysph-f run dam-break --set scene.resolution=80 --out runs/zhou80   # etc.
    pysph-f run martin-moyce --set scene.resolution=80 --out runs/mm80
    python validation/dam_break/dam_break_table.py runs/zhou40 runs/zhou80 runs/mm40 runs/mm80 ...
    python validation/dam_break/dam_break_table.py --quick [--out DIR]

For each Zhou / Buchner run: P1 at every probe height against Buchner (2002), the
signal low-passed by a centred running mean over 0.05 in t sqrt(g/H): impact time
(first p / (rho g H) > 0.2) and its delay from the experiment's, mean absolute
difference over t sqrt(g/H) in [2.3, 6.5] and the low-passed peak; the energy
budget (largest excess of kinetic + potential + elastic over its initial value, and
the share dissipated by the end). For each Martin & Moyce run: the RMS relative
front difference against Koshizuka & Oka and Martin & Moyce Table 2 (Z <= 3.5).
For every run: particles, steps, wall time and particle-steps per second. The table
goes to stdout, and with --out to DIR/dam_break_table.txt as well.

--quick first makes two tiny runs, dam-break at H/dx = 10 to t sqrt(g/H) = 6.6 and
martin-moyce at H/dx = 12 (seconds), in DIR/runs (default DIR
runs/validation/dam_break_table), and tabulates them: it shows that the script works,
not how close the runs are.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from pysph_f import set_threads
from pysph_f.cases import load_case, recorded_case
from pysph_f.io.reference import load_reference
from pysph_f.metrics.dam_break import front_error, pressure_metrics
from pysph_f.post.run_view import RunView
from pysph_f.run import start_run

BUCHNER_P1 = "dambreak_pressure_buchner2002_P1_digitised_jaxsph.csv"
FRONTS = {"K&O": "dambreak_front_koshizuka_oka_1996.csv",
          "MM": "dambreak_front_MM1952_n2-2_a2.25in_table2.csv"}
#: the quick mode's runs: folder name -> (built-in case, overrides); few snapshots, no
#: figures, since the table reads the probes alone
QUICK_RUNS = {"zhou10": ("dam-break", ["scene.resolution=10", "scene.t_end_star=6.6"]),
              "mm12": ("martin-moyce", ["scene.resolution=12"])}
QUICK_OUTPUT = ["output.interval=0.5", "output.figures=false"]


def energy_budget(scene, probes) -> tuple[float, float]:
    """Largest relative excess of the total over its initial value, and the energy lost
    by the end as a share of what the collapse can release: the initial total less
    the potential energy of the same water at rest, level across the tank."""
    total = probes["kinetic_energy"] + probes["potential_energy"] + probes["elastic_energy"]
    rest_depth = scene.column_height * scene.column_length / scene.tank_length
    rho_g = scene.scheme.rho0 * scene.gravity
    at_rest = 0.5 * rho_g * scene.tank_length * rest_depth**2
    return float(np.max(total) / total[0] - 1.0), float((total[0] - total[-1])
                                                         / (total[0] - at_rest))


def describe(path: str) -> list[str]:
    run = RunView(path)
    # the scene's own methods (front_series, pressure_star) from the run's recorded case
    scene = recorded_case(path).scene
    probes, summary = run.probes, run.directory.summary()
    lines = [f"{path}: {scene.name}, H/dx = {scene.resolution}, {summary['n_fluid']} fluid + "
             f"{summary['n_wall']} wall particles, {summary['steps']:,} steps to "
             f"t = {summary['t']:.4g} s, {summary['wall_s']:.0f} s wall on "
             f"{summary['threads']} thread(s), {summary['particle_steps_per_s'] / 1e6:.2f} M "
             f"particle-steps/s, status {summary['status']}"]
    excess, dissipated = energy_budget(scene, probes)
    lines.append(f"  energy: largest excess over the initial total {excess:+.4%}; lost by "
                 f"t = {summary['t']:.3g} s: {dissipated:.1%} of the releasable energy")
    if scene.name == "martin-moyce":
        T, Z = scene.front_series(probes.times, probes["front"])
        errors = ", ".join(f"{label} {front_error(T, Z, load_reference(name)):.3f}"
                           for label, name in FRONTS.items())
        lines.append(f"  front RMS relative difference (Z <= 3.5): {errors}")
        return lines
    reference = load_reference(BUCHNER_P1)
    t_star = probes.times / scene.time_scale
    for y in scene.pressure_probes:
        m = pressure_metrics(t_star, scene.pressure_star(probes[scene.probe_name(y)]), reference)
        lines.append(f"  P1 at y = {y:.3f} m ({y / scene.column_height:.3f} H): impact "
                     f"{m['impact_time']:.3f} (experiment {m['impact_time_reference']:.3f}, "
                     f"delay {m['impact_delay']:+.3f}), mean |difference| over [2.3, 6.5] "
                     f"{m['mean_abs_difference']:.3f}, low-passed peak {m['peak']:.2f}")
    return lines


def quick_runs(folder: Path) -> list[str]:
    """Make the quick mode's runs in folder; their paths."""
    paths = []
    for name, (case_name, overrides) in QUICK_RUNS.items():
        path = folder / name
        start_run(load_case(case_name, overrides + QUICK_OUTPUT), path)
        paths.append(str(path))
    return paths


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="*", help="finished dam-break or martin-moyce run folders")
    parser.add_argument("--out", type=Path, default=None,
                        help="folder for the table (quick: default "
                             "runs/validation/dam_break_table, its runs in DIR/runs)")
    parser.add_argument("--quick", action="store_true",
                        help="make two tiny runs (seconds) and tabulate them")
    parser.add_argument("--threads", type=int, default=1, help="for the quick runs")
    args = parser.parse_args(argv)
    if args.quick:
        args.out = args.out or Path("runs/validation/dam_break_table")
        set_threads(args.threads)
        args.runs = args.runs + quick_runs(args.out / "runs")
    if not args.runs:
        parser.error("give run folders, or --quick")
    lines = []
    for path in args.runs:
        described = describe(path)
        print("\n".join(described))
        lines += described
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / "dam_break_table.txt").write_text("\n".join(lines) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
