"""The cart-pole's equations of motion derived twice on sympy, linearized, and transformed.

Both derivations use the coordinates of :mod:`pendulab.cartpole.model`: ``x``
(m) positive to the right, ``theta`` (rad) from the upright, counter-clockwise
positive (the thesis' ``phi``, §2.7.17), the pole's centre of mass at
``(x - l sin(theta), l cos(theta))``. Cart friction ``b`` (N·s/m) acts on the
cart, pivot friction ``c`` (N·m·s/rad) between cart and pole.

* **Newton–Euler** (thesis §2.6–2.7): forces on the cart and on the pole, with
  the pivot's reaction ``(N, P)`` on the pole (horizontal, vertical), and the
  pole's rotation about its centre of mass; ``N`` and ``P`` are eliminated.
  With ``I = 0`` the reaction lies along the rod: the thesis' tension ``T``.
* **Lagrange** (thesis §2.7.15): :class:`sympy.physics.mechanics.LagrangesMethod`
  on a particle (the cart) and a rigid body (the pole), gravity in the
  potential energy, ``F - b x_dot`` and the pivot torque ``-c theta_dot`` as
  generalized forces.

Every result is in one form: :class:`EquationsOfMotion`, explicit ``x_ddot``
and ``theta_ddot`` in the plain symbols :data:`STATE_SYMBOLS`, :data:`FORCE`
and :data:`PARAMETER_SYMBOLS`. Results are cached: the first call of
:func:`newton_euler_equations` plus :func:`lagrange_equations` costs about a
second, repeated calls nothing.
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from functools import lru_cache

import control as ct
import numpy as np
import sympy as sp

from .model import STATE_NAMES, THESIS_PARAMETERS, CartPoleParameters

__all__ = [
    "PARAMETER_SYMBOLS",
    "STATE_SYMBOLS",
    "FORCE",
    "Q",
    "EquationsOfMotion",
    "newton_euler_equations",
    "lagrange_equations",
    "equations_difference",
    "linearized_state_space_symbolic",
    "transfer_functions_symbolic",
    "q_expression",
    "substitute_parameters",
    "numeric_state_space",
    "numeric_transfer_functions",
]

_M, _m, _b, _I, _l, _g, _c = sp.symbols("M m b I l g c", positive=True)

#: The parameters' symbols, keyed by the field names of CartPoleParameters.
PARAMETER_SYMBOLS: dict[str, sp.Symbol] = {
    "cart_mass": _M,
    "pole_mass": _m,
    "cart_friction": _b,
    "inertia": _I,
    "length": _l,
    "gravity": _g,
    "pivot_friction": _c,
}

_x, _theta = sp.symbols("x theta", real=True)
_x_dot, _theta_dot = sp.symbols(r"\dot{x} \dot{\theta}", real=True)
_x_ddot, _theta_ddot = sp.symbols(r"\ddot{x} \ddot{\theta}", real=True)

#: Plain symbols of the states ``x, x_dot, theta, theta_dot`` (rendered with dots).
STATE_SYMBOLS: tuple[sp.Symbol, ...] = (_x, _x_dot, _theta, _theta_dot)

#: Symbol of the force on the cart, ``F`` (N).
FORCE = sp.Symbol("F", real=True)

#: Symbol ``q`` of the thesis' transfer functions.
Q = sp.Symbol("q", positive=True)


@dataclass(frozen=True)
class EquationsOfMotion:
    """The cart-pole's equations of motion, solved for the accelerations.

    Attributes
    ----------
    implicit : tuple of sympy.Eq
        The two equations before solving, in the derivation's own form
        (``x`` equation first), for display.
    x_ddot : sympy.Expr
        The cart's acceleration (m/s²) in :data:`STATE_SYMBOLS`, :data:`FORCE`
        and :data:`PARAMETER_SYMBOLS`.
    theta_ddot : sympy.Expr
        The pole's angular acceleration (rad/s²), same symbols.
    """

    implicit: tuple[sp.Eq, sp.Eq]
    x_ddot: sp.Expr
    theta_ddot: sp.Expr

    def state_derivative(self) -> sp.Matrix:
        """``d/dt [x, x_dot, theta, theta_dot]`` as a column.

        Returns
        -------
        sympy.Matrix
            ``[x_dot, x_ddot, theta_dot, theta_ddot]`` (4×1).
        """
        return sp.Matrix([_x_dot, self.x_ddot, _theta_dot, self.theta_ddot])


def _solve_accelerations(equations: list[sp.Expr]) -> tuple[sp.Expr, sp.Expr]:
    """Solve two expressions (``= 0``), linear in the accelerations, for them."""
    mass, forcing = sp.linear_eq_to_matrix(equations, [_x_ddot, _theta_ddot])
    det = sp.factor(mass.det())
    adjugate = mass.adjugate()
    solution = adjugate * forcing
    return (sp.together(sp.expand(solution[0]) / det), sp.together(sp.expand(solution[1]) / det))


@lru_cache(maxsize=1)
def newton_euler_equations() -> EquationsOfMotion:
    """Newton–Euler: force balances on the cart and the pole, the rod's reaction eliminated.

    The thesis' §2.7 balances (2.7.1–2.7.5), generalized to a pole with a
    moment of inertia ``I`` about its centre of mass, so that the pivot's
    reaction ``(N, P)`` on the pole is not along the rod:

    * cart, horizontal: ``M x_dd = F - b x_d - N``;
    * pole, translation: ``m p_dd = (N, P - m g)`` with ``p`` the centre of mass;
    * pole, rotation about ``p``: ``I theta_dd = l (N cos(theta) + P sin(theta)) - c theta_d``.

    Returns
    -------
    EquationsOfMotion
        ``implicit`` holds the cart's equation (2.7.10) and the pole's
        rotation with ``N`` and ``P`` substituted.
    """
    t = sp.Symbol("t")
    x_t, th_t = sp.Function("x")(t), sp.Function("theta")(t)
    p = sp.Matrix([x_t - _l * sp.sin(th_t), _l * sp.cos(th_t)])
    p_dd = p.diff(t, 2)
    to_symbols = {
        x_t.diff(t, 2): _x_ddot,
        th_t.diff(t, 2): _theta_ddot,
        x_t.diff(t): _x_dot,
        th_t.diff(t): _theta_dot,
    }
    p_dd = p_dd.subs(to_symbols).subs({x_t: _x, th_t: _theta})
    N_, P_ = sp.symbols("N P", real=True)
    reaction = {N_: _m * p_dd[0], P_: _m * p_dd[1] + _m * _g}  # pole's translation, solved
    cart = sp.Eq(_M * _x_ddot, FORCE - _b * _x_dot - N_)
    rotation = sp.Eq(
        _I * _theta_ddot,
        _l * (N_ * sp.cos(_theta) + P_ * sp.sin(_theta)) - _c * _theta_dot,
    )
    cart = sp.Eq(sp.expand(cart.lhs - cart.rhs.subs(reaction) + FORCE), FORCE)
    rotation = sp.Eq(sp.expand(rotation.lhs - rotation.rhs.subs(reaction)), 0)
    rotation = sp.Eq(sp.trigsimp(rotation.lhs), 0)
    x_ddot, theta_ddot = _solve_accelerations([cart.lhs - cart.rhs, rotation.lhs - rotation.rhs])
    return EquationsOfMotion((cart, rotation), x_ddot, theta_ddot)


@lru_cache(maxsize=1)
def lagrange_equations() -> EquationsOfMotion:
    """Lagrange: ``L = T - V`` of the cart (particle) and the pole (rigid body).

    ``T`` is the cart's and the pole's kinetic energy (the pole's includes its
    rotation, ``I theta_dot^2 / 2``; the thesis' §2.7.15 omits it), ``V = m g l
    cos(theta)``; the force ``F - b x_dot`` acts on the cart and the torque
    ``-c theta_dot`` on the pole (a Rayleigh dissipation ``(b x_dot^2 + c
    theta_dot^2)/2``).

    Returns
    -------
    EquationsOfMotion
        ``implicit`` holds Lagrange's equations ``d/dt dL/dq_dot - dL/dq = Q``.
    """
    from sympy.physics import mechanics as me

    x_q, th_q = me.dynamicsymbols("x theta")
    x_u, th_u = me.dynamicsymbols("x theta", 1)
    frame = sp.physics.vector.ReferenceFrame("N")
    pole_frame = frame.orientnew("B", "Axis", [th_q, frame.z])
    origin = me.Point("O")
    origin.set_vel(frame, 0)
    cart_point = origin.locatenew("C", x_q * frame.x)
    cart_point.set_vel(frame, x_u * frame.x)
    centre = cart_point.locatenew("G", _l * pole_frame.y)
    centre.v2pt_theory(cart_point, frame, pole_frame)
    cart = me.Particle("cart", cart_point, _M)
    pole = me.RigidBody("pole", centre, pole_frame, _m, (me.inertia(pole_frame, 0, 0, _I), centre))
    pole.potential_energy = _m * _g * centre.pos_from(origin).dot(frame.y)
    lagrangian = me.Lagrangian(frame, cart, pole)
    forces = [
        (cart_point, (FORCE - _b * x_u) * frame.x),
        (pole_frame, -_c * th_u * frame.z),
    ]
    method = me.LagrangesMethod(lagrangian, [x_q, th_q], forcelist=forces, frame=frame)
    raw = method.form_lagranges_equations()
    to_symbols = {
        x_q.diff(me.dynamicsymbols._t, 2): _x_ddot,
        th_q.diff(me.dynamicsymbols._t, 2): _theta_ddot,
        x_u: _x_dot,
        th_u: _theta_dot,
    }
    exprs = [sp.expand(e.subs(to_symbols).subs({x_q: _x, th_q: _theta})) for e in raw]
    implicit = (sp.Eq(exprs[0] + FORCE, FORCE), sp.Eq(exprs[1], 0))
    x_ddot, theta_ddot = _solve_accelerations(exprs)
    return EquationsOfMotion(implicit, x_ddot, theta_ddot)


def equations_difference() -> tuple[sp.Expr, sp.Expr]:
    """Newton–Euler minus Lagrange, simplified: zero if the derivations agree.

    Returns
    -------
    tuple of sympy.Expr
        ``(x_ddot_newton - x_ddot_lagrange, theta_ddot_newton - theta_ddot_lagrange)``
        after :func:`sympy.simplify` (both 0).
    """
    newton, lagrange = newton_euler_equations(), lagrange_equations()
    return (
        sp.simplify(newton.x_ddot - lagrange.x_ddot),
        sp.simplify(newton.theta_ddot - lagrange.theta_ddot),
    )


@lru_cache(maxsize=2)
def linearized_state_space_symbolic(pivot_friction: bool = True) -> tuple[sp.Matrix, sp.Matrix]:
    """Jacobians of the Newton–Euler equations at the upright rest, ``theta = 0`` (eq. 2.8.8).

    Parameters
    ----------
    pivot_friction : bool
        Keep the pivot friction ``c``; False sets ``c = 0`` (the thesis' form).

    Returns
    -------
    A : sympy.Matrix
        4×4, for the states ``[x, x_dot, theta, theta_dot]``; denominators are
        ``I (M + m) + M m l^2``, which equals ``q``.
    B : sympy.Matrix
        4×1, for the input ``F`` (N).
    """
    f = newton_euler_equations().state_derivative()
    if not pivot_friction:
        f = f.subs(_c, 0)
    rest = {s: 0 for s in STATE_SYMBOLS} | {FORCE: 0}
    A = f.jacobian(sp.Matrix(STATE_SYMBOLS)).subs(rest).applyfunc(sp.factor)
    B = f.jacobian(sp.Matrix([FORCE])).subs(rest).applyfunc(sp.factor)
    return A, B


def q_expression() -> sp.Expr:
    """The thesis' ``q = (M + m)(I + m l^2) - (m l)^2`` (kg²·m²), correctly squared.

    Returns
    -------
    sympy.Expr
        Unexpanded, as the thesis writes it (its §2.8 prints ``- (m l)``); render
        with ``sympy.latex(q_expression(), order="none")``.
    """
    return sp.Add(
        sp.Mul(_M + _m, _I + _m * _l**2, evaluate=False),
        sp.Mul(-1, sp.Pow(_m * _l, 2, evaluate=False), evaluate=False),
        evaluate=False,
    )


def _in_terms_of_q(transfer: sp.Expr, s: sp.Symbol) -> sp.Expr:
    numerator, denominator = sp.fraction(sp.cancel(transfer))
    den = sp.Poly(denominator, s)
    lead = den.LC()
    assert sp.expand(lead - q_expression()) == 0, "the leading coefficient should be q"
    num = sp.Poly(numerator, s)

    def over_q(poly: sp.Poly, monic: bool) -> sp.Expr:
        # Descending powers, kept in that order (render with sympy.latex(..., order="none")).
        terms = []
        for (power,), coeff in poly.terms():
            if monic and power == poly.degree():
                terms.append(s**power)
            else:
                coeff = sp.factor(coeff)
                negative = coeff.could_extract_minus_sign()
                term = -coeff / Q if negative else coeff / Q
                if power > 0:
                    term = sp.Mul(term, s**power, evaluate=False)
                terms.append(sp.Mul(-1, term, evaluate=False) if negative else term)
        return sp.Add(*terms, evaluate=False) if len(terms) > 1 else terms[0]

    return sp.Mul(over_q(num, False), sp.Pow(over_q(den, True), -1), evaluate=False)


@lru_cache(maxsize=4)
def transfer_functions_symbolic(
    pivot_friction: bool = False, in_terms_of_q: bool = True
) -> tuple[sp.Expr, sp.Expr]:
    """``P_pend = Phi(s)/F(s)`` and ``P_cart = X(s)/F(s)`` from the Laplace transform.

    The two linearized equations (2.7.20–2.7.21, from the Jacobians of
    :func:`linearized_state_space_symbolic`) are Laplace-transformed with
    zero initial conditions and solved for ``X`` and ``Phi``; the common
    factor ``s`` of ``P_pend`` cancels (eq. 2.8.6).

    Parameters
    ----------
    pivot_friction : bool
        Keep the pivot friction ``c``; False (default) is the thesis' form.
    in_terms_of_q : bool
        Write every coefficient over the symbol :data:`Q` with monic
        denominators, as the thesis does; False gives plain rational functions.

    Returns
    -------
    P_pend : sympy.Expr
        Pole angle over force (rad/N), in ``s``.
    P_cart : sympy.Expr
        Cart position over force (m/N), in ``s``.
    """
    s = sp.Symbol("s")
    A, B = linearized_state_space_symbolic(pivot_friction)
    # Rows 2 and 4 of dx/dt = A x + B F are the two accelerations; in Laplace form
    # s^2 X = a_x(X, s X, Phi, s Phi, F) and s^2 Phi = a_phi(...).
    X, Phi, U = sp.symbols("X Phi U")
    laplace_state = sp.Matrix([X, s * X, Phi, s * Phi])
    eq_x = sp.Eq(s**2 * X, (A[1, :] * laplace_state)[0] + B[1] * U)
    eq_phi = sp.Eq(s**2 * Phi, (A[3, :] * laplace_state)[0] + B[3] * U)
    solution = sp.solve([eq_x, eq_phi], [X, Phi], dict=True)[0]
    p_pend = sp.factor(sp.cancel(solution[Phi] / U))
    p_cart = sp.factor(sp.cancel(solution[X] / U))
    if in_terms_of_q:
        return _in_terms_of_q(p_pend, s), _in_terms_of_q(p_cart, s)
    return p_pend, p_cart


def substitute_parameters(
    expr: sp.Expr | sp.Matrix, params: CartPoleParameters = THESIS_PARAMETERS
) -> sp.Expr | sp.Matrix:
    """Replace the parameter symbols (and :data:`Q`) by the numbers of ``params``.

    Parameters
    ----------
    expr : sympy.Expr or sympy.Matrix
        An expression in :data:`PARAMETER_SYMBOLS` (and possibly :data:`Q`).
    params : CartPoleParameters
        The numbers (kg, m, N·s/m, kg·m², m/s², N·m·s/rad).

    Returns
    -------
    sympy.Expr or sympy.Matrix
        The expression with floats in place of the parameters.
    """
    if not isinstance(params, CartPoleParameters):
        raise ValueError(f"params must be a CartPoleParameters, got {type(params).__name__}")
    values = {PARAMETER_SYMBOLS[f.name]: getattr(params, f.name) for f in fields(params)}
    values[Q] = params.q
    return expr.subs(values)


@lru_cache(maxsize=2)
def _state_space_functions(pivot_friction: bool):
    A, B = linearized_state_space_symbolic(pivot_friction)
    symbols = list(PARAMETER_SYMBOLS.values())
    return sp.lambdify(symbols, A, "numpy"), sp.lambdify(symbols, B, "numpy")


def numeric_state_space(params: CartPoleParameters = THESIS_PARAMETERS) -> ct.StateSpace:
    """The symbolic linearization evaluated for ``params`` (an independent route to eq. 2.8.8).

    Parameters
    ----------
    params : CartPoleParameters
        Physical parameters.

    Returns
    -------
    control.StateSpace
        Same states, input and outputs as :func:`pendulab.cartpole.model.linear_state_space`.
    """
    if not isinstance(params, CartPoleParameters):
        raise ValueError(f"params must be a CartPoleParameters, got {type(params).__name__}")
    a_fun, b_fun = _state_space_functions(True)
    values = [getattr(params, name) for name in PARAMETER_SYMBOLS]
    A = np.asarray(a_fun(*values), dtype=float)
    B = np.asarray(b_fun(*values), dtype=float).reshape(4, 1)
    C = np.array([[1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]])
    return ct.ss(
        A,
        B,
        C,
        np.zeros((2, 1)),
        inputs=["F"],
        outputs=["x", "theta"],
        states=list(STATE_NAMES),
        name="cartpole_symbolic",
    )


def numeric_transfer_functions(
    params: CartPoleParameters = THESIS_PARAMETERS,
) -> tuple[ct.TransferFunction, ct.TransferFunction]:
    """The symbolic ``P_pend`` and ``P_cart`` evaluated for ``params``.

    Parameters
    ----------
    params : CartPoleParameters
        Physical parameters.

    Returns
    -------
    P_pend : control.TransferFunction
        Pole angle over force (rad/N).
    P_cart : control.TransferFunction
        Cart position over force (m/N).
    """
    s = sp.Symbol("s")
    result = []
    for expr, output in zip(
        transfer_functions_symbolic(pivot_friction=True, in_terms_of_q=False),
        ("theta", "x"),
        strict=True,
    ):
        numerator, denominator = sp.fraction(sp.cancel(substitute_parameters(expr, params)))
        num = [float(v) for v in sp.Poly(numerator, s).all_coeffs()]
        den = [float(v) for v in sp.Poly(denominator, s).all_coeffs()]
        num, den = np.array(num) / den[0], np.array(den) / den[0]
        result.append(ct.tf(num, den, inputs="F", outputs=output))
    return result[0], result[1]
