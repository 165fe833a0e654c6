"""The laminar viscous term at a free surface: the decay of a standing wave (kH = pi,
eps = 0.1, Re = 250). References: Lamb's (1932, section 348) leading order,
exp(-4 nu k^2 t) for its kinetic energy (../shared/refdata/
standing_wave_viscous_decay_analytic.csv), and the exact linear wave of section 349
(StandingWave.exact_linear_decay), which at Re = 250 decays as 0.893 nu would. The
viscosity a run has is read from the decay of its energy peaks
(StandingWave.measured_viscosity); validation/viscous_flows/standing_wave_viscosity.py gives the
table at H/dx = 20, 40 and 80."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pysph_f.core.scheme import Scheme
from pysph_f.errors import CaseError
from pysph_f.scenes import StandingWave

REYNOLDS = 250.0


def viscous_wave(resolution: int, form: str = "monaghan_cleary") -> StandingWave:
    """The wave at Re = H sqrt(g H) / nu = 250, without artificial viscosity."""
    base = StandingWave(resolution=resolution)
    nu = base.reynolds_of(REYNOLDS)
    return StandingWave(resolution=resolution,
                        scheme=Scheme(viscosity=nu, alpha=0.0, viscous_form=form))


def measured_ratio(wave: StandingWave) -> float:
    """The run's decay over the exact linear wave's."""
    solver = wave.solver()
    solver.advance_to(wave.default_t_end)
    measured = wave.measured_viscosity(solver.series.times, solver.series["kinetic_energy"])
    exact = -wave.exact_linear_decay(wave.scheme.viscosity).real / (2 * wave.wavenumber**2)
    return measured["viscosity"] / exact


def test_exact_linear_decay_has_the_asymptotic_correction():
    """Reference: the small-viscosity expansion of the dispersion relation, decay
    2 nu k^2 (1 - (nu k^2 / (2 omega))^(1/2)) (Lamb 1932, section 349): within 2 % of
    the correction at Re = 1e5; without viscosity the root is i omega exactly."""
    wave = StandingWave()
    assert wave.exact_linear_decay(0.0) == complex(0.0, wave.omega)
    for reynolds in (1e5, 250.0):
        nu = wave.reynolds_of(reynolds)
        leading = 2 * nu * wave.wavenumber**2
        correction = math.sqrt(nu * wave.wavenumber**2 / (2 * wave.omega))
        ratio = -wave.exact_linear_decay(nu).real / leading
        print(f"Re {reynolds:g}: exact linear decay {ratio:.4f} of 2 nu k^2, expansion "
              f"{1 - correction:.4f}")
        if reynolds > 1e4:
            assert 1 - ratio == pytest.approx(correction, rel=0.02)
    assert ratio == pytest.approx(0.8932, abs=1e-4)   # Re = 250


def test_the_decay_reader_returns_the_viscosity_of_the_analytic_energy():
    """Reference: Lamb's E_k(t) itself, sampled at T / 80 over 5 periods. Tolerance:
    1e-4 relative (the parabola through three samples of each peak)."""
    wave = viscous_wave(12)
    times = np.arange(0, 401) * wave.period / 80
    energy = wave.kinetic_energy_ratio(times, wave.scheme.viscosity)
    measured = wave.measured_viscosity(times, energy)
    assert measured["viscosity"] == pytest.approx(wave.scheme.viscosity, rel=1e-4)
    assert measured["period"] == pytest.approx(wave.period, rel=1e-4)
    with pytest.raises(ValueError, match="too few"):
        wave.measured_viscosity(times[:60], energy[:60])


def test_monaghan_cleary_damps_the_wave_at_its_physical_viscosity():
    """Reference: the exact linear wave at Re = 250. Tolerance: 10 % at H/dx = 20, 5
    periods; measured +7.3 % (+6.1 % at H/dx = 40, +5.2 % at 80). The Morris form
    gives 0.56 of it (next test): a viscous term that missed the free surface's share
    of the dissipation fails this test, as would a factor 2 (d + 2) taken as 2 d."""
    ratio = measured_ratio(viscous_wave(20))
    print(f"Monaghan-Cleary, H/dx 20: decay {ratio:.3f} of the exact linear wave's")
    assert ratio == pytest.approx(1.0, abs=0.10)


def test_morris_form_gives_half_the_damping_of_a_wave():
    """A property of the Morris form, held so that it stays documented: its pairs
    dissipate mu |grad u|^2, which for the wave's potential flow is half of the
    2 mu e:e that the free surface's stress condition sets (sph_rates_loop.inc).
    Reference: half the decay of the Monaghan-Cleary form at the same resolution
    (H/dx = 12). Tolerance: 0.05; measured 0.518."""
    morris = measured_ratio(viscous_wave(12, "morris"))
    cleary = measured_ratio(viscous_wave(12))
    print(f"H/dx 12: Morris {morris:.3f}, Monaghan-Cleary {cleary:.3f} of the exact linear "
          f"decay")
    assert morris / cleary == pytest.approx(0.5, abs=0.05)


@pytest.mark.parametrize("changes, parameter", [
    (dict(steepness=0.0), "steepness"),
    (dict(steepness=0.9), "steepness"),
    (dict(wavelength=-1.0), "wavelength"),
    (dict(depth=math.nan), "depth"),
    (dict(resolution=2), "resolution"),
    (dict(t_end_periods=0.0), "t_end_periods"),
])
def test_bad_parameters_name_themselves(changes, parameter):
    with pytest.raises(CaseError) as error:
        StandingWave(**changes)
    assert error.value.parameter == parameter


@pytest.mark.slow
def test_measured_viscosity_approaches_the_physical_one():
    """Reference: the exact linear wave at Re = 250. Tolerance: the error falls with
    each halving of dx and is below 6 % at H/dx = 80; measured +7.3 / +6.1 / +5.2 % at
    H/dx = 20 / 40 / 80. Prints the observed order."""
    errors = {}
    for resolution in (20, 40, 80):
        ratio = measured_ratio(viscous_wave(resolution))
        errors[resolution] = abs(ratio - 1.0)
        print(f"Monaghan-Cleary, H/dx {resolution}: decay {ratio:.4f} of the exact linear")
    print(f"observed order: {math.log2(errors[20] / errors[40]):.2f} (20 -> 40), "
          f"{math.log2(errors[40] / errors[80]):.2f} (40 -> 80)")
    assert errors[40] < errors[20] and errors[80] < errors[40]
    assert errors[80] < 0.06
