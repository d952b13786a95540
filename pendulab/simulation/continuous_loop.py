"""The continuous loop ``u = -C(s) e^{-s delay} theta``, for comparison with the sampled one."""

from __future__ import annotations

import control as ct
import numpy as np

from ..controllers import PID
from ..delay import pade

__all__ = ["continuous_loop_initial_response"]


def continuous_loop_initial_response(
    plant: ct.LTI,
    controller: PID,
    T: np.ndarray,
    x0,
    delay: float = 0.0,
    pade_order: int = 6,
) -> ct.TimeResponseData:
    """Free response of the continuous loop ``u = -C(s) e^{-s delay} theta`` from state ``x0``.

    The delay is replaced by a Padé approximation of ``pade_order``; an
    unfiltered derivative is given a filter 1000 times faster than the
    plant's fastest pole so that the loop has a state-space realization.
    The loop is linear: ``controller.output_limit`` is not applied.
    Outputs: ``theta`` and the command ``u``.

    Parameters
    ----------
    plant : control.LTI
        Continuous-time plant, from the command ``u`` (rad) to ``theta``
        (rad).
    controller : PID
        The continuous controller ``C(s)``.
    T : array_like
        Times at which to evaluate the response (s), starting at 0.
    x0 : array_like
        Initial state of the plant (its state units, e.g. rad and rad/s).
    delay : float, default 0.0
        Dead time between the controller and the plant (s).
    pade_order : int, default 6
        Order of the Padé approximation of the delay.

    Returns
    -------
    control.TimeResponseData
        Outputs ``theta`` (rad) and ``u`` (rad) at the times ``T`` (s).
    """
    sys = ct.ss(plant)
    pid = controller
    if not pid.is_proper:
        fastest = float(np.max(np.abs(sys.poles())))
        pid = PID(
            pid.kp, pid.ki, pid.kd, derivative_filter=1.0 / (1000.0 * fastest), output_limit=None
        )
    controller_ss = ct.ss(pid.transfer_function())
    feedback_path = controller_ss
    if delay > 0:
        # For a product b * a, python-control orders the states [a, b]: controller first,
        # then delay.
        feedback_path = ct.ss(pade(delay, pade_order)) * controller_ss
    closed = ct.feedback(sys, feedback_path, sign=-1)
    # The controller is switched on at t = 0 without a derivative kick: its filter starts in
    # equilibrium with the initial angle (an integrator has none and starts at zero). The delay
    # starts empty: the first command reaches the plant after the dead time.
    x0 = np.asarray(x0, float)
    theta0 = float(np.asarray(sys.C)[0] @ x0)
    Ac, Bc = np.asarray(controller_ss.A), np.asarray(controller_ss.B)[:, 0]
    settled = np.zeros(controller_ss.nstates)
    if (
        controller_ss.nstates
        and theta0 != 0.0
        and abs(np.linalg.det(Ac)) > 1e-12 * max(1.0, np.abs(Ac).max())
    ):
        settled = -np.linalg.solve(Ac, Bc) * theta0
    controller_state = np.concatenate(
        [settled, np.zeros(feedback_path.nstates - controller_ss.nstates)]
    )
    x = np.concatenate([x0, controller_state])
    response = ct.initial_response(closed, T=T, X0=x)
    theta = np.asarray(response.outputs, float)
    u = -np.asarray(
        ct.forced_response(feedback_path, T=T, U=theta, X0=controller_state).outputs, float
    )
    return ct.TimeResponseData(
        T,
        np.vstack([theta, u]),
        output_labels=["theta", "u"],
        title="continuous loop",
        issiso=False,
    )
