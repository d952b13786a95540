"""The sympy derivations: Newton–Euler equals Lagrange, and both equal the numerical model.

Independent routes: two derivations (force balances with the pivot reaction
eliminated, and ``LagrangesMethod`` on a particle and a rigid body); the
symbolic linearization against ``ct.linearize`` of the hand-written ``nlsys``;
the symbolic Laplace solution against the hand-written transfer functions; the
thesis' printed equations (2.7.9, 2.7.10, 2.7.21, 2.8.8) transcribed here.
"""

from __future__ import annotations

import control as ct
import numpy as np
import pytest
import sympy as sp

from pendulab.cartpole import derivation as d
from pendulab.cartpole.model import (
    THESIS_PARAMETERS,
    CartPoleParameters,
    cart_tf,
    cartpole_system,
    pendulum_tf,
)

M, m, b, I, l, g, c = (d.PARAMETER_SYMBOLS[k] for k in d.PARAMETER_SYMBOLS)
x, x_dot, theta, theta_dot = d.STATE_SYMBOLS
F = d.FORCE
x_ddot, theta_ddot = sp.symbols(r"\ddot{x} \ddot{\theta}", real=True)

OTHER = CartPoleParameters(
    cart_mass=1.3,
    pole_mass=0.4,
    cart_friction=0.7,
    inertia=0.02,
    length=0.5,
    gravity=9.8,
    pivot_friction=0.05,
)


def _implicit(eq: sp.Eq) -> sp.Expr:
    return eq.lhs - eq.rhs


def test_newton_equals_lagrange():
    assert d.equations_difference() == (0, 0)
    newton, lagrange = d.newton_euler_equations(), d.lagrange_equations()
    for a, b_ in zip(newton.implicit, lagrange.implicit, strict=True):
        assert sp.simplify(_implicit(a) - _implicit(b_)) == 0


def test_equations_are_cached():
    assert d.newton_euler_equations() is d.newton_euler_equations()
    assert d.lagrange_equations() is d.lagrange_equations()


def test_point_mass_reduces_to_the_thesis_equations_2_7_9_and_2_7_10():
    cart, pole = (_implicit(e) for e in d.newton_euler_equations().implicit)
    frictionless_point = {I: 0, b: 0, c: 0}
    # 2.7.10: F = (m1 + m2) x_dd + m2 l theta_d^2 sin(theta) - m2 l theta_dd cos(theta)
    eq_2_7_10 = (
        (M + m) * x_ddot
        + m * l * theta_dot**2 * sp.sin(theta)
        - m * l * theta_ddot * sp.cos(theta)
        - F
    )
    assert sp.simplify(cart.subs(frictionless_point) - eq_2_7_10) == 0
    # 2.7.9: -g sin(theta) = x_dd cos(theta) - l theta_dd, times -m l.
    eq_2_7_9 = -g * sp.sin(theta) - (x_ddot * sp.cos(theta) - l * theta_ddot)
    assert sp.simplify(pole.subs(frictionless_point) - m * l * eq_2_7_9) == 0


def test_linear_pole_equation_is_2_7_21_not_2_7_22():
    pole = _implicit(d.newton_euler_equations().implicit[1])
    small = {sp.sin(theta): theta, sp.cos(theta): 1, c: 0}
    linear = sp.expand(pole.subs(small))
    # 2.7.21: phi_dd (I + m l^2) - m l g phi = x_dd m l
    eq_2_7_21 = theta_ddot * (I + m * l**2) - m * l * g * theta - x_ddot * m * l
    assert sp.simplify(linear - eq_2_7_21) == 0
    # 2.7.22 as printed: phi_dd = (x_dd m l - m l g phi)/(I + m l): not a solution of 2.7.21.
    theta_dd_2_7_22 = (x_ddot * m * l - m * l * g * theta) / (I + m * l)
    assert sp.simplify(linear.subs(theta_ddot, theta_dd_2_7_22)) != 0


def test_state_space_is_the_thesis_eq_2_8_8():
    A, B = d.linearized_state_space_symbolic(pivot_friction=False)
    den = I * (M + m) + m * M * l**2  # as printed in 2.8.8
    A_printed = sp.Matrix(
        [
            [0, 1, 0, 0],
            [0, -(I + m * l**2) * b / den, m**2 * g * l**2 / den, 0],
            [0, 0, 0, 1],
            [0, -m * l * b / den, m * g * l * (M + m) / den, 0],
        ]
    )
    B_printed = sp.Matrix([0, (I + m * l**2) / den, 0, m * l / den])
    assert sp.simplify(A - A_printed) == sp.zeros(4, 4)
    assert sp.simplify(B - B_printed) == sp.zeros(4, 1)
    # The denominator is q with (m l) squared.
    assert sp.expand(den - d.q_expression()) == 0


def test_q_as_printed_in_the_thesis_is_wrong():
    q_printed = (M + m) * (I + m * l**2) - m * l  # line 900 of the seed: no square
    assert sp.expand(q_printed - d.q_expression()) != 0
    assert float(d.substitute_parameters(d.q_expression())) == pytest.approx(0.0132)
    assert float(d.substitute_parameters(q_printed)) == pytest.approx(-0.0432)


@pytest.mark.parametrize("params", [THESIS_PARAMETERS, OTHER], ids=["thesis", "other"])
def test_symbolic_linearization_matches_ct_linearize(params):
    numeric = ct.linearize(cartpole_system(params), np.zeros(4), [0.0])
    symbolic = d.numeric_state_space(params)
    # Measured: 1.4e-11 (thesis), 8.3e-12 (other), from linearize's finite differences.
    np.testing.assert_allclose(symbolic.A, numeric.A, rtol=0, atol=1e-9)
    np.testing.assert_allclose(symbolic.B, numeric.B, rtol=0, atol=1e-9)


def test_nonlinear_equations_match_the_nlsys_everywhere():
    rng = np.random.default_rng(8)
    newton = d.newton_euler_equations()
    symbols = list(d.PARAMETER_SYMBOLS.values())
    f = sp.lambdify([*d.STATE_SYMBOLS, F, *symbols], [newton.x_ddot, newton.theta_ddot])
    for params in (OTHER, CartPoleParameters(pivot_friction=0.03)):
        sys = cartpole_system(params)
        values = [getattr(params, name) for name in d.PARAMETER_SYMBOLS]
        for _ in range(30):
            state = rng.uniform(-3.0, 3.0, 4)
            force = rng.uniform(-10.0, 10.0)
            ours = sys.updfcn(0.0, state, [force], {})[[1, 3]]
            # Measured: 7e-16 relative.
            np.testing.assert_allclose(ours, f(*state, force, *values), rtol=1e-12)


@pytest.mark.parametrize("params", [THESIS_PARAMETERS, OTHER], ids=["thesis", "other"])
def test_symbolic_transfer_functions_match_the_model(params):
    p_pend, p_cart = d.numeric_transfer_functions(params)
    for ours, theirs in ((p_pend, pendulum_tf(params)), (p_cart, cart_tf(params))):
        # Measured: 4e-15 in the coefficients.
        np.testing.assert_allclose(ours.num[0][0], theirs.num[0][0], rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(ours.den[0][0], theirs.den[0][0], rtol=1e-12, atol=1e-12)


def test_transfer_functions_in_terms_of_q():
    s = sp.Symbol("s")
    with_q = d.transfer_functions_symbolic(pivot_friction=False, in_terms_of_q=True)
    plain = d.transfer_functions_symbolic(pivot_friction=False, in_terms_of_q=False)
    q = d.q_expression()
    for a, b_ in zip(with_q, plain, strict=True):
        assert sp.simplify(a.subs(d.Q, q) - b_) == 0
    # Eq. 2.8.6: (m l/q) s / (s^3 + b (I + m l^2)/q s^2 - (M + m) m g l/q s - b m g l/q).
    eq_2_8_6 = (m * l / q * s) / (
        s**3 + b * (I + m * l**2) / q * s**2 - (M + m) * m * g * l / q * s - b * m * g * l / q
    )
    assert sp.simplify(plain[0] - eq_2_8_6) == 0
    # The correct P_cart (eq. 2.8.7 prints P_pend again).
    p_cart = ((I + m * l**2) * s**2 - m * g * l) / (
        s * (q * s**3 + b * (I + m * l**2) * s**2 - (M + m) * m * g * l * s - b * m * g * l)
    )
    assert sp.simplify(plain[1] - p_cart) == 0
    assert sp.simplify(plain[1] - eq_2_8_6) != 0
    # Rendered in the thesis' order.
    latex = sp.latex(with_q[0], order="none")
    assert latex.startswith(r"\frac{\frac{l m}{q} s}{s^{3} + ")


def test_substitute_parameters():
    expr = d.substitute_parameters(M + m * g + d.Q)
    assert float(expr) == pytest.approx(0.5 + 0.2 * 9.81 + 0.0132)
    with pytest.raises(ValueError, match="CartPoleParameters"):
        d.substitute_parameters(M, {"cart_mass": 1.0})
