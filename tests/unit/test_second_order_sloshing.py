"""Second-order sloshing theory (pysph_f.theory.second_order_sloshing) against the closed-form
second-order standing wave of Tadjbakhsh & Keller (1960), J. Fluid Mech. 8:442, eq. (27)
(its deep-water limit is Penney & Price 1952), and against properties any second-order
response must have."""

import numpy as np
import pytest

from pysph_f.theory.linear_sloshing import LinearSloshing
from pysph_f.theory.second_order_sloshing import SecondOrderSloshing

BREADTH = 1.0


def standing_wave(depth, amplitude, n_periods=5, steps_per_period=200):
    """A free first-mode standing wave zeta1 = a cos(k xi) cos(omega t) and its
    second-order response started on the periodic solution."""
    linear = LinearSloshing(BREADTH, depth, n_modes=20)
    omega = linear.frequencies[0]
    times = np.linspace(0.0, n_periods * 2 * np.pi / omega, n_periods * steps_per_period + 1)
    beta0 = np.zeros(20)
    beta0[0] = amplitude
    first = linear.modal_response(times, np.zeros_like(times), initial_beta=beta0)
    k, tanh = linear.wavenumbers[0], np.tanh(linear.wavenumbers[0] * depth)
    theory = SecondOrderSloshing(linear, n_modes=10)
    mean = k * amplitude ** 2 / 8 * (tanh + 1 / tanh)
    oscillating = k * amplitude ** 2 / 8 * (3 / tanh ** 3 - 1 / tanh)
    start = np.zeros(10)
    start[0] = mean + oscillating
    second = theory.response(first, initial_b=start)
    closed_form = mean + oscillating * np.cos(2 * omega * times)
    return theory, second, closed_form


@pytest.mark.parametrize("filling", [0.2, 0.35, 1.0, 3.0])
def test_standing_wave_matches_tadjbakhsh_keller(filling):
    """zeta2 = (k a^2 / 8) [(T + 1/T) + (3/T^3 - 1/T) cos(2 omega t)] cos(2 k xi), T =
    tanh(k h): the cos(2 k xi) amplitude follows it within 1e-6 of its scale over 5 periods,
    and no other even mode is driven."""
    amplitude = 0.01 * BREADTH
    theory, second, closed_form = standing_wave(filling * BREADTH, amplitude)
    scale = np.pi * amplitude ** 2
    error = np.max(np.abs(second.b[:, 0] - closed_form)) / scale
    print(f"h/L = {filling}: max |b_2 - Tadjbakhsh-Keller| = {error:.2e} k a^2")
    assert error < 1e-6
    assert np.max(np.abs(second.b[:, 1:])) < 1e-6 * scale


def test_deep_water_standing_wave_is_flat_at_the_node_instant():
    """Penney & Price: in deep water zeta2 = (k a^2 / 4) (1 + cos 2 omega t) cos 2 k xi, so
    the surface is flat to second order a quarter period after the crest instant."""
    amplitude = 0.01 * BREADTH
    theory, second, _ = standing_wave(3.0 * BREADTH, amplitude, n_periods=1,
                                      steps_per_period=400)
    zeta = theory.elevation(second, np.linspace(0.0, BREADTH, 11))
    scale = np.pi * amplitude ** 2
    assert np.max(np.abs(zeta[100])) < 1e-5 * scale
    assert zeta[0, 0] == pytest.approx(np.pi * amplitude ** 2 / 2, rel=1e-5)


def test_forced_response_scales_with_amplitude_squared_and_is_symmetric():
    """A sway from rest: the second-order response is quadratic in the amplitude, the same
    at both walls (even modes), and has zero mean over the breadth."""
    linear = LinearSloshing(BREADTH, 0.35 * BREADTH, n_modes=40)
    theory = SecondOrderSloshing(linear, n_modes=20)
    sigma = linear.frequencies[0] / 1.3
    times = np.linspace(0.0, 6 * 2 * np.pi / sigma, 1201)
    walls = np.array([0.0, BREADTH])
    elevations = []
    for amplitude in (0.0025, 0.005):
        first = linear.modal_response(times, lambda t, a=amplitude: -a * sigma ** 2
                                      * np.sin(sigma * t))
        elevations.append(theory.elevation(theory.response(first), walls))
    small, large = elevations
    assert np.max(np.abs(large - 4 * small)) < 1e-9 * np.max(np.abs(large))
    assert np.max(np.abs(large[:, 0] - large[:, 1])) < 1e-12
    xi = (np.arange(200) + 0.5) / 200 * BREADTH
    first = linear.modal_response(times, lambda t: -0.005 * sigma ** 2 * np.sin(sigma * t))
    profile = theory.elevation(theory.response(first), xi)
    assert np.max(np.abs(profile.mean(axis=1))) < 1e-12


def test_rejects_a_response_of_another_tank():
    theory = SecondOrderSloshing(LinearSloshing(BREADTH, 0.35, n_modes=20))
    other = LinearSloshing(BREADTH, 0.35, n_modes=10)
    times = np.linspace(0.0, 1.0, 11)
    with pytest.raises(ValueError, match="modes"):
        theory.forcing(other.modal_response(times, np.zeros_like(times)))
    with pytest.raises(ValueError, match="n_modes"):
        SecondOrderSloshing(other, n_modes=0)
