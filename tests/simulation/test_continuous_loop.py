"""The continuous loop with a Padé delay (:mod:`pendulab.simulation.continuous_loop`), on plants
simple enough for closed forms (``1/(s+1)``, a two-state oscillator).
"""

from __future__ import annotations

import control as ct
import numpy as np
import pytest
from scipy.linalg import expm

from pendulab.controllers import PID
from pendulab.simulation import continuous_loop_initial_response

OSCILLATOR = ct.ss([[0.0, 1.0], [-4.0, -0.4]], [[0.0], [1.0]], [[1.0, 0.0]], [[0.0]])


@pytest.mark.parametrize("x0", [[0.2, 0.0], [0.0, 1.0], [-0.1, 0.3]])
def test_proportional_loop_equals_control_feedback(x0):
    kp = 3.0
    T = np.linspace(0.0, 6.0, 1201)
    response = continuous_loop_initial_response(OSCILLATOR, PID(kp=kp), T, x0)
    theta, u = response.outputs
    expected = ct.initial_response(ct.feedback(OSCILLATOR, kp), T=T, X0=x0).outputs
    np.testing.assert_allclose(theta, np.ravel(expected), atol=1e-9)
    # Independently: x(t) = expm((A - kp B C) t) x0.
    A, B, C = (np.asarray(m) for m in (OSCILLATOR.A, OSCILLATOR.B, OSCILLATOR.C))
    closed = A - kp * B @ C
    by_expm = np.array([(C @ expm(closed * t) @ np.asarray(x0))[0] for t in T[::50]])
    np.testing.assert_allclose(theta[::50], by_expm, atol=1e-9)
    np.testing.assert_allclose(u, -kp * theta, atol=1e-12)
    assert list(response.output_labels) == ["theta", "u"]


def test_unfiltered_pd_loop_after_a_tap_equals_the_exact_pd_loop():
    # u = -(kp theta + kd theta_dot); C B = 0, so theta_dot = C A x and A_cl = A - B (kp C + kd C
    # A).
    kp, kd = 3.0, 0.8
    x0 = np.array([0.0, 1.0])  # a tap: the angle starts at 0
    T = np.linspace(0.0, 5.0, 1001)
    response = continuous_loop_initial_response(OSCILLATOR, PID(kp=kp, kd=kd), T, x0)
    A, B, C = (np.asarray(m) for m in (OSCILLATOR.A, OSCILLATOR.B, OSCILLATOR.C))
    closed = A - B @ (kp * C + kd * C @ A)
    states = np.array([expm(closed * t) @ x0 for t in T])
    theta, rate = states[:, 0], states[:, 1]
    peak = np.abs(theta).max()
    np.testing.assert_allclose(response.outputs[0], theta, atol=2e-3 * peak)
    # The command, after the derivative filter's first few time constants.
    later = T > 0.05
    np.testing.assert_allclose(
        response.outputs[1][later],
        -(kp * theta + kd * rate)[later],
        atol=5e-3 * np.abs(kp * theta + kd * rate).max(),
    )


def test_unfiltered_pd_loop_from_an_initial_angle_equals_the_exact_pd_loop():
    kp, kd = 3.0, 0.8
    x0 = np.array([0.2, 0.0])
    T = np.linspace(0.0, 5.0, 1001)
    response = continuous_loop_initial_response(OSCILLATOR, PID(kp=kp, kd=kd), T, x0)
    A, B, C = (np.asarray(m) for m in (OSCILLATOR.A, OSCILLATOR.B, OSCILLATOR.C))
    closed = A - B @ (kp * C + kd * C @ A)
    theta = np.array([(C @ expm(closed * t) @ x0)[0] for t in T])
    np.testing.assert_allclose(response.outputs[0], theta, atol=0.02 * np.abs(theta).max())


def _delayed_first_order_loop(kp: float, delay: float, theta0: float, T: np.ndarray) -> np.ndarray:
    """theta' = -theta + u, u(t) = -kp theta(t - delay) (u = 0 before the delay), stepped exactly.

    The loop is advanced sample by sample with the exact solution for a held u.
    """
    dt = T[1] - T[0]
    lag = int(round(delay / dt))
    theta = np.empty(len(T))
    theta[0] = theta0
    decay = np.exp(-dt)
    for k in range(len(T) - 1):
        u = -kp * theta[k - lag] if k >= lag else 0.0
        theta[k + 1] = decay * theta[k] + (1 - decay) * u
    return theta


def test_delayed_proportional_loop_matches_the_delay_differential_equation():
    plant = ct.ss(-1.0, 1.0, 1.0, 0.0)
    kp, delay = 2.0, 0.2
    T = np.arange(0.0, 4.0 + 1e-9, 1e-4)
    exact = _delayed_first_order_loop(kp, delay, 1.0, T)
    errors = {}
    for order in (2, 6):
        response = continuous_loop_initial_response(
            plant, PID(kp=kp), T, [1.0], delay=delay, pade_order=order
        )
        errors[order] = np.abs(response.outputs[0] - exact).max()
    # A Padé approximant of the delay, fed the jump of theta at t = 0: errors of order 1/order.
    assert errors[6] < 0.02
    assert errors[6] < errors[2]
    undelayed = continuous_loop_initial_response(plant, PID(kp=kp), T, [1.0]).outputs[0]
    assert np.abs(undelayed - exact).max() > 10 * errors[6]


def test_delayed_loop_command_is_the_delayed_angle():
    plant = ct.ss(-1.0, 1.0, 1.0, 0.0)
    T = np.linspace(0.0, 2.0, 2001)
    response = continuous_loop_initial_response(
        plant, PID(kp=2.0), T, [1.0], delay=0.2, pade_order=6
    )
    u = response.outputs[1]
    # Long after the delay, u = -kp theta(t - delay) to Padé accuracy.
    theta = response.outputs[0]
    later = T >= 1.0
    lagged = np.interp(T[later] - 0.2, T, theta)
    np.testing.assert_allclose(u[later], -2.0 * lagged, atol=0.01)
