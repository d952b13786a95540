"""The Laplace rules of the Riemann–Liouville and Caputo derivatives, checked two ways.

First symbolically: sympy computes the derivative from its integral
definition (d^n/dt^n of the Riemann–Liouville integral, or the integral of
f^(n)), its transform and the initial values, with no use of the package.
Then numerically: the rule against the direct transform of the exact
derivative, for functions whose initial values are nonzero.
"""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from pendulab.fractional.laplace_rules import (
    caputo_initial_values,
    caputo_transform,
    riemann_liouville_initial_values,
    riemann_liouville_transform,
)
from pendulab.fractional.power_functions import PowerSum

t, u, s = sp.symbols("t u s", positive=True)
HALF = sp.Rational(1, 2)


def rl_integral(f, order):
    """I^order f(t) = ∫_0^t (t − u)^{order−1} f(u) du / Γ(order), by sympy."""
    return sp.simplify(
        sp.integrate((t - u) ** (order - 1) * f.subs(t, u), (u, 0, t)) / sp.gamma(order)
    )


def test_riemann_liouville_rule_symbolically():
    # α = 3/2 on f = t^{1/2} + t^{-1/2}: D^α t^{α−1} = D^α t^{α−2} = 0, so the whole
    # transform comes from the initial values [D^{1/2} f](0) and [I^{1/2} f](0)
    f = sp.sqrt(t) + 1 / sp.sqrt(t)
    half_integral = rl_integral(f, HALF)
    derivative = sp.simplify(sp.diff(half_integral, t, 2))  # D^{3/2} = d²/dt² I^{1/2}
    assert derivative == 0
    F = sp.laplace_transform(f, t, s, noconds=True)
    initial = [sp.limit(sp.diff(half_integral, t), t, 0), sp.limit(half_integral, t, 0)]
    rule = s ** sp.Rational(3, 2) * F - initial[0] - s * initial[1]
    assert sp.simplify(rule) == 0
    # the package's initial values are sympy's
    ours = PowerSum.terms([sp.gamma(1.5), sp.gamma(0.5)], 0.0, [0.5, -0.5])
    values = riemann_liouville_initial_values(ours, 1.5)
    np.testing.assert_allclose(values, [float(v) for v in initial], rtol=1e-14)


def test_caputo_rule_symbolically():
    # α = 3/2 on f = 1 + t + t^{5/2}: ᶜD^α f = I^{1/2} f''
    f = 1 + t + t ** sp.Rational(5, 2)
    derivative = rl_integral(sp.diff(f, t, 2), HALF)
    direct = sp.laplace_transform(derivative, t, s, noconds=True)
    F = sp.laplace_transform(f, t, s, noconds=True)
    a = sp.Rational(3, 2)
    rule = s**a * F - s ** (a - 1) * f.subs(t, 0) - s ** (a - 2) * sp.diff(f, t).subs(t, 0)
    assert sp.simplify(rule - direct) == 0
    ours = PowerSum.terms([1.0, 1.0, float(sp.gamma(sp.Rational(7, 2)))], 0.0, [0.0, 1.0, 2.5])
    points = np.array([0.7, 2.0, 1.0 + 1.5j])
    expected = np.array([complex(direct.subs(s, p)) for p in points])
    # measured 4.0e-16 relative
    np.testing.assert_allclose(caputo_transform(ours, 1.5, points), expected, rtol=2e-15)


@pytest.mark.parametrize("alpha", [0.4, 1.0, 1.5, 2.3])
def test_riemann_liouville_rule_is_the_transform_of_the_derivative(alpha):
    # the terms t^{α−k−1}, k < ⌈α⌉, are annihilated and carry the initial values;
    # t^{α+0.3} and a delayed power do not
    n = int(np.ceil(alpha - 1e-12))
    exponents = [alpha - k - 1 for k in range(n)] + [alpha + 0.3, alpha + 0.5]
    coefficients = [1.0 + k for k in range(n)] + [-2.0, 1.5]
    f = PowerSum.terms(coefficients, [0.0] * (n + 1) + [0.8], exponents)
    points = np.array([0.3, 1.0, 4.0, 2.0 + 3.0j])
    direct = f.differintegral(alpha).laplace(points)
    # measured 4.2e-14 relative at most (α = 2.3)
    np.testing.assert_allclose(riemann_liouville_transform(f, alpha, points), direct, rtol=1.5e-13)


@pytest.mark.parametrize("alpha", [0.4, 1.0, 1.5, 2.3])
def test_caputo_rule_is_the_transform_of_the_derivative(alpha):
    f = PowerSum.terms([2.0, -1.0, 0.5, 3.0], [0.0, 0.0, 0.0, 0.5], [0.0, 1.0, 3.2, alpha + 0.5])
    points = np.array([0.3, 1.0, 4.0, 2.0 + 3.0j])
    direct = f.caputo(alpha).laplace(points)
    # measured 3.7e-14 relative at most (α = 2.3)
    np.testing.assert_allclose(caputo_transform(f, alpha, points), direct, rtol=1.5e-13)
    assert caputo_initial_values(f, alpha)[0] == 2.0


def test_infinite_initial_values_are_refused():
    with pytest.raises(ValueError, match="infinite"):
        riemann_liouville_initial_values(PowerSum.monomial(-0.9), 0.2)
    with pytest.raises(ValueError, match="infinite"):
        caputo_initial_values(PowerSum.monomial(0.5), 1.5)
    with pytest.raises(ValueError, match="alpha"):
        caputo_transform(PowerSum.monomial(1.0), 0.0, 1.0)
