"""The benchmark machinery: Pareto front, presets, one measured run, the report.
The timings themselves belong to `pysph-f bench`, not to these tests."""

import json

import numpy as np
import pytest
from cli_helpers import pysph_f

from pysph_f.core.scheme import Scheme
from pysph_f.studies.error_vs_time.measures import MEASURES, run_measure
from pysph_f.studies.error_vs_time.pareto import pareto_optimal
from pysph_f.studies.error_vs_time.presets import PRESETS, VARIANTS
from pysph_f.studies.error_vs_time.runner import COLUMNS, read_rows, summarise, write_report
from pysph_f.studies.error_vs_time.worker import main as worker_main


def test_pareto_front_keeps_only_unbeaten_runs():
    wall = np.array([1.0, 2.0, 3.0, 2.0, 4.0, np.nan])
    error = np.array([0.5, 0.2, 0.1, 0.3, 0.1, 0.01])
    # (2, 0.3) is beaten by (2, 0.2); (4, 0.1) by (3, 0.1); NaN is never optimal
    assert pareto_optimal(wall, error).tolist() == [True, True, True, False, False, False]


def test_every_variant_is_a_valid_scheme_and_differs_from_the_default():
    for variant in VARIANTS.values():
        scheme = variant.scheme()
        assert (scheme == Scheme()) == (variant.name == "default")
    for preset in PRESETS.values():
        assert "default" in preset.variants
        for measure, variant, resolution in preset.configurations():
            assert measure in MEASURES and resolution > 0


def test_the_costly_ship_measure_runs_only_its_three_variants():
    """DTMB 5415 costs minutes a run: the full preset runs it for the default and the
    two schemes the ship case compares, not for every variant."""
    chosen = {v.name for _, v, _ in PRESETS["full"].configurations(["ship_dtmb"])}
    assert chosen == {"default", "h2.0", "shifting_tic_h2.0"}
    chosen = {v.name for _, v, _ in PRESETS["full"].configurations(["ship_wigley"])}
    assert chosen == {"default", "h2.0", "shifting_h2.0"}
    assert len({v.name for _, v, _ in PRESETS["full"].configurations(["ship"])}) == len(VARIANTS)


def test_wigley_measure_converges_on_the_surface_off_the_hull():
    """Reference: the T/dx 80 run of the same scheme (h/dx 2; cases/reference). At T/dx
    10 and 14 the surface 0.25 T off the hull is within 15 % and 10 % of it on average
    over x/LPP 0.04 to 0.2 (measured 11.5 and 6.5 %), and the error falls as dx does.
    The crest on the hull, the run-up's tip, is farther off (measured 30 and 24 %): it
    does not converge, and is not the measure's error. With the contour's velocity
    zeroed (b_t = 0) the error is 107 % and the test fails."""
    coarse = run_measure("ship_wigley", 10, Scheme(h_ratio=2.0))
    fine = run_measure("ship_wigley", 14, Scheme(h_ratio=2.0))
    print(f"surface 0.25 T off: {coarse['error']:.4f} / {fine['error']:.4f}; 0.5 T off: "
          f"{coarse['far_surface_error']:.4f} / {fine['far_surface_error']:.4f}; crest: "
          f"{coarse['crest_error']:.4f} / {fine['crest_error']:.4f}")
    assert coarse["error"] < 0.15 and fine["error"] < 0.10
    assert fine["error"] < coarse["error"] and fine["far_surface_error"] < coarse["far_surface_error"]


def test_a_sweep_can_be_limited_to_named_variants(tmp_path):
    chosen = {v.name for _, v, _ in PRESETS["full"].configurations(
        ["front"], ["default", "molteni_cfl0.4"])}
    assert chosen == {"default", "molteni_cfl0.4"}
    result = pysph_f("bench", "--quick", "--variant", "molteni_cfl0.4", "--out", "b",
                     cwd=tmp_path)
    assert result.returncode == 2 and len(result.stderr.strip().splitlines()) == 1
    assert "--variant" in result.stderr and "quick" in result.stderr
    assert not (tmp_path / "b").exists()


def test_hydrostatic_measure_against_the_exact_pressure():
    """H/dx = 10 and 20 to t sqrt(g/H) = 10: the L2 error of p/(rho g H) against
    1 - y/H is below 2 % and falls as the resolution doubles."""
    coarse = run_measure("hydrostatic", 10, Scheme())
    fine = run_measure("hydrostatic", 20, Scheme())
    assert coarse["steps"] > 0 and coarse["max_rss_mib"] > 0
    assert coarse["particle_steps_per_s"] > 0
    assert 0 < fine["error"] < coarse["error"] < 0.02


def test_sloshing_measure_against_linear_theory():
    """Small sway at T = 1.3 T1, 4 periods, default scheme, at the bench's coarsest
    L/dx = 25: the RMS wall-elevation error against the linear modal solution, over the
    linear amplitude, is below 0.35 (0.274 measured). The error is not monotonic in
    L/dx at this scale (0.274 / 0.169 / 0.286 / 0.167 at L/dx 25 / 28 / 30 / 35), so its
    convergence is held at the bench's 25 and 50, in the slow test below."""
    result = run_measure("sloshing", 25, Scheme())
    assert result["steps"] > 0
    assert 0 < result["error"] < 0.35


@pytest.mark.slow
def test_sloshing_measure_against_linear_theory_at_the_bench_resolutions():
    """The same at the bench's L/dx 25 and 50: below 0.2 at L/dx = 50 (0.155 measured)
    and below 0.7 of its L/dx = 25 value (0.274 measured)."""
    coarse = run_measure("sloshing", 25, Scheme())
    fine = run_measure("sloshing", 50, Scheme())
    assert fine["steps"] > coarse["steps"] > 0
    assert 0 < fine["error"] < 0.2
    assert fine["error"] < 0.7 * coarse["error"]


def test_taylor_green_measure_scores_shifting_against_the_exact_field():
    """Reference: the exact Taylor-Green field at t U / L = 1, Re = 100 (the measure adds
    the physical viscosity to the variant's scheme), at 32^2: delta-plus shifting keeps
    the lattice where it breaks without (velocity error 0.23 with it, 0.41 without;
    kinetic energy -40 % and -65 % measured). Tolerance: shifting at most 0.65 of the
    error without it, and both energies below the exact decay (the scheme only adds
    dissipation). 50^2 is the slow test below."""
    plain = run_measure("taylor_green", 32, Scheme())
    shifted = run_measure("taylor_green", 32, Scheme(shifting="delta_plus"))
    assert 0 < shifted["error"] < 0.65 * plain["error"]
    assert -1 < plain["energy_error"] < shifted["energy_error"] < 0


@pytest.mark.slow
def test_taylor_green_measure_at_the_bench_resolution():
    """The same at 50^2: without shifting the lattice breaks into lines (velocity error
    0.65, kinetic energy -87 % measured); delta-plus shifting keeps it (0.18, -33 %).
    Tolerance: shifting at most half the error without it, and both energies below the
    exact decay."""
    plain = run_measure("taylor_green", 50, Scheme())
    shifted = run_measure("taylor_green", 50, Scheme(shifting="delta_plus"))
    print(f"50^2: velocity error {plain['error']:.3f} without shifting, "
          f"{shifted['error']:.3f} with; kinetic energy {100 * plain['energy_error']:+.1f} / "
          f"{100 * shifted['energy_error']:+.1f} %")
    assert 0 < shifted["error"] < 0.5 * plain["error"]
    assert -1 < plain["energy_error"] < shifted["energy_error"] < 0


def test_worker_reports_one_json_line(capsys):
    worker_main([json.dumps({"measure": "hydrostatic", "resolution": 10,
                             "scheme": {"kernel": "cubic_spline"}, "threads": 1})])
    result = json.loads(capsys.readouterr().out.strip())
    assert result["status"] == "ok" and result["error"] > 0
    worker_main([json.dumps({"measure": "hydrostatic", "resolution": 10,
                             "scheme": {"h_ratio": 5.0}, "threads": 1})])
    assert "h_ratio" in json.loads(capsys.readouterr().out.strip())["status"]


def synthetic_rows():
    rows = []
    for variant, scale in (("default", 1.0), ("slow", 3.0)):
        for resolution, error in ((10, 0.04), (20, 0.01)):
            row = dict.fromkeys(COLUMNS)
            row.update(measure="hydrostatic", variant=variant, resolution=resolution,
                       changes="-", status="ok", n_particles=100 * resolution,
                       n_fluid=80 * resolution, steps=1000, wall_s=scale * resolution,
                       particle_steps_per_s=1e6, max_rss_mib=90.0, error=error,
                       experiment_offset=float("nan"), threads=1)
            rows.append(row)
    failed = dict.fromkeys(COLUMNS)
    failed.update(measure="hydrostatic", variant="broken", resolution=10, changes="-",
                  status="failed: non-finite value", threads=1)
    return rows + [failed]


def test_report_marks_the_pareto_runs_and_draws_the_plot(tmp_path):
    rows = synthetic_rows()
    write_report(rows, tmp_path)
    assert (tmp_path / "pareto_hydrostatic.png").stat().st_size > 10_000
    text = (tmp_path / "summary.txt").read_text()
    assert "default scheme Pareto-optimal at H/dx = 10, 20" in text
    assert "failed: non-finite value" in text
    slow = [line for line in text.splitlines() if line.strip().startswith("slow")]
    assert slow and not any("Pareto" in line for line in slow)


def test_csv_round_trips(tmp_path):
    import csv
    path = tmp_path / "bench.csv"
    with open(path, "w", newline="") as f:
        f.write("# header line\n")
        writer = csv.DictWriter(f, fieldnames=COLUMNS)
        writer.writeheader()
        writer.writerows(synthetic_rows())
    rows = read_rows(path)
    assert [r["wall_s"] for r in rows[:4]] == [10.0, 20.0, 30.0, 60.0]
    assert summarise(rows) == summarise(synthetic_rows())


def test_bench_command_line_refuses_bad_threads(tmp_path):
    result = pysph_f("bench", "--threads", "0", "--out", tmp_path / "b", cwd=tmp_path)
    assert result.returncode == 2 and "--threads" in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1


def test_converged_references_cover_what_the_measures_read():
    from pysph_f.io.reference import load_reference, reference_header
    from pysph_f.studies.error_vs_time.measures import CONVERGED_FRONT, CONVERGED_P1

    front = load_reference(CONVERGED_FRONT)
    assert front[0, 0] == 0.0 and abs(front[0, 1] - 1.0) < 0.01   # the column's face
    assert np.all(np.diff(front[:, 1]) >= -1e-3) and front[-1, 1] > 3.5
    pressure = load_reference(CONVERGED_P1)
    assert pressure[0, 0] < 2.3 and pressure[-1, 0] > 6.5
    for name in (CONVERGED_FRONT, CONVERGED_P1):
        assert "CONVERGED SPH RUN" in reference_header(name)


def test_the_dtmb_reference_covers_the_measures_sections():
    from pysph_f.io.reference import load_reference, reference_header
    from pysph_f.studies.error_vs_time.measures import CONVERGED_DTMB_CREST, DTMB_SECTIONS

    crest = load_reference(CONVERGED_DTMB_CREST)
    assert crest[0, 0] < DTMB_SECTIONS[0] and crest[-1, 0] >= DTMB_SECTIONS[-1] - 1e-3
    assert np.all(np.diff(crest[:, 0]) > 0) and np.all(crest[:, 1:] > 0)
    header = reference_header(CONVERGED_DTMB_CREST)
    # the finest run, not a converged one: the header says so
    assert "FINEST SPH RUN" in header and "NOT CONVERGED" in header and "T/dx = 80" in header


def test_the_wigley_reference_covers_the_measures_sections():
    from pysph_f.io.reference import load_reference, reference_header
    from pysph_f.studies.error_vs_time.measures import CONVERGED_WIGLEY_SURFACE, WIGLEY_SECTIONS

    reference = load_reference(CONVERGED_WIGLEY_SURFACE)
    assert reference.shape[1] == 5
    assert reference[0, 0] < WIGLEY_SECTIONS[0] and reference[-1, 0] >= WIGLEY_SECTIONS[-1] - 1e-3
    scored = reference[:, 0] >= WIGLEY_SECTIONS[0] - 1e-3
    assert np.all(np.diff(reference[:, 0]) > 0) and np.all(reference[scored, 1:] > 0)
    header = reference_header(CONVERGED_WIGLEY_SURFACE)
    assert "FINEST SPH RUN" in header and "T/dx = 80" in header
