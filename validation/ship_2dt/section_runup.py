"""The water on the hull in a 2D+t ship section: where the crest stands
against the hull's side, and how high the water runs up it, for runs of one case at
several resolutions.

For each finished run folder (a `ship-2dt` run with snapshots), at x/LPP 0.01 ... 0.12:

- the crest (the scene's own measure: the highest water connected to the bulk) and its
  distance from the hull's side at that height, in dx;
- the run-up: the highest fluid particle from 1 dx inside to 2 dx outside the hull's
  contour, over T (it may be a drop above the crest, not connected to it);
- the gap: how far the water stands off the hull's side below the waterline, the mean
  over levels z = -0.1 ... -0.01 m (one a dx) of the innermost fluid's distance from the
  contour, in dx. Water on the wall sits about half a dx off it; more says the water has
  parted from the hull;
- the tension: the mean pressure of the water below the waterline within 3 dx of the
  side, and the lowest pressure of all the water (with --pressure).

A crest within a dx or two of the side is the run-up on the hull, not a wave standing
off it.

With --figure the fluid near the hull at x/LPP 0.02, 0.04 and 0.08, a column per run.
The report goes to stdout, and with --out to DIR/section_runup.txt as well.

    python validation/ship_2dt/section_runup.py RUN_T20 RUN_T40 RUN_T80 [--pressure] \
        [--figure FILE.png]
    python validation/ship_2dt/section_runup.py --quick [--out DIR]

--quick first makes two tiny runs (section_plane_sound.quick_runs: a small wedge bow at
T/dx 5 and 10; seconds) in DIR/runs, then reports on them with --pressure and draws the
figure into DIR (default runs/validation/section_runup): it shows that the script works,
not where the water stands.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
from section_plane_sound import nearest_snapshot, quick_runs, scheme_label, sections_reached

from pysph_f.cases import recorded_case
from pysph_f.core.particles import BODY, FLUID
from pysph_f.post.run_view import RunView

SECTIONS = (0.01, 0.02, 0.04, 0.06, 0.08, 0.10, 0.12)
FIGURE_SECTIONS = (0.02, 0.04, 0.08)
NEAR_HULL = 2.0      # dx from the contour that counts as on the hull
BY_THE_SIDE = 3.0    # dx from the contour over which the side's pressure is taken
GAP_LEVELS = (-0.1, -0.01)   # m, below the waterline, above the bilge


def runup(scene, particles, xi: float, dx: float) -> float:
    """Height [m] of the highest fluid near the hull's contour (NaN if none)."""
    fluid = particles.kind == FLUID
    x, z = particles.x[fluid], particles.y[fluid]
    offset = x - np.asarray(scene.hull_shape.half_breadth(xi, z))
    # fluid deeper than a dx inside the contour is among the body layers, not on the side
    on_hull = (offset > -dx) & (offset < NEAR_HULL * dx)
    return float(z[on_hull].max()) if on_hull.any() else float("nan")


def side_gap(scene, particles, xi: float, dx: float) -> float:
    """Mean distance [m] of the innermost fluid from the contour over GAP_LEVELS."""
    fluid = particles.kind == FLUID
    x, z = particles.x[fluid], particles.y[fluid]
    offset = x - np.asarray(scene.hull_shape.half_breadth(xi, z))
    gaps = []
    for level in np.arange(GAP_LEVELS[0], GAP_LEVELS[1], dx):
        row = (np.abs(z - level) < 0.5 * dx) & (offset > -dx)
        if row.any():
            gaps.append(offset[row].min())
    return float(np.mean(gaps)) if gaps else float("nan")


def side_pressure(scene, particles, xi: float, dx: float) -> float:
    """Mean pressure [Pa] of the water below the waterline within BY_THE_SIDE of the
    contour."""
    fluid = particles.kind == FLUID
    x, z, p = particles.x[fluid], particles.y[fluid], particles.p[fluid]
    offset = x - np.asarray(scene.hull_shape.half_breadth(xi, z))
    near = (offset > -dx) & (offset < BY_THE_SIDE * dx) & (z < 0)
    return float(p[near].mean()) if near.any() else float("nan")


def report(folder: str, pressure: bool = False) -> list[str]:
    run = RunView(folder)
    # the scene's own measures (crest, the hull) from the run's recorded case
    scene = recorded_case(folder).scene
    draft, lpp, dx = scene.hull_shape.draft, scene.hull_shape.lpp, run.dx
    lines = [f"{folder}: {scene.name}, T/dx {scene.resolution}, dx {dx * 1e3:.2f} mm"]
    for _, at, k in sections_reached(run, SECTIONS):
        particles = run.snapshot(k).particle_set()
        crest_y, crest = scene.crest(particles, run.times[k])
        off_hull = crest_y - float(scene.hull_shape.half_breadth(at, np.array([crest]))[0])
        height = runup(scene, particles, at, dx)
        gap = side_gap(scene, particles, at, dx)
        line = (f"  x/LPP {at:.3f}: crest {crest / draft:.3f} T at y/LPP {crest_y / lpp:.4f}, "
                f"{off_hull / dx:5.1f} dx off the hull; run-up {height / draft:.3f} T; "
                f"water off the side below the waterline {gap / dx:4.1f} dx ({gap * 1e3:.1f} mm)")
        if pressure:
            lowest = particles.p[particles.kind == FLUID].min()
            line += (f"; by the side {side_pressure(scene, particles, at, dx) / 1e3:6.1f} kPa, "
                     f"lowest {lowest / 1e3:7.1f} kPa")
        lines.append(line)
    return lines


def figure(folders: list[str], path: str) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(len(FIGURE_SECTIONS), len(folders), squeeze=False, sharex=True,
                             sharey=True, figsize=(4.2 * len(folders), 5.4 * len(FIGURE_SECTIONS)))
    for j, folder in enumerate(folders):
        run = RunView(folder)
        scene = recorded_case(folder).scene
        draft = scene.hull_shape.draft
        size = 0.5 if scene.resolution >= 80 else 1.5 if scene.resolution >= 40 else 5.0
        for i, xi in enumerate(FIGURE_SECTIONS):
            ax = axes[i, j]
            k = nearest_snapshot(run, xi)
            particles = run.snapshot(k).particle_set()
            fluid, body = particles.kind == FLUID, particles.kind == BODY
            ax.scatter(particles.x[fluid], particles.y[fluid], s=size, lw=0, color="tab:blue")
            ax.scatter(particles.x[body], particles.y[body], s=size, lw=0, color="k")
            crest_y, crest = scene.crest(particles, run.times[k])
            ax.plot([crest_y], [crest], "+", color="tab:red", ms=14, mew=2)
            ax.set_title(f"T/dx {scene.resolution}, x/LPP {run.times[k] / scene.time_scale:.3f}: "
                         f"crest {crest / draft:.2f} T (+)\n{scheme_label(scene.scheme)}",
                         fontsize=9)
            ax.set_aspect("equal")
            ax.set_xlim(0.0, 0.3)
            ax.set_ylim(-0.15, 0.35)
    for ax in axes[-1]:
        ax.set_xlabel("y (m)")
    for ax in axes[:, 0]:
        ax.set_ylabel("z (m)")
    fig.suptitle("Fluid (blue) and hull (black) near the side; the crest is the scene's measure")
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    print(f"wrote {path}")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="*", help="finished ship-2dt run folders")
    parser.add_argument("--figure", default=None, help="write the near-hull figure here")
    parser.add_argument("--pressure", action="store_true",
                        help="add the pressure by the side and the lowest pressure")
    parser.add_argument("--quick", action="store_true",
                        help="make two tiny runs (seconds), then report on them")
    parser.add_argument("--out", type=Path, default=None,
                        help="folder for the report (quick: default "
                             "runs/validation/section_runup, its runs in DIR/runs)")
    args = parser.parse_args(argv)
    if args.quick:
        args.out = args.out or Path("runs/validation/section_runup")
        args.runs = args.runs + quick_runs(args.out / "runs", (5, 10))
        args.pressure = True
        args.figure = args.figure or str(args.out / "section_runup.png")
    if not args.runs:
        parser.error("give run folders, or --quick")
    lines = []
    for folder in args.runs:
        described = report(folder, args.pressure)
        print("\n".join(described), flush=True)
        lines += described
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / "section_runup.txt").write_text("\n".join(lines) + "\n")
    if args.figure:
        figure(args.runs, args.figure)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
