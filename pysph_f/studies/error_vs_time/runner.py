"""Run a benchmark preset: every (measure, variant, resolution), one process each.

Writes to the output folder, as the runs finish:

- ``bench.csv``: one row per run (measure, variant, resolution, the scheme changes,
  status, particles, steps, wall time, particle-steps per second, peak memory,
  error and the offset from the experiment);
- ``pareto_MEASURE.png``: error against wall time, Pareto-optimal runs ringed;
- ``summary.txt``: per measure, the Pareto-optimal runs and where the default
  scheme stands.
"""

from __future__ import annotations

import csv
import json
import math
import os
import subprocess
import sys
import time
from pathlib import Path

from ...run.provenance import provenance
from .measures import MEASURES
from .pareto import pareto_optimal, plot_error_against_time
from .presets import PRESETS

COLUMNS = ["measure", "variant", "resolution", "changes", "status", "n_particles", "n_fluid",
           "steps", "wall_s", "particle_steps_per_s", "max_rss_mib", "error",
           "experiment_offset", "impact_delay", "position_error", "energy_error",
           "far_surface_error", "crest_error", "threads"]


def run_one(measure: str, variant, resolution: int, threads: int) -> dict:
    job = json.dumps({"measure": measure, "resolution": resolution,
                      "scheme": variant.changes, "threads": threads})
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    done = subprocess.run([sys.executable, "-m", "pysph_f.studies.error_vs_time.worker", job],
                          env=env, capture_output=True, text=True)
    if done.returncode != 0:
        last = (done.stderr.strip().splitlines() or ["no output"])[-1]
        result = {"status": f"crashed: {last}"}
    else:
        result = json.loads(done.stdout.strip().splitlines()[-1])
    row = {key: None for key in COLUMNS}
    row.update(result)
    row.update(measure=measure, variant=variant.name, resolution=resolution,
               changes=" ".join(f"{k}={v}" for k, v in variant.changes.items()) or "-",
               threads=threads)
    return row


def _number(value):
    if value in (None, ""):
        return None
    try:
        return float(value)
    except ValueError:
        return value


def read_rows(path) -> list[dict]:
    with open(path, newline="") as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    for row in rows:
        for key in COLUMNS[5:]:
            # files written before a column was added lack it
            row[key] = _number(row.get(key))
        row["resolution"] = int(row["resolution"])
    return rows


def summarise(rows: list[dict]) -> str:
    lines = []
    for name, measure in MEASURES.items():
        runs = [r for r in rows if r["measure"] == name]
        if not runs:
            continue
        lines += [f"{measure.title}: {measure.error_label} against {measure.reference}",
                  f"  {'variant':<16}{measure.resolution_label:>5}{'particles':>10}{'steps':>8}"
                  f"{'wall s':>9}"
                  f"{'Mpart-steps/s':>14}{'RSS MiB':>9}{'error':>10}{'vs exp.':>9}  status"]
        ok = [r for r in runs if r["status"] == "ok"]
        optimal = pareto_optimal([r["wall_s"] for r in ok], [r["error"] for r in ok])
        marked = {id(r) for r, best in zip(ok, optimal) if best}
        for r in sorted(runs, key=lambda r: (r["variant"], r["resolution"])):
            if r["status"] != "ok":
                lines.append(f"  {r['variant']:<16}{r['resolution']:>5}  {r['status']}")
                continue
            offset = r["experiment_offset"]
            lines.append(
                f"  {r['variant']:<16}{r['resolution']:>5}{int(r['n_particles']):>10}"
                f"{int(r['steps']):>8}{r['wall_s']:>9.2f}{r['particle_steps_per_s'] / 1e6:>14.3f}"
                f"{r['max_rss_mib']:>9.0f}{r['error']:>10.3g}"
                f"{offset if offset is not None and math.isfinite(offset) else float('nan'):>9.3g}"
                f"  {'Pareto' if id(r) in marked else ''}")
        default_optimal = [r["resolution"] for r in ok if id(r) in marked
                           and r["variant"] == "default"]
        lines.append(f"  default scheme Pareto-optimal at {measure.resolution_label} = "
                     f"{', '.join(map(str, default_optimal)) or 'none'}")
        lines.append("")
    return "\n".join(lines)


def run_preset(preset_name: str, out_dir, threads: int = 1, measures=None,
               variants=None, say=print) -> list[dict]:
    preset = PRESETS[preset_name]
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    configurations = list(preset.configurations(measures, variants))
    csv_path = out / "bench.csv"
    info = provenance()
    rows = []
    started = time.perf_counter()
    with open(csv_path, "w", newline="") as f:
        f.write(f"# pysph-f bench --preset {preset_name}, {threads} thread(s), "
                f"pysph_f {info['pysph_f_version']} revision {info['git_revision']}, "
                f"{time.strftime('%Y-%m-%d %H:%M')}\n")
        writer = csv.DictWriter(f, fieldnames=COLUMNS)
        writer.writeheader()
        for k, (measure, variant, resolution) in enumerate(configurations, 1):
            row = run_one(measure, variant, resolution, threads)
            writer.writerow(row)
            f.flush()
            rows.append(row)
            elapsed = time.perf_counter() - started
            detail = (f"error {row['error']:.3g}, {row['wall_s']:.1f} s"
                      if row["status"] == "ok" else row["status"])
            say(f"[{k}/{len(configurations)} {elapsed:6.0f} s] {measure} {variant.name} "
                f"{MEASURES[measure].resolution_label}={resolution}: {detail}")
    write_report(rows, out)
    return rows


def write_report(rows: list[dict], out: Path) -> None:
    for name, measure in MEASURES.items():
        runs = [r for r in rows if r["measure"] == name]
        if runs:
            plot_error_against_time(runs, measure.title, measure.error_label,
                                    measure.reference, out / f"pareto_{name}.png",
                                    measure.resolution_label)
    (out / "summary.txt").write_text(summarise(rows) + "\n")
