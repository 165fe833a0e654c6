"""The Taylor-Green vortex at Re = 100 against the exact decay.

    python validation/viscous_flows/taylor_green.py [--resolutions 50 100 200] [--h-ratios 2 3]
                                      [--shifting delta_plus off] [--append] [--threads 1]
    python validation/viscous_flows/taylor_green.py --quick [--out DIR]

pysph_f.scenes.TaylorGreen (L = 1 m, U = 1 m/s, c0 = 10 U, the Monaghan-Cleary viscous
term, no artificial viscosity, Antuono density diffusion) to t U / L = 1, at each
resolution with and without delta-plus shifting, at h/dx = 2 and 3. At t U / L = 0.2,
0.5 and 1: the kinetic energy's and the largest speed's error against exp(2 b t) and
exp(b t) (../shared/refdata/taylor_green_vortex_decay_analytic.csv), the velocity
field's relative L2 error against the exact field (a norm, from which an order can be
read where the energy's error changes sign), the mean pressure
(exactly 0) and the particles' volume sum (exactly L^2): the last two show the lattice's
failure mode, a divergence biased by the stretched lattice. Output: a table on stdout
and in reference_output/taylor_green.txt (with --out, DIR/taylor_green.txt). About an
hour at the default resolutions on one thread.

--quick runs the same table at 12^2 and 16^2 particles, h/dx 2, both shiftings (a few
seconds), into DIR (default runs/validation/taylor_green): it shows that the script
works, not how accurate the scheme is.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from pysph_f import set_threads
from pysph_f.core.scheme import Scheme
from pysph_f.errors import SimulationError
from pysph_f.scenes import TaylorGreen

REYNOLDS = 100.0
TIMES = (0.2, 0.5, 1.0)
QUICK = {"resolutions": [12, 16], "h_ratios": [2.0]}


def scheme(h_ratio: float, shifting: str) -> Scheme:
    return Scheme(viscosity=1.0 / REYNOLDS, alpha=0.0, h_ratio=h_ratio, shifting=shifting)


def run(resolution: int, h_ratio: float, shifting: str) -> dict:
    vortex = TaylorGreen(resolution=resolution, scheme=scheme(h_ratio, shifting))
    solver = vortex.solver()
    initial = vortex.particles()
    rows, failure, started = {}, None, time.perf_counter()
    try:
        for t in TIMES:
            solver.advance_to(t * vortex.time_scale)
            rows[t] = vortex.errors(solver.particles, t * vortex.time_scale, initial)
    except SimulationError as error:
        failure = str(error)
    return {"rows": rows, "failure": failure, "wall_s": time.perf_counter() - started,
            "steps": solver.stats.steps, "rate": solver.stats.particle_steps_per_second}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--resolutions", type=int, nargs="+", default=[50, 100, 200])
    parser.add_argument("--h-ratios", type=float, nargs="+", default=[2.0, 3.0])
    parser.add_argument("--shifting", nargs="+", default=["delta_plus", "off"],
                        choices=["delta_plus", "off"])
    parser.add_argument("--append", action="store_true",
                        help="add to the report instead of writing a new one")
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--report", type=Path,
                        default=Path(__file__).parent / "reference_output" / "taylor_green.txt")
    parser.add_argument("--quick", action="store_true",
                        help="a seconds-long version at 12^2 and 16^2 particles, h/dx 2")
    parser.add_argument("--out", type=Path, default=None,
                        help="folder for the report (instead of --report; quick: default "
                             "runs/validation/taylor_green)")
    args = parser.parse_args(argv)
    if args.quick:
        vars(args).update(QUICK)
        args.out = args.out or Path("runs/validation/taylor_green")
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
        args.report = args.out / "taylor_green.txt"
    set_threads(args.threads)
    lines = [f"# Taylor-Green vortex, Re = {REYNOLDS:g}, c0 = 10 U, Monaghan-Cleary viscosity, "
             "Antuono diffusion, no artificial viscosity",
             "# errors at t U / L = " + ", ".join(f"{t:g}" for t in TIMES)
             + ": kinetic energy / exact - 1, largest speed / exact - 1, velocity field's "
               "relative L2 error, mean p / (rho U^2), volume sum / L^2 - 1", ""]
    if args.append:
        lines = [""]
    print("\n".join(lines), flush=True)
    for h_ratio in args.h_ratios:
        for shifting in args.shifting:
            label = f"h/dx {h_ratio:g}, shifting {shifting}"
            lines.append(label)
            print(label, flush=True)
            for resolution in args.resolutions:
                result = run(resolution, h_ratio, shifting)
                cells = [f"t {t:g}: KE {100 * r['energy']:+.2f} %, "
                         f"u_max {100 * r['speed']:+.2f} %, "
                         f"u field {100 * r['velocity']:.2f} %, "
                         f"p mean {r['mean_pressure']:+.3f}, volume {r['volume']:+.1e}"
                         for t, r in result["rows"].items()]
                if result["failure"]:
                    cells.append(f"FAILED: {result['failure']}")
                line = (f"  {resolution}^2: " + "; ".join(cells)
                        + f" ({result['steps']} steps, {result['wall_s']:.0f} s, "
                          f"{result['rate'] / 1e6:.2f} M particle-steps/s)")
                lines.append(line)
                print(line, flush=True)
    with open(args.report, "a" if args.append else "w", encoding="utf-8") as report:
        report.write("\n".join(lines) + "\n")
    print(f"report in {args.report}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
