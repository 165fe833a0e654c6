"""Convergence of the SPH interpolation and gradient of a smooth field (issue 13, item
3.1), per kernel, on a regular lattice and on one moved at random by up to 0.1 dx.

Reference: f = sin(2 pi x) cos(2 pi y) and its exact gradient, in a periodic unit box
(no boundary), at N = 20, 40, 80 and 160 particles across with h/dx fixed (1.5; 1.2 for
the quintic spline, whose support is 3h). Sums use the core's kernels
(`_core.kernel_samples`) and its gradient moments (`_core.kernel_moments`, with the
volumes weighted by f for sum_j f_j grad W_ij V_j). Errors are RMS over the particles
(the gradient's over the RMS of the exact gradient). Each test prints the observed
orders, log2(e_N / e_2N).

Measured (2026-12-17), orders from N = 40 to 80 to 160:

- regular lattice: Shepard interpolation and the renormalised gradient (the form of the
  density diffusion) converge at 2.0 for every kernel; the plain sum_j f_j W_ij V_j and
  sum_j f_j grad W_ij V_j stop at the lattice's quadrature error (2e-3 and 4e-3 for
  Wendland C2 at N = 160), which does not fall at fixed h/dx;
- perturbed lattice: Shepard and the renormalised gradient fall at 1.8 then 1.6 (their
  consistency guarantees first order); the difference form sum_j (f_j - f_i) grad W_ij
  V_j stalls at 3e-2 of the gradient (no first-order consistency), and the plain
  gradient grows like 1/h (no zeroth-order consistency: sum_j grad W_ij V_j is no
  longer zero).

Broken on purpose once (Wendland C2's value and gradient factor scaled by 1.03 in the
core): the regular-lattice test fails (plain interpolation error 1.7 %); the orders of
the consistent operators do not see a scale, as they should not.
"""

import numpy as np
import pytest

from pysph_f import _core
from pysph_f.core.scheme import KERNEL_SUPPORT, KERNELS

RESOLUTIONS = (20, 40, 80, 160)
H_RATIO = {"wendland_c2": 1.5, "cubic_spline": 1.5, "quintic_spline": 1.2}
WAVENUMBER = 2 * np.pi


def periodic_lattice(n: int, perturbation: float):
    dx = 1.0 / n
    centres = (np.arange(n) + 0.5) * dx
    x, y = np.meshgrid(centres, centres, indexing="ij")
    if perturbation:
        random = np.random.default_rng(7)
        x = x + random.uniform(-perturbation, perturbation, x.shape) * dx
        y = y + random.uniform(-perturbation, perturbation, y.shape) * dx
    return x, y, dx


def errors(name: str, n: int, perturbation: float) -> dict[str, float]:
    """RMS errors of the five operators at N = n."""
    x, y, dx = periodic_lattice(n, perturbation)
    h = H_RATIO[name] * dx
    volume = np.full(x.shape, dx * dx)
    f = np.sin(WAVENUMBER * x) * np.cos(WAVENUMBER * y)
    exact_x = WAVENUMBER * np.cos(WAVENUMBER * x) * np.cos(WAVENUMBER * y)
    exact_y = -WAVENUMBER * np.sin(WAVENUMBER * x) * np.sin(WAVENUMBER * y)

    # interpolation: neighbours by lattice offset (a particle moves at most 0.1 dx)
    reach = int(np.ceil(KERNEL_SUPPORT[name] * H_RATIO[name] + 2 * perturbation)) + 1
    weighted, weights = np.zeros(x.shape), np.zeros(x.shape)
    for a in range(-reach, reach + 1):
        for b in range(-reach, reach + 1):
            xj, yj, fj = (np.roll(q, (a, b), (0, 1)) for q in (x, y, f))
            r = np.hypot((x - xj + 0.5) % 1.0 - 0.5, (y - yj + 0.5) % 1.0 - 0.5)
            w = _core.kernel_samples(KERNELS[name], h, r.ravel())[0].reshape(x.shape)
            weighted += fj * w * volume
            weights += w * volume

    def moments(weight):
        *sums, status = _core.kernel_moments(KERNELS[name], h, x.ravel(), y.ravel(),
                                             weight.ravel(), 0.0, 0.0, 1.0, 1.0, 1, 1)
        assert status == 0
        return sums

    g_x, g_y, m11, m12, m21, m22 = moments(volume)
    plain_x, plain_y, *_ = moments(volume * f)
    fi = f.ravel()
    difference_x, difference_y = plain_x - fi * g_x, plain_y - fi * g_y
    # M_kl = sum_j V_j d_k W_ij (x_j - x_i)_l: the renormalised gradient solves M g = G
    det = m11 * m22 - m12 * m21
    renormalised_x = (m22 * difference_x - m12 * difference_y) / det
    renormalised_y = (-m21 * difference_x + m11 * difference_y) / det

    scale = np.sqrt(np.mean(exact_x**2 + exact_y**2))

    def gradient_error(gx, gy):
        return float(np.sqrt(np.mean((gx - exact_x.ravel())**2 + (gy - exact_y.ravel())**2))
                     / scale)

    return {"plain": float(np.sqrt(np.mean((weighted - f)**2))),
            "shepard": float(np.sqrt(np.mean((weighted / weights - f)**2))),
            "gradient": gradient_error(plain_x, plain_y),
            "difference": gradient_error(difference_x, difference_y),
            "renormalised": gradient_error(renormalised_x, renormalised_y)}


def ladder(name: str, perturbation: float):
    rows = [errors(name, n, perturbation) for n in RESOLUTIONS]
    table = {key: np.array([row[key] for row in rows]) for key in rows[0]}
    orders = {key: np.log2(e[:-1] / e[1:]) for key, e in table.items()}
    for key in table:
        print(f"{name} perturbed {perturbation:g} dx, {key}: errors "
              + " ".join(f"{e:.2e}" for e in table[key]) + ", orders "
              + " ".join(f"{o:+.2f}" for o in orders[key]))
    return table, orders


@pytest.mark.parametrize("name", KERNELS)
def test_regular_lattice(name):
    """Shepard and the renormalised gradient at second order (>= 1.9 from N = 40 on;
    measured 1.99 to 2.00); the plain interpolation and gradient within their lattice
    quadrature error: under 1 % at N = 160 (measured 0.05 to 0.6 %), which a wrong
    kernel normalisation or gradient factor would exceed."""
    table, orders = ladder(name, 0.0)
    assert np.all(orders["shepard"][1:] >= 1.9)
    assert np.all(orders["renormalised"][1:] >= 1.9)
    assert table["plain"][-1] < 0.01
    assert table["gradient"][-1] < 0.01


@pytest.mark.parametrize("name", KERNELS)
def test_perturbed_lattice(name):
    """Shepard and the renormalised gradient, consistent to zeroth and first order, fall
    at every refinement and at least at first order (>= 0.9; measured 1.56 to 1.66 from
    80 to 160). The plain gradient, which is not zeroth-order consistent on a disordered
    lattice, grows (orders <= -0.8 from N = 40 on); the difference form stalls
    (|order| < 0.3 from 80 to 160)."""
    _, orders = ladder(name, 0.1)
    assert np.all(orders["shepard"] >= 0.9)
    assert np.all(orders["renormalised"] >= 0.9)
    assert np.all(orders["gradient"][1:] <= -0.8)
    assert abs(orders["difference"][-1]) < 0.3
