"""The cart-pole's equations about its two equilibria, and the thesis' printed eq. 2.7.24.

Independent routes: the thesis' own equations transcribed here (2.6.12,
2.6.20, 2.7.20, 2.7.21), the characteristic roots of the sympy linear
equations against the eigenvalues of ``ct.linearize`` of the ``nlsys`` at each
equilibrium, and the printed model's poles against the determinant of its
polynomial matrix.
"""

from __future__ import annotations

import control as ct
import helpers
import numpy as np
import pytest
import sympy as sp

from pendulab.cartpole import derivation as d
from pendulab.cartpole import equilibria as e
from pendulab.cartpole.model import (
    THESIS_PARAMETERS,
    CartPoleParameters,
    cartpole_system,
    linear_state_space,
)

M, m, b, I, l, g, c = (d.PARAMETER_SYMBOLS[k] for k in d.PARAMETER_SYMBOLS)
x, x_dot, theta, theta_dot = d.STATE_SYMBOLS
F = d.FORCE
x_ddot = sp.Symbol(r"\ddot{x}", real=True)
OTHER = CartPoleParameters(1.3, 0.4, 0.7, 0.02, 0.5, 9.8, 0.05)


def _implicit(eq):
    return eq.lhs - eq.rhs


def test_upright_linearization_is_the_thesis_eqs_2_7_20_and_2_7_21():
    phi, phi_dot, phi_ddot = e.DEVIATION_SYMBOLS["upright"]
    cart, pole = (
        _implicit(q) for q in e.equations_about("upright", linear=True, pivot_friction=False)
    )
    eq_2_7_20 = (M + m) * x_ddot - m * l * phi_ddot + b * x_dot - F  # F = ... + mu x_dot
    eq_2_7_21 = phi_ddot * (I + m * l**2) - m * l * g * phi - x_ddot * m * l
    assert sp.simplify(cart - eq_2_7_20) == 0
    assert sp.simplify(pole - eq_2_7_21) == 0


def test_hanging_equations_are_the_thesis_section_2_6():
    th, th_dot, th_ddot = e.DEVIATION_SYMBOLS["hanging"]
    cart, pole = (_implicit(q) for q in e.equations_about("hanging"))
    # 2.6.19 times (m1 + m2): F = (m1 + m2) x_dd + m2 l th_dd cos - m2 l th_d^2 sin + mu1 x_d.
    eq_2_6_19 = (M + m) * x_ddot + m * l * th_ddot * sp.cos(th) - m * l * th_dot**2 * sp.sin(th)
    assert sp.simplify(cart - (eq_2_6_19 + b * x_dot - F)) == 0
    # 2.6.20, point mass (I = 0): th_dd = (-x_dd cos - g sin - mu2 th_d/(m2 l))/l, times m l^2.
    eq_2_6_20 = th_ddot - (-x_ddot * sp.cos(th) - g * sp.sin(th) - c * th_dot / (m * l)) / l
    assert sp.simplify(pole.subs(I, 0) - m * l**2 * eq_2_6_20) == 0


def _characteristic_roots(equations, deviation, params):
    """Roots of det(mass s^2 + damping s + stiffness) of the two linear equations."""
    angle, rate, acceleration = deviation
    s = sp.Symbol("s")
    rows = []
    for eq in equations:
        expr = _implicit(eq).subs(F, 0)
        rows.append(
            [
                expr.coeff(x_ddot) * s**2 + expr.coeff(x_dot) * s,
                expr.coeff(acceleration) * s**2 + expr.coeff(rate) * s + expr.coeff(angle),
            ]
        )
    det = d.substitute_parameters(sp.Matrix(rows).det(), params)
    coefficients = [float(v) for v in sp.Poly(sp.expand(det), s).all_coeffs()]
    return np.sort_complex(np.roots(coefficients))


@pytest.mark.parametrize("params", [THESIS_PARAMETERS, OTHER], ids=["thesis", "other"])
@pytest.mark.parametrize("equilibrium", ["upright", "hanging"])
def test_linear_equations_have_the_eigenvalues_of_ct_linearize(equilibrium, params):
    equations = e.equations_about(equilibrium, linear=True)
    ours = _characteristic_roots(equations, e.DEVIATION_SYMBOLS[equilibrium], params)
    state = [0.0, 0.0, float(e.EQUILIBRIA[equilibrium]), 0.0]
    numeric = np.sort_complex(
        np.linalg.eigvals(ct.linearize(cartpole_system(params), state, [0.0]).A)
    )
    # Measured: 3.9e-10 at most (linearize's finite differences).
    np.testing.assert_allclose(ours, numeric, rtol=0, atol=1.5e-9)


def test_hanging_is_stable_and_upright_is_not():
    for equilibrium, unstable in (("upright", True), ("hanging", False)):
        roots = _characteristic_roots(
            e.equations_about(equilibrium, linear=True),
            e.DEVIATION_SYMBOLS[equilibrium],
            THESIS_PARAMETERS,
        )
        assert bool(np.max(roots.real) > 1.0) is unstable


def test_nonlinear_equations_about_upright_are_the_derivation():
    phi, phi_dot, phi_ddot = e.DEVIATION_SYMBOLS["upright"]
    back = {phi: theta, phi_dot: theta_dot, phi_ddot: sp.Symbol(r"\ddot{\theta}", real=True)}
    for ours, theirs in zip(
        e.equations_about("upright"), d.newton_euler_equations().implicit, strict=True
    ):
        assert sp.simplify(_implicit(ours).subs(back) - _implicit(theirs)) == 0


@pytest.mark.parametrize("params", [THESIS_PARAMETERS, OTHER], ids=["thesis", "other"])
def test_printed_model_poles_from_its_polynomial_matrix(params):
    M_, m_, b_, I_, l_, g_ = (
        params.cart_mass,
        params.pole_mass,
        params.cart_friction,
        params.inertia,
        params.length,
        params.gravity,
    )
    # Eq. 2.7.24 as printed, Laplace-transformed: rows [x, phi] of
    # [m l s^2, -(I + m l) s^2 - m l g; (M + m) s^2 + b s, -m l s^2].
    a11, a12 = np.array([m_ * l_, 0, 0]), np.array([-(I_ + m_ * l_), 0, -m_ * l_ * g_])
    a21, a22 = np.array([M_ + m_, b_, 0]), np.array([-m_ * l_, 0, 0])
    det = np.polysub(np.polymul(a11, a22), np.polymul(a12, a21))
    expected = np.sort_complex(np.roots(det))
    poles = np.sort_complex(e.printed_linear_model(params).poles())
    # Measured: 1.3e-15.
    np.testing.assert_allclose(poles, expected, rtol=0, atol=5e-15)


def test_printed_model_would_keep_the_pole_up():
    printed = e.printed_linear_model().poles()
    right = linear_state_space().poles()
    assert np.max(printed.real) <= 1e-12  # no pole in the right half-plane
    assert np.max(right.real) > 5.0  # the right model falls (5.568 rad/s)
    assert np.max(np.abs(printed.imag)) > 1.0  # it would oscillate instead


@pytest.mark.parametrize(
    "call, word",
    [
        (lambda: e.equations_about("sideways"), "equilibrium"),
        (lambda: e.printed_linear_model("thesis"), "params"),
    ],
)
def test_bad_input_raises_one_line_errors(call, word):
    with pytest.raises(ValueError, match=word) as info:
        call()
    assert helpers.one_line(str(info.value))
