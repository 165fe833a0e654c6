"""The files of a sweep folder (pysph_f.studies.sweep writes them): sweep.json, the
record of the sweep (its case, the swept keys and their values), and sweep.csv, one
row per point."""

from __future__ import annotations

import contextlib
import csv
import io
from pathlib import Path

from . import user_files

SWEEP_FILE = "sweep.json"
TABLE_FILE = "sweep.csv"
#: a point's status in sweep.csv: ok, failed (the run's failure, in error), error (an
#: exception, or its worker died twice), interrupted (continued by the next sweep) or
#: not run; then the run's own columns
RUN_COLUMNS = ("status", "wall_s", "steps", "t", "threads", "error")


def read_table(folder) -> list[dict]:
    """sweep.csv of a sweep folder, numbers as floats, empty cells as None."""
    path = Path(folder) / TABLE_FILE
    text = user_files.read_text(path, "sweep table", 64 * 2**20)
    rows = list(csv.DictReader(io.StringIO(text)))
    for row in rows:
        for key, value in row.items():
            if value == "":
                row[key] = None
            elif key not in ("point", "status", "error"):
                with contextlib.suppress(ValueError):
                    row[key] = float(value)
    return rows


def read_record(folder) -> dict:
    """sweep.json of a sweep folder."""
    return user_files.read_json_object(Path(folder) / SWEEP_FILE, "sweep record")
