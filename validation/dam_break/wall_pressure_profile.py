"""The dam break's wall pressure at five heights against a published SPH solution and
the experiment.

Runs the Zhou / Buchner dam break (default scheme and scene) to t* = t sqrt(g/H) = 6.6
with pressure probes on the downstream wall at the four sensor heights of De Courcy et
al. (2024), 6, 30, 60 and 160 mm, and at P1 = 0.2H = 0.12 m, and compares the signal,
low-passed over 0.05 in t* as in the validation, with

- De Courcy et al.'s delta-SPH solution at H/dx = 400 (cases/reference/
  dambreak_wall_pressure_decourcy2024.csv) at its four heights, over t* in [2.3, 6.0]
  (the rise [2.3, 3.0] and the plateau [3.0, 6.0] apart): the mean absolute difference
  read at the digitised points, as the validation reads Buchner's;
- Marrone et al.'s (2011) delta-SPH P1 at H/dx = 80 and 320 as TrixiParticles digitised it
  (cases/reference/dambreak_pressure_P1_marrone2011_deltasph.csv), read at P1 = 0.12 m,
  over the same spans;
- Buchner's (2002) experiment at 0.12 m and 0.16 m (its sensor's centre), over [2.3, 6.5].

The source holds two interleaved curves per sensor: their own spread (the mean
absolute difference of its points from their running mean over 0.05 in t*) is
printed beside each figure, as the floor below which a difference means nothing.

    OMP_NUM_THREADS=1 python validation/dam_break/wall_pressure_profile.py 40 80 [--save DIR]
    python validation/dam_break/wall_pressure_profile.py --from DIR 40 80 160   # saved runs only
    python validation/dam_break/wall_pressure_profile.py --quick [--out DIR]

About 100 s at H/dx = 40 on one thread, 15 minutes at 80, 2 hours at 160. --save (or
--out) keeps each run's probe series (DIR/wall_pressure_rNN.npz), the report and the
figure. --quick runs H/dx = 10 and saves it, then makes the report again from the saved
run as --from does and checks that the two agree (seconds), into DIR (default
runs/validation/wall_pressure_profile): it shows that the script works, not how close
the pressure is.
"""

from __future__ import annotations

import argparse
import os
import sys

import numpy as np

from pysph_f import set_threads
from pysph_f.io.reference import load_reference
from pysph_f.metrics.dam_break import pressure_metrics
from pysph_f.metrics.signals import moving_average
from pysph_f.scenes import DamBreak

DE_COURCY = "dambreak_wall_pressure_decourcy2024.csv"
MARRONE_P1 = "dambreak_pressure_P1_marrone2011_deltasph.csv"
BUCHNER_P1 = "dambreak_pressure_buchner2002_P1_digitised_jaxsph.csv"
SENSOR_HEIGHTS = (0.006, 0.030, 0.060, 0.160)      # De Courcy et al.'s sensor centres, m
P1_HEIGHT = 0.12
WINDOW = 0.05
SPANS = {"rise": (2.3, 3.0), "plateau": (3.0, 6.0), "all": (2.3, 6.0)}
READ_TIMES = (2.5, 2.6, 2.7, 2.8, 3.0, 3.5, 4.0, 5.0)
QUICK_RESOLUTION = 10


def run(resolution: int) -> dict:
    heights = tuple(sorted(SENSOR_HEIGHTS + (P1_HEIGHT,)))
    scene = DamBreak(resolution=resolution, t_end_star=6.6, pressure_probes=heights)
    solver = scene.solver()
    solver.advance_to(scene.default_t_end)
    series = solver.series
    return dict(t_star=series.times / scene.time_scale, heights=np.array(heights),
                p_star=np.array([scene.pressure_star(series[scene.probe_name(y)])
                                 for y in heights]),
                wall_s=solver.stats.wall_seconds, steps=solver.stats.steps)


def de_courcy(y: float) -> np.ndarray:
    """(t*, p*) rows of the published solution at sensor height y."""
    table = load_reference(DE_COURCY)
    return table[np.isclose(table[:, 0], y)][:, 1:]


def running_mean(reference: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The digitised points sorted in t (t, p) and their centred running mean over WINDOW
    (the source's points are not evenly spaced, so moving_average does not apply)."""
    order = np.argsort(reference[:, 0], kind="stable")
    t, p = reference[order, 0], reference[order, 1]
    return t, p, np.array([p[np.abs(t - ti) <= WINDOW / 2].mean() for ti in t])


def own_spread(reference: np.ndarray, span: tuple[float, float]) -> float:
    """Mean absolute difference of the digitised points from their own running mean:
    the two interleaved curves' spread plus the digitisation's."""
    t, p, smooth = running_mean(reference)
    inside = (t >= span[0]) & (t <= span[1])
    return float(np.mean(np.abs(p - smooth)[inside]))


def compare(saved: dict) -> dict:
    t_star, out = saved["t_star"], {}
    for y, p_star in zip(saved["heights"], saved["p_star"]):
        smooth = moving_average(t_star, p_star, WINDOW)
        row = {"read": [float(np.interp(t, t_star, smooth)) for t in READ_TIMES]}
        if any(np.isclose(y, SENSOR_HEIGHTS)):
            reference = de_courcy(y)
            for name, span in SPANS.items():
                row[f"de_courcy_{name}"] = pressure_metrics(
                    t_star, p_star, reference, WINDOW, span)["mean_abs_difference"]
                row[f"spread_{name}"] = own_spread(reference, span)
            t_ref, _, smooth_ref = running_mean(reference)
            row["de_courcy_read"] = [float(np.interp(t, t_ref, smooth_ref)) for t in READ_TIMES]
        if np.isclose(y, P1_HEIGHT):
            marrone = load_reference(MARRONE_P1)
            for name, span in SPANS.items():
                row[f"marrone_{name}"] = pressure_metrics(
                    t_star, p_star, marrone[:, [0, 2]], WINDOW, span)["mean_abs_difference"]
            row["marrone_read"] = [float(np.interp(t, marrone[:, 0], marrone[:, 2]))
                                   for t in READ_TIMES]
        if np.isclose(y, P1_HEIGHT) or np.isclose(y, 0.16):
            row["buchner"] = pressure_metrics(
                t_star, p_star, load_reference(BUCHNER_P1))["mean_abs_difference"]
        out[float(y)] = row
    return out


def report(resolution: int, saved: dict, figures: dict) -> str:
    lines = [f"H/dx = {resolution} ({int(saved['steps'])} steps, {float(saved['wall_s']):.0f} s); "
             f"low-passed p* at t* {READ_TIMES}"]
    for y, row in figures.items():
        lines.append(f"  y = {1000 * y:5.1f} mm: " + " ".join(f"{v:5.2f}" for v in row["read"]))
        if "de_courcy_read" in row:
            lines.append("     De Courcy:  "
                         + " ".join(f"{v:5.2f}" for v in row["de_courcy_read"]))
            lines.append("     |ours - De Courcy| mean: " + ", ".join(
                f"{name} {row[f'de_courcy_{name}']:.3f} (its own spread "
                f"{row[f'spread_{name}']:.3f})" for name in SPANS))
        if "marrone_read" in row:
            lines.append("     Marrone 320: " + " ".join(f"{v:5.2f}" for v in row["marrone_read"]))
            lines.append("     |ours - Marrone et al. (2011), H/dx 320| mean: " + ", ".join(
                f"{name} {row[f'marrone_{name}']:.3f}" for name in SPANS))
        if "buchner" in row:
            lines.append(f"     |ours - Buchner (2002)| mean over [2.3, 6.5]: "
                         f"{row['buchner']:.3f}")
    return "\n".join(lines)


def plot(runs: dict, path: str) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    heights = SENSOR_HEIGHTS[:3] + (P1_HEIGHT, SENSOR_HEIGHTS[3])
    fig, axes = plt.subplots(len(heights), 1, figsize=(8, 2.3 * len(heights)), sharex=True)
    buchner = load_reference(BUCHNER_P1)
    for ax, y in zip(axes, heights):
        if any(np.isclose(y, SENSOR_HEIGHTS)):
            ref = de_courcy(y)
            ax.plot(ref[:, 0], ref[:, 1], ".", ms=2.5, color="0.35",
                    label="De Courcy et al. (2024), delta-SPH, H/dx 400")
        if np.isclose(y, P1_HEIGHT):
            marrone = load_reference(MARRONE_P1)
            ax.plot(marrone[:, 0], marrone[:, 2], color="tab:red", lw=1.2,
                    label="Marrone et al. (2011), delta-SPH, H/dx 320 (probe height not given)")
        if np.isclose(y, P1_HEIGHT) or np.isclose(y, 0.16):
            order = np.argsort(buchner[:, 0], kind="stable")
            ax.plot(buchner[order, 0], buchner[order, 1], "k--", lw=1,
                    label="Buchner (2002), experiment P1 (sensor centred at 0.16 m)")
        for resolution, saved in sorted(runs.items()):
            k = int(np.argmin(np.abs(saved["heights"] - y)))
            ax.plot(saved["t_star"], moving_average(saved["t_star"], saved["p_star"][k], WINDOW),
                    lw=1, label=f"pysph-f, H/dx {resolution}")
        ax.set_ylabel("p / (rho g H)")
        ax.set_title(f"downstream wall, y = {1000 * y:.0f} mm ({y / 0.6:.3f} H)", fontsize=9)
        ax.set_xlim(2.2, 6.6)
        ax.legend(fontsize=7, loc="lower right" if y > 0.1 else "upper right")
    axes[-1].set_xlabel("t sqrt(g/H)")
    fig.tight_layout()
    fig.savefig(path, dpi=100)


def profile(resolutions: list[int], source: str | None, save: str | None) -> str:
    """Run (or read from source) each resolution, print its report, and write the report
    and the figure into save (or source): the report's text."""
    runs, texts = {}, []
    for resolution in resolutions:
        if source:
            saved = dict(np.load(os.path.join(source, f"wall_pressure_r{resolution}.npz")))
        else:
            saved = run(resolution)
            if save:
                os.makedirs(save, exist_ok=True)
                np.savez(os.path.join(save, f"wall_pressure_r{resolution}.npz"), **saved)
        runs[resolution] = saved
        texts.append(report(resolution, saved, compare(saved)))
        print(texts[-1], flush=True)
    text = "\n\n".join(texts) + "\n"
    folder = save or source
    if folder:
        with open(os.path.join(folder, "wall_pressure_profile.txt"), "w") as f:
            f.write("Zhou / Buchner dam break, default scheme and scene (validation/dam_break/"
                    "wall_pressure_profile.py): p* = p / (rho g H) on the downstream wall,\n"
                    f"low-passed over {WINDOW} in t* = t sqrt(g/H), against De Courcy et al. "
                    "(2024), Marrone et al. (2011) and Buchner (2002).\n\n")
            f.write(text)
        plot(runs, os.path.join(folder, "wall_pressure_profile.png"))
    return text


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("resolutions", nargs="*", type=int, help="H / dx")
    parser.add_argument("--from", dest="source", default=None,
                        help="folder of saved runs (wall_pressure_rNN.npz): no run is made")
    parser.add_argument("--save", "--out", dest="save", default=None,
                        help="folder for the runs, report and figure (quick: default "
                             "runs/validation/wall_pressure_profile)")
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--quick", action="store_true",
                        help=f"a seconds-long version at H/dx {QUICK_RESOLUTION}, "
                             "then read back as --from does")
    args = parser.parse_args(argv)
    set_threads(args.threads)
    if args.quick:
        folder = args.save or "runs/validation/wall_pressure_profile"
        made = profile([QUICK_RESOLUTION], None, folder)
        if profile([QUICK_RESOLUTION], folder, None) != made:
            print("the report read back from the saved run differs from the run's")
            return 1
        return 0
    if not args.resolutions:
        parser.error("give one or more resolutions H/dx, or --quick")
    profile(args.resolutions, args.source, args.save)
    return 0


if __name__ == "__main__":
    sys.exit(main())
