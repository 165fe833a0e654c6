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
import tomllib
import types
import typing
from dataclasses import dataclass
from importlib.resources.abc import Traversable
from pathlib import Path

from .errors import CaseError
from .io.h5part import FIELDS, REQUIRED_FIELDS
from .scenes.base import Scene
from .scheme import Scheme

SECTIONS = ("case", "scene", "scheme", "run", "output")
#: snapshots of a run whose [output] interval is not given
DEFAULT_SNAPSHOTS = 50


@dataclass(frozen=True)
class RunSettings:
    t_end: float
    probe_interval: float


@dataclass(frozen=True)
class OutputSettings:
    interval: float
    fields: tuple[str, ...] = FIELDS
    checkpoint_every: int = 1
    figures: bool = True
    animation: bool = False


@dataclass
class Case:
    """A validated case: the scene (with its scheme), how long to run and what to write."""

    name: str
    description: str
    scene: Scene
    run: RunSettings
    output: OutputSettings
    warnings: list[str] = dataclasses.field(default_factory=list)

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


def read_case_document(spec: str) -> tuple[dict, str]:
    """The TOML document of a built-in case name or a case file, and its default name."""
    builtin = builtin_cases()
    path = Path(spec)
    if spec in builtin and not path.is_file():
        text, name, where = builtin[spec].read_text(), spec, f"built-in case {spec}"
    elif path.suffix == ".toml" or path.is_file():
        if not path.is_file():
            raise CaseError(spec, "no such case file")
        text, name, where = path.read_text(), path.stem, str(path)
    else:
        raise CaseError(spec, "not a built-in case (" + (", ".join(builtin) or "none found")
                        + ") nor a .toml file")
    try:
        return tomllib.loads(text), name
    except tomllib.TOMLDecodeError as error:
        raise CaseError(where, f"invalid TOML: {error}") from None


def load_case(spec: str, overrides: list[str] = ()) -> Case:
    """Read, override and validate a case: a built-in name or a path to a .toml file."""
    document, name = read_case_document(spec)
    apply_overrides(document, overrides)
    return case_from_document(document, name)


# --- --set overrides -----------------------------------------------------------------

def parse_override(text: str) -> tuple[str, str, object]:
    """``section.key=value`` -> (section, key, value). The value is read as a TOML
    value (``40``, ``1.5``, ``true``, ``["x", "y"]``) and else taken as a bare string."""
    target, separator, raw = text.partition("=")
    parts = target.strip().split(".")
    if not separator or len(parts) != 2 or not all(parts):
        raise CaseError(f"--set {text}", "expected section.key=value, "
                                         "for example scene.resolution=40")
    try:
        value = tomllib.loads(f"value = {raw.strip()}")["value"]
    except tomllib.TOMLDecodeError:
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
    return f"{_TOML_TYPES.get(type(value), type(value).__name__)} {value!r}"


def coerce(key: str, value, hint):
    """``value`` checked against the type annotation ``hint`` (ints accepted for floats,
    arrays for tuples); raises CaseError naming ``key``."""
    origin, args = typing.get_origin(hint), typing.get_args(hint)
    if hint is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise CaseError(key, f"expected a number, got {_describe(value)}")
        return float(value)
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
            raise CaseError(key, f"{value!r} is not one of {', '.join(map(repr, args))}")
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
            close = difflib.get_close_matches(key, known, n=1)
            hint = f"did you mean {close[0]}? " if close else ""
            raise CaseError(f"{section}.{key}", f"unknown key; {hint}known: {', '.join(known)}")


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


def _positive(key: str, value: float) -> float:
    if not value > 0 or value == float("inf"):
        raise CaseError(key, f"must be a positive, finite number, got {value}")
    return value


def case_from_document(document: dict, default_name: str) -> Case:
    """Validate a parsed case document and build its scene."""
    for section in document:
        if section not in SECTIONS:
            reason = "unknown table" if isinstance(document[section], dict) else \
                "unknown top-level key (keys belong in a table such as [scene])"
            raise CaseError(section, f"{reason}; known tables: {', '.join(SECTIONS)}")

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
        raise CaseError("case.scene", f"unknown scene {scene_name!r}; known: "
                                      + ", ".join(scenes))
    scene_class = scenes[scene_name]
    name = case_table.get("name", default_name)
    if not name or "/" in name or name.startswith("."):
        raise CaseError("case.name", f"{name!r} cannot name a run folder")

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
    run = RunSettings(
        t_end=_positive("run.t_end", coerce("run.t_end", run_table.get(
            "t_end", scene.default_t_end), float)),
        probe_interval=_positive("run.probe_interval", coerce("run.probe_interval", run_table.get(
            "probe_interval", scene.default_probe_interval), float)))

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
    values.setdefault("interval", scene_interval or t_end / DEFAULT_SNAPSHOTS)
    _positive("output.interval", values["interval"])
    fields = values.get("fields", FIELDS)
    for name in fields:
        if name not in FIELDS:
            raise CaseError("output.fields", f"unknown field {name!r}; known: {', '.join(FIELDS)}")
    # geometry and identity are always written; keep the declared order canonical
    values["fields"] = tuple(name for name in FIELDS if name in set(fields) | set(REQUIRED_FIELDS))
    if values.get("checkpoint_every", 1) < 1:
        raise CaseError("output.checkpoint_every", f"must be >= 1, got {values['checkpoint_every']}")
    return OutputSettings(**values)
