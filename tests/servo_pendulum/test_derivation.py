"""The sympy linearization of the pendulum (:mod:`pendulab.servo_pendulum.derivation`, report
§2.2).

Every expression is compared with the one written out by hand, and the numeric transfer function
with :func:`pendulab.servo_pendulum.models.pendulum_tf`.
"""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from pendulab.servo_pendulum.derivation import pendulum_linearization
from pendulab.servo_pendulum.models import pendulum_tf


@pytest.fixture(scope="module")
def linearization():
    return pendulum_linearization()


def _symbols():
    t, s = sp.symbols("t s")
    m, l, g, b = sp.symbols("m l g b", positive=True)
    theta = sp.Function("theta")(t)
    tau = sp.Function("tau")(t)
    return t, s, m, l, g, b, theta, tau


def test_linearization_keys(linearization):
    assert set(linearization) == {
        "nonlinear",
        "linear",
        "A",
        "B",
        "state_equation",
        "transfer_function",
    }


def test_nonlinear_equation_is_newtons_law(linearization):
    t, s, m, l, g, b, theta, tau = _symbols()
    eq = linearization["nonlinear"]
    expected = m * l**2 * theta.diff(t, 2) + b * theta.diff(t) + m * g * l * sp.sin(theta) - tau
    assert sp.simplify(eq.lhs - eq.rhs - expected) == 0


def test_linear_equation_replaces_sine_by_its_argument(linearization):
    t, s, m, l, g, b, theta, tau = _symbols()
    nonlinear, linear = linearization["nonlinear"], linearization["linear"]
    assert (
        sp.simplify(
            (linear.lhs - linear.rhs) - (nonlinear.lhs - nonlinear.rhs).subs(sp.sin(theta), theta)
        )
        == 0
    )
    assert not linear.has(sp.sin)


def test_state_matrices(linearization):
    t, s, m, l, g, b, theta, tau = _symbols()
    A, B = linearization["A"], linearization["B"]
    assert sp.simplify(A - sp.Matrix([[0, 1], [-g / l, -b / (m * l**2)]])) == sp.zeros(2, 2)
    assert sp.simplify(B - sp.Matrix([[0], [1 / (m * l**2)]])) == sp.zeros(2, 1)


def test_state_equation_is_x_dot_equals_A_x_plus_B_tau(linearization):
    t, s, m, l, g, b, theta, tau = _symbols()
    eq = linearization["state_equation"]
    x = sp.Matrix([theta, theta.diff(t)])
    assert sp.simplify(eq.lhs.doit() - x.diff(t)) == sp.zeros(2, 1)
    rhs = sp.Matrix(eq.rhs.doit())
    expected = sp.Matrix(
        [theta.diff(t), (tau - b * theta.diff(t) - m * g * l * theta) / (m * l**2)]
    )
    assert sp.simplify(rhs - expected) == sp.zeros(2, 1)


def test_transfer_function(linearization):
    t, s, m, l, g, b, theta, tau = _symbols()
    transfer = linearization["transfer_function"].rhs.doit()
    assert sp.simplify(transfer - 1 / (m * l**2 * s**2 + b * s + m * g * l)) == 0
    # The same as C (sI - A)^-1 B of the state matrices.
    A, B = linearization["A"], linearization["B"]
    from_ss = (sp.Matrix([[1, 0]]) * (s * sp.eye(2) - A).inv() * B)[0, 0]
    assert sp.simplify(transfer - from_ss) == 0


def test_transfer_function_with_numbers_matches_pendulum_tf(linearization):
    t, s, m, l, g, b, theta, tau = _symbols()
    values = {m: 0.2, l: 0.15, g: 9.81, b: 0.003}
    wn = np.sqrt(9.81 / 0.15)
    zeta = 0.003 / (2 * 0.2 * 0.15**2 * wn)
    model = pendulum_tf(wn, zeta, gain=1 / (0.2 * 0.15**2))
    transfer = sp.lambdify(s, linearization["transfer_function"].rhs.doit().subs(values))
    for w in (0.5, wn, 30.0):
        assert complex(transfer(1j * w)) == pytest.approx(complex(model(1j * w)), rel=1e-12)
