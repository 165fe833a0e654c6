"""Case files: the registry of scenes and built-in cases, type checking, overrides and
the resolved case (every parameter, defaults included)."""

import tomllib

import pytest

from pysph_f import CaseError, Scheme
from pysph_f.cases import (builtin_cases, case_from_document, coerce, load_case,
                           parse_override, scene_classes)
from pysph_f.scenes import HydrostaticTank


def test_registry_holds_the_scenes_and_the_built_in_cases():
    assert scene_classes()["hydrostatic"] is HydrostaticTank
    assert "hydrostatic" in builtin_cases()
    for name in builtin_cases():
        load_case(name)  # every shipped case file is valid


def test_resolved_case_has_every_parameter():
    case = load_case("hydrostatic")
    resolved = case.resolved()
    assert resolved["scene"]["wall_height"] == 1.5  # a default derived by the scene
    assert resolved["scheme"] == Scheme().as_dict()
    assert resolved["run"]["t_end"] == pytest.approx(50 * case.scene.time_scale)
    assert resolved["output"]["interval"] == 0.32
    again = case_from_document(resolved, "again")
    assert again.resolved() == resolved


def test_overrides_are_toml_values_or_bare_strings():
    assert parse_override("scene.resolution=40") == ("scene", "resolution", 40)
    assert parse_override("scheme.kernel=cubic_spline") == ("scheme", "kernel", "cubic_spline")
    assert parse_override("output.fields=[\"p\", \"u\"]") == ("output", "fields", ["p", "u"])
    assert parse_override("output.figures=false") == ("output", "figures", False)
    for bad in ("scene", "scene=1", "a.b.c=1", ".x=1"):
        with pytest.raises(CaseError, match="expected section.key=value"):
            parse_override(bad)


def test_override_takes_precedence_over_the_file(tmp_path):
    path = tmp_path / "tank.toml"
    path.write_text('[case]\nscene = "hydrostatic"\nname = "my-tank"\n[scene]\nresolution = 12\n')
    case = load_case(str(path), ["scene.resolution=16", "scheme.alpha=0.02"])
    assert case.name == "my-tank"
    assert case.scene.resolution == 16 and case.scene.scheme.alpha == 0.02


@pytest.mark.parametrize("hint, value, expected", [
    (float, 2, 2.0), (int, 3, 3), (bool, True, True), (str, "a", "a"),
    (float | None, None, None), (tuple[float, ...], [1, 2.5], (1.0, 2.5)),
    (tuple[float, float], [1, 2], (1.0, 2.0)),
])
def test_coerce_accepts(hint, value, expected):
    assert coerce("k", value, hint) == expected


@pytest.mark.parametrize("hint, value, message", [
    (float, True, "expected a number, got boolean"), (int, 2.0, "expected an integer"),
    (str, 1, "expected a string"), (tuple[float, ...], 1.0, "expected an array"),
    (tuple[float, ...], [1, "x"], r"k\[1\]: expected a number"),
    (tuple[float, float], [1], "expected 2 values"),
])
def test_coerce_refuses(hint, value, message):
    with pytest.raises(CaseError, match=message):
        coerce("k", value, hint)


def test_shipped_case_file_is_plain_toml():
    text = builtin_cases()["hydrostatic"].read_text()
    assert tomllib.loads(text)["case"]["scene"] == "hydrostatic"
