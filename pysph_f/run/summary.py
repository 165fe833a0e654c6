"""summary.json: what a run did, in numbers (counts, timings, time steps, probe extremes)."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from ..core.particles import BODY, FLUID, WALL
from ..core.probes import ProbeSeries
from ..core.solver import Solver
from ..io.atomic import write_text_atomically


def _finite_or_none(value: float) -> float | None:
    return float(value) if math.isfinite(value) else None


def probe_extremes(series: ProbeSeries) -> dict:
    """Per probe: min and max with their times, and the final value (None when the
    probe never had a value, for example an elevation probe above dry ground)."""
    times, values = series.times, series.values
    extremes = {}
    for column, probe in enumerate(series.probes):
        column_values = values[:, column] if len(times) else np.zeros(0)
        valid = np.isfinite(column_values)
        entry = {"unit": probe.unit, "min": None, "t_min": None, "max": None, "t_max": None,
                 "final": None}
        if valid.any():
            masked_low = np.where(valid, column_values, np.inf)
            masked_high = np.where(valid, column_values, -np.inf)
            low, high = int(np.argmin(masked_low)), int(np.argmax(masked_high))
            entry.update(min=float(column_values[low]), t_min=float(times[low]),
                         max=float(column_values[high]), t_max=float(times[high]),
                         final=_finite_or_none(column_values[-1]))
        extremes[probe.name] = entry
    return extremes


def run_summary(case_name: str, scene_name: str, solver: Solver, t_end: float, status: str,
                wall_seconds: float, extra: dict) -> dict:
    stats, kind = solver.stats, solver.particles.kind
    return {
        "case": case_name,
        "scene": scene_name,
        "status": status,
        "n_fluid": int(np.count_nonzero(kind == FLUID)),
        "n_wall": int(np.count_nonzero(kind == WALL)),
        "n_body": int(np.count_nonzero(kind == BODY)),
        "steps": solver.step,
        "t": solver.t,
        "t_end": t_end,
        "wall_s": wall_seconds,
        "solver_wall_s": stats.wall_seconds,
        "neighbour_sort_s": stats.sort_seconds,
        "body_motion_s": stats.motion_seconds,
        "probes_s": stats.probe_seconds,
        "fluid_captured_by_bodies": stats.fluid_captured,
        "particle_steps_per_s": stats.particle_steps_per_second,
        "dt_min": _finite_or_none(stats.dt_min) if stats.steps else None,
        "dt_mean": stats.dt_mean if stats.steps else None,
        "dt_max": stats.dt_max if stats.steps else None,
        "probes": probe_extremes(solver.series),
        **extra,
    }


def write_summary(path: Path, summary: dict) -> None:
    write_text_atomically(path, json.dumps(summary, indent=2, allow_nan=False) + "\n")
