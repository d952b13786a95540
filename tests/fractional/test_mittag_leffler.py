"""The Mittag-Leffler function against closed forms and a high-precision series."""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest
from scipy.special import erfcx, rgamma

from pendulab.fractional import mittag_leffler


def _relative(got, want):
    return np.max(np.abs(got - want) / np.abs(want))


def test_alpha_one_is_the_exponential():
    z = np.linspace(-10.0, 50.0, 601)
    # measured 3.8e-13 relative (the contour's absolute 1e-15 near e^-10)
    assert _relative(mittag_leffler(z, 1.0), np.exp(z)) < 1.2e-12
    far = np.linspace(-50.0, -10.0, 401)
    # e^z < 5e-5 here: the error is absolute, measured 2.8e-17
    assert np.max(np.abs(mittag_leffler(far, 1.0) - np.exp(far))) < 1e-16
    circle = 10 * np.exp(1j * np.linspace(-np.pi, np.pi, 73))
    # measured 6.0e-13 relative on |z| = 10
    assert _relative(mittag_leffler(circle, 1.0), np.exp(circle)) < 2e-12


def test_alpha_two_is_the_cosine():
    x = np.linspace(0.0, 7.0, 701)  # z = -x² down to -49
    # cos has zeros, so absolute: measured 4.4e-16
    assert np.max(np.abs(mittag_leffler(-(x**2), 2.0) - np.cos(x))) < 1.5e-15
    w = 0.5 + 3 * np.exp(1j * np.linspace(-np.pi, np.pi, 73))
    # complex arguments, measured 6.7e-16 relative
    assert _relative(mittag_leffler(-(w**2), 2.0), np.cos(w)) < 2e-15


def test_alpha_half_is_erfcx_on_the_negative_axis():
    x = np.linspace(0.0, 30.0, 3001)
    # measured 1.1e-15 relative
    assert _relative(mittag_leffler(-x, 0.5), erfcx(x)) < 3.5e-15


def test_beta_two_is_the_divided_exponential():
    z = np.linspace(-50.0, 50.0, 1000)  # avoids z = 0
    # measured 3.8e-15 relative
    assert _relative(mittag_leffler(z, 1.0, 2.0), np.expm1(z) / z) < 1.2e-14


def test_the_issue_value_at_minus_thirty():
    value = float(mittag_leffler(-30.0, 0.5))
    assert round(value, 7) == 0.0187959  # the value as the issue prints it
    # measured 2.2e-16 relative to erfcx(30)
    assert abs(value / erfcx(30.0) - 1) < 1e-15


def _series(z: complex, alpha: float, beta: float) -> complex:
    """Σ z^k/Γ(αk+β) in enough digits to absorb the cancellation."""
    size = abs(z) ** (1 / alpha)
    with mpmath.workdps(int(30 + size / 2.3)):
        z, a, b = mpmath.mpc(z), mpmath.mpf(alpha), mpmath.mpf(beta)
        total, k = mpmath.mpf(0), 0
        while True:
            term = z**k * mpmath.rgamma(a * k + b)
            total += term
            k += 1
            if a * k + b > 2 * size + 5 and abs(term) < mpmath.mpf(10) ** -30 * abs(total):
                return complex(total)


@pytest.mark.parametrize("alpha", [0.5, 0.8, 1.2, 1.5, 1.9])
@pytest.mark.parametrize("beta", [0.5, 1.0, 2.0])
def test_complex_arguments_against_a_high_precision_series(alpha, beta):
    rng = np.random.default_rng(9)
    z = rng.uniform(0.2, 5.0, 12) * np.exp(1j * rng.uniform(-np.pi, np.pi, 12))
    want = np.array([_series(v, alpha, beta) for v in z])
    # worst over all α, β measured 4.4e-15 relative
    assert _relative(mittag_leffler(z, alpha, beta), want) < 1.5e-14


@pytest.mark.parametrize("alpha", [0.45, 0.7, 1.6])
def test_the_beta_recurrence_across_both_methods(alpha):
    """E_{α,β}(z) = 1/Γ(β) + z E_{α,α+β}(z), on points both inside and outside |z| = 1."""
    rng = np.random.default_rng(3)
    z = rng.uniform(0.0, 20.0, 200) * np.exp(1j * rng.uniform(-np.pi, np.pi, 200))
    lhs = mittag_leffler(z, alpha, 1.3)
    rhs = rgamma(1.3) + z * mittag_leffler(z, alpha, alpha + 1.3)
    # measured 7.6e-14 (α = 0.45), 6.5e-15, 1.6e-15, relative to max(|E|, 1)
    assert np.max(np.abs(lhs - rhs) / np.maximum(np.abs(lhs), 1)) < 2.5e-13


def test_shape_and_type_follow_the_input():
    grid = -np.linspace(0.0, 4.0, 6).reshape(2, 3)
    out = mittag_leffler(grid, 0.5)
    assert out.shape == (2, 3) and out.dtype == float
    assert np.iscomplexobj(mittag_leffler(grid + 0j, 0.5))
    assert float(mittag_leffler(0.0, 0.7, 3.0)) == pytest.approx(1 / math.gamma(3.0), rel=1e-15)


def test_overflow_is_inf_not_nan():
    # E_0.5(50) = e^2500 erfc(-50) is beyond the float range
    assert np.isposinf(mittag_leffler(50.0, 0.5))


@pytest.mark.parametrize(
    "args",
    [(1.0, 0.0), (1.0, -0.5), (np.nan, 0.5), (np.array([1.0, np.inf]), 0.5), (1.0, 0.5, np.nan)],
)
def test_bad_input_raises(args):
    with pytest.raises(ValueError, match="mittag_leffler"):
        mittag_leffler(*args)
