"""Linear sloshing theory of a 2D rectangular tank (pysph_f.theory.linear_sloshing) against the
reference frequencies in cases/reference/ and closed-form solutions of linear potential theory
(Faltinsen & Timokha 2009, Sloshing, ch. 5)."""

import numpy as np
import pytest

from pysph_f.io.reference import load_reference
from pysph_f.theory.linear_sloshing import LinearSloshing, natural_frequency, natural_period

G = 9.81
BREADTH = 1.0
DEPTH = 0.35 * BREADTH
AMPLITUDE = 0.005 * BREADTH
STEPS_PER_PERIOD = 200


def harmonic_from_rest(tank, sigma, times):
    """Exact Duhamel solution from rest of beta_n'' + omega_n^2 beta_n = Q_n a(t) for
    x_T = A sin(sigma t), a = -A sigma^2 sin(sigma t): with K_n = -Q_n A sigma^2,
    beta_n = K_n [sin(sigma t) - (sigma / omega_n) sin(omega_n t)] / (omega_n^2 - sigma^2)
    (particular solution plus the free mode that makes beta_n(0) = beta_n'(0) = 0)."""
    omega = tank.frequencies
    gain = -tank.forcing_coefficients * AMPLITUDE * sigma ** 2 / (omega ** 2 - sigma ** 2)
    t = times[:, None]
    beta = gain * (np.sin(sigma * t) - sigma / omega * np.sin(omega * t))
    rate = gain * sigma * (np.cos(sigma * t) - np.cos(omega * t))
    second = gain * sigma * (omega * np.sin(omega * t) - sigma * np.sin(sigma * t))
    return beta, rate, second


def harmonic_acceleration(sigma):
    return lambda t: -AMPLITUDE * sigma ** 2 * np.sin(sigma * t)


def sampled_times(period, n_periods, steps_per_period=STEPS_PER_PERIOD):
    return np.linspace(0.0, n_periods * period, n_periods * steps_per_period + 1)


def test_natural_frequencies_match_reference_table():
    """omega_n sqrt(L/g) = sqrt(n pi tanh(n pi h/L)) for every row of
    sloshing_linear_natural_frequencies.csv (h/L = 0.05..1, n = 1..5), within 1e-5."""
    rows = load_reference("sloshing_linear_natural_frequencies.csv")
    depth_ratio, mode, omega_hat, period_hat = rows.T
    assert rows.shape == (50, 4) and depth_ratio.min() == 0.05 and depth_ratio.max() == 1.0
    np.testing.assert_allclose(natural_frequency(mode, 1.0, depth_ratio, 1.0), omega_hat,
                               rtol=1e-5)
    np.testing.assert_allclose(natural_period(mode, 1.0, depth_ratio, 1.0), period_hat,
                               rtol=1e-5)
    # dimensional form: the same number for a 0.9 m tank (SPHERIC Test 10 breadth)
    for ratio, n, expected in rows[:, :3]:
        omega = natural_frequency(int(n), 0.9, ratio * 0.9, G)
        assert omega * np.sqrt(0.9 / G) == pytest.approx(expected, rel=1e-5)


def test_first_period_at_h_035_L():
    """h = 0.35 L gives T1 sqrt(g/L) = 3.9625 (refdata/README.md; Colagrossi et al. 2006)."""
    assert round(natural_period(1, 1.0, 0.35, 1.0), 4) == 3.9625
    assert natural_period(1, BREADTH, DEPTH, G) * np.sqrt(G / BREADTH) \
        == pytest.approx(3.9625, abs=5e-5)


@pytest.mark.parametrize("sampled", [True, False], ids=["samples", "callable"])
def test_modal_response_from_rest_matches_duhamel_solution(sampled):
    """Modal response from rest to a(t) = -A sigma^2 sin(sigma t), sampled every 1/200 of the
    forcing period for 20 periods, against the exact Duhamel solution (harmonic_from_rest):
    error below 1e-6 of each mode's amplitude of beta and beta', of the wall elevation and of
    the force; 1e-5 for beta'' of each mode (beta'' = Q a - omega^2 beta cancels for the
    quasi-static high modes)."""
    tank = LinearSloshing(BREADTH, DEPTH, G)
    sigma = 0.8 * tank.frequencies[0]
    times = sampled_times(2 * np.pi / sigma, 20)
    exact_beta, exact_rate, exact_second = harmonic_from_rest(tank, sigma, times)
    # the exact solution does solve the modal equation, from rest
    residual = exact_second + tank.frequencies ** 2 * exact_beta \
        - tank.forcing_coefficients * harmonic_acceleration(sigma)(times)[:, None]
    assert np.max(np.abs(residual)) < 1e-12 * np.max(np.abs(exact_second))
    assert np.all(exact_beta[0] == 0.0) and np.all(exact_rate[0] == 0.0)

    forcing = harmonic_acceleration(sigma)
    response = tank.modal_response(times, forcing(times) if sampled else forcing)
    for computed, exact, tolerance in ((response.beta, exact_beta, 1e-6),
                                       (response.beta_rate, exact_rate, 1e-6),
                                       (response.beta_acceleration, exact_second, 1e-5)):
        error = np.max(np.abs(computed - exact), axis=0) / np.max(np.abs(exact), axis=0)
        assert np.max(error) < tolerance
    wall = tank.elevation(response, 0.0, static_correction=False)
    exact_wall = exact_beta.sum(axis=1)
    assert np.max(np.abs(wall - exact_wall)) < 1e-6 * np.max(np.abs(exact_wall))
    exact_force = -tank.fluid_mass * forcing(times) \
        + 2 * tank.rho * exact_second @ (1 / tank.wavenumbers ** 2)
    force = tank.horizontal_force_on_tank(response)
    assert np.max(np.abs(force - exact_force)) < 1e-6 * np.max(np.abs(exact_force))


@pytest.mark.parametrize("frequency_ratio", [0.7, 1.3])
def test_long_run_from_rest_minus_free_modes_is_the_steady_formula(frequency_ratio):
    """30 forcing periods from rest, minus the free modes of the Duhamel solution
    (-K_n (sigma / omega_n) sin(omega_n t) / (omega_n^2 - sigma^2)), equals at both walls the
    steady formula zeta(0, t) = Z sin(sigma t) of Faltinsen & Timokha (2009) (refdata README),
    below and above the first resonance, within 1e-6 of |Z|."""
    tank = LinearSloshing(BREADTH, DEPTH, G)
    sigma = frequency_ratio * tank.frequencies[0]
    period = 2 * np.pi / sigma
    times = sampled_times(period, 30)
    response = tank.modal_response(times, harmonic_acceleration(sigma))
    omega = tank.frequencies
    gain = -tank.forcing_coefficients * AMPLITUDE * sigma ** 2 / (omega ** 2 - sigma ** 2)
    free = (-gain * sigma / omega * np.sin(np.multiply.outer(times, omega)))
    walls = tank.elevation(response, np.array([0.0, BREADTH]))
    steady = tank.steady_wall_amplitude(AMPLITUDE, period) * np.sin(sigma * times)
    assert np.max(np.abs(walls[:, 0] - free.sum(axis=1) - steady)) < 1e-6 * np.max(steady)
    assert np.max(np.abs(walls[:, 1] + free.sum(axis=1) + steady)) < 1e-6 * np.max(steady)


@pytest.mark.parametrize("frequency_ratio", [0.7, 1.3])
def test_long_run_from_steady_state_stays_on_the_steady_formula(frequency_ratio):
    """Started on the steady harmonic state, 30 forcing periods stay on zeta(0, t) =
    Z sin(sigma t) within 1e-6 |Z|. Z itself equals the refdata README formula
    -(4 L A sigma^2 / (pi^2 g)) sum_odd omega_n^2 / (n^2 (omega_n^2 - sigma^2)) summed plainly
    over a million odd modes (truncation error ~2e-7): within 1e-6 with 5000 modes, 2e-5 with
    the default ones; and it changes sign across the first resonance."""
    tank = LinearSloshing(BREADTH, DEPTH, G)
    sigma = frequency_ratio * tank.frequencies[0]
    period = 2 * np.pi / sigma
    wall_amplitude = tank.steady_wall_amplitude(AMPLITUDE, period)

    n = 2.0 * np.arange(1_000_000) + 1.0
    omega2 = natural_frequency(n, BREADTH, DEPTH, G) ** 2
    readme = -(4 * BREADTH * AMPLITUDE * sigma ** 2 / (np.pi ** 2 * G)) \
        * np.sum(omega2 / (n ** 2 * (omega2 - sigma ** 2)))
    many_modes = LinearSloshing(BREADTH, DEPTH, G, n_modes=5000)
    assert many_modes.steady_wall_amplitude(AMPLITUDE, period) == pytest.approx(readme, rel=1e-6)
    assert wall_amplitude == pytest.approx(readme, rel=2e-5)
    assert np.sign(wall_amplitude) == (-1.0 if frequency_ratio < 1 else 1.0)

    times = sampled_times(period, 30)
    beta, rate = tank.steady_modal_state(AMPLITUDE, period, times[0])
    response = tank.modal_response(times, harmonic_acceleration(sigma),
                                   initial_beta=beta, initial_rate=rate)
    steady = wall_amplitude * np.sin(sigma * times)
    assert np.max(np.abs(tank.elevation(response, 0.0) - steady)) < 1e-6 * abs(wall_amplitude)


def test_default_modes_are_converged():
    """The default number of odd modes gives the steady wall amplitude (forcing up to 2.2
    omega_1) within 3e-5 of the quasi-static tilt a L / (2 g), and the wall elevation and force
    of a transient from rest within 3e-5 of their maxima, compared with ten times as many
    modes. Without the static correction the truncated modal sum at the wall is ten times
    worse (it converges like 1/n_modes, the cosine series of the plane -(a/g)(xi - L/2))."""
    tank = LinearSloshing(BREADTH, DEPTH, G)
    fine = LinearSloshing(BREADTH, DEPTH, G, n_modes=10 * tank.n_modes)
    for ratio in (0.3, 0.9, 1.6, 2.2):
        sigma = ratio * tank.frequencies[0]
        quasi_static_tilt = BREADTH * AMPLITUDE * sigma ** 2 / (2 * G)
        difference = tank.steady_wall_amplitude(AMPLITUDE, 2 * np.pi / sigma) \
            - fine.steady_wall_amplitude(AMPLITUDE, 2 * np.pi / sigma)
        assert abs(difference) < 3e-5 * quasi_static_tilt

    sigma = 0.9 * tank.frequencies[0]
    times = sampled_times(2 * np.pi / sigma, 5)
    acceleration = harmonic_acceleration(sigma)(times)
    coarse = tank.modal_response(times, acceleration)
    reference = fine.modal_response(times, acceleration)
    wall_fine = fine.elevation(reference, 0.0)
    error = np.max(np.abs(tank.elevation(coarse, 0.0) - wall_fine))
    assert error < 3e-5 * np.max(np.abs(wall_fine))
    plain = tank.elevation(coarse, 0.0, static_correction=False)
    assert np.max(np.abs(plain - wall_fine)) > 10 * error
    force = tank.horizontal_force_on_tank(coarse)
    force_fine = fine.horizontal_force_on_tank(reference)
    assert np.max(np.abs(force - force_fine)) < 3e-5 * np.max(np.abs(force_fine))


def wall_pressure_force(tank, response, n_points=200):
    """Horizontal force on the tank from the linear wall pressures, by Gauss quadrature over
    the mean wetted walls: F_x = int_{-h}^0 [p(L, z) - p(0, z)] dz, with the tank-frame
    linearised Bernoulli pressure p = -rho phi_t - rho a (xi - L/2) - rho g z. phi_t comes from
    the dynamic free-surface condition alone, R_n' = -(g beta_n + c_n a), c_n = -4L/(n pi)^2,
    not from beta_n''. Also returns p at z = 0 on both walls, which must be the hydrostatic
    head rho g zeta of the wall elevation."""
    rho, g, breadth, depth = tank.rho, tank.gravity, tank.breadth, tank.depth
    k = tank.wavenumbers
    c = -4.0 * breadth / (tank.mode_numbers * np.pi) ** 2
    potential_rate = -(g * response.beta + c * response.acceleration[:, None])
    nodes, weights = np.polynomial.legendre.leggauss(n_points)
    z = 0.5 * depth * (nodes - 1.0)
    weights = 0.5 * depth * weights
    z_all = np.append(z, 0.0)
    # cosh(k (z + h)) / cosh(k h), written with exponentials to stay finite for large k h
    depth_decay = (np.exp(np.multiply.outer(k, z_all))
                   + np.exp(-np.multiply.outer(k, z_all + 2 * depth))) \
        / (1.0 + np.exp(-2 * k * depth))[:, None]
    forces, surface = [], []
    for xi in (0.0, breadth):
        phi_t = potential_rate @ (np.cos(k * xi)[:, None] * depth_decay)
        pressure = -rho * phi_t - rho * response.acceleration[:, None] * (xi - breadth / 2) \
            - rho * g * z_all
        forces.append(pressure[:, :-1] @ weights)
        surface.append(pressure[:, -1])
    return forces[1] - forces[0], np.column_stack(surface)


@pytest.mark.parametrize("case", ["forced", "free"])
def test_force_formula_matches_wall_pressure_integration(case):
    """F_x = -M a + 2 rho sum_odd beta_n'' / k_n^2 (momentum derivation, module docstring)
    equals the quadrature of the linear wall pressures (wall_pressure_force), for a forced
    response from rest near resonance and for a free oscillation of three odd modes; and the
    linear pressure at z = 0 on each wall equals rho g zeta there."""
    tank = LinearSloshing(BREADTH, DEPTH, G)
    period1 = 2 * np.pi / tank.frequencies[0]
    times = sampled_times(period1, 4, steps_per_period=50)
    if case == "forced":
        response = tank.modal_response(times, harmonic_acceleration(0.9 * tank.frequencies[0]))
    else:
        initial = np.zeros(tank.n_modes)
        initial[:3] = [0.01, -0.004, 0.002]
        response = tank.modal_response(times, np.zeros_like(times), initial_beta=initial)
    force = tank.horizontal_force_on_tank(response)
    from_pressure, surface_pressure = wall_pressure_force(tank, response)
    sloshing = force + tank.fluid_mass * response.acceleration
    assert np.max(np.abs(sloshing)) > 1.0  # the check is not trivially 0 = 0
    np.testing.assert_allclose(from_pressure, force, rtol=0,
                               atol=1e-9 * np.max(np.abs(force)))
    np.testing.assert_allclose(from_pressure + tank.fluid_mass * response.acceleration,
                               sloshing, rtol=0, atol=1e-9 * np.max(np.abs(sloshing)))
    walls = tank.elevation(response, np.array([0.0, BREADTH]))
    np.testing.assert_allclose(surface_pressure, tank.rho * G * walls, rtol=0,
                               atol=1e-9 * tank.rho * G * np.max(np.abs(walls)))


def test_quasi_static_acceleration_to_the_right():
    """A tank accelerated slowly to the right (a > 0; smooth ramp over 20 T1, then held) tilts
    its surface to the quasi-static plane zeta = -(a/g)(xi - L/2): up by a L / (2 g) at the
    LEFT wall, down at the right; the fluid pushes the tank to the LEFT with F_x ~ -M a (the
    fluid moves with the tank), and vertically with its weight, -M g."""
    tank = LinearSloshing(BREADTH, DEPTH, G)
    period1 = 2 * np.pi / tank.frequencies[0]
    final_acceleration, ramp = 0.5, 20 * period1

    def acceleration(t):
        u = np.clip(t / ramp, 0.0, 1.0)
        return final_acceleration * (u - np.sin(2 * np.pi * u) / (2 * np.pi))

    times = sampled_times(period1, 25, steps_per_period=50)
    response = tank.modal_response(times, acceleration)
    held = times > ramp
    walls = tank.elevation(response, np.array([0.0, BREADTH]))[held]
    tilt = final_acceleration * BREADTH / (2 * G)
    assert np.all(walls[:, 0] > 0.0) and np.all(walls[:, 1] < 0.0)
    np.testing.assert_allclose(walls, np.broadcast_to([tilt, -tilt], walls.shape), rtol=0.01)
    force = tank.horizontal_force_on_tank(response)[held]
    assert np.all(force < 0.0)
    np.testing.assert_allclose(force, np.full(force.shape, -tank.fluid_mass * final_acceleration),
                               rtol=0.01)
    np.testing.assert_allclose(tank.vertical_force_on_tank(response),
                               np.full(times.shape, -tank.fluid_mass * G))


def test_bad_input_is_refused_naming_the_parameter():
    """Non-physical tanks, non-integer modes, resonant or too short forcing periods and
    malformed histories raise ValueError naming what is wrong."""
    with pytest.raises(ValueError, match="breadth"):
        LinearSloshing(0.0, DEPTH)
    with pytest.raises(ValueError, match="depth"):
        LinearSloshing(BREADTH, -1.0)
    with pytest.raises(ValueError, match="n_modes"):
        LinearSloshing(BREADTH, DEPTH, n_modes=0)
    with pytest.raises(ValueError, match="depth"):
        natural_frequency(1, BREADTH, float("nan"))
    with pytest.raises(ValueError, match="n must be integers"):
        natural_frequency(1.5, BREADTH, DEPTH)
    with pytest.raises(ValueError, match="n must be integers"):
        natural_period(0, BREADTH, DEPTH)

    tank = LinearSloshing(BREADTH, DEPTH, G)
    for mode in (1, 3):
        with pytest.raises(ValueError, match=f"period .* mode n = {mode}"):
            tank.steady_wall_amplitude(AMPLITUDE, natural_period(mode, BREADTH, DEPTH, G))
    with pytest.raises(ValueError, match="period"):
        tank.steady_modal_state(AMPLITUDE, -1.0)
    with pytest.raises(ValueError, match="raise n_modes"):
        LinearSloshing(BREADTH, DEPTH, G, n_modes=2).steady_wall_amplitude(AMPLITUDE, 0.1)

    times = np.linspace(0.0, 1.0, 11)
    with pytest.raises(ValueError, match="times"):
        tank.modal_response(times[::-1], np.zeros(11))
    with pytest.raises(ValueError, match="acceleration"):
        tank.modal_response(times, np.zeros(10))
    with pytest.raises(ValueError, match="acceleration"):
        tank.modal_response(times, lambda t: 0.0 * t[:-1])
    with pytest.raises(ValueError, match="substeps"):
        tank.modal_response(times, np.zeros(11), substeps=4)
    with pytest.raises(ValueError, match="initial_beta"):
        tank.modal_response(times, np.zeros(11), initial_beta=np.zeros(3))
    response = tank.modal_response(times, lambda t: 0.0)
    with pytest.raises(ValueError, match="xi"):
        tank.elevation(response, 1.5 * BREADTH)
