"""The package's layers, read from its own imports: no module imports from a layer
above its own, so that data flows one way (case file -> scene -> solver -> files ->
post-processing). Post-processing reads files and the numbers a run recorded: it never
imports the scenes, the case machinery or the run driver, and the run driver never
imports post-processing. A new import that breaks this fails here, naming the line."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

import pysph_f

PACKAGE = Path(pysph_f.__file__).parent

#: each part of the package and the parts it may import (besides itself); the compiled
#: core (_core, _codes, _revision), the errors and the version are below everything
BELOW = {"_core", "_codes", "_revision", "errors", "__version__"}
ALLOWED = {
    "__init__": {"core"},     # the public names
    "theory": set(),
    "progress": set(),
    "core": set(),
    "metrics": {"theory"},
    "io": {"core"},
    "geometry": {"core", "io", "theory"},
    "scenes": {"core", "io", "geometry", "metrics", "theory", "progress"},
    "cases": {"core", "io", "scenes"},
    "run": {"core", "io", "geometry", "metrics", "theory", "scenes", "cases", "progress"},
    "post": {"core", "io", "geometry", "metrics", "theory"},
    "studies": {"core", "io", "geometry", "metrics", "theory", "scenes", "cases", "run",
                "post", "progress"},
    "cli": {"core", "io", "geometry", "metrics", "theory", "scenes", "cases", "run", "post",
            "studies", "progress"},
    "__main__": {"cli"},
}


def part_of(module: str) -> str:
    """pysph_f.run.driver -> run; pysph_f.cases -> cases."""
    return module.split(".")[1] if module.count(".") else "__init__"


def imported_modules(source: str, module: str, is_package: bool = False):
    """(line, absolute module) of every pysph_f import in ``source``, the text of the
    module named ``module`` (a package's __init__ with ``is_package``)."""
    parts = module.split(".")
    package = parts if is_package else parts[:-1]
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = package[:len(package) - (node.level - 1)]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            # "from pysph_f import x" names modules or the root's public names
            names = [f"{target}.{alias.name}" for alias in node.names] \
                if target == "pysph_f" else [target]
            for name in names:
                if name.startswith("pysph_f."):
                    yield node.lineno, name
        elif isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.startswith("pysph_f."):
                    yield node.lineno, alias.name


def violations(source: str, module: str, is_package: bool = False) -> list[str]:
    """The imports of ``module`` from a part of the package it may not import."""
    own = part_of(module)
    own_allowed = set() if own in BELOW else ALLOWED.get(own)
    if own_allowed is None:
        return [f"{module}: the part {own!r} has no place in the layers"]
    found = []
    for line, imported in imported_modules(source, module, is_package):
        part = part_of(imported)
        if part not in BELOW and part != own and part not in own_allowed:
            found.append(f"{module}:{line} imports {imported}: {own} may import only "
                         f"{sorted(own_allowed)}")
    return found


MODULES = sorted(path for path in PACKAGE.rglob("*.py") if "__pycache__" not in path.parts)


def module_name(path: Path) -> str:
    parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


@pytest.mark.parametrize("path", MODULES, ids=lambda path: str(path.relative_to(PACKAGE)))
def test_no_module_imports_from_a_layer_above_it(path):
    assert violations(path.read_text(), module_name(path), path.name == "__init__.py") == []


def test_the_check_finds_an_import_from_above():
    """Post-processing that builds a scene, and a driver that draws figures, are caught;
    a scene that uses the core is not."""
    assert violations("from ..scenes import DamBreak\n", "pysph_f.post.figures")
    assert violations("from ..post.figures import make_figures\n", "pysph_f.run.driver")
    assert violations("from pysph_f.cases import load_case\n", "pysph_f.post.sloshing")
    assert not violations("from ..core.solver import Solver\n", "pysph_f.scenes.base")
