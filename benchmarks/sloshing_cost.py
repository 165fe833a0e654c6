"""Cost of the sloshing tank (issue 10): wall time per forcing period, particle-steps per
second, and the share of the step loop spent on moving the tank and on the probes.

    python benchmarks/sloshing_cost.py [--resolutions 100 200] [--periods 1] [--threads 2]

For each L/dx the built-in `sloshing` case (the source paper's violent case, pure
delta-SPH at h/dx = 2) runs from its settled start for --periods forcing periods past
its one-period ramp: first with its 26 probes, then with none (the same steps, as
an A/B of what the probes cost, alternated so that machine noise falls on both). The
core times placing the tank's particles (move_bodies, twice per step) and the probes
with the energy budget (sampling every T/200, and the budget's loads and rates every
step) inside the loop. The settling (2 T1 in the tank at rest) is not timed.
"""

from __future__ import annotations

import argparse
import sys

from pysph_f import Solver, set_threads
from pysph_f.cases import load_case


def timed_run(scene, particles, with_probes: bool, t_start: float, t_end: float) -> dict:
    solver = Solver(particles.copy(), scene.scheme, scene.dx, scene.c0, scene.domain(),
                    gravity=(0.0, -scene.gravity), motion=scene.motion(),
                    probes=scene.probes() if with_probes else [],
                    probe_interval=scene.default_probe_interval if with_probes else 0.0)
    solver.advance_to(t_start)           # through the ramp, untimed
    before = solver.stats.wall_seconds, solver.stats.steps, solver.stats.motion_seconds, \
        solver.stats.probe_seconds, solver.stats.sort_seconds, solver.stats.particle_steps
    solver.advance_to(t_end)
    stats = solver.stats
    wall = stats.wall_seconds - before[0]
    return {"wall_s": wall, "steps": stats.steps - before[1],
            "motion_s": stats.motion_seconds - before[2],
            "probe_s": stats.probe_seconds - before[3],
            "sort_s": stats.sort_seconds - before[4],
            "particle_steps_per_s": (stats.particle_steps - before[5]) / wall,
            "n": len(particles)}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--resolutions", type=int, nargs="+", default=[100, 200])
    parser.add_argument("--periods", type=float, default=1.0)
    parser.add_argument("--threads", type=int, default=2)
    args = parser.parse_args(argv)
    set_threads(args.threads)
    print(f"# sloshing cost, {args.threads} threads, {args.periods:g} period(s) after the ramp")
    print(f"{'L/dx':>5} {'particles':>9} {'steps/T':>8} {'s/T':>8} {'s/T bare':>9} "
          f"{'Mpart-steps/s':>13} {'motion %':>9} {'probes %':>9} {'sort %':>7} "
          f"{'probes A/B':>10}")
    for resolution in args.resolutions:
        case = load_case("sloshing", [f"scene.resolution={resolution}"])
        scene = case.scene
        particles = scene.initial_particles()
        period = scene.forcing_period
        start = scene.ramp_periods * period
        end = start + args.periods * period
        full = timed_run(scene, particles, True, start, end)
        bare = timed_run(scene, particles, False, start, end)
        per_period = full["wall_s"] / args.periods
        print(f"{resolution:>5} {full['n']:>9} {full['steps'] / args.periods:>8.0f} "
              f"{per_period:>8.1f} {bare['wall_s'] / args.periods:>9.1f} "
              f"{full['particle_steps_per_s'] / 1e6:>13.2f} "
              f"{100 * full['motion_s'] / full['wall_s']:>9.2f} "
              f"{100 * full['probe_s'] / full['wall_s']:>9.2f} "
              f"{100 * full['sort_s'] / full['wall_s']:>7.1f} "
              f"{full['wall_s'] / bare['wall_s']:>10.3f}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
