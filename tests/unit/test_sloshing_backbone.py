"""The amplitude dependence of a tank's first-mode frequency (pysph_f.theory.sloshing_backbone,
Tadjbakhsh & Keller 1960) and the free-oscillation results a sweep gathers.

References: the deep-water standing wave of Penney & Price (1952), omega = omega_1
(1 - (k a)^2 / 8), and the depth where Tadjbakhsh & Keller's correction changes sign,
kh = 1.058 (h / L = 0.3368; Faltinsen's forced-tank theory gives 0.3374)."""

import math

import numpy as np
import pytest

from pysph_f.post.sweep_figures import free_oscillation_backbone
from pysph_f.scenes import SloshingTank
from pysph_f.theory.sloshing_backbone import critical_filling, frequency_coefficient, period_shift


def test_deep_water_limit_is_penney_and_price():
    assert frequency_coefficient(40.0) == pytest.approx(-1.0 / 8.0, abs=1e-12)


def test_the_change_from_hard_to_soft_spring():
    assert critical_filling() * math.pi == pytest.approx(1.058, abs=5e-4)
    assert critical_filling() == pytest.approx(0.3374, abs=1e-3)
    # a hard spring below (the period falls with the amplitude), soft above
    assert period_shift(0.25, 0.08, 0.01) < -0.01
    assert period_shift(0.40, 0.08, 0.01) > 0.003
    assert abs(period_shift(critical_filling(), 0.08, 0.01)) < 1e-9
    assert period_shift(0.3, 0.01, 0.01) == 0.0


def test_a_free_oscillation_reports_its_period_and_damping():
    scene = SloshingTank(resolution=27, forcing="none", initial_tilt=0.05, filling=0.35)
    times = np.linspace(0.0, 6 * scene.natural_period, 600)
    period = 1.003 * scene.natural_period
    wave = 0.05 * np.exp(-0.02 * times) * np.cos(2 * math.pi * times / period)
    probes = {"eta_left": scene.depth + wave, "eta_right": scene.depth - wave,
              "force_x": np.zeros_like(times)}
    probes.update({name: np.zeros_like(times) for name in scene.pressure_probe_positions()})
    results = scene.key_results(times, probes)
    # recovered to 1e-5 (sampled ten times finer than a run's probes are, as fine as
    # they need: the shifts measured are 1e-3 to 1e-2)
    assert results["free_period_s"] == pytest.approx(period, rel=1e-4)
    assert results["free_period_error"] == pytest.approx(0.003, abs=1e-4)
    assert results["free_damping_per_period"] == pytest.approx(
        1 - math.exp(-0.02 * period), rel=1e-3)
    assert "free_period_s" not in SloshingTank(resolution=27).key_results(times, probes)


def test_the_backbone_figure_from_a_sweeps_rows(tmp_path):
    rows = [{"status": "ok", "h/L": h, "h": h, "scene.initial_tilt": a,
             "free_period_s": 1.0 + period_shift(h, a, 0.01)}
            for h in (0.25, 0.35) for a in (0.01, 0.05)]
    [path] = free_oscillation_backbone(tmp_path, {"case": "sloshing"}, rows, tmp_path)
    assert path.name == "backbone.png" and path.stat().st_size > 10_000
