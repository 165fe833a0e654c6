"""The bow-wave crest of 2D+t runs of one hull at several resolutions: its height over
T and its y / LPP at chosen sections, each run's
mean relative difference from the finest and from the next finer run, the height's
observed order where three resolutions each halve dx, the free surface at fixed
distances off the hull (the wave, without the run-up's thin tip), and what each run
cost.

    python validation/ship_2dt/section_crest_convergence.py RUN_T20 RUN_T40 RUN_T80 \
        [--sections 0.04 0.08 0.12]
    python validation/ship_2dt/section_crest_convergence.py --quick [--out DIR]

The runs are finished (or stopped) `pysph-f run` folders of a ship-section case; the
finest is the one with the highest T/dx. A section a run has not reached is left out
of its difference. The crest is the scene's own measure (the highest water connected
to the bulk, on dx cells). The report goes to stdout, and with --out to
DIR/section_crest_convergence.txt as well.

--quick first makes three tiny runs (section_plane_sound.quick_runs: a small wedge bow
at T/dx 4, 8 and 16, to x/LPP 0.04; seconds) in DIR/runs, then reports on them at
x/LPP 0.02 and 0.04 into DIR (default runs/validation/section_crest_convergence): it
shows that the script works, not that the crest converges.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json
from pathlib import Path

import numpy as np
from section_plane_sound import quick_runs, sections_reached

from pysph_f.cases import recorded_case
from pysph_f.post.run_view import RunView
from pysph_f.studies.error_vs_time.measures import surface_off_hull

OFF_HULL = (0.1, 0.25, 0.5)     # distances off the hull's waterline, over T
QUICK = {"resolutions": (4, 8, 16), "sections": [0.02, 0.04]}


def crests(folder: str, sections: list[float]) -> tuple[object, dict, dict]:
    """The run's scene; x/LPP -> (crest / T, y / LPP) at the sections it reached; and
    x/LPP -> the free surface's height over T at OFF_HULL."""
    run = RunView(folder)
    # the scene's own measures (crest, surface_profile) from the run's recorded case
    scene = recorded_case(folder).scene
    draft = scene.hull_shape.draft
    found, surface = {}, {}
    for xi, _, k in sections_reached(run, sections):
        particles = run.snapshot(k).particle_set()
        y, height = scene.crest(particles, run.times[k])
        found[xi] = (height / draft, y / scene.hull_shape.lpp)
        surface[xi] = surface_off_hull(scene, particles, xi, OFF_HULL)
    return scene, found, surface


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="*", help="ship-section run folders, one hull")
    parser.add_argument("--sections", type=float, nargs="+", default=[0.04, 0.08, 0.12])
    parser.add_argument("--quick", action="store_true",
                        help="make three tiny runs (seconds), then report on them")
    parser.add_argument("--out", type=Path, default=None,
                        help="folder for the report (quick: default "
                             "runs/validation/section_crest_convergence, its runs in DIR/runs)")
    args = parser.parse_args(argv)
    if args.quick:
        args.out = args.out or Path("runs/validation/section_crest_convergence")
        args.runs = args.runs + quick_runs(args.out / "runs", QUICK["resolutions"])
        args.sections = QUICK["sections"]
    if not args.runs:
        parser.error("give run folders, or --quick")
    text = io.StringIO()
    with contextlib.redirect_stdout(text):
        compare(args.runs, args.sections)
    print(text.getvalue(), end="")
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / "section_crest_convergence.txt").write_text(text.getvalue())
    return 0


def compare(folders: list[str], sections: list[float]) -> None:
    """Print each run's crest and cost, the differences between the runs, the observed
    order and the surface off the hull."""
    measured = [(folder, *crests(folder, sections)) for folder in folders]
    measured.sort(key=lambda run: run[1].resolution)
    runs = [(folder, scene, found) for folder, scene, found, _ in measured]
    finest = runs[-1][2]
    for folder, scene, found in runs:
        summary = json.loads((Path(folder) / "summary.json").read_text())
        cost = (f"{summary['wall_s']:.0f} s, {summary['steps']} steps, "
                f"{summary['n_fluid']} fluid, {summary['threads']} thread(s), "
                f"{summary['status']} at x/LPP "
                f"{summary['t'] / scene.time_scale:.3f}")
        print(f"{folder}: {scene.hull}, Fr {scene.froude:g}, T/dx {scene.resolution} ({cost})")
        cells = "  ".join(f"{xi:g}: {h:.3f} T at y/LPP {y:.4f}" for xi, (h, y) in found.items())
        print(f"  crest  {cells}")
        if found is not finest:
            print_difference(found, finest, f"T/dx {runs[-1][1].resolution}")
    for (_, coarse_scene, coarse), (_, fine_scene, fine) in zip(runs, runs[1:]):
        print(f"T/dx {coarse_scene.resolution} against {fine_scene.resolution}:")
        print_difference(coarse, fine, f"T/dx {fine_scene.resolution}")
    print_observed_order(runs)
    print_surface_off_hull(measured)


def print_surface_off_hull(measured: list) -> None:
    """The free surface at fixed distances off the hull, which the wave sets and the thin
    run-up on the hull does not, and its mean relative difference between successive
    resolutions."""
    label = " / ".join(f"{d:g}" for d in OFF_HULL)
    print(f"free surface at {label} T off the hull's waterline, over T:")
    for _, scene, _, surface in measured:
        cells = "  ".join(f"{xi:g}: " + " / ".join(f"{v:.3f}" for v in values)
                          for xi, values in surface.items())
        print(f"  T/dx {scene.resolution}: {cells}")
    for (_, coarse_scene, _, coarse), (_, fine_scene, _, fine) in zip(measured, measured[1:]):
        for j, d in enumerate(OFF_HULL):
            common = [xi for xi in coarse if xi in fine and fine[xi][j] > 0]
            if common:
                difference = np.mean([abs(coarse[xi][j] / fine[xi][j] - 1) for xi in common])
                print(f"  T/dx {coarse_scene.resolution} against {fine_scene.resolution}, "
                      f"{d:g} T off: mean relative difference {difference:.3f}")


def print_difference(found: dict, reference: dict, label: str) -> None:
    """The mean relative difference of the crest's height and position from a reference
    run's, over the sections both reached."""
    common = [xi for xi in found if xi in reference]
    if not common:
        return
    height = np.mean([abs(found[xi][0] / reference[xi][0] - 1) for xi in common])
    position = np.mean([abs(found[xi][1] / reference[xi][1] - 1) for xi in common])
    print(f"  mean relative difference from {label} over x/LPP "
          f"{', '.join(f'{xi:g}' for xi in common)}: height {height:.3f}, "
          f"position {position:.3f}")


def print_observed_order(runs: list) -> None:
    """Where three successive resolutions each halve dx, the crest height's observed order
    at each section, log2 of the ratio of its two successive changes: 1 for a first-order
    approach, 0 for changes that do not shrink."""
    for (_, s0, h0), (_, s1, h1), (_, s2, h2) in zip(runs, runs[1:], runs[2:]):
        if not (s1.resolution == 2 * s0.resolution and s2.resolution == 2 * s1.resolution):
            continue
        cells = []
        for xi in h2:
            if xi in h0 and xi in h1:
                first, second = h1[xi][0] - h0[xi][0], h2[xi][0] - h1[xi][0]
                order = (f"{np.log2(abs(first / second)):.2f}"
                         if second != 0 and first * second > 0 else "changes sign")
                cells.append(f"{xi:g}: {first:+.3f} then {second:+.3f} T, order {order}")
        print(f"crest height, T/dx {s0.resolution} / {s1.resolution} / {s2.resolution}, "
              "successive changes:\n  " + "\n  ".join(cells))


if __name__ == "__main__":
    raise SystemExit(main())
