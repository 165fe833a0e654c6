"""Replace a file in one step, so that a reader or a crash never sees it half written."""

from __future__ import annotations

import os
from contextlib import contextmanager
from pathlib import Path


@contextmanager
def replaced_atomically(path: Path):
    """Yield a temporary path beside ``path``; on success it is synced and renamed
    onto ``path`` (atomic on POSIX), on failure it is removed and ``path`` is untouched."""
    path = Path(path)
    temporary = path.with_name(f".{path.name}.tmp")
    try:
        yield temporary
        with open(temporary, "rb") as written:
            os.fsync(written.fileno())
        os.replace(temporary, path)
    finally:
        temporary.unlink(missing_ok=True)


def write_text_atomically(path: Path, text: str) -> None:
    with replaced_atomically(path) as temporary:
        temporary.write_text(text)
