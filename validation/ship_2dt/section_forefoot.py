"""What the hull's forefoot does to a 2D+t plane (issue 14): where the keel line
plunges, the section's bottom moves at U times its slope, and the plane's water takes
that motion up. For each run, at sections near the stem: the keel's depth and vertical
speed, the fastest water and where it is, the water's kinetic energy over the plane
[J per metre of track], and the voids below z = -0.05 m (on lattices of dx 10 mm
or finer).

    python validation/ship_2dt/section_forefoot.py RUN ... [--sections 0.005 0.01 0.02 0.04]
"""

from __future__ import annotations

import argparse

import numpy as np
from section_plane_sound import sections_reached, void_area

from pysph_f.core.particles import FLUID
from pysph_f.post.run_view import RunView


def report(folder: str, sections: list[float]) -> None:
    run = RunView(folder)
    scene = run.scene
    shape = scene.hull_shape
    print(f"{folder}: {scene.hull}, Fr {scene.froude:g}, T/dx {scene.resolution}, "
          f"U {scene.speed:.2f} m/s")
    for _, at, k in sections_reached(run, sections):
        particles = run.snapshot(k).particle_set()
        fluid = particles.kind == FLUID
        speed = np.hypot(particles.u[fluid], particles.v[fluid])
        fastest = int(np.argmax(speed))
        energy = 0.5 * float(np.sum(particles.m[fluid] * speed**2))
        keel, keel_slope, _ = shape.keel(at)
        print(f"  x/LPP {at:.3f}: keel at z {keel:.3f} m moving {keel_slope * scene.speed / shape.lpp:+6.2f}"
              f" m/s; fastest water {speed[fastest]:5.2f} m/s at (y, z) ({particles.x[fluid][fastest]:.3f},"
              f" {particles.y[fluid][fastest]:.3f}) m; kinetic energy {energy:6.1f} J/m; voids "
              f"{void_area(scene, particles, at) * 1e4:6.1f} cm^2")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+", help="ship-section run folders")
    parser.add_argument("--sections", type=float, nargs="+",
                        default=[0.005, 0.01, 0.015, 0.02, 0.03, 0.04])
    args = parser.parse_args(argv)
    for folder in args.runs:
        report(folder, args.sections)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
