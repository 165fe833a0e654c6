"""Observed order of the hydrostatic pressure error against dx.

    python validation/hydrostatic/hydrostatic_convergence.py [--resolutions 10 20 40] [--threads 1]
    python validation/hydrostatic/hydrostatic_convergence.py --quick [--out DIR]

Still water (HydrostaticTank: H = 1 m, width 2H, default scheme) at H/dx = 10, 20, 40,
run to t sqrt(g/H) = 10; each particle's pressure and height are averaged over the last
2 t sqrt(g/H) (20 samples, about 5 periods of the column's lowest acoustic mode, 4 H /
c0), so that what is left is the state the particles settle to, not the start-up's
sound. The error is the relative L2 norm of that mean pressure against two references:
the incompressible p = rho0 g (H - y), and the exact still water of the weakly
compressible equations we solve (HydrostaticTank.compressible_pressure: the Tait
column). It is also split into the particles within 3 h of a wall (bed and sides),
within 3 h of the surface, and the rest, as a mean and an RMS of p / (rho0 g H).
Output: a table on stdout and in reference_output/hydrostatic_convergence.txt (with
--out, DIR/hydrostatic_convergence.txt).

--quick runs the same table at H/dx = 4 and 8 to t sqrt(g/H) = 4 (seconds), into DIR
(default runs/validation/hydrostatic_convergence): it shows that the script works, not
the order.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

import numpy as np

from pysph_f import set_threads
from pysph_f.scenes import HydrostaticTank

WINDOW = 2.0
SAMPLES = 20
QUICK = {"resolutions": [4, 8], "t_end": 4.0}


def settled_state(tank: HydrostaticTank, t_end_star: float):
    """Per fluid particle, in id order: the pressure and the x and y positions averaged
    over the last WINDOW t sqrt(g/H) of a run to t_end_star."""
    solver = tank.solver()
    solver.advance_to((t_end_star - WINDOW) * tank.time_scale)
    sums = None
    for sample in range(1, SAMPLES + 1):
        solver.advance_to((t_end_star - WINDOW + WINDOW * sample / SAMPLES) * tank.time_scale)
        particles = solver.particles
        fluid = particles.fluid
        order = np.argsort(particles.id[fluid])
        values = np.stack([particles.p[fluid][order], particles.x[fluid][order],
                           particles.y[fluid][order]])
        sums = values if sums is None else sums + values
    return sums / SAMPLES


def relative_l2(values: np.ndarray, exact: np.ndarray) -> float:
    return float(np.sqrt(np.sum((values - exact) ** 2) / np.sum(exact ** 2)))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--resolutions", type=int, nargs="+", default=[10, 20, 40])
    parser.add_argument("--t-end", type=float, default=10.0, help="t sqrt(g/H)")
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--report", type=Path,  # beside the script, from any folder
                        default=Path(__file__).parent / "reference_output"
                        / "hydrostatic_convergence.txt")
    parser.add_argument("--quick", action="store_true",
                        help="a seconds-long version at H/dx 4 and 8 to t sqrt(g/H) = 4")
    parser.add_argument("--out", type=Path, default=None,
                        help="folder for the report (instead of --report; quick: default "
                             "runs/validation/hydrostatic_convergence)")
    args = parser.parse_args(argv)
    if args.quick:
        vars(args).update(QUICK)
        args.out = args.out or Path("runs/validation/hydrostatic_convergence")
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
        args.report = args.out / "hydrostatic_convergence.txt"
    set_threads(args.threads)
    lines = [f"# {Path(__file__).name}: time-mean pressure over t sqrt(g/H) in "
             f"[{args.t_end - WINDOW:g}, {args.t_end:g}], {time.strftime('%Y-%m-%d %H:%M')}, "
             f"{args.threads} thread(s)",
             "H/dx | L2 vs rho0 g (H - y) | L2 vs Tait column | by region (mean / RMS of "
             "(p - p_Tait) / (rho0 g H)): walls | surface | interior | wall s"]
    errors = {"incompressible": [], "tait": []}
    for resolution in args.resolutions:
        tank = HydrostaticTank(depth=1.0, width=2.0, resolution=resolution)
        started = time.perf_counter()
        pressure, x, y = settled_state(tank, args.t_end)
        wall_s = time.perf_counter() - started
        incompressible = tank.scheme.rho0 * tank.gravity * (tank.depth - y)
        tait = tank.compressible_pressure(y)
        errors["incompressible"].append(relative_l2(pressure, incompressible))
        errors["tait"].append(relative_l2(pressure, tait))
        band = 3.0 * tank.scheme.h_ratio * tank.dx
        near_wall = (x < band) | (x > tank.width - band) | (y < band)
        near_surface = (y > tank.depth - band) & ~near_wall
        interior = ~near_wall & ~near_surface
        scaled = (pressure - tait) / (tank.scheme.rho0 * tank.gravity * tank.depth)
        regions = " | ".join(
            f"{scaled[part].mean():+.5f} / {math.sqrt(np.mean(scaled[part] ** 2)):.5f}"
            if part.any() else "-" for part in (near_wall, near_surface, interior))
        lines.append(f"{resolution} | {errors['incompressible'][-1]:.5f} | "
                     f"{errors['tait'][-1]:.5f} | {regions} | {wall_s:.0f}")
        print(lines[-1], flush=True)
    for name, values in errors.items():
        orders = [math.log(values[k] / values[k + 1])
                  / math.log(args.resolutions[k + 1] / args.resolutions[k])
                  for k in range(len(values) - 1)]
        lines.append(f"observed order against the {name} reference: "
                     + ", ".join(f"{order:.2f}" for order in orders))
    text = "\n".join(lines) + "\n"
    print(text)
    args.report.write_text(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
