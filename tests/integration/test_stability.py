"""The stability suite (pysph_f.studies.stability). The quick versions run here: each case reports
its criterion and measurement, the report and CSV are written, and the cases that must
hold even small and short do. The full suite, ``pysph-f stability``, is marked slow, one
test a case."""

import csv

import pytest

from pysph_f.cli import main
from pysph_f.studies import stability

#: the quick cases the default suite runs (seconds each); the quick sloshing CFL sweep,
#: violent impact and rotating patch take a minute together: the slow test runs them
QUICK_SUBSET = ["long_hydrostatic", "perturbed_start_0.1", "perturbed_start_0.2",
                "cfl_sweep", "ladder_hydrostatic", "ladder_rotating-patch",
                "unstable_on_purpose"]


def check_report(folder, results, names):
    """The suite's CSV and report hold every case run, each with its criterion, its
    measurement, its verdict and its figure."""
    assert [result.case for result in results] == names
    rows = list(csv.DictReader(open(folder / "stability.csv", encoding="utf-8")))
    assert [row["case"] for row in rows] == names
    report = (folder / "report.txt").read_text()
    for result in results:
        assert result.criterion and result.measured
        assert f"{result.case}: {'PASS' if result.passed else 'FAIL'}" in report
        if result.figure:
            assert (folder / result.figure).is_file()


def test_quick_cases_write_their_report(tmp_path):
    assert set(QUICK_SUBSET) <= set(stability.case_names(quick=True))
    results = stability.run_stability(tmp_path, quick=True, only=QUICK_SUBSET,
                                      echo=lambda line: None)
    check_report(tmp_path, results, QUICK_SUBSET)
    passed = {result.case: result.passed for result in results}
    # still water stays still, no CFL up to 0.4 blows up or writes NaN, even small, and
    # the run unstable on purpose stops with a typed error and a finite last state
    assert passed["long_hydrostatic"] and passed["cfl_sweep"] and passed["unstable_on_purpose"]


@pytest.mark.slow
def test_quick_suite_writes_its_report(tmp_path):
    """`pysph-f stability --quick`, every case."""
    results = stability.run_stability(tmp_path, quick=True, echo=lambda line: None)
    check_report(tmp_path, results, stability.case_names(quick=True))
    passed = {result.case: result.passed for result in results}
    assert passed["long_hydrostatic"] and passed["cfl_sweep"]


def test_cfl_sweep_names_the_largest_stable_value(tmp_path):
    result = stability.cfl_sweep(quick=True, out=tmp_path)
    assert "largest stable CFL: antuono" in result.measured
    assert "NON-FINITE" not in result.measured


def test_unknown_stability_case_is_one_line(capsys):
    with pytest.raises(SystemExit) as exit_:
        main(["stability", "--only", "no_such_case"])
    assert exit_.value.code == 2
    assert "no_such_case" in capsys.readouterr().err


#: cases measured by `pysph-f stability` as not met yet (name: reason), so that a pass is
#: noticed; none since the perturbed start is watched to t* = 60 (2026-12-17)
KNOWN_FAILING: dict[str, str] = {}


@pytest.mark.slow
@pytest.mark.parametrize("name", [
    pytest.param(name, marks=pytest.mark.xfail(strict=True, reason=KNOWN_FAILING[name]))
    if name in KNOWN_FAILING else name for name in stability.all_names()])
def test_full_stability_case(name, tmp_path):
    """`pysph-f stability`: the case meets its criterion (pysph_f/studies/stability.py
    states each)."""
    [result] = stability.run_stability(tmp_path, only=[name], echo=print)
    assert result.passed, result.measured
