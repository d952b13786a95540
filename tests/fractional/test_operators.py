"""Fractional operators on sampled signals against closed forms, with observed orders."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.special import gamma

from pendulab.fractional import (
    caputo,
    conformable,
    fractional_integral,
    grunwald_letnikov,
    riemann_liouville,
)
from pendulab.fractional.operators import grunwald_letnikov_weights

ALPHAS = [0.3, 0.5, 0.8]
POWERS = [1, 2, 3]


def _power_derivative(p: float, alpha: float, t):
    """D^α t^p = Γ(p+1)/Γ(p+1−α) t^{p−α} (RL = Caputo = GL, since t^p vanishes at 0)."""
    return gamma(p + 1) / gamma(p + 1 - alpha) * t ** (p - alpha)


def _errors_at_one(operator, p, alpha, sizes=(100, 200, 400, 800)):
    errors = []
    for n in sizes:
        h = 1.0 / n
        t = np.arange(n + 1) * h
        errors.append(abs(operator(t**p, alpha, h)[-1] - _power_derivative(p, alpha, 1.0)))
    return np.array(errors)


def _orders(errors):
    return np.log2(errors[:-1] / errors[1:])


@pytest.mark.parametrize("alpha", ALPHAS)
@pytest.mark.parametrize("p", POWERS)
def test_grunwald_letnikov_of_a_power_is_first_order(p, alpha):
    errors = _errors_at_one(grunwald_letnikov, p, alpha)
    # measured orders 0.998 ... 1.000; errors at h = 1/800 from 1.1e-4 to 2.7e-3
    assert np.all(np.abs(_orders(errors) - 1) < 0.01)
    assert errors[-1] < 3e-3


@pytest.mark.parametrize("alpha", ALPHAS)
@pytest.mark.parametrize("p", [2, 3])
@pytest.mark.parametrize("operator", [caputo, riemann_liouville])
def test_l1_of_a_power_has_order_two_minus_alpha(operator, p, alpha):
    errors = _errors_at_one(operator, p, alpha)
    # measured orders 1.655 ... 1.681 (α = 0.3), 1.482 ... 1.496, 1.195 ... 1.200: the worst
    # is 0.045 below 2 − α (pre-asymptotic, p = 3, α = 0.3), so the band is ±0.1
    assert np.all(np.abs(_orders(errors) - (2 - alpha)) < 0.1)


@pytest.mark.parametrize("alpha", ALPHAS)
@pytest.mark.parametrize("operator", [caputo, riemann_liouville])
def test_l1_is_exact_on_a_ramp(operator, alpha):
    n = 400
    h = 1.0 / n
    t = np.arange(n + 1) * h
    # L1 interpolates linearly, so t is reproduced to rounding: measured 6e-15
    assert np.max(np.abs(operator(t, alpha, h) - _power_derivative(1, alpha, t))) < 2e-14


@pytest.mark.parametrize("alpha", ALPHAS)
@pytest.mark.parametrize("p", POWERS)
def test_caputo_bdf2_of_a_power_is_second_order(p, alpha):
    errors = _errors_at_one(lambda f, a, h: caputo(f, a, h, method="bdf2"), p, alpha)
    # measured orders 1.996 ... 2.007
    assert np.all(np.abs(_orders(errors) - 2) < 0.02)


def test_the_worked_example_half_integral_of_x_cubed():
    """I^{1/2} x³ at x = 1 is Γ(4)/Γ(4.5) = 32/(35√π) (thesis §4)."""
    exact = 32 / (35 * math.sqrt(math.pi))
    trapezoid, gl = [], []
    for n in (100, 200, 400, 800):
        h = 1.0 / n
        t = np.arange(n + 1) * h
        trapezoid.append(fractional_integral(t**3, 0.5, h)[-1] - exact)
        gl.append(grunwald_letnikov(t**3, -0.5, h)[-1] - exact)
        assert riemann_liouville(t**3, -0.5, h)[-1] == fractional_integral(t**3, 0.5, h)[-1]
    # product trapezoid: measured 5.8e-7 at h = 1/800, orders 1.99 ... 2.0
    assert abs(trapezoid[-1]) < 1.8e-6
    assert np.all(np.abs(_orders(np.abs(trapezoid)) - 2) < 0.03)
    # GL integral: measured 5.6e-4 at h = 1/800, first order
    assert abs(gl[-1]) < 1.7e-3
    assert np.all(np.abs(_orders(np.abs(gl)) - 1) < 0.01)


@pytest.mark.parametrize("alpha", ALPHAS)
def test_riemann_liouville_and_caputo_differ_on_a_constant(alpha):
    n = 1001
    h = 1e-3
    t = np.arange(n) * h
    one = np.ones(n)
    exact = t[1:] ** (-alpha) / gamma(1 - alpha)
    # Caputo kills constants (measured exactly 0), RL gives t^-α/Γ(1-α) (measured exactly)
    assert np.all(caputo(one, alpha, h) == 0)
    assert np.all(caputo(one, alpha, h, method="bdf2") == 0)
    rl = riemann_liouville(one, alpha, h)
    assert np.isposinf(rl[0])
    np.testing.assert_allclose(rl[1:], exact, rtol=1e-14)
    # GL, an independent route to RL, converges to it: measured 1.0e-4 ... 1.25e-4 at t = 1
    assert abs(grunwald_letnikov(one, alpha, h)[-1] / exact[-1] - 1) < 4e-4


def _operators():
    return {
        "gl": lambda f, h, **kw: grunwald_letnikov(f, 0.6, h, **kw),
        "gl_integral": lambda f, h, **kw: grunwald_letnikov(f, -0.6, h, **kw),
        "integral": lambda f, h, **kw: fractional_integral(f, 0.6, h, **kw),
        "caputo_l1": lambda f, h, **kw: caputo(f, 0.6, h, **kw),
        "caputo_bdf2": lambda f, h, **kw: caputo(f, 0.6, h, method="bdf2", **kw),
        "riemann_liouville": lambda f, h, **kw: riemann_liouville(f, 0.6, h, **kw)[1:],
    }


@pytest.mark.parametrize("name", sorted(_operators()))
@pytest.mark.parametrize("memory", [None, 0.5])
def test_fft_and_direct_convolution_agree(name, memory):
    operator = _operators()[name]
    rng = np.random.default_rng(1)
    f = 1 + 0.01 * np.cumsum(rng.standard_normal(4000))
    fft = operator(f, 1e-3, memory=memory, convolution="fft")
    direct = operator(f, 1e-3, memory=memory, convolution="direct")
    # measured up to 1.5e-14 relative to max |result| (caputo_bdf2), others < 2e-15
    assert np.max(np.abs(fft - direct)) < 1e-12 * np.max(np.abs(direct))


@pytest.mark.parametrize("name", sorted(_operators()))
def test_short_memory_longer_than_the_record_is_the_full_result(name):
    operator = _operators()[name]
    h = 1e-3
    t = np.arange(1001) * h
    f = np.sin(t) + t**2
    full = operator(f, h)
    for memory in (1.0, 5.0):  # the record is 1 s long
        assert np.array_equal(operator(f, h, memory=memory), full)
    assert np.max(np.abs(operator(f, h, memory=0.2) - full)) > 1e-2  # and a short one differs


def test_short_memory_drops_exactly_the_old_history():
    """GL with memory L at t_n equals full GL of the signal zeroed before t_n − L."""
    h = 1e-3
    t = np.arange(1001) * h
    f = np.cos(3 * t) + 2
    short = grunwald_letnikov(f, 0.7, h, memory=0.25)
    for n in (600, 1000):
        cut = f[: n + 1].copy()
        cut[: n - 250] = 0.0
        assert short[n] == pytest.approx(grunwald_letnikov(cut, 0.7, h)[-1], rel=1e-13)


@pytest.mark.parametrize("alpha", [0.3, 0.5, 0.8, 1.0])
@pytest.mark.parametrize("p", POWERS)
def test_conformable_derivative_of_a_power(p, alpha):
    t = np.linspace(0.0, 1.0, 201)
    error = np.max(np.abs(conformable(t**p, alpha, t) - p * t ** (p - alpha)))
    # exact differences for p ≤ 2 (measured 5.7e-14); p = 3 measured 5.0e-5 (h² = 2.5e-5)
    assert error < (1.5e-4 if p == 3 else 2e-13)


def test_conformable_is_local():
    t = np.linspace(0.0, 2.0, 401)
    f = np.where(t < 0.5, np.sin(40 * t), 0.0) + t**2
    # changing f on [0, 0.5) does not change T_α f after t = 0.51, unlike Caputo
    changed = conformable(f, 0.5, t) - conformable(t**2, 0.5, t)
    assert np.all(changed[t > 0.51] == 0)
    memory = caputo(f, 0.5, t[1]) - caputo(t**2, 0.5, t[1])
    assert np.all(np.abs(memory[t > 0.51]) > 1e-6)


def test_gl_weights_are_signed_binomials():
    from scipy.special import binom

    k = np.arange(30)
    np.testing.assert_allclose(grunwald_letnikov_weights(0.4, 30), (-1.0) ** k * binom(0.4, k))


@pytest.mark.parametrize(
    "call",
    [
        lambda: grunwald_letnikov([0.0, np.nan, 1.0], 0.5, 0.1),
        lambda: grunwald_letnikov([0.0, 1.0], 0.5, 0.0),
        lambda: grunwald_letnikov([0.0, 1.0], 0.5, -1e-3),
        lambda: grunwald_letnikov([0.0, 1.0], 0.5, 1e-3, memory=-1.0),
        lambda: fractional_integral([0.0, 1.0], 0.0, 1e-3),
        lambda: fractional_integral([0.0, 1.0], -0.5, 1e-3),
        lambda: caputo([0.0, 1.0], 0.0, 1e-3),
        lambda: caputo([0.0, 1.0], 1.5, 1e-3),
        lambda: caputo([0.0, 1.0], 0.5, 1e-3, method="l2"),
        lambda: caputo([0.0, 1.0], 0.5, 1e-3, convolution="fast"),
        lambda: riemann_liouville([0.0, 1.0], 0.0, 1e-3),
        lambda: conformable([0.0, 1.0, 2.0], 0.0, [0.0, 1.0, 2.0]),
        lambda: conformable([0.0, 1.0, 2.0], 0.5, [0.0, 2.0, 1.0]),
        lambda: conformable([0.0, np.inf, 2.0], 0.5, [0.0, 1.0, 2.0]),
    ],
)
def test_bad_input_raises_a_one_line_value_error(call):
    with pytest.raises(ValueError) as error:
        call()
    assert "\n" not in str(error.value)
