"""Kernel properties through the compiled core: normalisation, compact support and
the discrete gradient consistency on a lattice (exact references: 1, 0 and I)."""

import numpy as np
import pytest

from pysph_f import _core
from pysph_f.core.scheme import KERNEL_SUPPORT, KERNELS

H = 0.37


@pytest.mark.parametrize("name", KERNELS)
def test_kernel_integrates_to_one(name):
    radius = KERNEL_SUPPORT[name] * H
    r = np.linspace(0.0, radius, 20001)
    w, _ = _core.kernel_samples(KERNELS[name], H, r)
    integral = 2 * np.pi * np.trapezoid(w * r, r)
    assert integral == pytest.approx(1.0, abs=1e-7)


@pytest.mark.parametrize("name", KERNELS)
def test_kernel_vanishes_beyond_support(name):
    r = np.array([KERNEL_SUPPORT[name] * H * 1.0001, 10 * H])
    w, f = _core.kernel_samples(KERNELS[name], H, r)
    assert np.all(w == 0) and np.all(f == 0)


@pytest.mark.parametrize("name", KERNELS)
def test_gradient_factor_is_derivative(name):
    """F = (dW/dr) / r, checked against a central difference of W."""
    r = np.linspace(0.05, KERNEL_SUPPORT[name] * H * 0.98, 200)
    step = 1e-6
    w_plus, _ = _core.kernel_samples(KERNELS[name], H, r + step)
    w_minus, _ = _core.kernel_samples(KERNELS[name], H, r - step)
    _, f = _core.kernel_samples(KERNELS[name], H, r)
    derivative = (w_plus - w_minus) / (2 * step)
    np.testing.assert_allclose(f * r, derivative, rtol=1e-5, atol=1e-6 * np.abs(derivative).max())


def lattice_moments(name, h_ratio):
    dx, side = 0.1, 30
    xs = (np.arange(side) + 0.5) * dx
    x, y = (a.ravel() for a in np.meshgrid(xs, xs))
    volume = np.full(x.size, dx * dx)
    gx, gy, m11, m12, m21, m22, status = _core.kernel_moments(
        KERNELS[name], h_ratio * dx, x, y, volume, 0.0, 0.0, side * dx, side * dx, 0, 0)
    assert status == 0
    margin = KERNEL_SUPPORT[name] * h_ratio * dx + dx
    interior = (x > margin) & (x < side * dx - margin) & (y > margin) & (y < side * dx - margin)
    assert interior.sum() > 50
    return gx[interior], gy[interior], m11[interior], m12[interior], m21[interior], m22[interior]


@pytest.mark.parametrize("name", KERNELS)
@pytest.mark.parametrize("h_ratio", [1.5, 2.0])
def test_gradient_consistency_on_lattice(name, h_ratio):
    """sum_j V_j grad W_ij = 0 and sum_j V_j grad W_ij (x) (x_j - x_i) = I for particles
    whose support is full. Tolerance on I: 2 % (lattice quadrature error of the kernel)."""
    gx, gy, m11, m12, m21, m22 = lattice_moments(name, h_ratio)
    assert np.max(np.hypot(gx, gy)) < 1e-10
    assert np.max(np.abs(m11 - 1)) < 0.02
    assert np.max(np.abs(m22 - 1)) < 0.02
    assert np.max(np.abs(m12)) < 1e-10
    assert np.max(np.abs(m21)) < 1e-10


@pytest.mark.parametrize("name", KERNELS)
def test_lattice_quadrature_error_falls_with_h_ratio(name):
    errors = [np.max(np.abs(lattice_moments(name, ratio)[2] - 1)) for ratio in (1.2, 1.6, 2.0)]
    assert errors[2] < errors[0]
