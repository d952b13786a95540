"""What the thesis leaves out: a full-state LQR baseline, and how far each controller can recover.

The thesis controls the angle only, so its cart drifts (§3.3, Fig. 31). A
full-state feedback ``F = -K x`` from :func:`control.lqr` on the linear model
(eq. 2.8.8) also returns the cart. The weights default to those of the
thesis' own source, the Michigan CTMS pages, ``Q = diag(5000, 0, 100, 0)`` and
``R = 1``.

On the nonlinear plant, each controller recovers the pole only from a limited
initial angle: :func:`largest_initial_angle` brackets it on a coarse grid and
bisects, every trial a :func:`~pendulab.cartpole.angle_loop.simulate_pulse`
run from rest at that angle.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import control as ct
import numpy as np

from .angle_loop import (
    T_FINAL,
    DisturbanceRejection,
    _simulate,
    disturbance_rejection,
)
from .feedback_law import (
    FeedbackLaw,
    TransferFunctionController,
    as_feedback_law,
    state_feedback,
)
from .model import THESIS_PARAMETERS, CartPoleParameters, linear_state_space

__all__ = [
    "LQR_STATE_WEIGHTS",
    "LQR_INPUT_WEIGHT",
    "FALL_ANGLE",
    "lqr_law",
    "compare_controllers",
    "survives",
    "largest_initial_angle",
]

#: Diagonal of ``Q`` for ``[x, x_dot, theta, theta_dot]`` (1/m², s²/m², 1/rad², s²/rad²).
LQR_STATE_WEIGHTS = (5000.0, 0.0, 100.0, 0.0)
#: ``R`` (1/N²).
LQR_INPUT_WEIGHT = 1.0
#: The pole counts as fallen when ``|theta|`` reaches this (rad): horizontal.
FALL_ANGLE = math.pi / 2


def lqr_law(
    params: CartPoleParameters = THESIS_PARAMETERS,
    state_weights=LQR_STATE_WEIGHTS,
    input_weight: float = LQR_INPUT_WEIGHT,
) -> FeedbackLaw:
    """The LQR state feedback ``F = -K x`` of the linearized cart-pole.

    Parameters
    ----------
    params : CartPoleParameters
        The cart-pole's parameters.
    state_weights : sequence of four float, default (5000, 0, 100, 0)
        Diagonal of ``Q`` (non-negative), for ``[x, x_dot, theta, theta_dot]``.
    input_weight : float, default 1
        ``R`` (positive).

    Returns
    -------
    FeedbackLaw
        The law, named ``"LQR"``; its gain is ``-law.D`` (N/m, N·s/m, N/rad, N·s/rad).

    Raises
    ------
    ValueError
        If a weight is negative or not finite, or ``R`` is not positive.
    """
    Q = np.asarray(state_weights, dtype=float)
    if Q.shape != (4,) or not np.all(np.isfinite(Q)) or np.any(Q < 0):
        raise ValueError(f"state_weights must be four finite non-negative numbers, got {Q}")
    R = float(input_weight)
    if not math.isfinite(R) or R <= 0:
        raise ValueError(f"input_weight must be positive and finite, got {R}")
    K, _, _ = ct.lqr(linear_state_space(params), np.diag(Q), R)
    return state_feedback(np.asarray(K).reshape(-1), name="LQR")


def compare_controllers(
    controllers: Mapping[str, FeedbackLaw | TransferFunctionController | ct.TransferFunction],
    params: CartPoleParameters = THESIS_PARAMETERS,
    *,
    nonlinear: bool = False,
    t_final: float = T_FINAL,
) -> dict[str, DisturbanceRejection]:
    """The same 1 N·s pulse for several controllers.

    Parameters
    ----------
    controllers : mapping of str to controller
        Label to law or angle controller (as
        :func:`~pendulab.cartpole.angle_loop.disturbance_rejection` takes them).
    params : CartPoleParameters
        The cart-pole's parameters.
    nonlinear : bool, default False
        Simulate the nonlinear plant.
    t_final : float, default 5
        Simulated time (s).

    Returns
    -------
    dict of str to DisturbanceRejection
        One result per label, in the given order.
    """
    return {
        label: disturbance_rejection(controller, params, nonlinear=nonlinear, t_final=t_final)
        for label, controller in controllers.items()
    }


def survives(
    controller: FeedbackLaw | TransferFunctionController | ct.TransferFunction,
    initial_angle: float,
    params: CartPoleParameters = THESIS_PARAMETERS,
    *,
    t_final: float = T_FINAL,
    force_limit: float | None = None,
    fall_angle: float = FALL_ANGLE,
    recovery: float = 0.05,
) -> bool:
    """Whether the nonlinear loop brings the pole back from rest at ``initial_angle``.

    Survival means that ``|theta|`` never reaches ``fall_angle`` and ends
    below ``recovery * |initial_angle|``.

    Parameters
    ----------
    controller : FeedbackLaw, TransferFunctionController or control.TransferFunction
        The controller (starting with zero state).
    initial_angle : float
        ``theta(0)`` (rad), with the cart at rest.
    params : CartPoleParameters
        The cart-pole's parameters.
    t_final : float, default 5
        Simulated time (s).
    force_limit : float, optional
        Saturation of the actuator (N); ``None`` for an unlimited force.
    fall_angle : float, default pi/2
        ``|theta|`` at which the pole counts as fallen (rad).
    recovery : float, default 0.05
        Largest final ``|theta|``, as a fraction of ``|initial_angle|``.

    Returns
    -------
    bool
        True if the pole recovers.
    """
    law = as_feedback_law(controller)
    angle = float(initial_angle)
    if not abs(angle) < fall_angle:
        return False
    if angle == 0:
        return True
    response, status = _simulate(
        law,
        params,
        True,
        t_final,
        1e-2,
        0.0,
        0.0,
        initial_angle=angle,
        fall_angle=fall_angle,
        force_limit=force_limit,
        rtol=1e-6,
    )
    theta_end = float(response.outputs[2][-1])
    return status == "completed" and abs(theta_end) <= recovery * abs(angle)


def largest_initial_angle(
    controller: FeedbackLaw | TransferFunctionController | ct.TransferFunction,
    params: CartPoleParameters = THESIS_PARAMETERS,
    *,
    t_final: float = T_FINAL,
    force_limit: float | None = None,
    fall_angle: float = FALL_ANGLE,
    tolerance: float = 2e-3,
    grid: int = 8,
) -> float:
    """The largest initial angle from which the controller recovers (see :func:`survives`).

    The angles ``k fall_angle / grid`` are tried upwards until one fails; the
    boundary between the last success and that failure is then bisected to
    ``tolerance``. The search is deterministic. An angle between two
    successes of the grid that fails is not found: the result is the first
    boundary above zero that the grid brackets.

    Parameters
    ----------
    controller : FeedbackLaw, TransferFunctionController or control.TransferFunction
        The controller.
    params : CartPoleParameters
        The cart-pole's parameters.
    t_final : float, default 5
        Simulated time of each trial (s).
    force_limit : float, optional
        Saturation of the actuator (N).
    fall_angle : float, default pi/2
        The fallen angle (rad); the search stays below it.
    tolerance : float, default 0.002
        Width of the final bracket (rad).
    grid : int, default 8
        Number of grid intervals below ``fall_angle``.

    Returns
    -------
    float
        The largest angle found to survive (rad, positive initial tilt);
        0 if even the smallest tried angle fails.

    Raises
    ------
    ValueError
        If ``tolerance`` or ``grid`` is not positive.
    """
    if not tolerance > 0 or grid < 1:
        raise ValueError("tolerance and grid must be positive")
    law = as_feedback_law(controller)

    def ok(angle: float) -> bool:
        return survives(
            law, angle, params, t_final=t_final, force_limit=force_limit, fall_angle=fall_angle
        )

    low, high = 0.0, fall_angle
    for k in range(1, grid):
        angle = fall_angle * k / grid
        if not ok(angle):
            high = angle
            break
        low = angle
    # Bisection; an unstable loop fails at every angle and converges to 0.
    while high - low > tolerance:
        middle = 0.5 * (low + high)
        if ok(middle):
            low = middle
        else:
            high = middle
    return float(low)
