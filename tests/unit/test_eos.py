"""Tait equation of state (gamma = 7) and its inverse."""

import numpy as np

from pysph_f import _core


def test_round_trip():
    rho = np.linspace(950.0, 1100.0, 301)
    p = _core.eos_pressure(rho, 1000.0, 35.0, 7.0)
    back = _core.eos_density(p, 1000.0, 35.0, 7.0)
    np.testing.assert_allclose(back, rho, rtol=1e-13)


def test_pressure_formula():
    rho = np.array([1000.0, 1010.0])
    p = _core.eos_pressure(rho, 1000.0, 30.0, 7.0)
    expected = 1000.0 * 30.0**2 / 7.0 * ((rho / 1000.0) ** 7 - 1.0)
    np.testing.assert_allclose(p, expected, rtol=1e-14, atol=1e-9)
