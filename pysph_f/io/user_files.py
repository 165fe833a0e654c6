"""Checked reading of the files a user names: case files, motion tables, and the files
of a run folder given back to ``info``, ``plot`` and ``--restart`` (whose contents
pysph_f.io.run_folder_checks checks).

Every problem is a :class:`~pysph_f.errors.CaseError` naming the file (at most a short
excerpt of its name) and the reason: a null byte or an over-long name, a missing or
unreadable file, a folder, FIFO or device where a file belongs, an oversized, empty,
binary or non-UTF-8 file, a damaged HDF5 or JSON file. The type of a file is checked
with ``stat`` before it is opened: opening a FIFO for reading would wait for a writer.
"""

from __future__ import annotations

import errno
import json
import os
import stat
from pathlib import Path

from ..errors import CaseError

#: a case file is a few hundred bytes; this leaves room for long comments
CASE_BYTES = 1 << 20
#: a measured motion history (CSV)
TABLE_BYTES = 64 << 20
#: summary.json: its size grows with the number of probes only
SUMMARY_BYTES = 16 << 20
#: longest file name echoed in full
NAME_LIMIT = 100


def shown(path) -> str:
    """The name of ``path`` for an error line: printable, at most NAME_LIMIT characters."""
    text = os.fsdecode(path) if isinstance(path, (bytes, os.PathLike)) else str(path)
    text = text.encode("unicode_escape", "backslashreplace").decode("ascii") \
        if not text.isprintable() else text
    if len(text) > NAME_LIMIT:
        text = f"{text[:NAME_LIMIT // 2]}...{text[-(NAME_LIMIT // 2 - 3):]}"
    return text


def status(path, what: str = "file") -> os.stat_result:
    """``os.stat(path)``, or a CaseError that says why not."""
    name = shown(path)
    text = os.fsdecode(path) if not isinstance(path, str) else path
    if "\0" in text:
        raise CaseError(name, f"the {what} name contains a null byte")
    if not text:
        raise CaseError("''", f"an empty {what} name")
    try:
        return os.stat(text)
    except FileNotFoundError:
        raise CaseError(name, f"no such {what}") from None
    except NotADirectoryError:
        raise CaseError(name, f"no such {what}: a part of the path is a file, not a folder") \
            from None
    except PermissionError:
        raise CaseError(name, f"the {what} cannot be reached (permission denied)") from None
    except OSError as error:
        if error.errno == errno.ENAMETOOLONG:
            raise CaseError(name, f"the {what} name is too long ({len(text)} characters)") \
                from None
        if error.errno == errno.ELOOP:
            raise CaseError(name, "symbolic links loop") from None
        raise CaseError(name, f"the {what} cannot be read ({error.strerror})") from None


def _kind(mode: int) -> str | None:
    """What a non-regular file is, for the error line (None: a regular file)."""
    if stat.S_ISREG(mode):
        return None
    if stat.S_ISDIR(mode):
        return "a folder"
    if stat.S_ISFIFO(mode):
        return "a FIFO (named pipe)"
    if stat.S_ISSOCK(mode):
        return "a socket"
    return "a device"


def check_file(path, what: str = "file", max_bytes: int | None = None,
               allow_empty: bool = True) -> os.stat_result:
    """A regular, readable file of at most ``max_bytes``; nothing is opened."""
    info = status(path, what)
    name = shown(path)
    kind = _kind(info.st_mode)
    if kind:
        raise CaseError(name, f"is {kind}, not a {what}")
    if not os.access(path, os.R_OK):
        raise CaseError(name, f"the {what} cannot be read (permission denied)")
    if max_bytes is not None and info.st_size > max_bytes:
        raise CaseError(name, f"is {info.st_size:,} bytes, too large for a {what} "
                              f"(at most {max_bytes:,})")
    if not allow_empty and info.st_size == 0:
        raise CaseError(name, f"is empty (0 bytes): a damaged or unfinished {what}")
    return info


def check_folder(path, what: str = "folder") -> None:
    info = status(path, what)
    if not stat.S_ISDIR(info.st_mode):
        raise CaseError(shown(path), f"is {_kind(info.st_mode) or 'a file'}, not a {what}")


def read_text(path, what: str = "file", max_bytes: int = CASE_BYTES) -> str:
    """The UTF-8 text of a checked file."""
    check_file(path, what, max_bytes)
    name = shown(path)
    try:
        data = Path(path).read_bytes()
    except OSError as error:
        raise CaseError(name, f"the {what} cannot be read ({error.strerror})") from None
    null = data.find(b"\0")
    if null >= 0:
        raise CaseError(name, f"holds a null byte at offset {null}: a binary file, not a {what}")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as error:
        raise CaseError(name, f"is not UTF-8 text (byte 0x{data[error.start]:02x} at offset "
                              f"{error.start}): a binary file, or another encoding") from None


def read_json_object(path, what: str = "JSON file", max_bytes: int = SUMMARY_BYTES) -> dict:
    """A JSON object (a dict) from a checked file."""
    text = read_text(path, what, max_bytes)
    name = shown(path)
    if not text.strip():
        raise CaseError(name, f"is empty: a damaged {what}")
    try:
        value = json.loads(text)
    except RecursionError:
        raise CaseError(name, f"is nested too deeply to be a {what}") from None
    except ValueError as error:
        raise CaseError(name, f"is damaged, not valid JSON ({str(error)[:80]})") from None
    if not isinstance(value, dict):
        raise CaseError(name, f"holds a JSON {type(value).__name__}, not the object of a {what}")
    return value


#: the first bytes of every HDF5 file
HDF5_SIGNATURE = b"\x89HDF\r\n\x1a\n"


def check_hdf5(path, what: str = "HDF5 file") -> None:
    """A regular, non-empty file that HDF5 opens."""
    import h5py

    check_file(path, what, allow_empty=False)
    name = shown(path)
    with open(path, "rb") as file:
        head = file.read(len(HDF5_SIGNATURE))
    if head != HDF5_SIGNATURE:  # HDF5 may also find a signature at 512, 1024, ... bytes
        if not h5py.is_hdf5(os.fsdecode(path)):
            raise CaseError(name, f"is not an HDF5 file (damaged, or another kind of file), "
                                  f"so not a {what}")
    try:
        with h5py.File(path, "r", locking=False):
            pass
    except OSError as error:
        raise CaseError(name, f"is damaged: HDF5 cannot open it ({first_line(error)})") \
            from None


def first_line(error: BaseException, limit: int = 80) -> str:
    text = str(error).strip().splitlines()[0] if str(error).strip() else type(error).__name__
    return text if len(text) <= limit else text[:limit - 3] + "..."
