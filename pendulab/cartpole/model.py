"""The cart-pole of the thesis (§2.6–2.8) as python-control objects.

Coordinates and sign convention
-------------------------------
``x`` (m) is the cart's position, positive to the right; ``theta`` (rad) is the
pole's angle from the **upright** vertical, positive counter-clockwise (with
``x`` to the right and up the page), so a positive ``theta`` tilts the pole's
top towards ``-x``. This is the thesis' ``phi`` of §2.7.17–2.8 (and its
``theta`` of §2.7, whose unit vector is ``e = -sin(theta) i + cos(theta) j``);
the ``theta`` of §2.6, and of the substitution ``theta = pi + phi`` in §2.7.17,
is measured counter-clockwise from the hanging position. It is also the
convention of the thesis' MATLAB source, in which a positive force gives a
positive initial angle: ``Phi(s)/F(s)`` has the positive numerator
``(m l / q) s`` (MATLAB prints ``1.045e-05 s``).

The pole's centre of mass is at ``(x - l sin(theta), l cos(theta))``. With the
cart friction ``b`` and a pivot friction ``c`` (``pivot_friction``) the
equations of motion are::

    (M + m) x_dd - m l cos(theta) theta_dd + m l sin(theta) theta_d^2 = F - b x_d
    (I + m l^2) theta_dd - m l cos(theta) x_dd - m g l sin(theta) = -c theta_d

and linearized about ``theta = 0`` (eq. 2.7.20–2.7.21)::

    (M + m) x_dd + b x_d - m l theta_dd = F
    (I + m l^2) theta_dd + c theta_d - m g l theta = m l x_dd

with ``q = (M + m)(I + m l^2) - (m l)^2``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

import control as ct
import numpy as np

__all__ = [
    "CartPoleParameters",
    "THESIS_PARAMETERS",
    "STATE_NAMES",
    "cartpole_system",
    "linear_state_space",
    "pendulum_tf",
    "cart_tf",
]

#: State order of every model here: cart position (m), velocity (m/s), pole angle (rad), rate.
STATE_NAMES = ("x", "x_dot", "theta", "theta_dot")


@dataclass(frozen=True)
class CartPoleParameters:
    """Physical parameters of the cart-pole (thesis §2.8, after its MATLAB source).

    Attributes
    ----------
    cart_mass : float
        Cart mass ``M`` (kg).
    pole_mass : float
        Pole mass ``m`` (kg).
    cart_friction : float
        Viscous friction of the cart on its rail ``b`` (N·s/m).
    inertia : float
        Pole's moment of inertia about its centre of mass ``I`` (kg·m²).
    length : float
        Distance from the pivot to the pole's centre of mass ``l`` (m).
    gravity : float
        Gravitational acceleration ``g`` (m/s²); 9.81 reproduces the thesis'
        MATLAB output, 9.8 does not.
    pivot_friction : float
        Viscous friction torque coefficient at the pivot ``c`` (N·m·s/rad); the
        thesis' numerical model has none.
    """

    cart_mass: float = 0.5
    pole_mass: float = 0.2
    cart_friction: float = 0.1
    inertia: float = 0.006
    length: float = 0.3
    gravity: float = 9.81
    pivot_friction: float = 0.0

    def __post_init__(self) -> None:
        may_be_zero = {"cart_friction", "inertia", "pivot_friction"}
        for field in fields(self):
            value = getattr(self, field.name)
            if isinstance(value, bool) or not isinstance(value, (int, float, np.floating)):
                raise ValueError(f"{field.name} must be a real number, got {value!r}")
            if not math.isfinite(value):
                raise ValueError(f"{field.name} must be finite, got {value!r}")
            if field.name in may_be_zero:
                if value < 0:
                    raise ValueError(f"{field.name} must be >= 0, got {value!r}")
            elif value <= 0:
                raise ValueError(f"{field.name} must be > 0, got {value!r}")

    @property
    def q(self) -> float:
        """``q = (M + m)(I + m l^2) - (m l)^2`` (kg²·m²), the linear model's determinant."""
        m, l_ = self.pole_mass, self.length
        return (self.cart_mass + m) * (self.inertia + m * l_**2) - (m * l_) ** 2


#: The thesis' numerical values (§2.8): M = 0.5 kg, m = 0.2 kg, b = 0.1 N·s/m,
#: I = 0.006 kg·m², l = 0.3 m, g = 9.81 m/s².
THESIS_PARAMETERS = CartPoleParameters()


def _check_params(params: CartPoleParameters) -> None:
    if not isinstance(params, CartPoleParameters):
        raise ValueError(f"params must be a CartPoleParameters, got {type(params).__name__}")


def cartpole_system(
    params: CartPoleParameters = THESIS_PARAMETERS,
    force_limit: float | None = None,
    name: str = "cartpole",
) -> ct.NonlinearIOSystem:
    """The nonlinear cart-pole as a python-control ``nlsys``.

    Parameters
    ----------
    params : CartPoleParameters
        Physical parameters (kg, m, N·s/m, kg·m², m/s², N·m·s/rad).
    force_limit : float or None
        If given, the input force is saturated at ``±force_limit`` (N) before it
        acts on the cart.
    name : str
        System name.

    Returns
    -------
    control.NonlinearIOSystem
        States ``[x, x_dot, theta, theta_dot]`` (m, m/s, rad, rad/s), ``theta``
        from upright, counter-clockwise positive (see the module docstring);
        input ``F`` (N); outputs ``[x, theta]`` (m, rad).
    """
    _check_params(params)
    if force_limit is not None:
        force_limit = float(force_limit)
        if not math.isfinite(force_limit) or force_limit <= 0:
            raise ValueError(f"force_limit must be a positive finite force (N), got {force_limit}")
    M, m, b = params.cart_mass, params.pole_mass, params.cart_friction
    inertia, l_, g, c = params.inertia, params.length, params.gravity, params.pivot_friction
    ml = m * l_
    jp = inertia + m * l_**2
    total = M + m

    def update(t, state, u, _params):
        _, x_dot, theta, theta_dot = state
        force = u[0]
        if force_limit is not None:
            force = min(max(force, -force_limit), force_limit)
        sin_t, cos_t = math.sin(theta), math.cos(theta)
        rhs_x = force - b * x_dot - ml * sin_t * theta_dot**2
        rhs_t = ml * g * sin_t - c * theta_dot
        det = total * jp - (ml * cos_t) ** 2
        x_dd = (jp * rhs_x + ml * cos_t * rhs_t) / det
        theta_dd = (ml * cos_t * rhs_x + total * rhs_t) / det
        return np.array([x_dot, x_dd, theta_dot, theta_dd])

    def output(t, state, u, _params):
        return np.array([state[0], state[2]])

    return ct.nlsys(
        update,
        output,
        inputs=["F"],
        outputs=["x", "theta"],
        states=list(STATE_NAMES),
        name=name,
    )


def linear_state_space(params: CartPoleParameters = THESIS_PARAMETERS) -> ct.StateSpace:
    """The upright linearization in the form of the thesis' eq. 2.8.8.

    Parameters
    ----------
    params : CartPoleParameters
        Physical parameters.

    Returns
    -------
    control.StateSpace
        ``dx/dt = A x + B F``, ``y = [x, theta]`` with states
        ``[x, x_dot, theta, theta_dot]`` (m, m/s, rad, rad/s) and input ``F`` (N).
        With ``c = 0``, ``A[1, 2] = m² g l²/q``, ``A[3, 2] = m g l (M + m)/q``,
        ``B = [0, (I + m l²)/q, 0, m l/q]``.
    """
    _check_params(params)
    M, m, b = params.cart_mass, params.pole_mass, params.cart_friction
    inertia, l_, g, c = params.inertia, params.length, params.gravity, params.pivot_friction
    q = params.q
    jp = inertia + m * l_**2
    ml = m * l_
    A = np.array(
        [
            [0.0, 1.0, 0.0, 0.0],
            [0.0, -jp * b / q, ml**2 * g / q, -ml * c / q],
            [0.0, 0.0, 0.0, 1.0],
            [0.0, -ml * b / q, ml * g * (M + m) / q, -(M + m) * c / q],
        ]
    )
    B = np.array([[0.0], [jp / q], [0.0], [ml / q]])
    C = np.array([[1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]])
    D = np.zeros((2, 1))
    return ct.ss(
        A,
        B,
        C,
        D,
        inputs=["F"],
        outputs=["x", "theta"],
        states=list(STATE_NAMES),
        name="cartpole_linear",
    )


def _common_cubic(params: CartPoleParameters) -> np.ndarray:
    """Monic ``s^3 + a2 s^2 + a1 s + a0`` shared by both transfer functions."""
    M, m, b = params.cart_mass, params.pole_mass, params.cart_friction
    inertia, l_, g, c = params.inertia, params.length, params.gravity, params.pivot_friction
    jp = inertia + m * l_**2
    q = params.q
    return np.array(
        [
            1.0,
            (b * jp + (M + m) * c) / q,
            (b * c - (M + m) * m * g * l_) / q,
            -b * m * g * l_ / q,
        ]
    )


def pendulum_tf(params: CartPoleParameters = THESIS_PARAMETERS) -> ct.TransferFunction:
    """Pole angle over force, ``P_pend = Phi(s)/F(s)``, after the common ``s`` cancels.

    Parameters
    ----------
    params : CartPoleParameters
        Physical parameters.

    Returns
    -------
    control.TransferFunction
        ``(m l/q) s / (s^3 + (b (I + m l^2) + (M + m) c)/q s^2
        + (b c - (M + m) m g l)/q s - b m g l/q)`` (rad/N); with ``c = 0`` this is
        the thesis' eq. 2.8.6. Positive force gives a positive initial angle
        (the thesis' ``phi``); with the thesis' parameters the poles are
        5.5680, -5.6069 and -0.1428 rad/s.
    """
    _check_params(params)
    ml_q = params.pole_mass * params.length / params.q
    return ct.tf([ml_q, 0.0], _common_cubic(params), inputs="F", outputs="theta", name="P_pend")


def cart_tf(params: CartPoleParameters = THESIS_PARAMETERS) -> ct.TransferFunction:
    """Cart position over force, ``P_cart = X(s)/F(s)``.

    Parameters
    ----------
    params : CartPoleParameters
        Physical parameters.

    Returns
    -------
    control.TransferFunction
        ``((I + m l^2)/q s^2 + c/q s - m g l/q) / (s (s^3 + ...))`` (m/N), the
        cubic of :func:`pendulum_tf` times ``s``; its zeros are
        ``±sqrt(m g l/(I + m l^2))`` (±4.9523 rad/s for the thesis' values)
        when ``c = 0``. The thesis' eq. 2.8.7 prints ``P_pend`` again instead.
    """
    _check_params(params)
    m, l_, g = params.pole_mass, params.length, params.gravity
    jp = params.inertia + m * l_**2
    q = params.q
    numerator = [jp / q, params.pivot_friction / q, -m * g * l_ / q]
    denominator = np.append(_common_cubic(params), 0.0)
    return ct.tf(numerator, denominator, inputs="F", outputs="x", name="P_cart")
