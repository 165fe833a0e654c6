"""How fast the deforming section's contour moves: the body law's velocities,
evaluated from the scene's table as the core's evaluate_contour (fortran/core/
sph_section.f90) takes them, at many times between the outputs, without running SPH.

Per resolution it prints the fastest the keel sinks or rises, the keel corner's
sideways velocity as the rate at which its position moves (b_t at the keel's height
plus z_keel_t times the slope of b between the levels around the keel, as the core
gives it since 2026-12-17), the first term alone (as the core gave it before), and the
side vertices' normal speed (b_t n_y, as the core projects it), each with where it
happens. Checked against the core before that mend: at
x/LPP 0.005 / 0.010 / 0.015 of a T/dx 80 run the fastest body particle of the
snapshot moved at (0.3, -17.2) / (5.9, -11.6) / (1.0, -3.3) m/s, against a corner at
(0.4, -17.2) / (6.1, -11.6) / (1.5, -3.2) m/s here.

    python validation/ship_2dt/section_contour_speeds.py [--case ship-2dt] [--xi-end 0.03] 20 40 80
    python validation/ship_2dt/section_contour_speeds.py --quick [--out DIR]

The table goes to stdout, and with --out to DIR/section_contour_speeds.txt as well.
--quick takes ship-2dt at T/dx 10 at 400 times (seconds), into DIR (default
runs/validation/section_contour_speeds): it shows that the script works.
"""

import argparse
from pathlib import Path

import numpy as np

from pysph_f.cases import load_case

QUICK = {"resolutions": [10], "samples": 400}


def contour_speeds(case_name: str, resolution: int, xi_end: float, samples: int = 4000):
    case = load_case(case_name, [f"scene.resolution={resolution}"])
    scene = case.scene
    table = scene._deforming()
    times, levels = np.asarray(table.times), np.asarray(table.levels)
    columns = {name: np.asarray(getattr(table, name)) for name in
               ("b", "b_t", "keel", "keel_t")}
    rows = []
    time_scale = scene.time_scale   # DTMB 5415's hull is built again at each call
    t_end = min(times[-1], xi_end * time_scale)
    for t in np.linspace(times[1], t_end, samples):
        k = min(max(int(np.searchsorted(times, t)) - 1, 0), len(times) - 2)
        f = (t - times[k]) / (times[k + 1] - times[k])
        b, b_t, keel, keel_t = ((1 - f) * columns[name][k] + f * columns[name][k + 1]
                                for name in ("b", "b_t", "keel", "keel_t"))
        m = int(np.searchsorted(levels, keel, side="right"))    # first level above the keel
        dz = levels[m] - levels[m - 1]
        g = (keel - levels[m - 1]) / dz
        corner_given = (1 - g) * b_t[m - 1] + g * b_t[m]
        corner_moves = corner_given + keel_t * (b[m] - b[m - 1]) / dz
        # the side: the levels above the keel from the top, then the corner
        y = np.concatenate([b[m:][::-1], [(1 - g) * b[m - 1] + g * b[m]]])
        z = np.concatenate([levels[m:][::-1], [keel]])
        ty, tz = np.diff(y), np.diff(z)
        length = np.hypot(ty, tz)
        length[length == 0] = np.inf
        normal_y, normal_z = np.zeros(len(y)), np.zeros(len(y))
        normal_y[:-1] -= tz / length
        normal_z[:-1] += ty / length
        normal_y[1:] -= tz / length
        normal_z[1:] += ty / length
        norm = np.hypot(normal_y, normal_z)
        norm[norm == 0] = 1.0
        side = np.abs(b_t[m:][::-1] * normal_y[:-1] / norm[:-1])
        i = int(np.argmax(side))
        rows.append((t / time_scale, keel, keel_t, corner_given, corner_moves,
                     side[i], z[i]))
    return scene, np.array(rows)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("resolutions", nargs="*", type=int)
    parser.add_argument("--case", default="ship-2dt")
    parser.add_argument("--xi-end", type=float, default=0.03)
    parser.add_argument("--samples", type=int, default=4000, help="times between the outputs")
    parser.add_argument("--quick", action="store_true",
                        help="a seconds-long version: T/dx 10 at 400 times")
    parser.add_argument("--out", type=Path, default=None,
                        help="folder for the table (quick: default "
                             "runs/validation/section_contour_speeds)")
    args = parser.parse_args(argv)
    if args.quick:
        vars(args).update(QUICK)
        args.out = args.out or Path("runs/validation/section_contour_speeds")
    if not args.resolutions:
        parser.error("give one or more resolutions T/dx, or --quick")
    lines = []
    for resolution in args.resolutions:
        scene, rows = contour_speeds(args.case, resolution, args.xi_end, args.samples)
        lines.append(f"{args.case} at T/dx {resolution} (U = {scene.speed:.2f} m/s), x/LPP to "
                     f"{args.xi_end}, {len(rows)} times:")
        for label, column, at_z in (("keel, vertical", 2, False),
                                    ("keel corner, sideways (the core)", 4, False),
                                    ("keel corner, b_t alone (the core before)", 3, False),
                                    ("side vertices, normal", 5, True)):
            j = int(np.argmax(np.abs(rows[:, column])))
            where = f", z {rows[j, 6]:+.3f} m" if at_z else ""
            lines.append(f"  {label:46s} {abs(rows[j, column]):8.2f} m/s at x/LPP "
                         f"{rows[j, 0]:.4f} (keel {rows[j, 1]:+.3f} m{where})")
    print("\n".join(lines))
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / "section_contour_speeds.txt").write_text("\n".join(lines) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
