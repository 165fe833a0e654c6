"""Case files: TOML descriptions of a run, validated before anything runs.

A case file has up to five tables::

    [case]    scene = "hydrostatic"   which scene (required); name, description
    [scene]   the scene's parameters; the ones left out take the scene's defaults
    [scheme]  numerical options (pysph_f.Scheme)
    [run]     t_end [s] (default: the scene's standard run), probe_interval [s]
    [output]  interval [s] between snapshots, fields, checkpoint_every (snapshots
              between checkpoints), figures, animation

Any key can be set from the command line as ``--set section.key=value``, with the
same checks as in the file. Every problem is a :class:`CaseError` naming the key
(``scene.depth``) and the reason. The built-in cases are the files of the package's
``cases/`` folder; ``pysph-f run NAME`` finds them by their file name.
"""

from __future__ import annotations

import dataclasses
import difflib
import importlib.resources
import math
import os
import tomllib
import types
import typing
from dataclasses import dataclass
from importlib.resources.abc import Traversable
from pathlib import Path

from .core.scheme import Scheme
from .errors import CaseError
from .io import user_files
from .io.h5part import FIELDS, REQUIRED_FIELDS
from .io.run_directory import RunDirectory
from .scenes.base import Scene
from .scenes.checks import excerpt

SECTIONS = ("case", "scene", "scheme", "run", "output")
#: snapshots of a run whose [output] interval is not given
DEFAULT_SNAPSHOTS = 50


@dataclass(frozen=True)
class RunSettings:
    t_end: float
    probe_interval: float

    def __post_init__(self):  # also when built in Python, not from a case file
        for key in ("t_end", "probe_interval"):
            _positive(f"run.{key}", getattr(self, key))


@dataclass(frozen=True)
class OutputSettings:
    interval: float
    fields: tuple[str, ...] = FIELDS
    checkpoint_every: int = 1
    figures: bool = True
    animation: bool = False

    def __post_init__(self):
        _positive("output.interval", self.interval)
        if isinstance(self.fields, str) or not all(name in FIELDS for name in self.fields):
            raise CaseError("output.fields", f"{excerpt(self.fields)} are not fields of "
                                             f"{', '.join(FIELDS)}")
        if isinstance(self.checkpoint_every, bool) or not isinstance(self.checkpoint_every, int) \
                or self.checkpoint_every < 1:
            raise CaseError("output.checkpoint_every",
                            f"must be >= 1, got {excerpt(self.checkpoint_every)}")
        for key in ("figures", "animation"):
            if not isinstance(getattr(self, key), bool):
                raise CaseError(f"output.{key}", f"must be true or false, got "
                                                 f"{excerpt(getattr(self, key))}")


@dataclass
class Case:
    """A validated case: the scene (with its scheme), how long to run and what to write."""

    name: str
    description: str
    scene: Scene
    run: RunSettings
    output: OutputSettings
    warnings: list[str] = dataclasses.field(default_factory=list)
    #: the case file it was read from (None: a built-in case, or built in Python)
    source: Path | None = None

    def resolved(self) -> dict:
        """Every parameter, defaults included: the document that reproduces this case."""
        scene = {f.name: _plain(getattr(self.scene, f.name)) for f in _scene_fields(type(self.scene))}
        return {
            "case": {"name": self.name, "scene": self.scene.name,
                     "description": self.description},
            "scene": scene,
            "scheme": self.scene.scheme.as_dict(),
            "run": dataclasses.asdict(self.run),
            "output": {key: _plain(value)
                       for key, value in dataclasses.asdict(self.output).items()},
        }


def _plain(value):
    return list(value) if isinstance(value, tuple) else value


# --- scenes --------------------------------------------------------------------------

def scene_classes() -> dict[str, type[Scene]]:
    """The built-in scenes by name (a case's ``case.scene``): every concrete Scene
    defined in pysph_f.scenes (which this module imported, with Scene), so a new scene
    needs only its module, imported by the package, and its case files."""
    found: dict[str, type[Scene]] = {}
    pending = [Scene]
    while pending:
        cls = pending.pop()
        pending.extend(cls.__subclasses__())
        if (cls is not Scene and not getattr(cls, "__abstractmethods__", None)
                and "name" in vars(cls) and cls.__module__.startswith("pysph_f.scenes.")):
            found[cls.name] = cls
    return dict(sorted(found.items()))


def _scene_fields(cls: type[Scene]) -> list[dataclasses.Field]:
    return [f for f in dataclasses.fields(cls) if f.init and f.name != "scheme"]


# --- built-in case files -----------------------------------------------------------

def builtin_cases() -> dict[str, Traversable]:
    """Case files shipped with the package, by name (the file name without .toml)."""
    folder = importlib.resources.files("pysph_f") / "cases"
    if not folder.is_dir():
        return {}
    files = [entry for entry in folder.iterdir() if entry.name.endswith(".toml")]
    return {entry.name[:-len(".toml")]: entry for entry in sorted(files, key=lambda e: e.name)}


def _exists(spec: str) -> bool:
    try:
        os.stat(spec)
    except (OSError, ValueError):  # missing, unreadable, too long, a null byte
        return False
    return True


def _case_text(spec) -> tuple[str, str, str, Path | None]:
    """(TOML text, default case name, where it came from, the file or None)."""
    if not isinstance(spec, (str, os.PathLike)):
        raise CaseError("case", f"expected a case name or a file name, got {excerpt(spec)}")
    spec = os.fspath(spec)
    builtin = builtin_cases()
    exists = _exists(spec)
    if spec in builtin and not (exists and os.path.isfile(spec)):
        return builtin[spec].read_text(), spec, f"built-in case {spec}", None
    if spec.endswith(".toml") or exists:
        text = user_files.read_text(spec, "case file", user_files.CASE_BYTES)
        return text, Path(spec).stem, user_files.shown(spec), Path(spec)
    raise CaseError(user_files.shown(spec), "not a built-in case ("
                    + (", ".join(builtin) or "none found") + ") nor a .toml file")


def _parse_toml(text: str, where: str) -> dict:
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as error:
        raise CaseError(where, f"invalid TOML: {error}") from None
    except RecursionError:
        raise CaseError(where, "invalid TOML: arrays or tables nested too deeply") from None
    except ValueError as error:  # an integer of thousands of digits
        raise CaseError(where, f"invalid TOML: {str(error)[:80]}") from None


def read_case_document(spec: str) -> tuple[dict, str]:
    """The TOML document of a built-in case name or a case file, and its default name."""
    text, name, where, _ = _case_text(spec)
    return _parse_toml(text, where), name


def load_case(spec: str, overrides: list[str] = ()) -> Case:
    """Read, override and validate a case: a built-in name or a path to a .toml file."""
    text, name, where, source = _case_text(spec)
    document = _parse_toml(text, where)
    apply_overrides(document, overrides)
    case = case_from_document(document, name)
    case.source = source
    return case


def recorded_case(run_folder) -> Case:
    """The case a run folder's snapshots record (every parameter, resolved when the run
    started), validated and built again: for scripts that study finished runs with the
    scene's own methods. Post-processing reads the recorded numbers instead."""
    directory = run_folder if isinstance(run_folder, RunDirectory) else RunDirectory(run_folder)
    document = directory.metadata()["case"]
    return case_from_document(document, document["case"]["name"])


# --- --set overrides -----------------------------------------------------------------

def parse_override(text: str) -> tuple[str, str, object]:
    """``section.key=value`` -> (section, key, value). The value is read as a TOML
    value (``40``, ``1.5``, ``true``, ``["x", "y"]``) and else taken as a bare string."""
    target, separator, raw = text.partition("=")
    parts = target.strip().split(".")
    if not separator or len(parts) != 2 or not all(parts):
        raise CaseError(f"--set {_short(text)}", "expected section.key=value, "
                                         "for example scene.resolution=40")
    try:
        value = tomllib.loads(f"value = {raw.strip()}")["value"]
    except RecursionError:
        raise CaseError(f"--set {_short(target)}", "the value is nested too deeply") from None
    except ValueError:  # not TOML (TOMLDecodeError), or an integer of thousands of digits
        value = raw.strip()
    return parts[0], parts[1], value


def apply_overrides(document: dict, overrides: list[str]) -> None:
    for text in overrides:
        section, key, value = parse_override(text)
        table = document.setdefault(section, {})
        if not isinstance(table, dict):
            raise CaseError(section, "is a value, not a table")
        table[key] = value


# --- validation ----------------------------------------------------------------------

_TOML_TYPES = {bool: "boolean", int: "integer", float: "float", str: "string",
               list: "array", dict: "table"}


def _describe(value) -> str:
    return f"{_TOML_TYPES.get(type(value), type(value).__name__)} {excerpt(value)}"


def _short(text: str, limit: int = 60) -> str:
    """A key or table name for an error line: printable, at most ``limit`` characters."""
    text = str(text)
    if not text.isprintable():
        text = text.encode("unicode_escape").decode("ascii")
    return text if len(text) <= limit else f"{text[:limit - 5]}...{text[-2:]}"


def coerce(key: str, value, hint):
    """``value`` checked against the type annotation ``hint`` (ints accepted for floats,
    arrays for tuples); raises CaseError naming ``key``."""
    origin, args = typing.get_origin(hint), typing.get_args(hint)
    if hint is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise CaseError(key, f"expected a number, got {_describe(value)}")
        try:
            return float(value)
        except OverflowError:
            raise CaseError(key, f"must be a finite number, got an integer of "
                                 f"{len(str(value))} digits") from None
    if hint in (int, bool, str):
        if type(value) is not hint:
            expected = {int: "an integer", bool: "true or false", str: "a string"}[hint]
            raise CaseError(key, f"expected {expected}, got {_describe(value)}")
        return value
    if origin in (typing.Union, types.UnionType):
        options = [arg for arg in args if arg is not type(None)]
        if value is None and len(options) < len(args):
            return None
        if len(options) == 1:
            return coerce(key, value, options[0])
        for option in options:
            try:
                return coerce(key, value, option)
            except CaseError:
                continue
        raise CaseError(key, f"got {_describe(value)}, expected one of {options}")
    if origin is typing.Literal:
        if value not in args:
            raise CaseError(key, f"{excerpt(value)} is not one of {', '.join(map(repr, args))}")
        return value
    if origin in (tuple, list):
        if not isinstance(value, (list, tuple)):
            raise CaseError(key, f"expected an array, got {_describe(value)}")
        if origin is tuple and args and args[-1] is not Ellipsis:
            if len(value) != len(args):
                raise CaseError(key, f"expected {len(args)} values, got {len(value)}")
            items = [coerce(f"{key}[{i}]", item, arg) for i, (item, arg) in
                     enumerate(zip(value, args))]
        else:
            item_hint = args[0] if args else typing.Any
            items = [coerce(f"{key}[{i}]", item, item_hint) for i, item in enumerate(value)]
        return tuple(items) if origin is tuple else items
    return value  # an annotation this checker does not know: the scene validates it


def _check_keys(section: str, table, known: list[str]) -> None:
    if not isinstance(table, dict):
        raise CaseError(section, f"expected a table [{section}], got {_describe(table)}")
    for key in table:
        if key not in known:
            close = difflib.get_close_matches(key[:100], known, n=1)
            hint = f"did you mean {close[0]}? " if close else ""
            raise CaseError(f"{section}.{_short(key)}",
                            f"unknown key; {hint}known: {', '.join(known)}")


def _typed_table(section: str, table: dict, cls) -> dict:
    """Keys of ``table`` checked against the dataclass ``cls``'s fields and types."""
    fields = [f for f in dataclasses.fields(cls) if f.init and f.name != "scheme"]
    _check_keys(section, table, [f.name for f in fields])
    hints = typing.get_type_hints(cls)
    return {key: coerce(f"{section}.{key}", value, hints[key]) for key, value in table.items()}


def _prefixed(section: str, error: CaseError) -> CaseError:
    parameter = error.parameter
    if not parameter.startswith(section + "."):
        parameter = f"{section}.{parameter}"
    return CaseError(parameter, error.reason)


#: a case name is a folder name: the file systems' NAME_MAX is 255 bytes
NAME_BYTES = 200


def _check_run_name(name: str) -> None:
    if not name or "/" in name or name.startswith(".") or not name.isprintable():
        raise CaseError("case.name", f"{excerpt(name)} cannot name a run folder")
    if len(name.encode()) > NAME_BYTES:
        raise CaseError("case.name", f"{excerpt(name)} is {len(name.encode())} bytes long; a "
                                     f"run folder's name takes at most {NAME_BYTES}")


def _positive(key: str, value: float) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise CaseError(key, f"expected a number, got {_describe(value)}")
    try:
        finite = math.isfinite(value)
    except OverflowError:
        finite = False
    if not (finite and value > 0):
        raise CaseError(key, f"must be a positive, finite number, got "
                             f"{value if finite or isinstance(value, float) else 'a huge integer'}")
    return value


def _derived(key: str, value: float, what: str) -> float:
    """A default derived from the scene's parameters: if it is unusable, the scene's
    parameters are to blame, not the key that was left out."""
    if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
        raise CaseError("scene", f"the scene's {what} is {value}, not a positive finite "
                                 f"number: check its parameters, or set {key}")
    return float(value)


def _run_value(table: dict, key: str, default: float) -> float:
    name = f"run.{key}"
    if key not in table:
        return _derived(name, default, {"t_end": "standard run length",
                                        "probe_interval": "probe interval"}[key])
    return _positive(name, coerce(name, table[key], float))


def case_from_document(document: dict, default_name: str) -> Case:
    """Validate a parsed case document and build its scene."""
    for section in document:
        if section not in SECTIONS:
            reason = "unknown table" if isinstance(document[section], dict) else \
                "unknown top-level key (keys belong in a table such as [scene])"
            raise CaseError(_short(section), f"{reason}; known tables: {', '.join(SECTIONS)}")

    case_table = document.get("case", {})
    _check_keys("case", case_table, ["scene", "name", "description"])
    for key in case_table:
        coerce(f"case.{key}", case_table[key], str)
    if "scene" not in case_table:
        raise CaseError("case.scene", "missing: name the scene, one of "
                                      + ", ".join(scene_classes()))
    scenes = scene_classes()
    scene_name = case_table["scene"]
    if scene_name not in scenes:
        raise CaseError("case.scene", f"unknown scene {excerpt(scene_name)}; known: "
                                      + ", ".join(scenes))
    scene_class = scenes[scene_name]
    name = case_table.get("name", default_name)
    _check_run_name(name)

    scheme_values = _typed_table("scheme", document.get("scheme", {}), Scheme)
    try:
        scheme = Scheme(**scheme_values)
    except CaseError as error:
        raise _prefixed("scheme", error) from None

    scene_values = _typed_table("scene", document.get("scene", {}), scene_class)
    try:
        scene = scene_class(**scene_values, scheme=scheme)
    except CaseError as error:
        raise _prefixed("scene", error) from None
    except ValueError as error:  # geometry helpers (lattice) raise plain ValueErrors
        raise CaseError("scene", str(error)) from None

    run_table = document.get("run", {})
    _check_keys("run", run_table, ["t_end", "probe_interval"])
    run = RunSettings(t_end=_run_value(run_table, "t_end", scene.default_t_end),
                      probe_interval=_run_value(run_table, "probe_interval",
                                                scene.default_probe_interval))

    output = _output_settings(document.get("output", {}), run.t_end,
                              scene.default_output_interval)
    description = case_table.get("description", scene_class.description)
    return Case(name=name, description=description, scene=scene, run=run, output=output,
                warnings=list(scene.warnings()))


def _output_settings(table: dict, t_end: float, scene_interval: float | None) -> OutputSettings:
    known = [f.name for f in dataclasses.fields(OutputSettings)]
    _check_keys("output", table, known)
    hints = typing.get_type_hints(OutputSettings)
    values = {key: coerce(f"output.{key}", value, hints[key]) for key, value in table.items()}
    if "interval" in values:
        _positive("output.interval", values["interval"])
    else:
        values["interval"] = _derived("output.interval",
                                      scene_interval or t_end / DEFAULT_SNAPSHOTS,
                                      "output interval")
    fields = values.get("fields", FIELDS)
    for name in fields:
        if name not in FIELDS:
            raise CaseError("output.fields", f"unknown field {excerpt(name)}; known: "
                                             f"{', '.join(FIELDS)}")
    # geometry and identity are always written; keep the declared order canonical
    values["fields"] = tuple(name for name in FIELDS if name in set(fields) | set(REQUIRED_FIELDS))
    if values.get("checkpoint_every", 1) < 1:
        raise CaseError("output.checkpoint_every", f"must be >= 1, got {values['checkpoint_every']}")
    return OutputSettings(**values)
