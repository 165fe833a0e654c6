"""Every validation script still runs: its quick mode, in the default suite.

What this guards is staleness, not accuracy. Each script under validation/ (found by
glob, so that a new script without a quick mode, or without an entry in CHECKS, fails
here) runs as ``python SCRIPT --quick --out DIR`` in a fresh folder, on one thread, with
matplotlib's Agg backend: it must exit 0 within TIMEOUT_S and leave in DIR what its
full mode writes (reports, references, saved series, figures), with finite numbers in
the shape that mode gives them (so many lines of the report, so many columns, no nan),
so that an analysis broken by a change of the package fails here, and not only a
crash. It must not touch the stored results (validation/*/reference_output/,
cases/reference/). Whether the numbers are right is held by the other tests of
tests/validation/ and by the slow runs (``pytest -m slow``); the quick runs are far too
coarse to say.

Checked by breaking it on purpose, once each: sloshing_validation.py calling the
sloshing tank's former ``scene.linear_amplitudes()`` (the theory moved to
``scene.tank_theory()``) fails on the exit status; p1_sensitivity.py giving
pressure_metrics its span backwards, ``(t_end, 2.3)``, exits 0 and fails on the nan of
its mean difference; a new script with no entry in CHECKS fails at once.
"""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
VALIDATION = ROOT / "validation"
SCRIPTS = sorted(path.relative_to(VALIDATION).as_posix() for path in VALIDATION.rglob("*.py"))
#: stored results that no quick mode may write
STORED = [ROOT / "cases" / "reference", *sorted(VALIDATION.glob("*/reference_output"))]
#: each quick mode takes seconds on one thread; the limit is for a loaded machine
TIMEOUT_S = 300

#: a number as the reports print it, nan and inf included (so that they fail the checks)
F = r"([-+]?(?:\d+\.?\d*(?:e[-+]?\d+)?|nan|inf))"


def rows(text: str, pattern: str, count: int) -> np.ndarray:
    """The numbers that pattern's groups capture on each line of text it matches: there
    must be count such lines, every number finite."""
    found = [[float(value) for value in match.groups()]
             for match in re.finditer(pattern, text, re.MULTILINE)]
    assert len(found) == count, (f"{count} lines like {pattern!r} expected, found "
                                 f"{len(found)} in:\n{text}")
    values = np.array(found, dtype=float)
    assert np.isfinite(values).all(), f"a number is not finite in lines like {pattern!r}:\n{text}"
    return values


def report(out: Path, name: str) -> str:
    path = out / name
    assert path.is_file(), f"{name} was not written; {sorted(p.name for p in out.iterdir())}"
    return path.read_text()


def figure(out: Path, name: str) -> None:
    path = out / name
    assert path.is_file() and path.stat().st_size > 10_000, f"no figure {name}"


def csv_table(path: Path) -> tuple[list[str], np.ndarray]:
    """A reference file as cases/reference holds it: '# ' header lines, a line of column
    names, comma-separated rows."""
    lines = [line for line in path.read_text().splitlines() if not line.startswith("#")]
    return lines[0].split(","), np.loadtxt(lines[1:], delimiter=",", ndmin=2)


# --- what each quick mode writes -----------------------------------------------------

def check_converged_references(out: Path) -> None:
    # file -> its columns and its header's convergence line (the coarser run against the
    # finest)
    written = {
        "converged_front_martin_moyce.csv": (
            ["T", "Z"], rf"a/dx = \d+: RMS relative difference from a/dx = \d+ "
                        rf"\(Z <= 3\.5\) {F}$"),
        "converged_pressure_P1_zhou.csv": (
            ["t_star", "p_star"], rf"H/dx = \d+: mean \|p\*\| difference from H/dx = \d+ "
                                  rf"over t\* in \[2\.3, 6\.5\] {F}$"),
        "converged_ship_crest_wedge.csv": (
            ["xi", "crest_over_draft", "y_over_lpp"],
            rf"T/dx = \d+: crest height {F}, its y {F} \(mean"),
        "converged_ship_surface_wigley.csv": (
            ["xi", "crest_over_draft", "y_over_lpp", "surface_025T_over_draft",
             "surface_05T_over_draft"],
            rf"T/dx = \d+: surface 0\.25 T off {F}, 0\.5 T off {F}, crest {F} \(mean"),
    }
    for name, (columns, convergence) in written.items():
        names, data = csv_table(out / name)
        assert names == columns, f"{name}: columns {names}"
        assert np.isfinite(data).all() and np.all(np.diff(data[:, 0]) > 0), name
        rows((out / name).read_text(), "^# convergence: " + convergence, 1)
    assert len(csv_table(out / "converged_ship_crest_wedge.csv")[1]) == 4   # its sections
    assert len(csv_table(out / "converged_front_martin_moyce.csv")[1]) > 20


def check_dam_break_table(out: Path) -> None:
    text = report(out, "dam_break_table.txt")
    rows(text, rf"^\S+: (?:dam-break|martin-moyce), H/dx = {F},.* status ok$", 2)
    rows(text, rf"energy: largest excess over the initial total {F}%; lost by t = {F} s: "
               rf"{F}% of the releasable energy", 2)
    rows(text, rf"impact {F} \(experiment {F}, delay {F}\), mean \|difference\| over "
               rf"\[2\.3, 6\.5\] {F}, low-passed peak {F}", 2)
    rows(text, rf"front RMS relative difference \(Z <= 3\.5\): K&O {F}, MM {F}", 1)


def check_p1_impact_study(out: Path) -> None:
    figures = json.loads(report(out, "base_r10.json"))
    assert set(figures["probes"]) == {"0.120", "0.160"}
    for probe in figures["probes"].values():
        assert len(probe["values"]) == 5
        assert np.isfinite([*probe["values"], probe["mad"], probe["noise"], probe["impact"],
                            probe["minimum"], probe["t_contact"]]).all()
    assert np.isfinite(list(figures["energy"].values())).all()
    assert len(figures["front"]) == 3 and np.isfinite(figures["front"]).all()
    saved = np.load(out / "base_r10.npz")
    study = saved["probe_study"]
    assert study.ndim == 2 and study.shape[1] == 8 and np.isfinite(study).all()
    assert saved["wall_map"].shape == (len(study), 121)
    assert any(name.startswith("snap40_") for name in saved.files)   # t* = 2.40 ... 2.80
    figure(out, "wall_pressure_map.png")
    figure(out, "first_contact_r10.png")


def check_p1_sensitivity(out: Path) -> None:
    text = report(out, "p1_sensitivity.txt")
    rows(text, rf"Buchner \(2002\): +{F} +{F} +{F} +{F} +{F}$", 1)
    rows(text, rf"P1 y = {F} m: +{F} +{F} +{F} +{F} +{F} +mean \|difference\| over "
               rf"\[2\.3, 3\.6\] {F}", 4)
    rows(text, r"incoming depth at t\* = 2\.4 \[m\], SPH / Ritter: "
               + ", ".join([rf"x = {F} m {F} / {F}"] * 3), 2)
    rows(text, r"line \[0\.07, 0\.16\] m, ours / TrixiParticles: "
               + ", ".join([rf"t\* {F} {F} / {F}"] * 9), 2)
    rows(text, r"wall pressure p/\(rho g H\) at t\* = 2\.7 to 2\.8, y = "
               + ", ".join([rf"{F}: {F}"] * 8), 2)


def check_wall_pressure_profile(out: Path) -> None:
    text = report(out, "wall_pressure_profile.txt")
    rows(text, r"^  y = +" + F + r" mm:" + rf" +{F}" * 8 + "$", 5)
    rows(text, r"\|ours - De Courcy\| mean: "
               + ", ".join([rf"\w+ {F} \(its own spread {F}\)"] * 3), 4)
    rows(text, r"\|ours - Marrone et al\. \(2011\), H/dx 320\| mean: "
               + ", ".join([rf"\w+ {F}"] * 3), 1)
    rows(text, rf"\|ours - Buchner \(2002\)\| mean over \[2\.3, 6\.5\]: {F}", 2)
    saved = np.load(out / "wall_pressure_r10.npz")
    assert saved["p_star"].shape == (5, len(saved["t_star"]))
    figure(out, "wall_pressure_profile.png")


def check_hydrostatic_convergence(out: Path) -> None:
    text = report(out, "hydrostatic_convergence.txt")
    rows(text, rf"^{F} \| {F} \| {F} \| {F} / {F} \|", 2)
    rows(text, rf"observed order against the \w+ reference: {F}$", 2)


def check_sloshing_validation(out: Path) -> None:
    text = report(out, "sloshing_validation.txt")
    assert "not run" not in text
    rows(text, rf"^\w+_18_h1\.5: L/dx = {F}, h/dx = {F}, .*status ok", 4)
    rows(text, rf"cost: {F} particles, [\d,]+ steps, {F} s wall", 4)
    rows(text, rf"period \(fit of a decaying cosine, left / right wall\) {F} / {F} s over {F} "
               rf"periods, T1 = {F} s: {F} / {F} %", 1)
    rows(text, rf"amplitude lost per period {F} / {F} %; the fluid's energy fell by {F} %", 1)
    rows(text, rf"against linear theory: left {F}, right {F}; their antisymmetric part {F}", 1)
    rows(text, rf"against second-order theory: left {F}, right {F}; its symmetric part "
               rf"against the even modes {F}", 1)
    rows(text, rf"horizontal force: RMS difference / RMS of linear theory {F}", 1)
    rows(text, rf"energy residual max\|R\| / max\|W\| = {F}$", 2)
    rows(text, rf"fluid particles out of the tank \(beyond the wall layers\): {F}; past a "
               rf"wall surface: up to {F} at once, in {F} of {F} snapshots", 2)
    rows(text, rf"energy residual max\|R\| / max\|W\|: {F} over the first 10 periods, {F} "
               rf"over the run", 1)
    rows(text, rf"roll {F} \.\. {F} degrees", 1)


def check_section_contour_speeds(out: Path) -> None:
    text = report(out, "section_contour_speeds.txt")
    rows(text, rf"^  .+? +{F} m/s at x/LPP {F} \(keel {F} m", 4)


def check_section_crest_convergence(out: Path) -> None:
    text = report(out, "section_crest_convergence.txt")
    rows(text, rf"^  crest  0\.02: {F} T at y/LPP {F}  0\.04: {F} T at y/LPP {F}$", 3)
    rows(text, rf"mean relative difference from T/dx \d+ over x/LPP 0\.02, 0\.04: height {F}, "
               rf"position {F}$", 4)
    assert "crest height, T/dx 4 / 8 / 16, successive changes:" in text
    rows(text, rf"^  0\.0[24]: {F} then {F} T, order", 2)
    rows(text, rf"^  T/dx \d+: 0\.02: {F} / {F} / {F}  0\.04: {F} / {F} / {F}$", 3)


def check_section_forefoot(out: Path) -> None:
    text = report(out, "section_forefoot.txt")
    rows(text, rf"x/LPP {F}: keel at z {F} m moving +{F} m/s; fastest water +{F} m/s at "
               rf"\(y, z\) \({F}, {F}\) m; kinetic energy +{F} J/m; voids +{F} cm\^2", 12)


def check_section_plane_sound(out: Path) -> None:
    text = report(out, "section_plane_sound.txt")
    rows(text, rf"x/LPP {F}: sound RMS +{F} kPa, lowest +{F} kPa; voids +{F} cm\^2; surface "
               rf"at y .+? m {F} / {F} / {F} T; crest {F} T at y {F} m", 6)
    figure(out, "section_plane_sound.png")


def check_section_runup(out: Path) -> None:
    text = report(out, "section_runup.txt")
    rows(text, rf"x/LPP {F}: crest {F} T at y/LPP {F}, +{F} dx off the hull; run-up {F} T; "
               rf"water off the side below the waterline +{F} dx \({F} mm\); by the side "
               rf"+{F} kPa, lowest +{F} kPa", 6)
    figure(out, "section_runup.png")


def check_standing_wave_viscosity(out: Path) -> None:
    text = report(out, "standing_wave_viscosity.txt")
    rows(text, rf"^  H/dx +{F}: nu measured {F} m\^2/s \(.*?\); period {F} s", 6)
    figure(out, "standing_wave_viscosity.png")


def check_taylor_green(out: Path) -> None:
    text = report(out, "taylor_green.txt")
    assert "FAILED" not in text
    at_time = (rf"t {F}: KE {F} %, u_max {F} %, u field {F} %, p mean {F}, volume {F}")
    rows(text, rf"^  {F}\^2: " + "; ".join([at_time] * 3), 4)


CHECKS = {
    "converged_references.py": check_converged_references,
    "dam_break/dam_break_table.py": check_dam_break_table,
    "dam_break/p1_impact_study.py": check_p1_impact_study,
    "dam_break/p1_sensitivity.py": check_p1_sensitivity,
    "dam_break/wall_pressure_profile.py": check_wall_pressure_profile,
    "hydrostatic/hydrostatic_convergence.py": check_hydrostatic_convergence,
    "sloshing/sloshing_validation.py": check_sloshing_validation,
    "ship_2dt/section_contour_speeds.py": check_section_contour_speeds,
    "ship_2dt/section_crest_convergence.py": check_section_crest_convergence,
    "ship_2dt/section_forefoot.py": check_section_forefoot,
    "ship_2dt/section_plane_sound.py": check_section_plane_sound,
    "ship_2dt/section_runup.py": check_section_runup,
    "viscous_flows/standing_wave_viscosity.py": check_standing_wave_viscosity,
    "viscous_flows/taylor_green.py": check_taylor_green,
}


def stored_state() -> dict[Path, tuple[int, int]]:
    return {path: (path.stat().st_size, path.stat().st_mtime_ns)
            for folder in STORED for path in folder.rglob("*") if path.is_file()}


@pytest.mark.parametrize("script", SCRIPTS)
def test_quick_mode_runs_and_writes_its_report(script, tmp_path):
    assert script in CHECKS, (f"validation/{script} has no entry in CHECKS: give it a quick "
                              f"mode and say here what it writes")
    stored = stored_state()
    env = {**os.environ, "OMP_NUM_THREADS": "1", "MPLBACKEND": "Agg"}
    done = subprocess.run([sys.executable, str(VALIDATION / script), "--quick", "--out",
                           str(tmp_path)], cwd=tmp_path, env=env, capture_output=True,
                          text=True, timeout=TIMEOUT_S)
    assert done.returncode == 0, (f"exit {done.returncode}\n{done.stdout[-3000:]}\n"
                                  f"{done.stderr[-3000:]}")
    CHECKS[script](tmp_path)
    assert stored_state() == stored, "the quick mode wrote into the stored results"
