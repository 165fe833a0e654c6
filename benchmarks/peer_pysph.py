"""PySPH and pysph_f side by side on the Koshizuka & Oka dam break (issue 5, item 3).

Column 1 x 2 (L = 1, H = 2) in an open 4 x 4 tank, run to t = 0.63 s, at the same dx,
the same kernel (Wendland C2: PySPH's WendlandQuintic), the same h/dx = 1.3 and the
same sound speed c0 = 10 sqrt(2 g H) (PySPH's example value; ours via c_factor). Each
repeat runs PySPH's WCSPH and then each of our variants, alternately, all on the same
number of OpenMP threads, so machine noise hits both. Reports the medians of wall time
(the solve only), fluid particle-steps per second, fluid particle rate evaluations per
second (PySPH's PEC integrator makes one evaluation per step, our modified Euler two)
and the RMS relative front error (Z <= 3.5) against two references: Koshizuka & Oka's
experiment (an offset, not a numerical error: the inviscid front converges to about 12 %
ahead of it) and our converged a/dx = 80 Martin & Moyce run, the same column shape (a
wide, 2a high) on a bed long enough that Z <= 3.5 is reached before any wall, so that the
numerical error of both codes is measured against one converged inviscid solution
(ours: a/dx = 40 differs from it by 1.3 %, so errors below about 0.01 are not resolved,
and being our delta-SPH scheme it favours our delta-SPH variant). From those, each
code's wall time at equal numerical error: PySPH's error at each dx against the time
each of our variants needs for it, interpolated log-log between our runs, and our best.

PySPH is never a dependency of pysph_f: it lives in its own virtual environment, and
benchmarks/pysph_dam_break_driver.py is run by that interpreter (see
its docstring below and docs/performance.md for the commands that create it).

    python benchmarks/peer_pysph.py [--pysph-python /tmp/pysph_venv/bin/python]
        [--dx 0.04 0.03] [--repeat 3] [--threads 2] [--csv benchmarks/results/peer_pysph.csv]
        [--pysph-variants wcsph delta-sph]   # PySPH's delta-SPH too (2.3x its WCSPH's time)

Cost on 2 idle cores: a repeat (PySPH and both our variants) takes about 7 s at dx = 0.04,
15 s at 0.03 and 50 s at 0.02; the defaults take about a minute and a half, and
--dx 0.04 0.03 0.025 0.02 about 5 minutes. The first PySPH run also compiles its
generated code (about a minute, cached in ~/.pysph). Time it on an idle machine only.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from pysph_f import Scheme, set_threads, threads
from pysph_f.io.reference import load_reference
from pysph_f.metrics.dam_break import front_error
from pysph_f.scenes import DamBreak
from pysph_f.studies.error_vs_time.measures import CONVERGED_FRONT

HERE = Path(__file__).resolve().parent
DRIVER = HERE / "pysph_dam_break_driver.py"
DEFAULT_PYSPH_PYTHON = "/tmp/pysph_venv/bin/python"
VENV_HOWTO = """\
PySPH's interpreter {python} is missing or cannot import pysph. Create its own venv
(never pysph_f's), e.g.:

    python -m venv /tmp/pysph_venv
    /tmp/pysph_venv/bin/pip install "numpy<2" "cython<3" mako setuptools cyarray compyle pytools
    /tmp/pysph_venv/bin/pip download --no-deps pysph==1.0b2 -d /tmp
    tar xzf /tmp/pysph-1.0b2.tar.gz -C /tmp
    # its gpu_nnps_base.pyx uses the old numpy C API, which the build forbids:
    cd /tmp/pysph-1.0b2/pysph/base && rm -f gpu_nnps_base.cpp && sed -i -E \\
        's/<unsigned int\\*> self\\.(_[a-z_]+)\\.data/<unsigned int*> np.PyArray_DATA(self.\\1)/' \\
        gpu_nnps_base.pyx && cd -
    /tmp/pysph_venv/bin/pip install --no-build-isolation /tmp/pysph-1.0b2

then pass --pysph-python if it lives elsewhere."""

COLUMN_LENGTH, COLUMN_HEIGHT, TANK = 1.0, 2.0, 4.0
GRAVITY = 9.81
T_FINAL = 0.63
H_RATIO = 1.3
# PySPH's example: c0 = 10 sqrt(2 g H); ours is c_factor * 2 sqrt(g H)
C_FACTOR_LIKE_PYSPH = 10.0 * math.sqrt(2.0 * GRAVITY * COLUMN_HEIGHT) / (
    2.0 * math.sqrt(GRAVITY * COLUMN_HEIGHT))
PYSPH_EVALUATIONS_PER_STEP = 1   # PEC: predict, evaluate, correct
REFERENCE_RESOLVES = 0.013       # the converged front's a/dx = 40 run differs from it by 1.3 %
OURS_EVALUATIONS_PER_STEP = 2    # modified Euler: predictor and corrector

# our variants: the plain-WCSPH one is the closest match to PySPH's WCSPH (alpha = 0.1
# as in its example, no density diffusion); delta-SPH is our default scheme's form
# PySPH's WCSPH scheme as its example sets it up, and with its delta-SPH terms on
PYSPH_VARIANTS = {"wcsph": [], "delta-sph": ["--delta-sph"]}
OUR_VARIANTS = {
    "wcsph": Scheme(kernel="wendland_c2", h_ratio=H_RATIO, c_factor=C_FACTOR_LIKE_PYSPH,
                    alpha=0.1, diffusion="off"),
    "delta-sph": Scheme(kernel="wendland_c2", h_ratio=H_RATIO, c_factor=C_FACTOR_LIKE_PYSPH),
    # the sweep's fastest variants at the default's front error (pysph-f bench: CFL 0.4
    # leaves the front error as it is; Molteni diffusion needs no second pair pass)
    "wcsph-cfl0.4": Scheme(kernel="wendland_c2", h_ratio=H_RATIO, c_factor=C_FACTOR_LIKE_PYSPH,
                           alpha=0.1, diffusion="off", cfl=0.4),
    "delta-sph-cfl0.4": Scheme(kernel="wendland_c2", h_ratio=H_RATIO,
                               c_factor=C_FACTOR_LIKE_PYSPH, cfl=0.4),
    "molteni-cfl0.4": Scheme(kernel="wendland_c2", h_ratio=H_RATIO, c_factor=C_FACTOR_LIKE_PYSPH,
                             diffusion="molteni", cfl=0.4),
}


def our_column(dx: float) -> dict:
    """Our DamBreak's lattice at nominal dx: H/dx is rounded to an integer resolution, so
    the spacing used is H / resolution and the column round(L / spacing) particles wide
    (at dx = 0.03: 34 x 67 at 0.02985). PySPH is given the same spacing and counts."""
    resolution = int(round(COLUMN_HEIGHT / dx))
    spacing = COLUMN_HEIGHT / resolution
    return {"resolution": resolution, "dx_used": spacing,
            "columns": int(round(COLUMN_LENGTH / spacing)), "rows": resolution}


def pysph_available(python: str) -> bool:
    if not Path(python).exists():
        return False
    check = subprocess.run([python, "-c", "import pysph, pysph.examples.dam_break_2d"],
                           capture_output=True)
    return check.returncode == 0


def run_pysph(python: str, variant: str, dx: float, n_threads: int, workdir: Path,
              t_final: float, nnps: str) -> dict:
    result = workdir / f"pysph_{variant}_dx{dx:g}.json"
    column = our_column(dx)
    command = [python, str(DRIVER), "--openmp", "--nnps", nnps,
               "--dx", repr(column["dx_used"]), "--columns", str(column["columns"]),
               "--rows", str(column["rows"]), "--hdx", str(H_RATIO), "--tf", str(t_final),
               "--disable-output", "-q", "--result", str(result),
               "-d", str(workdir / f"pysph_dx{dx:g}_output")] + PYSPH_VARIANTS[variant]
    env = dict(os.environ, OMP_NUM_THREADS=str(n_threads))
    done = subprocess.run(command, env=env, capture_output=True, text=True, cwd=workdir)
    if done.returncode != 0:
        raise RuntimeError(f"PySPH failed (status {done.returncode}):\n{done.stderr[-2000:]}")
    data = json.loads(result.read_text())
    t, x = np.asarray(data["front_t"]), np.asarray(data["front_x"])
    T = t * math.sqrt(2 * GRAVITY / COLUMN_LENGTH)
    return dict(code="pysph", variant=variant, n_fluid=data["n_fluid"],
                n_total=data["n_fluid"] + data["n_boundary"], steps=data["steps"],
                wall_s=data["solve_seconds"], evaluations_per_step=PYSPH_EVALUATIONS_PER_STEP,
                c0=data["c0"], T=T, Z=x / COLUMN_LENGTH, t_final=data["t_final"])


def run_ours(variant: str, dx: float, t_final: float) -> dict:
    scene = DamBreak(column_height=COLUMN_HEIGHT, column_length=COLUMN_LENGTH,
                     tank_length=TANK, tank_height=TANK, lid=False,
                     resolution=our_column(dx)["resolution"], pressure_probes=(),
                     gravity=GRAVITY, t_end_star=t_final / math.sqrt(COLUMN_HEIGHT / GRAVITY),
                     scheme=OUR_VARIANTS[variant])
    solver = scene.solver()
    solver.advance_to(scene.default_t_end)
    T, Z = scene.front_series(solver.series.times, solver.series["front"])
    n_fluid = int(solver.particles.n_fluid)
    return dict(code="pysph_f", variant=variant, n_fluid=n_fluid, n_total=len(solver.particles),
                steps=solver.stats.steps, wall_s=solver.stats.wall_seconds,
                evaluations_per_step=OURS_EVALUATIONS_PER_STEP, c0=scene.c0, T=T, Z=Z,
                t_final=solver.t)


def finish_row(row: dict, references: dict, dx: float, repeat: int) -> dict:
    particle_steps = row["n_fluid"] * row["steps"]
    row.update(dx=dx, dx_used=our_column(dx)["dx_used"], repeat=repeat,
               fluid_particle_steps_per_s=particle_steps / row["wall_s"],
               fluid_rate_evaluations_per_s=particle_steps * row["evaluations_per_step"]
               / row["wall_s"],
               front_error_ko=front_error(row["T"], row["Z"], references["ko"]),
               front_error_converged=front_error(row["T"], row["Z"], references["converged"]))
    return row


def medians(rows: list[dict]) -> list[dict]:
    keys = sorted({(r["dx"], r["code"], r["variant"]) for r in rows},
                  key=lambda k: (-k[0], k[1] != "pysph", k[2]))
    summary = []
    for dx, code, variant in keys:
        mine = [r for r in rows if (r["dx"], r["code"], r["variant"]) == (dx, code, variant)]
        summary.append(dict(
            dx=dx, code=code, variant=variant, runs=len(mine), n_fluid=mine[0]["n_fluid"],
            n_total=mine[0]["n_total"], steps=statistics.median(r["steps"] for r in mine),
            wall_s=statistics.median(r["wall_s"] for r in mine),
            fluid_particle_steps_per_s=statistics.median(
                r["fluid_particle_steps_per_s"] for r in mine),
            fluid_rate_evaluations_per_s=statistics.median(
                r["fluid_rate_evaluations_per_s"] for r in mine),
            front_error_ko=statistics.median(r["front_error_ko"] for r in mine),
            front_error_converged=statistics.median(r["front_error_converged"] for r in mine)))
    return summary


def time_at_error(runs: list[dict], error: float) -> tuple[float, str]:
    """Wall time at which a code's runs (one variant, several dx) reach `error` against
    the converged run: log-log interpolation between the two runs that bracket it. Where
    even the coarsest run is more accurate, its time bounds the answer from above (the
    ratio it gives is a lower bound); where even the finest is less accurate, there is
    no answer."""
    points = sorted((r["front_error_converged"], r["wall_s"]) for r in runs)
    if error >= points[-1][0]:
        return points[-1][1], "at most"
    if error < points[0][0]:
        return math.nan, "beyond the finest run"
    errors, times = np.log(points).T
    return float(np.exp(np.interp(math.log(error), errors, times))), "interpolated"


def table(summary: list[dict], n_threads: int, t_final: float) -> str:
    lines = [f"medians, {n_threads} OpenMP threads, t = {t_final} s, h/dx = {H_RATIO}, "
             f"Wendland C2, c0 = 10 sqrt(2gH)",
             "dx     code     variant    runs fluid  total  steps   wall s  "
             "M fluid p-steps/s  M fluid evals/s  front err vs K&O  vs converged"]
    for s in summary:
        lines.append(f"{s['dx']:<6g} {s['code']:<8s} {s['variant']:<10s} {s['runs']:>4d} "
                     f"{s['n_fluid']:>5d} {s['n_total']:>6d} {s['steps']:>6.0f} "
                     f"{s['wall_s']:>8.2f}  {s['fluid_particle_steps_per_s'] / 1e6:>17.2f}  "
                     f"{s['fluid_rate_evaluations_per_s'] / 1e6:>15.2f}  "
                     f"{s['front_error_ko']:>16.3f}  {s['front_error_converged']:>12.3f}")
    lines.append("")
    lines.append("ours over PySPH at equal dx: wall-time ratio (PySPH s / ours s), "
                 "rate evaluations per second ratio (ours / PySPH), particle-steps ratio")
    for s in summary:
        if s["code"] != "pysph_f":
            continue
        # against PySPH's same variant where it ran, else its plain WCSPH
        peer = sorted((p for p in summary if p["code"] == "pysph" and p["dx"] == s["dx"]),
                      key=lambda p: p["variant"] != s["variant"])
        if not peer:
            continue
        p = peer[0]
        evaluations = s["fluid_rate_evaluations_per_s"] / p["fluid_rate_evaluations_per_s"]
        steps = s["fluid_particle_steps_per_s"] / p["fluid_particle_steps_per_s"]
        lines.append(f"  dx = {s['dx']:<5g} {s['variant']:<10s} vs PySPH {p['variant']:<10s}"
                     f"faster by "
                     f"{p['wall_s'] / s['wall_s']:5.2f}x, evaluations/s {evaluations:5.2f}x, "
                     f"particle-steps/s {steps:5.2f}x")
    lines.append("")
    lines.append("at equal front error against the converged run: PySPH's wall time at each dx "
                 "over the time our variant needs for the same error")
    ours_by_variant = {}
    for s in summary:
        if s["code"] == "pysph_f":
            ours_by_variant.setdefault(s["variant"], []).append(s)
    ours_by_variant = {v: runs for v, runs in sorted(ours_by_variant.items()) if len(runs) >= 2}
    peers = [p for p in summary if p["code"] == "pysph"]
    best = {}
    for variant, ours in ours_by_variant.items():
        for k, p in enumerate(peers):
            ours_s, how = time_at_error(ours, p["front_error_converged"])
            bound = " (lower bound)" if how == "at most" else ""
            lines.append(f"  PySPH {p['variant']} dx = {p['dx']:<5g} error "
                         f"{p['front_error_converged']:.3f} in {p['wall_s']:6.2f} s; "
                         f"{variant} {how} {ours_s:6.2f} s: {p['wall_s'] / ours_s:5.2f}x{bound}")
            if ours_s == ours_s:
                best[k] = min(best.get(k, (math.inf,)), (ours_s, variant, bound))
    lines.append("  our best variant at each of PySPH's errors:")
    for k, (ours_s, variant, bound) in sorted(best.items()):
        p = peers[k]
        lines.append(f"    dx = {p['dx']:<5g} error {p['front_error_converged']:.3f}: "
                     f"PySPH {p['wall_s']:6.2f} s, ours ({variant}) {ours_s:6.2f} s, "
                     f"{p['wall_s'] / ours_s:5.2f}x{bound}")
    return "\n".join(lines)


def plot(summary: list[dict], path: Path) -> None:
    """Numerical front error (against the converged run) over wall time, log-log: one
    line per code and variant, each point labelled with its dx. Lower left is better;
    at equal height the horizontal distance is the speed-up at equal error."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7.5, 5.2))
    lines = sorted({(s["code"], s["variant"]) for s in summary},
                   key=lambda k: (k[0] != "pysph", k[1]))
    for code, variant in lines:
        runs = sorted((s for s in summary if (s["code"], s["variant"]) == (code, variant)),
                      key=lambda s: -s["dx"])
        style = (dict(color="tab:red", lw=2.2, marker="s") if code == "pysph"
                 else dict(lw=1.2, marker="o"))
        ax.plot([r["wall_s"] for r in runs], [r["front_error_converged"] for r in runs],
                label=f"{'PySPH' if code == 'pysph' else 'pysph_f'} {variant}", **style)
        for r in runs:
            ax.annotate(f"{r['dx']:g}", (r["wall_s"], r["front_error_converged"]),
                        fontsize=6, xytext=(3, 3), textcoords="offset points")
    # a/dx = 40 differs from the reference by 1.3 %: below that it cannot tell errors apart
    ax.axhspan(ax.get_ylim()[0], REFERENCE_RESOLVES, color="0.85", zorder=0)
    ax.text(0.01, 0.02, "below the converged run's own accuracy", transform=ax.transAxes,
            fontsize=7, color="0.4")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("wall time of the solve [s], 2 OpenMP threads")
    ax.set_ylabel("RMS relative front difference (Z <= 3.5)\nagainst our converged a/dx = 80 run")
    ax.set_title("Dam break, Koshizuka & Oka geometry, t = 0.63 s: numerical error against "
                 "cost\n(labels: dx; medians of the repeats)", fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def read_rows(path: Path) -> list[dict]:
    """Per-run rows as written to the CSV, numbers parsed back."""
    def parse(value: str):
        for kind in (int, float):
            try:
                return kind(value)
            except ValueError:
                pass
        return value
    with open(path, newline="") as f:
        return [{key: parse(value) for key, value in row.items()} for row in csv.DictReader(f)]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pysph-python", default=DEFAULT_PYSPH_PYTHON,
                        help="interpreter of the venv that has PySPH 1.0b2")
    parser.add_argument("--dx", type=float, nargs="+", default=[0.04, 0.03])
    parser.add_argument("--ours-only-dx", type=float, nargs="*", default=[],
                        help="coarser dx run by our variants alone, so that the time at "
                             "PySPH's error is interpolated, not bounded")
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--threads", type=int, default=2)
    # PySPH's default linked list crashes at t ~ 0.94 s, after our end time; its spatial
    # hash ('sh') completes longer runs but took 1.5x as long at dx = 0.04 (3.5 s, not 2.3)
    parser.add_argument("--nnps", default="ll", help="PySPH's neighbour search")
    parser.add_argument("--t-final", type=float, default=T_FINAL,
                        help="end time [s]; shorter only to try the script out")
    parser.add_argument("--variants", nargs="+", default=list(OUR_VARIANTS),
                        choices=list(OUR_VARIANTS), help="our scheme variants")
    parser.add_argument("--pysph-variants", nargs="+", default=["wcsph"],
                        choices=list(PYSPH_VARIANTS), help="PySPH's scheme variants")
    parser.add_argument("--csv", default=str(HERE / "results" / "peer_pysph.csv"))
    parser.add_argument("--table-from", metavar="CSV",
                        help="print the summary of the per-run rows of an earlier run, "
                             "running nothing")
    parser.add_argument("--plot", metavar="PNG",
                        help="also draw error against wall time (for this run or --table-from)")
    args = parser.parse_args(argv)
    if args.table_from:
        rows = read_rows(Path(args.table_from))
        summary = medians(rows)
        print(table(summary, args.threads, rows[0]["t_final"]))
        if args.plot:
            plot(summary, Path(args.plot))
        return 0

    if not pysph_available(args.pysph_python):
        print(VENV_HOWTO.format(python=args.pysph_python), file=sys.stderr)
        return 2
    references = {"ko": load_reference("dambreak_front_koshizuka_oka_1996.csv"),
                  "converged": load_reference(CONVERGED_FRONT)}
    original_threads = threads()
    set_threads(args.threads)
    print(f"# {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, {platform.node()}, "
          f"{platform.processor() or platform.machine()}, {os.cpu_count()} CPUs, "
          f"load {os.getloadavg()[0]:.2f}", flush=True)
    rows = []
    with tempfile.TemporaryDirectory(prefix="peer_pysph_") as scratch:
        workdir = Path(scratch)
        for dx in args.ours_only_dx + args.dx:
            for repeat in range(args.repeat):
                # alternate the codes within each repeat so that drifts in machine load
                # hit both
                runs = [lambda v=v, dx=dx: run_pysph(args.pysph_python, v, dx, args.threads,
                                                     workdir, args.t_final, args.nnps)
                        for v in args.pysph_variants if dx not in args.ours_only_dx]
                runs += [lambda v=v, dx=dx: run_ours(v, dx, args.t_final)
                         for v in args.variants]
                for run in runs:
                    row = finish_row(run(), references, dx, repeat)
                    first = next(r for r in rows + [row] if r["dx"] == dx)
                    if row["n_fluid"] != first["n_fluid"]:
                        print(f"warning: {row['code']} has {row['n_fluid']} fluid particles, "
                              f"{first['code']} {first['n_fluid']}", file=sys.stderr)
                    rows.append(row)
                    print(f"dx={dx:g} repeat {repeat} {row['code']:<8s} {row['variant']:<10s} "
                          f"fluid {row['n_fluid']:>6d} steps {row['steps']:>6d} "
                          f"wall {row['wall_s']:7.2f} s  "
                          f"{row['fluid_particle_steps_per_s'] / 1e6:5.2f} M fluid p-steps/s  "
                          f"front error {row['front_error_ko']:.3f} (K&O), "
                          f"{row['front_error_converged']:.3f} (converged)  "
                          f"(t = {row['t_final']:.3f})",
                          flush=True)
    set_threads(original_threads)

    summary = medians(rows)
    print()
    print(table(summary, args.threads, args.t_final))
    if args.plot:
        plot(summary, Path(args.plot))
    csv_path = Path(args.csv)
    csv_path.parent.mkdir(parents=True, exist_ok=True)
    columns = [k for k in rows[0] if k not in ("T", "Z")]
    with open(csv_path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=columns, extrasaction="ignore")
        writer.writeheader()
        writer.writerows(rows)
    print(f"\nper-run rows in {csv_path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
