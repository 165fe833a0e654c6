"""Why P1 falls short of Buchner's experiment after the first impact.

Runs the Zhou / Buchner dam break to t sqrt(g/H) = 3.6 (or --t-end-star) for the
default scheme and for variants that each change one thing that could plausibly make
the wall pressure after impact rise faster, and prints for each:

- P1 at y = 0.2H and y = 0.16 m, low-passed as in the validation (centred running mean
  over 0.05 in t sqrt(g/H)), at t sqrt(g/H) = 2.6, 2.7, 2.8, 3.0, 3.3, and its mean
  absolute difference from Buchner (2002) over [2.3, t_end];
- the depth of the incoming flow just before impact (t sqrt(g/H) = 2.4) at
  x = 2.2, 2.6, 2.9 m beside Ritter's shallow-water solution for a dam break,
  h = (H / 9) (2 - (x - L) / (t sqrt(g H)))^2;
- the pressure along the downstream wall at t sqrt(g/H) = 2.75 (Shepard over the fluid,
  the mean of t sqrt(g/H) = 2.70, 2.75 and 2.80), which shows how high the
  high-pressure zone of the impact reaches;
- the pressure averaged along the line x = wall - dx/2, y in [0.07, 0.16] m, beside
  TrixiParticles' WCSPH at the same resolution (its validation reference
  validation/dam_break_2d/validation_reference_wcsph_0015.json, H/dx = 40, sampled every
  0.02 s), whose set-up of that time appears to average its P1 over that line
  (sensor_size = 0.09 below 0.16 m); each of our values is the mean of three instants
  0.01 apart in t sqrt(g/H), for the acoustic ringing.

    python validation/dam_break/p1_sensitivity.py [--resolution 40] [--threads 2] [--only base c40]
    python validation/dam_break/p1_sensitivity.py --quick [--out DIR]

The default set takes about 7 minutes on 2 cores at H/dx = 40. The report goes to
stdout, and with --out to DIR/p1_sensitivity.txt as well. --quick runs the variants
base and open at H/dx = 10 on one thread (seconds), into DIR (default
runs/validation/p1_sensitivity): it shows that the script works, not what P1 does.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np

from pysph_f import FLUID, Scheme, set_threads
from pysph_f.io.reference import load_reference
from pysph_f.metrics.dam_break import pressure_metrics
from pysph_f.metrics.signals import moving_average
from pysph_f.post.sph import KernelSpec, kernel_pairs
from pysph_f.scenes import DamBreak

BUCHNER_P1 = "dambreak_pressure_buchner2002_P1_digitised_jaxsph.csv"
READ_TIMES = (2.6, 2.7, 2.8, 3.0, 3.3)
DEPTH_X = (2.2, 2.6, 2.9)
WALL_HEIGHTS = (0.0, 0.03, 0.06, 0.09, 0.12, 0.16, 0.2, 0.3)
WALL_PROFILE_TIMES = (2.70, 2.75, 2.80)
# TrixiParticles.jl WCSPH, H/dx = 40, "interpolated_pressure_P1" [Pa] at t = 0.64 ... 0.80 s
TRIXI_TIMES_S = (0.64, 0.66, 0.68, 0.70, 0.72, 0.74, 0.76, 0.78, 0.80)
TRIXI_P1_PA = (706.1, 1739.4, 3459.1, 3589.3, 3619.9, 3365.0, 3397.6, 3507.1, 3129.3)
LINE_HEIGHTS = np.linspace(0.07, 0.16, 10)
QUICK = {"resolution": 10, "threads": 1, "only": ["base", "open"]}

# each variant: (what it tests, scene overrides, scheme overrides)
VARIANTS = {
    "base": ("default scheme and scene", {}, {}),
    "c40": ("sound speed doubled, c0 = 40 sqrt(gH)", {}, {"c_factor": 20.0}),
    "h2": ("h/dx = 2.0 instead of 1.5", {}, {"h_ratio": 2.0}),
    "alpha0": ("no artificial viscosity", {}, {"alpha": 0.0}),
    "molteni": ("Molteni-Colagrossi diffusion, h/dx = 2, alpha = 0.02 (TrixiParticles' "
                "example)", {}, {"diffusion": "molteni", "h_ratio": 2.0, "alpha": 0.02}),
    "open": ("no lid, walls 4 m high", {"lid": False, "tank_height": 4.0}, {}),
}


def shepard_pressure(particles, kernel: KernelSpec, qx, qy) -> np.ndarray:
    """Pressure at the query points, Shepard-interpolated over the fluid (0 where dry)."""
    fluid = particles.kind == FLUID
    kp = kernel_pairs(np.asarray(qx, float), np.asarray(qy, float), particles.x[fluid],
                      particles.y[fluid], (particles.m / particles.rho)[fluid], kernel)
    weight = kp.w * kp.volume
    total = kp.sum(weight)
    weighted = kp.sum(weight * particles.p[fluid][kp.pairs.j])
    return np.divide(weighted, total, out=np.zeros_like(total), where=total > 0)


def study(name: str, resolution: int, t_end_star: float, reference: np.ndarray) -> dict:
    _, scene_changes, scheme_changes = VARIANTS[name]
    scene = DamBreak(resolution=resolution, t_end_star=t_end_star,
                     scheme=Scheme(**scheme_changes), **scene_changes)
    solver = scene.solver()
    H, T = scene.column_height, scene.time_scale
    kernel = KernelSpec(scene.scheme.kernel, scene.scheme.h_ratio * scene.dx)
    rho_g_H = scene.scheme.rho0 * scene.gravity * H

    solver.advance_to(2.4 * T)
    fluid = solver.particles.kind == FLUID
    x, y = solver.particles.x[fluid], solver.particles.y[fluid]
    depths = []
    for xc in DEPTH_X:
        band = np.abs(x - xc) < scene.dx
        sph = float(y[band].max() + 0.5 * scene.dx) if band.any() else 0.0
        xi = (xc - scene.column_length) / (solver.t * math.sqrt(scene.gravity * H))
        depths.append((sph, H / 9.0 * max(2.0 - xi, 0.0) ** 2))

    # the acoustic ringing of the impact is as large as the signal: each value is a mean
    # over three instants; the instants of both samplings are visited in time order
    wall = np.zeros(len(WALL_HEIGHTS))
    line = np.zeros(len(TRIXI_TIMES_S))
    instants = [(instant * T, "wall", 0) for instant in WALL_PROFILE_TIMES]
    instants += [(t_s + offset * T, "line", n) for n, t_s in enumerate(TRIXI_TIMES_S)
                 for offset in (-0.01, 0.0, 0.01)]
    for t_sample, what, n in sorted(instants):
        solver.advance_to(t_sample)
        if what == "wall":
            wall += shepard_pressure(solver.particles, kernel,
                                     np.full(len(WALL_HEIGHTS), scene.tank_length),
                                     WALL_HEIGHTS) / rho_g_H
        else:
            line[n] += shepard_pressure(solver.particles, kernel,
                                        np.full(len(LINE_HEIGHTS),
                                                scene.tank_length - 0.5 * scene.dx),
                                        LINE_HEIGHTS).mean() / rho_g_H
    wall /= len(WALL_PROFILE_TIMES)
    line /= 3.0

    solver.advance_to(scene.default_t_end)
    t_star = solver.series.times / T
    probes = {}
    for yp in scene.pressure_probes:
        p_star = scene.pressure_star(solver.series[scene.probe_name(yp)])
        metrics = pressure_metrics(t_star, p_star, reference, span=(2.3, t_end_star))
        smooth = moving_average(t_star, p_star, metrics["window"])
        probes[yp] = (metrics["mean_abs_difference"],
                      [float(np.interp(tr, t_star, smooth)) for tr in READ_TIMES])
    return dict(depths=depths, wall=wall.tolist(), line=line.tolist(), probes=probes,
                time_scale=T, rho_g_H=rho_g_H, wall_s=solver.stats.wall_seconds)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--resolution", type=int, default=40, help="H / dx")
    parser.add_argument("--t-end-star", type=float, default=3.6)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--only", nargs="+", choices=list(VARIANTS), default=list(VARIANTS))
    parser.add_argument("--quick", action="store_true",
                        help="a seconds-long version: base and open at H/dx 10, one thread")
    parser.add_argument("--out", type=Path, default=None,
                        help="folder for the report (quick: default "
                             "runs/validation/p1_sensitivity)")
    args = parser.parse_args(argv)
    if args.quick:
        vars(args).update(QUICK)
        args.out = args.out or Path("runs/validation/p1_sensitivity")
    set_threads(args.threads)
    reference = load_reference(BUCHNER_P1)
    lines = []

    def say(line: str) -> None:
        print(line, flush=True)
        lines.append(line)

    say(f"Zhou / Buchner dam break, H/dx = {args.resolution}, to t sqrt(g/H) = "
        f"{args.t_end_star}; P1 low-passed over 0.05, read at t* = "
        f"{', '.join(str(t) for t in READ_TIMES)}")
    order = np.argsort(reference[:, 0], kind="stable")
    experiment = [float(np.interp(t, reference[order, 0], reference[order, 1]))
                  for t in READ_TIMES]
    say(f"  Buchner (2002): {' '.join(f'{v:5.2f}' for v in experiment)}")
    for name in args.only:
        result = study(name, args.resolution, args.t_end_star, reference)
        say(f"\n{name}: {VARIANTS[name][0]}  ({result['wall_s']:.0f} s)")
        for yp, (mad, values) in result["probes"].items():
            say(f"  P1 y = {yp:.3f} m: {' '.join(f'{v:5.2f}' for v in values)}   "
                f"mean |difference| over [2.3, {args.t_end_star}] {mad:.3f}")
        say("  incoming depth at t* = 2.4 [m], SPH / Ritter: " + ", ".join(
            f"x = {xc} m {sph:.3f} / {ritter:.3f}"
            for xc, (sph, ritter) in zip(DEPTH_X, result["depths"])))
        say("  line [0.07, 0.16] m, ours / TrixiParticles: " + ", ".join(
            f"t* {t_s / result['time_scale']:.2f} {ours:.2f} / {theirs / result['rho_g_H']:.2f}"
            for t_s, ours, theirs in zip(TRIXI_TIMES_S, result["line"], TRIXI_P1_PA)))
        say("  wall pressure p/(rho g H) at t* = 2.7 to 2.8, y = "
            + ", ".join(f"{yw:g}: {v:.2f}" for yw, v in zip(WALL_HEIGHTS, result["wall"])))
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / "p1_sensitivity.txt").write_text("\n".join(lines) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
