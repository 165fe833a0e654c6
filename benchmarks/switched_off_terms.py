"""What each optional term costs, on and off (issue 5: skip what a scene does not need).

    python benchmarks/switched_off_terms.py [--resolution 70] [--t-end-star 0.5]
                                            [--repeat 3] [--threads 2]

A still-water tank (H/dx = 70: about 10k fluid particles) runs the same interval
with every optional term off, then with one term on at a time, then all on, the
variants interleaved in each repeat so that machine noise hits all of them. It
prints the median fluid particle-steps per second of each and its ratio to the
all-off run. A term that is off is compiled out of the pair loop (one loop
variant per set of terms) or skipped before any loop, so "off" is the baseline by
construction; the table measures what switching each on costs.

- artificial viscosity: alpha = 0.01 (off: alpha = 0);
- laminar viscosity: nu = 1e-6 m^2/s (water) with no-slip walls (off: nu = 0, free
  slip), in each of its forms; its time-step limit (0.125 h^2 / nu, a third of it for
  Monaghan-Cleary) is far above the acoustic one here;
- density diffusion: Molteni-Colagrossi, or Antuono with its renormalised density
  gradient (an extra pair pass);
- re-initialisation: Shepard or MLS every 30 steps;
- particle shifting: delta-plus (Sun et al. 2017) with its free-surface detection, two
  extra pair passes per step;
- tensile-instability control (Sun et al. 2018): the same free-surface detection, two
  extra neighbour passes per step (the still tank has no tension, so only the cost is
  seen);
- absorbing layer: along the right wall and the bed, a quarter of the depth wide
  (pysph_f.AbsorbingLayer), one pass over the fluid per evaluation;
- moving boundaries: the tank walls as a body with a prescribed (zero-amplitude
  harmonic) motion, moved and given their velocity at every sub-step (off: fixed
  walls, which the integrator never touches);
- probes: bed pressure, centre elevation and the three energies, sampled every
  0.005 sqrt(H/g) (the dam break's interval);
- output fields: a run through the run driver writing snapshots every 0.05
  sqrt(H/g) with all fields against only x, y, id and kind; the fields are written
  from Python at output times only, so the difference is per output, not per step.

Vorticity and free-surface detection live in pysph_f.post and read the files: the
step loop never computes them.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time

import numpy as np

from pysph_f import AbsorbingLayer, set_threads
from pysph_f.cases import load_case
from pysph_f.core.motion import HarmonicMotion
from pysph_f.core.particles import BODY, WALL
from pysph_f.core.scheme import Scheme
from pysph_f.core.solver import Solver
from pysph_f.run import start_run
from pysph_f.scenes import HydrostaticTank

ALL_OFF = dict(alpha=0.0, diffusion="off", reinit="off")
VARIANTS = {
    "all off": dict(),
    "artificial viscosity": dict(scheme=dict(alpha=0.01)),
    "laminar viscosity (Monaghan-Cleary), no-slip walls":
        dict(scheme=dict(viscosity=1e-6, walls="no_slip")),
    "laminar viscosity (Morris), no-slip walls":
        dict(scheme=dict(viscosity=1e-6, walls="no_slip", viscous_form="morris")),
    "diffusion molteni": dict(scheme=dict(diffusion="molteni")),
    "diffusion antuono": dict(scheme=dict(diffusion="antuono")),
    "reinit shepard /30": dict(scheme=dict(reinit="shepard")),
    "reinit mls /30": dict(scheme=dict(reinit="mls")),
    "particle shifting (delta-plus)": dict(scheme=dict(shifting="delta_plus")),
    "tensile control (Sun 2018)": dict(scheme=dict(tensile_control="sun2018")),
    "absorbing layer": dict(absorbing_layer=True),
    "moving boundaries": dict(moving=True),
    "probes": dict(probes=True),
    "all on (default + shepard, moving, probes)":
        dict(scheme=dict(alpha=0.01, diffusion="antuono", reinit="shepard"), moving=True,
             probes=True),
}


def solver_for(resolution: int, variant: dict) -> tuple[Solver, float]:
    scheme = Scheme(**{**ALL_OFF, **variant.get("scheme", {})})
    tank = HydrostaticTank(resolution=resolution, scheme=scheme)
    particles = tank.particles()
    motion = None
    if variant.get("moving"):
        walls = particles.kind == WALL
        particles.kind[walls] = BODY
        particles.body[walls] = 1   # the one motion's body
        motion = HarmonicMotion.sway(amplitude=0.0, period=1.0)
    probes = tank.probes() if variant.get("probes") else []
    layer = None
    if variant.get("absorbing_layer"):
        width = 0.25 * tank.depth
        layer = AbsorbingLayer.matched(width, tank.c0, x=(tank.width - width, tank.width),
                                       y=(width, 0.0), surface=tank.depth)
    solver = Solver(particles, scheme, tank.dx, tank.c0, tank.domain(),
                    gravity=(0.0, -tank.gravity), motion=motion, probes=probes,
                    probe_interval=0.005 * tank.time_scale if probes else 0.0,
                    absorbing_layer=layer)
    return solver, tank.time_scale


def fluid_steps_per_second(resolution: int, variant: dict, t_end_star: float) -> float:
    solver, time_scale = solver_for(resolution, variant)
    solver.advance_to(t_end_star * time_scale)
    return solver.stats.steps * solver.particles.n_fluid / solver.stats.wall_seconds


def output_seconds(fields: list[str], resolution: int, t_end_star: float) -> float:
    overrides = [f"scene.resolution={resolution}", f"scene.t_end_star={t_end_star}",
                 f"output.interval={0.05 * np.sqrt(1 / 9.81)}", "output.figures=false", "output.checkpoint_every=100000",
                 "output.fields=[" + ", ".join(f'"{f}"' for f in fields) + "]"]
    case = load_case("hydrostatic", overrides)
    with tempfile.TemporaryDirectory() as out:
        started = time.perf_counter()
        start_run(case, out)
        return time.perf_counter() - started


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--resolution", type=int, default=70)
    parser.add_argument("--t-end-star", type=float, default=0.5)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--threads", type=int, default=2)
    args = parser.parse_args(argv)
    set_threads(args.threads)
    rates = {name: [] for name in VARIANTS}
    outputs = {"all fields": [], "x, y, id, kind": []}
    fluid_steps_per_second(args.resolution, VARIANTS["all off"], args.t_end_star)  # warm-up
    for _ in range(args.repeat):
        for name, variant in VARIANTS.items():
            rates[name].append(fluid_steps_per_second(args.resolution, variant, args.t_end_star))
        outputs["all fields"].append(output_seconds(
            ["x", "y", "u", "v", "rho", "p", "m", "id", "kind"], args.resolution, args.t_end_star))
        outputs["x, y, id, kind"].append(output_seconds(
            ["x", "y", "id", "kind"], args.resolution, args.t_end_star))
    base = statistics.median(rates["all off"])
    print(f"# still-water tank H/dx = {args.resolution}, t sqrt(g/H) = {args.t_end_star}, "
          f"{args.threads} thread(s), medians of {args.repeat} interleaved repeats")
    print(f"{'variant':<44}{'M fluid particle-steps/s':>26}{'time / all off':>16}")
    for name, values in rates.items():
        median = statistics.median(values)
        print(f"{name:<44}{median / 1e6:>26.3f}{base / median:>16.3f}")
    full, bare = (statistics.median(v) for v in outputs.values())
    n_outputs = int(round(args.t_end_star / 0.05)) + 1
    print(f"run driver, snapshot every 0.05 sqrt(H/g) ({n_outputs} outputs): all fields "
          f"{full:.2f} s, x/y/id/kind only {bare:.2f} s: "
          f"{(full - bare) / n_outputs * 1e3:.1f} ms per output for the extra fields")
    return 0


if __name__ == "__main__":
    sys.exit(main())
