"""What the hull's forefoot does to a 2D+t plane: where the keel line
plunges, the section's bottom moves at U times its slope, and the plane's water takes
that motion up. For each run, at sections near the stem: the keel's depth and vertical
speed, the fastest water and where it is, the water's kinetic energy over the plane
[J per metre of track], and the voids below z = -0.05 m (on lattices of dx 10 mm
or finer).

    python validation/ship_2dt/section_forefoot.py RUN ... [--sections 0.005 0.01 0.02 0.04]
    python validation/ship_2dt/section_forefoot.py --quick [--out DIR]

The report goes to stdout, and with --out to DIR/section_forefoot.txt as well. --quick
first makes two tiny runs (section_plane_sound.quick_runs: a small wedge bow at T/dx 5
and 10, whose keel is level; seconds) in DIR/runs, then reports on them into DIR
(default runs/validation/section_forefoot): it shows that the script works.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
from section_plane_sound import quick_runs, sections_reached, void_area

from pysph_f.cases import recorded_case
from pysph_f.core.particles import FLUID
from pysph_f.post.run_view import RunView


def report(folder: str, sections: list[float]) -> list[str]:
    run = RunView(folder)
    # the scene's own measures (the hull, the voids' geometry) from the run's recorded case
    scene = recorded_case(folder).scene
    shape = scene.hull_shape
    speed = scene.speed
    lines = [f"{folder}: {scene.hull}, Fr {scene.froude:g}, T/dx {scene.resolution}, "
             f"U {speed:.2f} m/s"]
    for _, at, k in sections_reached(run, sections):
        particles = run.snapshot(k).particle_set()
        fluid = particles.kind == FLUID
        water = np.hypot(particles.u[fluid], particles.v[fluid])
        fastest = int(np.argmax(water))
        energy = 0.5 * float(np.sum(particles.m[fluid] * water**2))
        keel, keel_slope, _ = shape.keel(at)
        lines.append(f"  x/LPP {at:.3f}: keel at z {keel:.3f} m moving "
                     f"{keel_slope * speed / shape.lpp:+6.2f} m/s; fastest water "
                     f"{water[fastest]:5.2f} m/s at (y, z) ({particles.x[fluid][fastest]:.3f}, "
                     f"{particles.y[fluid][fastest]:.3f}) m; kinetic energy {energy:6.1f} J/m; "
                     f"voids {void_area(scene, particles, at) * 1e4:6.1f} cm^2")
    return lines


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="*", help="ship-section run folders")
    parser.add_argument("--sections", type=float, nargs="+",
                        default=[0.005, 0.01, 0.015, 0.02, 0.03, 0.04])
    parser.add_argument("--quick", action="store_true",
                        help="make two tiny runs (seconds), then report on them")
    parser.add_argument("--out", type=Path, default=None,
                        help="folder for the report (quick: default "
                             "runs/validation/section_forefoot, its runs in DIR/runs)")
    args = parser.parse_args(argv)
    if args.quick:
        args.out = args.out or Path("runs/validation/section_forefoot")
        args.runs = args.runs + quick_runs(args.out / "runs", (5, 10))
    if not args.runs:
        parser.error("give run folders, or --quick")
    lines = []
    for folder in args.runs:
        described = report(folder, args.sections)
        print("\n".join(described), flush=True)
        lines += described
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / "section_forefoot.txt").write_text("\n".join(lines) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
