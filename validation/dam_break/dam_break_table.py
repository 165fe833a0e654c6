"""Issue 4's validation table from finished dam-break runs (`pysph-f run` folders).

    pysph-f run dam-break --set scene.resolution=80 --out runs/zhou80   # etc.
    pysph-f run martin-moyce --set scene.resolution=80 --out runs/mm80
    python validation/dam_break/dam_break_table.py runs/zhou40 runs/zhou80 runs/mm40 runs/mm80 ...

For each Zhou / Buchner run: P1 at every probe height against Buchner (2002), the
signal low-passed by a centred running mean over 0.05 in t sqrt(g/H): impact time
(first p / (rho g H) > 0.2) and its delay from the experiment's, mean absolute
difference over t sqrt(g/H) in [2.3, 6.5] and the low-passed peak; the energy
budget (largest excess of kinetic + potential + elastic over its initial value, and
the share dissipated by the end). For each Martin & Moyce run: the RMS relative
front difference against Koshizuka & Oka and Martin & Moyce Table 2 (Z <= 3.5).
For every run: particles, steps, wall time and particle-steps per second.
"""

from __future__ import annotations

import sys

import numpy as np

from pysph_f.io.reference import load_reference
from pysph_f.post.run_view import RunView
from pysph_f.scenes.dam_break import front_error, pressure_metrics

BUCHNER_P1 = "dambreak_pressure_buchner2002_P1_digitised_jaxsph.csv"
FRONTS = {"K&O": "dambreak_front_koshizuka_oka_1996.csv",
          "MM": "dambreak_front_MM1952_n2-2_a2.25in_table2.csv"}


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
    scene, probes, summary = run.scene, run.probes, run.directory.summary()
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


def main(argv=None) -> int:
    for path in (argv or sys.argv[1:]):
        print("\n".join(describe(path)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
