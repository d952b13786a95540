"""The linearized pendulum of lab report §2.2, derived with sympy."""

from __future__ import annotations

import sympy as sp

__all__ = ["pendulum_linearization"]


def pendulum_linearization() -> dict:
    """Derive the linearized pendulum of report §2.2 with sympy.

    Starting from ``I theta'' + b theta' + m g l sin(theta) = tau`` with
    ``I = m l^2``, replace ``sin(theta)`` by its first-order Taylor polynomial
    about ``theta = 0`` and take the Laplace transform with zero initial
    conditions.

    Returns
    -------
    dict
        ``"nonlinear"`` and ``"linear"`` (sympy equations), ``"A"``, ``"B"``
        (state matrices for ``x = [theta, theta']``), ``"state_equation"``
        (``x' = A x + B tau``, unevaluated for display) and
        ``"transfer_function"`` (the equation ``Theta(s)/Tau(s) = ...``).
    """
    t, s = sp.symbols("t s")
    m, l, g, b = sp.symbols("m l g b", positive=True)
    theta = sp.Function("theta")(t)
    tau = sp.Function("tau")(t)
    inertia = m * l**2
    nonlinear = sp.Eq(
        inertia * theta.diff(t, 2) + b * theta.diff(t) + m * g * l * sp.sin(theta), tau
    )
    x = sp.Symbol("x")
    sine_first_order = sp.series(sp.sin(x), x, 0, 2).removeO().subs(x, theta)
    linear = sp.Eq(nonlinear.lhs.subs(sp.sin(theta), sine_first_order), tau)
    acceleration = sp.solve(linear, theta.diff(t, 2))[0]
    A = sp.Matrix([[0, 1], [sp.diff(acceleration, theta), sp.diff(acceleration, theta.diff(t))]])
    B = sp.Matrix([[0], [sp.diff(acceleration, tau)]])
    Theta, Tau = sp.symbols("Theta Tau")
    laplace = linear.lhs.subs({theta.diff(t, 2): s**2 * Theta, theta.diff(t): s * Theta}).subs(
        theta, Theta
    )
    transfer = sp.solve(sp.Eq(laplace, Tau), Theta)[0] / Tau
    # Written as the report does: (1/(m l^2)) / (s^2 + b/(m l^2) s + g/l).
    denominator = sp.expand(sp.cancel(1 / (transfer * inertia)))
    assert sp.simplify(transfer - 1 / (inertia * denominator)) == 0
    transfer = sp.UnevaluatedExpr(1 / inertia) / denominator
    x_vector = sp.Matrix([theta, theta.diff(t)])
    state_equation = sp.Eq(
        x_vector.diff(t),
        sp.MatAdd(
            sp.MatMul(A, x_vector, evaluate=False),
            sp.MatMul(B, sp.Matrix([tau]), evaluate=False),
            evaluate=False,
        ),
        evaluate=False,
    )
    return {
        "nonlinear": nonlinear,
        "linear": linear,
        "A": A,
        "B": B,
        "state_equation": state_equation,
        "transfer_function": sp.Eq(
            sp.Symbol(r"\frac{\Theta(s)}{T_{ext}(s)}"), transfer, evaluate=False
        ),
    }
