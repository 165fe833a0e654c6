"""Sound and voids in a 2D+t ship section's plane: what the runs of one case at two
resolutions hold besides the bow wave.

For each finished run folder (a `ship-2dt` run with snapshots), at x/LPP 0.01 ... 0.12:

- the sound: p minus the hydrostatic pressure under the local free surface, over the
  fluid in the far half of the plane (y > half_width / 2) below z = -0.1 m, outside an
  absorbing layer where the run has one: its RMS and its lowest value. An
  incompressible 2D+t flow has none; water at one atmosphere would cavitate below
  -101 kPa gauge;
- the voids: the area under z = -0.05 m, outside the hull's contour, with water or hull
  above it in its column, that no fluid or body particle covers (on 5 mm cells, each
  particle marking its cell and the four beside it; not measured where dx > 10 mm);
- the free surface's height over the draft at y = 0.3, 0.5 and 0.7 m, and the crest
  (the scene's own measure).

With --figure the pressure over the plane at x/LPP 0.04, 0.08 and 0.12, a column per run.
The report goes to stdout, and with --out to DIR/section_plane_sound.txt as well.

    python validation/ship_2dt/section_plane_sound.py RUN_T40 RUN_T80 [--figure FILE.png]
    python validation/ship_2dt/section_plane_sound.py --quick [--out DIR]

--quick first makes two tiny runs (quick_runs: a small wedge bow at dx 10 and 5 mm, to
x/LPP 0.04; seconds) in DIR/runs, then reports on them and draws the figure into DIR
(default runs/validation/section_plane_sound): it shows that the script works, not what
the plane holds. The other section scripts' quick modes make their runs here too.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from pysph_f import set_threads
from pysph_f.cases import load_case, recorded_case
from pysph_f.core.particles import BODY, FLUID
from pysph_f.post.run_view import RunView
from pysph_f.run import start_run

SECTIONS = (0.01, 0.02, 0.04, 0.06, 0.08, 0.10, 0.12)
FIGURE_SECTIONS = (0.04, 0.08, 0.12)
CELL = 0.005                 # m, the void grid, one for every resolution
VOID_BELOW = -0.05           # m
SOUND_BELOW = -0.1           # m
SURFACE_AT = (0.3, 0.5, 0.7)     # m across
#: the quick modes' plane: a wedge bow of draft 5 cm to x/LPP 0.04, in water 12 cm deep
#: and 15 cm across: hundreds to a few thousand particles at T/dx 4 to 16, and a lattice
#: of dx 10 mm or finer from T/dx 5, on which the voids are measured
QUICK_PLANE = ["scene.draft=0.05", "scene.half_width=0.15", "scene.depth=0.12",
               "scene.xi_end=0.04", "output.figures=false"]


def quick_runs(folder, resolutions) -> list[str]:
    """Tiny `pysph-f run ship-2dt-wedge` folders on QUICK_PLANE at each resolution (T/dx),
    for the section scripts' quick modes, made on one thread; their paths."""
    set_threads(1)
    paths = []
    for resolution in resolutions:
        path = Path(folder) / f"wedge_t{resolution}"
        start_run(load_case("ship-2dt-wedge", [*QUICK_PLANE, f"scene.resolution={resolution}"]),
                  path)
        paths.append(str(path))
    return paths


def nearest_snapshot(run: RunView, xi: float) -> int:
    sections = np.asarray(run.times) / run.time_scale
    return int(np.argmin(np.abs(sections - xi)))


def sections_reached(run: RunView, sections) -> list[tuple[float, float, int]]:
    """(section, the nearest snapshot's x/LPP, its index) for each section the run
    reached: a snapshot within 0.002 LPP of it."""
    reached = []
    for xi in sections:
        k = nearest_snapshot(run, xi)
        at = run.times[k] / run.time_scale
        if abs(at - xi) <= 2e-3:
            reached.append((xi, at, k))
    return reached


def sound(scene, particles, rho0: float = 1000.0) -> tuple[float, float]:
    """RMS and minimum of p minus the hydrostatic pressure under the local surface, in the
    plane's far half below SOUND_BELOW, outside the absorbing layer if there is one
    (which pulls its own water's pressure to hydrostatic)."""
    y, zeta = scene.surface_profile(particles)
    far = (particles.kind == FLUID) & (particles.x > 0.5 * scene.half_width) \
        & (particles.y < SOUND_BELOW)
    width = getattr(scene, "absorbing_width", 0.0)
    if width > 0:
        far &= (particles.x < scene.half_width - width) & (particles.y > -scene.depth + width)
    surface = np.interp(particles.x[far], y, np.nan_to_num(zeta))
    excess = particles.p[far] - rho0 * scene.gravity * (surface - particles.y[far])
    return float(np.sqrt(np.mean(excess**2))), float(excess.min())


def void_area(scene, particles, xi: float) -> float:
    """Area [m^2] under VOID_BELOW, outside the hull, below water or hull, that no
    particle covers; NaN for a lattice coarser than 2 CELL, whose particles leave gaps
    between them that their five cells do not cover."""
    if scene.dx > 2 * CELL:
        return float("nan")
    ny = int(np.ceil(scene.half_width / CELL))
    nz = int(np.ceil(scene.depth / CELL))
    covered = np.zeros((ny + 2, nz + 2), bool)
    kept = (particles.kind == FLUID) | (particles.kind == BODY)
    iy = np.floor(particles.x[kept] / CELL).astype(int) + 1
    iz = np.floor((particles.y[kept] + scene.depth) / CELL).astype(int) + 1
    inside = (iy >= 1) & (iy <= ny) & (iz >= 1) & (iz <= nz)
    for dy, dz in ((0, 0), (1, 0), (-1, 0), (0, 1), (0, -1)):
        covered[iy[inside] + dy, iz[inside] + dz] = True
    covered = covered[1:-1, 1:-1]
    y_centres = (np.arange(ny) + 0.5) * CELL
    z_centres = -scene.depth + (np.arange(nz) + 0.5) * CELL
    below_something = np.flip(np.cumsum(np.flip(covered, axis=1), axis=1), axis=1) > 0
    breadth = np.asarray(scene.hull_shape.half_breadth(xi, z_centres))
    outside_hull = y_centres[:, None] >= breadth[None, :] + 0.5 * CELL
    void = ~covered & below_something & outside_hull & (z_centres < VOID_BELOW)[None, :]
    return float(void.sum()) * CELL * CELL


def report(folder: str) -> list[str]:
    run = RunView(folder)
    # the scene's own measures (surface_profile, crest, the hull) from the recorded case
    scene = recorded_case(folder).scene
    draft = scene.hull_shape.draft
    lines = [f"{folder}: {scene.name}, T/dx {scene.resolution}"]
    for _, at, k in sections_reached(run, SECTIONS):
        particles = run.snapshot(k).particle_set()
        rms, lowest = sound(scene, particles)
        y, zeta = scene.surface_profile(particles)
        levels = " / ".join(f"{np.interp(v, y, np.nan_to_num(zeta)) / draft:.2f}"
                            for v in SURFACE_AT)
        crest_y, crest = scene.crest(particles, run.times[k])
        voids = void_area(scene, particles, at)
        lines.append(f"  x/LPP {at:.3f}: sound RMS {rms / 1e3:6.1f} kPa, lowest "
                     f"{lowest / 1e3:7.1f} kPa; voids {voids * 1e4:6.1f} cm^2; surface at y "
                     f"{SURFACE_AT} m {levels} T; crest {crest / draft:.2f} T at y "
                     f"{crest_y:.3f} m")
    return lines


def scheme_label(scheme) -> str:
    """The options that set a run's treatment of tension and disorder, where not off."""
    options = [f"{name} {getattr(scheme, name)}"
               for name in ("reinit", "shifting", "tensile_control")
               if getattr(scheme, name) != "off"]
    return ", ".join(options) or "no reinit, shifting or tensile control"


def layer_label(scene) -> str:
    width = getattr(scene, "absorbing_width", 0.0)
    return f"\nabsorbing layer {width:g} m" if width > 0 else ""


def figure(folders: list[str], path: str) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(len(FIGURE_SECTIONS), len(folders), squeeze=False, sharex=True,
                             sharey=True, figsize=(4.2 * len(folders), 4.0 * len(FIGURE_SECTIONS)))
    for j, folder in enumerate(folders):
        run = RunView(folder)
        scene = recorded_case(folder).scene
        # marker area in points^2: the particles tile the plane at each resolution
        size = 0.25 if scene.resolution >= 80 else 1.0 if scene.resolution >= 40 else 4.0
        for i, xi in enumerate(FIGURE_SECTIONS):
            ax = axes[i, j]
            k = nearest_snapshot(run, xi)
            particles = run.snapshot(k).particle_set()
            fluid, body = particles.kind == FLUID, particles.kind == BODY
            shown = ax.scatter(particles.x[fluid], particles.y[fluid], s=size, lw=0,
                               c=particles.p[fluid] / 1e3, cmap="coolwarm", vmin=-50, vmax=50)
            ax.scatter(particles.x[body], particles.y[body], s=size, lw=0, color="k")
            ax.set_title(f"T/dx {scene.resolution}, x/LPP {run.times[k] / scene.time_scale:.3f}"
                         f"\n{scheme_label(scene.scheme)}{layer_label(scene)}", fontsize=9)
            ax.set_aspect("equal")
            ax.set_xlim(0, scene.half_width)
            ax.set_ylim(-scene.depth, 0.5 * scene.depth)
    for ax in axes[-1]:
        ax.set_xlabel("y (m)")
    for ax in axes[:, 0]:
        ax.set_ylabel("z (m)")
    fig.colorbar(shown, ax=axes, label="p (kPa)", shrink=0.6)
    fig.suptitle("the transverse plane's pressure (white inside the water: voids)", fontsize=10)
    fig.savefig(path, dpi=90)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="*", help="finished ship-section run folders")
    parser.add_argument("--figure", default=None, help="write the pressure figure here")
    parser.add_argument("--quick", action="store_true",
                        help="make two tiny runs (seconds), then report on them")
    parser.add_argument("--out", type=Path, default=None,
                        help="folder for the report (quick: default "
                             "runs/validation/section_plane_sound, its runs in DIR/runs)")
    args = parser.parse_args(argv)
    if args.quick:
        args.out = args.out or Path("runs/validation/section_plane_sound")
        args.runs = args.runs + quick_runs(args.out / "runs", (5, 10))
        args.figure = args.figure or str(args.out / "section_plane_sound.png")
    if not args.runs:
        parser.error("give run folders, or --quick")
    lines = []
    for folder in args.runs:
        described = report(folder)
        print("\n".join(described), flush=True)
        lines += described
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / "section_plane_sound.txt").write_text("\n".join(lines) + "\n")
    if args.figure:
        figure(args.runs, args.figure)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
