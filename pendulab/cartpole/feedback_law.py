"""A linear controller of the cart-pole, and the closed loops it makes with the plant.

Every controller here is a linear map from the plant's state
``x = [x, x_dot, theta, theta_dot]`` to the force, with its own state ``xc``::

    xc' = A xc + B x,     F_control = C xc + D x.

An angle controller ``C(s)`` acting on the error ``e = 0 - theta`` (the
thesis' regulator, §3.1) fits this form even with an ideal derivative: ``C``
is split into ``c1 s + C_p(s)`` with ``C_p`` proper, and the derivative of the
angle is the state ``theta_dot``. A full-state feedback ``F = -K x`` has no
state of its own. The same law closes the loop on the linear model (a
:class:`control.StateSpace`) or on the nonlinear ``nlsys``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable

import control as ct
import numpy as np

from .model import THESIS_PARAMETERS, CartPoleParameters, linear_state_space, pendulum_tf

__all__ = [
    "TransferFunctionController",
    "FeedbackLaw",
    "angle_feedback",
    "state_feedback",
    "as_feedback_law",
    "controller_transfer_function",
    "closed_loop_system",
    "closed_loop_poles",
]


@runtime_checkable
class TransferFunctionController(Protocol):
    """Any controller that can state its continuous ``C(s)``.

    :class:`pendulab.controllers.PID` satisfies it; so does any other design
    (e.g. a fractional-order PID through its Oustaloup approximation) whose
    ``transfer_function()`` returns an integer-order :class:`control.TransferFunction`.
    """

    def transfer_function(self) -> ct.TransferFunction:
        """The controller's ``C(s)`` from the error (rad) to the force (N).

        Returns
        -------
        control.TransferFunction
            Continuous, SISO; it may be improper by one degree (an ideal derivative).
        """


def controller_transfer_function(
    controller: TransferFunctionController | ct.TransferFunction,
) -> ct.TransferFunction:
    """``C(s)`` of a controller: a transfer function itself, or its ``transfer_function()``.

    Parameters
    ----------
    controller : TransferFunctionController or control.TransferFunction
        The controller, from the error ``e = -theta`` (rad) to the force (N).

    Returns
    -------
    control.TransferFunction
        The continuous SISO ``C(s)``.

    Raises
    ------
    ValueError
        If it is not a continuous SISO transfer function with finite
        coefficients, or it is improper by more than one degree.
    """
    C = controller if isinstance(controller, ct.TransferFunction) else None
    if C is None:
        if not isinstance(controller, TransferFunctionController):
            raise ValueError(
                "the controller must be a control.TransferFunction or have a "
                f"transfer_function() method, got {type(controller).__name__}"
            )
        C = controller.transfer_function()
    if not isinstance(C, ct.TransferFunction) or not C.issiso() or not C.isctime():
        raise ValueError("the controller must be a continuous SISO transfer function")
    num, den = np.asarray(C.num[0][0], float), np.asarray(C.den[0][0], float)
    if not (np.all(np.isfinite(num)) and np.all(np.isfinite(den))):
        raise ValueError("the controller's transfer function has coefficients that are not finite")
    num, den = np.trim_zeros(num, "f"), np.trim_zeros(den, "f")
    if len(den) == 0:
        raise ValueError("the controller's denominator is zero")
    if len(num) - len(den) > 1:
        raise ValueError(
            "the controller is improper by more than one degree: the cart-pole's state "
            "gives only the first derivative of the angle"
        )
    return C


@dataclass(frozen=True)
class FeedbackLaw:
    """``xc' = A xc + B x``, ``F = C xc + D x``: a linear controller on the cart-pole's state.

    Attributes
    ----------
    A : numpy.ndarray
        Controller dynamics, ``(nc, nc)`` (1/s).
    B : numpy.ndarray
        Input of the plant's state ``[x, x_dot, theta, theta_dot]``, ``(nc, 4)``.
    C : numpy.ndarray
        Controller state to force, ``(1, nc)`` (N per unit of controller state).
    D : numpy.ndarray
        Plant state to force, ``(1, 4)`` (N/m, N·s/m, N/rad, N·s/rad).
    name : str
        A short label, e.g. ``"PID"`` or ``"LQR"``.
    transfer_function : control.TransferFunction or None
        For an angle controller, its ``C(s)`` on ``e = -theta``; ``None`` for a
        full-state feedback.
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    name: str = "controller"
    transfer_function: ct.TransferFunction | None = field(default=None, compare=False)

    @property
    def nstates(self) -> int:
        """Number of controller states ``nc``."""
        return int(self.A.shape[0])

    def force(self, plant_state: np.ndarray, controller_state: np.ndarray) -> np.ndarray:
        """The control force ``C xc + D x`` (N), for one state or a trajectory.

        Parameters
        ----------
        plant_state : numpy.ndarray
            ``(4,)`` or ``(4, n)``: ``[x, x_dot, theta, theta_dot]`` (m, m/s, rad, rad/s).
        controller_state : numpy.ndarray
            ``(nc,)`` or ``(nc, n)``.

        Returns
        -------
        numpy.ndarray
            The force (N): shape ``(1,)`` or ``(n,)``.
        """
        force = self.D @ plant_state + self.C @ controller_state
        return force if np.ndim(plant_state) == 1 else force[0]


def angle_feedback(controller: TransferFunctionController | ct.TransferFunction) -> FeedbackLaw:
    """The law ``F = C(s) (0 - theta)``: an angle controller on the regulator's error.

    ``C(s) = c1 s + C_p(s)`` with ``C_p`` proper: ``c1`` multiplies
    ``-theta_dot`` and ``C_p`` is realized by :func:`control.ss`.

    Parameters
    ----------
    controller : TransferFunctionController or control.TransferFunction
        The controller ``C(s)`` from the error (rad) to the force (N), e.g. a
        :class:`pendulab.controllers.PID`.

    Returns
    -------
    FeedbackLaw
        The law, with ``transfer_function`` set to ``C(s)``.
    """
    C = controller_transfer_function(controller)
    num = np.trim_zeros(np.asarray(C.num[0][0], float), "f")
    den = np.trim_zeros(np.asarray(C.den[0][0], float), "f")
    if len(num) == 0:
        num = np.zeros(1)
    quotient, remainder = np.polydiv(num, den)
    c1 = float(quotient[0]) if len(num) > len(den) else 0.0
    proper = np.polysub(num, np.polymul([c1, 0.0], den)) if c1 else num
    Cp = ct.ss(ct.tf(proper, den))
    Ac, Bc = np.asarray(Cp.A, float), np.asarray(Cp.B, float)
    Cc, Dc = np.asarray(Cp.C, float), float(np.asarray(Cp.D)[0, 0])
    select_theta = np.array([[0.0, 0.0, 1.0, 0.0]])
    D = np.array([[0.0, 0.0, -Dc, -c1]])
    name = getattr(controller, "name", None) or getattr(C, "name", None) or "controller"
    return FeedbackLaw(
        Ac.reshape(Cp.nstates, Cp.nstates),
        -Bc.reshape(Cp.nstates, 1) @ select_theta,
        Cc.reshape(1, Cp.nstates),
        D,
        name=str(name),
        transfer_function=C,
    )


def state_feedback(gain, name: str = "state feedback") -> FeedbackLaw:
    """The law ``F = -K x`` on the full state.

    Parameters
    ----------
    gain : array_like
        ``K``, four entries (N/m, N·s/m, N/rad, N·s/rad), e.g. from :func:`control.lqr`.
    name : str
        Label of the law.

    Returns
    -------
    FeedbackLaw
        A law without controller states.

    Raises
    ------
    ValueError
        If ``gain`` does not have four finite entries.
    """
    K = np.asarray(gain, dtype=float).reshape(-1)
    if K.shape != (4,) or not np.all(np.isfinite(K)):
        raise ValueError(f"the state-feedback gain must have four finite entries, got {gain!r}")
    return FeedbackLaw(
        np.zeros((0, 0)), np.zeros((0, 4)), np.zeros((1, 0)), -K.reshape(1, 4), name=name
    )


def as_feedback_law(
    controller: FeedbackLaw | TransferFunctionController | ct.TransferFunction,
) -> FeedbackLaw:
    """A law as it is; an angle controller through :func:`angle_feedback`.

    Parameters
    ----------
    controller : FeedbackLaw, TransferFunctionController or control.TransferFunction
        The controller.

    Returns
    -------
    FeedbackLaw
        The law.
    """
    if isinstance(controller, FeedbackLaw):
        return controller
    return angle_feedback(controller)


def closed_loop_system(
    law: FeedbackLaw, params: CartPoleParameters = THESIS_PARAMETERS
) -> ct.StateSpace:
    """The linear closed loop with a force disturbance ``d`` added to the control force.

    Parameters
    ----------
    law : FeedbackLaw
        The controller.
    params : CartPoleParameters
        The cart-pole's parameters.

    Returns
    -------
    control.StateSpace
        Input ``d`` (N); outputs ``x``, ``x_dot``, ``theta``, ``theta_dot``
        (m, m/s, rad, rad/s) and the control force ``F`` (N, without ``d``);
        states: the plant's four, then the controller's.
    """
    plant = linear_state_space(params)
    A, B = np.asarray(plant.A, float), np.asarray(plant.B, float)
    nc = law.nstates
    top = np.hstack([A + B @ law.D, B @ law.C])
    bottom = np.hstack([law.B, law.A])
    Acl = np.vstack([top, bottom])
    Bcl = np.vstack([B, np.zeros((nc, 1))])
    Ccl = np.vstack([np.hstack([np.eye(4), np.zeros((4, nc))]), np.hstack([law.D, law.C])])
    Dcl = np.zeros((5, 1))
    return ct.ss(
        Acl,
        Bcl,
        Ccl,
        Dcl,
        inputs=["d"],
        outputs=["x", "x_dot", "theta", "theta_dot", "F"],
        states=[*plant.state_labels, *(f"xc{i}" for i in range(nc))],
        name=f"cartpole + {law.name}",
    )


def closed_loop_poles(
    law: FeedbackLaw, params: CartPoleParameters = THESIS_PARAMETERS
) -> np.ndarray:
    """The poles that decide whether the loop rejects a disturbance.

    For an angle controller, the poles of the disturbance-to-angle transfer
    function ``P_pend / (1 + C P_pend)`` from :func:`control.feedback`, after
    :func:`control.minreal` cancels the pole-zero pair at the origin (the
    integrator against the plant's zero); the cart position, which the angle
    loop never sees, is left out. For a full-state feedback, the eigenvalues
    of the closed-loop ``A - B K``.

    Parameters
    ----------
    law : FeedbackLaw
        The controller.
    params : CartPoleParameters
        The cart-pole's parameters.

    Returns
    -------
    numpy.ndarray
        The poles (rad/s, complex), sorted by real part, then imaginary.
    """
    if law.transfer_function is not None:
        loop = ct.feedback(pendulum_tf(params), law.transfer_function)
        poles = ct.minreal(loop, verbose=False).poles()
    else:
        poles = closed_loop_system(law, params).poles()
    return np.sort_complex(np.asarray(poles, dtype=complex))
