"""Figures of a sloshing run (pysph_f.post.sloshing) and the breaking-event analysis.

The event functions are checked on synthetic signals with known answers: two
sinusoids in antiphase (events every period at each wall, taking turns, at the crests
that clear the threshold), a plateau (one event), noise below the threshold (none).
The figures are made from one tiny run of the source paper's violent case (L/dx = 24,
5.5 periods, about 5 s on one thread), long enough for the vorticity panels' t0 to be
chosen after the first three periods.
"""

import math

import numpy as np
import pytest
from matplotlib.image import imread

from pysph_f.cases import load_case
from pysph_f.core.solver import set_threads, threads
from pysph_f.post import animation, figures as figures_module, make_figures
from pysph_f.post.run_view import RunView
from pysph_f.post.sloshing import (PANEL_OFFSETS, SETTLING_PERIODS, alternation,
                                   breaking_threshold, panel_times, runup_events)
from pysph_f.run import start_run

PERIOD = 1.3
FIGURES = ("elevations", "vorticity_panels", "loads", "energy_budget", "linear_theory")


def antiphase_runup(t, depth=0.35, amplitude=0.4):
    """Run-up at the two walls of a tank sloshing in its first mode: crests at the
    left wall at t = (k + 1/4) T, at the right wall half a period later."""
    phase = 2.0 * np.pi * t / PERIOD
    return depth + amplitude * np.sin(phase), depth - amplitude * np.sin(phase)


def test_antiphase_walls_alternate_every_period():
    t = np.linspace(0.0, 6.0 * PERIOD, 3001)
    left, right = antiphase_runup(t)
    threshold = breaking_threshold(0.35, 1.0)
    assert threshold == pytest.approx(0.675)
    events_left = runup_events(t, left, threshold, 0.5 * PERIOD)
    events_right = runup_events(t, right, threshold, 0.5 * PERIOD)
    np.testing.assert_allclose(events_left.times / PERIOD, np.arange(6) + 0.25, atol=2e-3)
    np.testing.assert_allclose(events_right.times / PERIOD, np.arange(6) + 0.75, atol=2e-3)
    np.testing.assert_allclose(events_left.heights, 0.75, atol=1e-5)
    summary = alternation(events_left, events_right, PERIOD)
    assert summary.n_left == summary.n_right == 6
    assert summary.left_interval == pytest.approx(1.0, abs=1e-3)
    assert summary.right_interval == pytest.approx(1.0, abs=1e-3)
    assert summary.left_spread < 1e-3 and summary.right_spread < 1e-3
    assert summary.sequence == "LR" * 6 and summary.alternates
    assert "alternate" in summary.describe()


def test_only_the_crests_above_the_threshold_are_events():
    """A growing oscillation: only its last crests clear the threshold."""
    t = np.linspace(0.0, 5.0 * PERIOD, 2001)
    runup = 0.35 + 0.1 * (t / PERIOD) * np.sin(2.0 * np.pi * t / PERIOD)
    events = runup_events(t, runup, 0.35 + 0.25, 0.5 * PERIOD)
    # crests near (k + 1/4) T reach 0.1 (k + 1/4): above 0.25 for k = 3 and 4
    np.testing.assert_allclose(events.times / PERIOD, [3.25, 4.25], atol=0.02)


def test_events_closer_than_the_separation_merge_into_the_highest(rng):
    """Noise on a crest makes many local maxima: one event per crest survives, at the
    highest of them; a plateau (a jet held at the lid) is one event; NaN is skipped."""
    t = np.linspace(0.0, 3.0 * PERIOD, 1501)
    left, _ = antiphase_runup(t)
    noisy = left + rng.normal(0.0, 0.01, t.size)
    events = runup_events(t, noisy, 0.675, 0.5 * PERIOD)
    assert len(events) == 3
    np.testing.assert_allclose(events.times / PERIOD, [0.25, 1.25, 2.25], atol=0.06)
    for time, height in zip(events.times, events.heights):
        near = np.abs(t - time) < 0.25 * PERIOD
        assert height == noisy[near].max()
    held = np.minimum(left, 0.6)
    held[100:110] = np.nan
    plateau = runup_events(t, held, 0.5, 0.5 * PERIOD)
    assert len(plateau) == 3 and np.all(plateau.heights == 0.6)
    assert len(runup_events(t, held, 0.7, 0.5 * PERIOD)) == 0


def test_alternation_of_irregular_sequences():
    summary = alternation(np.array([1.0, 2.0, 2.4]), np.array([1.5]), period=1.0)
    assert summary.sequence == "LRLL" and not summary.alternates
    assert summary.switch_fraction == pytest.approx(2 / 3)
    assert summary.left_interval == pytest.approx(0.7)
    assert summary.left_spread == pytest.approx(0.3)
    assert math.isnan(summary.right_interval) and math.isnan(summary.right_spread)
    one_wall = alternation(np.array([1.0, 2.0]), np.zeros(0))
    assert not one_wall.alternates and math.isnan(one_wall.left_spread)
    assert "0 events" in one_wall.describe()


def test_panel_times_pick_the_strongest_right_wall_peak_after_three_periods():
    snapshots = np.arange(0.0, 6.5 * PERIOD + 1e-9, PERIOD / 8)
    t = np.linspace(0.0, 6.5 * PERIOD, 4001)
    _, right = antiphase_runup(t)
    # strongest crest of all at 1.75 T (too early), the strongest after 3 T at 4.75 T,
    # then one at 5.75 T whose t0 + 3T/2 would be past the end
    for crest, extra in ((1.75, 0.3), (3.75, 0.05), (4.75, 0.1), (5.75, 0.2)):
        right = right + extra * np.exp(-((t / PERIOD - crest) / 0.05) ** 2)
    choice = panel_times(snapshots, t, right, PERIOD)
    assert not choice.fallback
    assert choice.peak_time / PERIOD == pytest.approx(4.75, abs=2e-3)
    assert choice.t0 / PERIOD == pytest.approx(4.75)
    np.testing.assert_allclose(snapshots[list(choice.indices)] / PERIOD,
                               4.75 + np.array(PANEL_OFFSETS))
    # a run too short: the last four half-period-spaced snapshots
    short = snapshots[snapshots <= 4.0 * PERIOD + 1e-9]
    fallback = panel_times(short, t[t <= 4.0 * PERIOD], right[t <= 4.0 * PERIOD], PERIOD)
    assert fallback.fallback and "shorter" in fallback.note
    np.testing.assert_allclose(short[list(fallback.indices)] / PERIOD, [2.5, 3.0, 3.5, 4.0])


@pytest.fixture(scope="module")
def tiny_run(tmp_path_factory):
    directory = tmp_path_factory.mktemp("sloshing")
    case = load_case("sloshing", ["scene.resolution=24", "scene.t_end_periods=5.5",
                                  "scene.settle_periods=0.5"])
    before = threads()
    set_threads(1)    # tiny: more threads only wait on each other
    try:
        result = start_run(case, directory)
    finally:
        set_threads(before)
    assert result.ok, result.status
    return directory


def _is_drawn(path, min_colours=40):
    """A written PNG with a drawing in it: many distinct colours, not a blank canvas."""
    image = imread(path)
    rgb = (image[..., :3] * 255).astype(np.uint32)
    # one integer a colour: unique over rows of bytes sorts far more slowly
    colours = np.unique((rgb[..., 0] << 16) | (rgb[..., 1] << 8) | rgb[..., 2])
    return len(colours) >= min_colours and image[..., :3].std() > 0.02


def test_make_figures_draws_every_sloshing_figure(tiny_run, monkeypatch):
    """The scene's figures and its animation (coloured by vorticity); the generic ones
    every run gets are drawn by test_cli.py and test_data_flow.py, and left out here."""
    monkeypatch.setattr(animation, "MAX_FRAMES", 4)
    monkeypatch.setattr(figures_module, "GENERIC_FIGURES", {
        name: ((lambda run, folder: None), needs) if name != "energy" else (make, needs)
        for name, (make, needs) in figures_module.GENERIC_FIGURES.items()})
    written = {path.name: path for path in make_figures(tiny_run, with_animation=True)}
    for name in FIGURES:
        assert f"{name}.png" in written, sorted(written)
        assert _is_drawn(written[f"{name}.png"]), name
    assert "energy.png" not in written, "the budget replaces the generic energy figure"
    movie = next(path for name, path in written.items() if name.startswith("particles."))
    assert movie.stat().st_size > 10_000
    # the vorticity panels use a diverging map: strongly red and strongly blue particles
    image = imread(written["vorticity_panels.png"])[..., :3]
    red = (image[..., 0] > 0.6) & (image[..., 2] < 0.3)
    blue = (image[..., 2] > 0.6) & (image[..., 0] < 0.3)
    assert red.sum() > 200 and blue.sum() > 200


def test_tiny_run_panels_start_at_a_right_wall_peak(tiny_run):
    run = RunView(tiny_run)
    period = run.record.forcing_period
    table = run.probes
    choice = panel_times(run.times, table.times, table["eta_right"], period)
    assert not choice.fallback
    t0 = choice.t0 / period
    assert SETTLING_PERIODS <= t0 <= run.times[-1] / period - PANEL_OFFSETS[-1] + 1e-6
    assert abs(choice.peak_time - choice.t0) <= period / 16 + 1e-9
    window = (table.times >= SETTLING_PERIODS * period) \
        & (table.times <= run.times[-1] - PANEL_OFFSETS[-1] * period)
    assert choice.peak_height == pytest.approx(table["eta_right"][window].max(), rel=1e-12)
    np.testing.assert_allclose(np.diff(run.times[list(choice.indices)]) / period, 0.5,
                               atol=1e-6)
