"""The cart-pole's equations about its two equilibria, and the thesis' printed linearization.

The Newton–Euler equations of :mod:`pendulab.cartpole.derivation` measure
``theta`` from the upright. Writing ``theta = theta_e + deviation`` about an
equilibrium ``theta_e`` gives

* about the **upright** (``theta_e = 0``) the thesis' ``phi`` of §2.7.17, and
  to first order its eqs. 2.7.20–2.7.21;
* about the **hanging** rest (``theta_e = pi``) the angle of §2.6 (the
  pendulum suspended from the cart, ``vartheta`` here), and to first order a
  stable pendulum.

:func:`printed_linear_model` is the thesis' eq. 2.7.24 exactly as printed,
with ``I + m l`` for ``I + m l^2`` and the gravity term's sign flipped, for
showing what those slips would do; it is not a model of the cart-pole.
"""

from __future__ import annotations

from functools import lru_cache

import control as ct
import numpy as np
import sympy as sp

from .derivation import FORCE, PARAMETER_SYMBOLS, STATE_SYMBOLS, newton_euler_equations
from .model import STATE_NAMES, THESIS_PARAMETERS, CartPoleParameters

__all__ = ["EQUILIBRIA", "DEVIATION_SYMBOLS", "equations_about", "printed_linear_model"]

#: The equilibrium angles (rad, from the upright) by name.
EQUILIBRIA = {"upright": sp.Integer(0), "hanging": sp.pi}

#: The deviation from each equilibrium and its derivatives: ``phi`` (upright) and
#: ``vartheta`` (hanging), rad, rad/s, rad/s².
DEVIATION_SYMBOLS = {
    "upright": sp.symbols(r"\phi \dot{\phi} \ddot{\phi}", real=True),
    "hanging": sp.symbols(r"\vartheta \dot{\vartheta} \ddot{\vartheta}", real=True),
}

_x_ddot, _theta_ddot = sp.symbols(r"\ddot{x} \ddot{\theta}", real=True)


@lru_cache(maxsize=8)
def equations_about(
    equilibrium: str = "upright", linear: bool = False, pivot_friction: bool = True
) -> tuple[sp.Eq, sp.Eq]:
    """The Newton–Euler equations in the deviation from an equilibrium, optionally linearized.

    Parameters
    ----------
    equilibrium : str
        ``"upright"`` (``theta = phi``) or ``"hanging"`` (``theta = pi + vartheta``),
        a key of :data:`EQUILIBRIA`.
    linear : bool
        Keep only the first-order terms in the deviation, its rate and
        acceleration, the cart's velocity and acceleration, and the force
        (the equilibrium is at rest with ``F = 0``).
    pivot_friction : bool
        Keep the pivot friction ``c``; False sets ``c = 0``.

    Returns
    -------
    cart : sympy.Eq
        The cart's equation, ``... = F`` (N).
    pole : sympy.Eq
        The pole's rotation, ``... = 0`` (N·m).
    """
    if equilibrium not in EQUILIBRIA:
        raise ValueError(
            f"equilibrium must be one of {', '.join(EQUILIBRIA)}, got {equilibrium!r}"
        )
    _, x_dot, theta, theta_dot = STATE_SYMBOLS
    angle, rate, acceleration = DEVIATION_SYMBOLS[equilibrium]
    substitution = {
        theta: EQUILIBRIA[equilibrium] + angle,
        theta_dot: rate,
        _theta_ddot: acceleration,
    }
    variables = [x_dot, _x_ddot, angle, rate, acceleration, FORCE]
    rest = {v: 0 for v in variables}
    result = []
    for equation in newton_euler_equations().implicit:
        expr = (equation.lhs - equation.rhs).subs(substitution)
        if not pivot_friction:
            expr = expr.subs(PARAMETER_SYMBOLS["pivot_friction"], 0)
        if linear:
            expr = expr.subs(rest) + sum(expr.diff(v).subs(rest) * v for v in variables)
        expr = sp.collect(sp.expand(expr), [_x_ddot, acceleration, rate, x_dot])
        result.append(expr)
    cart, pole = result
    return sp.Eq(cart + FORCE, FORCE), sp.Eq(pole, 0)


def printed_linear_model(params: CartPoleParameters = THESIS_PARAMETERS) -> ct.StateSpace:
    """The thesis' eq. 2.7.24 as printed, solved for the accelerations, as a state space.

    The printed matrix form is::

        [m l   -(I + m l)] [x_dd  ]   [m l g phi  ]
        [M + m    -m l   ] [phi_dd] = [F - b x_dot]

    whose first row has ``I + m l`` where eq. 2.7.21 has ``I + m l^2``, and
    the gravity term with the opposite sign.

    Parameters
    ----------
    params : CartPoleParameters
        Physical parameters (the pivot friction is ignored: the thesis' form has none).

    Returns
    -------
    control.StateSpace
        States ``[x, x_dot, phi, phi_dot]`` (m, m/s, rad, rad/s), input ``F``
        (N), outputs ``[x, phi]``; with the thesis' parameters its poles lie in
        the closed left half-plane (the upright pole would oscillate), unlike
        those of :func:`pendulab.cartpole.linear_state_space`.
    """
    if not isinstance(params, CartPoleParameters):
        raise ValueError(f"params must be a CartPoleParameters, got {type(params).__name__}")
    M, m, b = params.cart_mass, params.pole_mass, params.cart_friction
    inertia, l_, g = params.inertia, params.length, params.gravity
    mass = np.array([[m * l_, -(inertia + m * l_)], [M + m, -m * l_]])
    # Right-hand side as a map of [x, x_dot, phi, phi_dot, F].
    rhs = np.array([[0.0, 0.0, m * l_ * g, 0.0, 0.0], [0.0, -b, 0.0, 0.0, 1.0]])
    accelerations = np.linalg.solve(mass, rhs)
    A = np.zeros((4, 4))
    A[0, 1] = A[2, 3] = 1.0
    A[1], A[3] = accelerations[0, :4], accelerations[1, :4]
    B = np.array([[0.0], [accelerations[0, 4]], [0.0], [accelerations[1, 4]]])
    C = np.array([[1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]])
    return ct.ss(
        A,
        B,
        C,
        np.zeros((2, 1)),
        inputs=["F"],
        outputs=["x", "theta"],
        states=list(STATE_NAMES),
        name="cartpole_as_printed",
    )
