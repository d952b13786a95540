"""Power sums and their exact operators, against quadrature of the defining integrals.

Every expected value comes from another route than the exponent rule the
class uses: scipy's quadrature of the Riemann–Liouville and Caputo integrals
(weight "alg" takes the weakly singular kernel exactly), the limit that
defines the conformable derivative, the package's sampled operators, and
quadrature of the Laplace integral.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import integrate
from scipy.special import gamma

from pendulab.fractional import caputo, conformable, riemann_liouville
from pendulab.fractional.power_functions import PowerSum


def rl_integral(f, alpha, t, lower=0.0):
    """I^α f(t) = ∫ f(u) (t − u)^{α−1} du / Γ(α) by QUADPACK's algebraic weight."""
    value = integrate.quad(
        f, lower, t, weight="alg", wvar=(0.0, alpha - 1), epsabs=1e-15, epsrel=1e-13
    )[0]
    return value / gamma(alpha)


@pytest.mark.parametrize("power", [0.0, 0.5, 2.0, 3.3])
@pytest.mark.parametrize("alpha", [0.3, 0.5, 1.7])
def test_integral_of_a_power_is_the_quadrature_of_its_definition(power, alpha):
    ours = PowerSum.monomial(power).differintegral(-alpha)(1.3)
    expected = rl_integral(lambda u: u**power, alpha, 1.3)
    # measured: at most 6.6e-16 relative
    assert ours == pytest.approx(expected, rel=2e-15)


def test_integral_of_a_delayed_power():
    ours = PowerSum.monomial(0.5, delay=0.4).differintegral(-0.6)(1.5)
    expected = integrate.quad(
        lambda u: (u - 0.4) ** 0.5, 0.4, 1.5, weight="alg", wvar=(0.0, -0.4)
    )[0] / gamma(0.6)
    # measured 5.1e-12 relative (the quadrature's)
    assert ours == pytest.approx(expected, rel=2e-11)
    assert PowerSum.monomial(0.5, delay=0.4).differintegral(-0.6)(0.39) == 0.0


def test_worked_example_of_the_thesis():
    # I^{1/2} x^3 = Γ(4)/Γ(9/2) x^{7/2}, which is 32/(35√π) at x = 1
    half = PowerSum.monomial(3).differintegral(-0.5)
    assert half(1.0) == pytest.approx(32 / (35 * math.sqrt(math.pi)), rel=1e-15)
    assert half(2.0) == pytest.approx(6 / gamma(4.5) * 2**3.5, rel=1e-15)


def test_caputo_is_the_integral_of_the_derivative():
    f = PowerSum.monomial(0) + PowerSum.monomial(1) + PowerSum.monomial(2.7)
    # order 1.5: I^{1/2} f'' with f'' = 2.7·1.7 t^0.7; order 0.5: I^{1/2} f'
    high = rl_integral(lambda u: 2.7 * 1.7 * u**0.7, 0.5, 1.2)
    low = rl_integral(lambda u: 1 + 2.7 * u**1.7, 0.5, 1.2)
    # measured 0 and 1.2e-16 relative
    assert f.caputo(1.5)(1.2) == pytest.approx(high, rel=1e-14)
    assert f.caputo(0.5)(1.2) == pytest.approx(low, rel=1e-14)


def test_riemann_liouville_and_caputo_of_a_constant_against_the_sampled_operators():
    one = PowerSum.monomial(0)
    h = 1e-3
    t = np.arange(2001) * h
    assert one.caputo(0.4).coefficients == ()
    assert np.all(one.caputo(0.4)(t) == 0)
    exact = one.differintegral(0.4)(t[1:])
    np.testing.assert_allclose(exact, t[1:] ** -0.4 / gamma(0.6), rtol=1e-15)
    sampled = riemann_liouville(np.ones_like(t), 0.4, h)
    # the sampled RL of a constant is its exact initial-value term (measured 4.4e-16 relative)
    np.testing.assert_allclose(sampled[1:], exact, rtol=2e-15)
    # and Caputo's L1 scheme gives exactly zero on a constant
    assert np.all(caputo(np.ones_like(t), 0.4, h) == 0)


def test_caputo_differs_from_riemann_liouville_by_the_initial_value_term():
    f = 2.0 * PowerSum.monomial(0) + PowerSum.monomial(1.5)
    t = np.linspace(0.1, 2.0, 7)
    difference = f.differintegral(0.3)(t) - f.caputo(0.3)(t)
    np.testing.assert_allclose(difference, 2.0 * t**-0.3 / gamma(0.7), rtol=1e-13)


def test_caputo_against_the_l1_scheme():
    f = PowerSum.monomial(2.0) + PowerSum.monomial(1.0, scale=-0.5)
    h = 1e-3
    t = np.arange(1001) * h
    sampled = caputo(f(t), 0.6, h)
    # L1 is of order 2 − α = 1.4: measured 3.5e-5 at h = 1e-3
    assert abs(sampled[-1] - f.caputo(0.6)(1.0)) < 1e-4


def test_conformable_is_its_limit_definition_and_the_sampled_one():
    f = PowerSum.monomial(2.5) + PowerSum.monomial(1.0, scale=3.0)
    t = np.array([0.5, 1.0, 2.0])
    alpha, eps = 0.4, 1e-6
    limit = (f(t + eps * t ** (1 - alpha)) - f(t - eps * t ** (1 - alpha))) / (2 * eps)
    # measured 5.7e-10 (the central difference's rounding)
    np.testing.assert_allclose(f.conformable(alpha, t), limit, atol=2e-9)
    grid = np.linspace(0.01, 2.0, 2001)
    sampled = conformable(f(grid), alpha, grid)
    # np.gradient, second order: measured 3.3e-7 in the interior
    np.testing.assert_allclose(sampled[1:-1], f.conformable(alpha, grid)[1:-1], atol=1e-6)
    # T_α t^p = p t^{p−α}, not Caputo's Γ(p+1)/Γ(p+1−α) t^{p−α}
    p = PowerSum.monomial(2.0)
    assert p.conformable(0.5, 1.0) == pytest.approx(2.0)
    assert p.caputo(0.5)(1.0) == pytest.approx(2 / gamma(2.5))


def test_laplace_transform_is_the_quadrature_of_its_integral():
    f = PowerSum.terms([1.0, -2.0, 0.5], [0.0, 0.7, 1.5], [0.0, -0.4, 1.3])
    for s in (0.8, 2.0):
        pieces = [(0, 0.7), (0.7, 1.5), (1.5, 60)]
        expected = sum(
            integrate.quad(lambda u, s=s: np.exp(-s * u) * float(f(u)), a, b, limit=200)[0]
            for a, b in pieces
        )
        # measured 2.9e-11 relative (the quadrature's, near the singular term)
        assert f.laplace(s).real == pytest.approx(expected, rel=1e-9)


def test_values_at_the_delays():
    step = PowerSum.terms([1.0, -1.0], [0.0, 1.0], 0.0)
    np.testing.assert_array_equal(step([-0.1, 0.0, 0.5, 1.0, 1.5]), [0, 1, 1, 0, 0])
    singular = PowerSum.terms([1.0, 1.0], [0.0, 1.0], -0.5)
    values = singular([0.0, 1.0, 2.0])
    assert values[0] == values[1] == math.inf and math.isfinite(values[2])
    with pytest.raises(ValueError, match="opposite signs"):
        PowerSum.terms([1.0, -1.0], [1.0, 1.0], [-0.5, -0.3])(1.0)
    assert singular.value_at_zero() == math.inf
    assert (3 * PowerSum.monomial(0) + PowerSum.monomial(2)).value_at_zero() == 3.0


def test_terms_that_vanish_or_are_impulses():
    # D^α t^{α−1} = 0 for t > 0: the term is dropped
    assert PowerSum.monomial(-0.5).differintegral(0.5).coefficients == ()
    # a delayed step differentiated once is an impulse, not a function
    with pytest.raises(ValueError, match="impulse at t = 1.0"):
        PowerSum.monomial(0.0, delay=1.0).differintegral(1.0)
    with pytest.raises(ValueError, match="not locally integrable"):
        PowerSum.monomial(0.0).differintegral(1.5)
    with pytest.raises(ValueError, match="not integrable at t = 0"):
        PowerSum.monomial(0.5).caputo(1.5)
    # a sum and its negative cancel
    f = PowerSum.monomial(1.3, delay=0.2)
    assert (f + (-1.0) * f).coefficients == ()


def test_bad_input():
    with pytest.raises(ValueError, match="exponents must be > -1"):
        PowerSum((1.0,), (0.0,), (-1.0,))
    with pytest.raises(ValueError, match="delays must be >= 0"):
        PowerSum((1.0,), (-1.0,), (0.0,))
    with pytest.raises(ValueError, match="differ"):
        PowerSum((1.0, 2.0), (0.0,), (0.0,))
    with pytest.raises(ValueError, match="finite"):
        PowerSum((math.nan,), (0.0,), (0.0,))
    with pytest.raises(ValueError, match="Re s > 0"):
        PowerSum.monomial(1.0).laplace(-1.0)
    with pytest.raises(ValueError, match="order must be in"):
        PowerSum.monomial(1.0).conformable(1.5, 1.0)
    with pytest.raises(ValueError, match="order must be > 0"):
        PowerSum.monomial(1.0).caputo(0.0)
