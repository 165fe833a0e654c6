"""Cost of the core's passes against N and threads (issues 2 and 5).

For a still-water tank of N fluid particles (with its wall layers), times inside
Fortran: binning into the cell list (the neighbour rebuild proper), the full cell
sort (binning plus reordering every particle array), one full rate evaluation of the default
scheme, and the floor loop (distance and kernel gradient only over the same pairs);
then a few whole time steps of the same tank (particle-steps per second). Binning is
timed on particles already in cell order, as every step after the first sees them.
Reports seconds per particle per pass, the spread of that cost across N, the
2-thread speed-up, and the rate evaluation as a multiple of the floor. The passes are
timed with the solver's cells (half the search radius wide, a 5 x 5 stencil) and, in
the same run, with cells one search radius wide (3 x 3, the layout before 2026-12-16),
so that the gain of the finer cells is measured under the same machine noise.

    python benchmarks/core_passes.py [--sizes 1e4 1e5 1e6] [--repeat 20] [--csv FILE]
"""

from __future__ import annotations

import argparse
import csv
import math
import statistics
import sys

from pysph_f import _core, set_threads, threads
from pysph_f.core.scheme import Scheme
from pysph_f.scenes import HydrostaticTank


def tank_with(n_fluid: int, scheme: Scheme) -> HydrostaticTank:
    """A tank of width 2H holding about n_fluid particles (2 resolution^2)."""
    resolution = max(8, int(round(math.sqrt(n_fluid / 2.0))))
    return HydrostaticTank(depth=1.0, width=2.0, resolution=resolution, scheme=scheme)


SOLVER_SUBDIVISION = 2     # the core's DEFAULT_SUBDIVISION


def time_tank(tank: HydrostaticTank, repeat: int, subdivision: int = SOLVER_SUBDIVISION,
              blocks: int = 5) -> dict:
    """Seconds per call of each pass: the median over `blocks` calls of the core's
    timer, each averaging `repeat` calls, so that a burst of noise from a neighbour
    on a shared machine moves one block, not the result."""
    solver = tank.solver()
    ps = solver.particles
    state_real, state_int, int_options, real_options = solver.core_arrays()
    samples = []
    for _ in range(blocks):
        seconds, status = _core.time_passes(state_real, state_int, int_options, real_options,
                                            subdivision, repeat)
        if status != 0:
            raise RuntimeError(f"time_passes failed with status {status}")
        samples.append(tuple(seconds))
    bin_s, sort_s, rates_s, floor_s = (statistics.median(column) for column in zip(*samples))
    return dict(n=len(ps), n_fluid=ps.n_fluid, bin_s=bin_s, sort_s=sort_s, rates_s=rates_s,
                floor_s=floor_s)


# the rate evaluation of each scheme form against the same floor, with the number of
# pair passes over the fluid it needs: the Antuono form (the default) needs the
# renormalised density gradient of every neighbour before its main pass
SCHEME_FORMS = {
    "default (AV + Antuono)": (Scheme(), 2),
    "AV + Molteni": (Scheme(diffusion="molteni"), 1),
    "AV only (as PySPH's WCSPH)": (Scheme(alpha=0.1, diffusion="off"), 1),
    "no AV, no diffusion": (Scheme(alpha=0.0, diffusion="off"), 1),
}


def time_steps(tank: HydrostaticTank, n_steps: int, blocks: int = 3) -> dict:
    """Seconds per time step of the whole step loop (sort, two rate evaluations,
    predictor, corrector, checks), and per sort of its binning and of the whole sort
    as timed inside the loop: the medians over `blocks` runs of about n_steps steps of
    the tank. A call to advance_to sorts once per step and once more before it returns."""
    samples = []
    for _ in range(blocks):
        solver = tank.solver()
        dt = tank.scheme.cfl * solver.h / tank.c0
        solver.advance_to(n_steps * dt)
        stats = solver.stats
        sorts = stats.steps + 1
        samples.append((stats.wall_seconds / stats.steps, stats.binning_seconds / sorts,
                        stats.sort_seconds / sorts))
    step_s, binning_s, sort_s = (statistics.median(column) for column in zip(*samples))
    return dict(step_s=step_s, loop_bin_s=binning_s, loop_sort_s=sort_s)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=float, nargs="+", default=[1e4, 1e5, 1e6])
    parser.add_argument("--repeat", type=int, default=20)
    parser.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--csv", default=None)
    parser.add_argument("--forms-size", type=float, default=1e5,
                        help="N of the rates-against-floor table per scheme form (0: skip)")
    args = parser.parse_args(argv)
    scheme = Scheme()
    rows = []
    original_threads = threads()
    for size in args.sizes:
        tank = tank_with(int(size), scheme)
        # fewer repeats for big N, same total work (split into blocks by time_tank)
        repeat = max(1, int(args.repeat * 1e4 / size / 5))
        for n_threads in args.threads:
            set_threads(n_threads)
            row = time_tank(tank, repeat)
            coarse = time_tank(tank, repeat, subdivision=1)
            row.update(threads=n_threads, repeat=repeat,
                       **time_steps(tank, max(10, repeat // 2)),
                       **{f"{key}_3x3": coarse[key]
                          for key in ("bin_s", "sort_s", "rates_s", "floor_s")})
            rows.append(row)
            print(f"N={row['n']:>8d} fluid={row['n_fluid']:>8d} threads={n_threads} "
                  f"bin {row['bin_s'] / row['n'] * 1e9:6.1f}  "
                  f"sort {row['sort_s'] / row['n'] * 1e9:6.1f} ns/particle  "
                  f"rates {row['rates_s'] / row['n_fluid'] * 1e9:7.1f} ns/fluid particle  "
                  f"floor {row['floor_s'] / row['n_fluid'] * 1e9:7.1f}  "
                  f"rates/floor {row['rates_s'] / row['floor_s']:.2f}  "
                  f"step {row['step_s'] / row['n'] * 1e9:6.0f} ns/particle "
                  f"({row['n'] / row['step_s'] / 1e6:.2f} M particle-steps/s)", flush=True)
            print(f"{'':>34s}in the step loop: bin {row['loop_bin_s'] / row['n'] * 1e9:6.1f}  "
                  f"sort {row['loop_sort_s'] / row['n'] * 1e9:6.1f} ns/particle", flush=True)
            print(f"{'':>34s}3x3 cells: bin {row['bin_s_3x3'] / row['n'] * 1e9:6.1f}  "
                  f"sort {row['sort_s_3x3'] / row['n'] * 1e9:6.1f} ns/particle  "
                  f"rates {row['rates_s_3x3'] / row['n_fluid'] * 1e9:7.1f} ns/fluid particle  "
                  f"floor {row['floor_s_3x3'] / row['n_fluid'] * 1e9:7.1f}  "
                  f"rates 3x3 / 5x5 {row['rates_s_3x3'] / row['rates_s']:.2f}", flush=True)
    set_threads(original_threads)

    print("\nsummary")
    for n_threads in args.threads:
        mine = [r for r in rows if r["threads"] == n_threads]
        bin_cost = [r["bin_s"] / r["n"] for r in mine]
        sort_cost = [r["sort_s"] / r["n"] for r in mine]
        rate_cost = [r["rates_s"] / r["n_fluid"] for r in mine]
        step_cost = [r["step_s"] / r["n"] for r in mine]
        loop_bin_cost = [r["loop_bin_s"] / r["n"] for r in mine]
        loop_sort_cost = [r["loop_sort_s"] / r["n"] for r in mine]
        print(f"  threads={n_threads}: cost per particle, largest over smallest across N: "
              f"binning {max(bin_cost) / min(bin_cost):.2f}x, "
              f"sort {max(sort_cost) / min(sort_cost):.2f}x,"
              f" rates {max(rate_cost) / min(rate_cost):.2f}x, "
              f"particle-step {max(step_cost) / min(step_cost):.2f}x; in the step loop: "
              f"binning {max(loop_bin_cost) / min(loop_bin_cost):.2f}x, "
              f"sort {max(loop_sort_cost) / min(loop_sort_cost):.2f}x")
    for size in sorted({r["n"] for r in rows}):
        by_threads = {r["threads"]: r for r in rows if r["n"] == size}
        if 1 in by_threads and 2 in by_threads:
            speedup = by_threads[1]["rates_s"] / by_threads[2]["rates_s"]
            step_speedup = by_threads[1]["step_s"] / by_threads[2]["step_s"]
            print(f"  N={size}: rates speed-up 2 threads / 1 thread = {speedup:.2f} "
                  f"(efficiency {speedup / 2:.0%}); whole step {step_speedup:.2f} "
                  f"(efficiency {step_speedup / 2:.0%}); sort speed-up "
                  f"{by_threads[1]['sort_s'] / by_threads[2]['sort_s']:.2f}")
    if args.forms_size > 0:
        n_threads = max(args.threads)
        set_threads(n_threads)
        print(f"\nrate evaluation against the floor by scheme form, N ~ {args.forms_size:.0e}, "
              f"{n_threads} thread(s), 5 x 5 cells")
        for name, (form, pair_passes) in SCHEME_FORMS.items():
            timing = time_tank(tank_with(int(args.forms_size), form),
                               max(1, int(args.repeat * 1e4 / args.forms_size / 5)))
            ratio = timing["rates_s"] / timing["floor_s"]
            print(f"  {name:28s} rates {timing['rates_s'] / timing['n_fluid'] * 1e9:7.1f}  "
                  f"floor {timing['floor_s'] / timing['n_fluid'] * 1e9:7.1f} ns/fluid particle  "
                  f"rates/floor {ratio:.2f}  fluid pair passes {pair_passes}: "
                  f"{ratio / pair_passes:.2f} per pass", flush=True)
        set_threads(original_threads)
    if args.csv:
        with open(args.csv, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=list(rows[0]))
            writer.writeheader()
            writer.writerows(rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
