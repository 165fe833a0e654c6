"""Where a result came from: the package version and the git revision it was built from."""

from __future__ import annotations

import platform

import numpy as np

from .. import __version__


def git_revision() -> str | None:
    """``git describe --always --dirty`` of the source tree at build time (-dirty: with
    uncommitted changes), or None outside a git checkout."""
    try:
        from .._revision import REVISION
    except ImportError:  # a source tree used without meson (no generated file)
        return None
    return None if REVISION in ("", "unknown") else REVISION


def provenance() -> dict:
    return {"pysph_f_version": __version__, "git_revision": git_revision(),
            "python": platform.python_version(), "numpy": np.__version__}
