"""Reference data shipped with the package (copies of ../shared/refdata with their
source headers), found in the installed case folder or, in a source checkout, in
the project's cases/ folder."""

from __future__ import annotations

from pathlib import Path

import numpy as np


def cases_dir() -> Path:
    """Folder of the built-in case files and their reference data."""
    package = Path(__file__).resolve().parent.parent   # pysph_f/, this file in pysph_f/io/
    for candidate in (package / "cases", package.parent / "cases"):
        if (candidate / "reference").is_dir():
            return candidate
    raise FileNotFoundError("built-in case folder not found next to the pysph_f package")


def reference_path(name: str) -> Path:
    path = cases_dir() / "reference" / name
    if not path.is_file():
        raise FileNotFoundError(f"reference data {name!r} not found in {path.parent}")
    return path


def load_reference(name: str) -> np.ndarray:
    """Rows of a reference CSV: comment lines start with #, then one header row."""
    with open(reference_path(name)) as f:
        rows = [line for line in f if line.strip() and not line.startswith("#")]
    return np.loadtxt(rows[1:], delimiter=",", ndmin=2)


def reference_header(name: str) -> str:
    """The source block of a reference file, for figure captions and reports."""
    with open(reference_path(name)) as f:
        return "".join(line[2:] for line in f if line.startswith("#"))
