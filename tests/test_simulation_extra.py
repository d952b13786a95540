"""More of :mod:`pendulab.simulation`: the actuator-limit sweep and the continuous loop's free
response, on plants simple enough for closed forms (``1/(s+1)``, a two-state oscillator).
"""

from __future__ import annotations

import control as ct
import numpy as np
import pytest
from scipy.linalg import expm
from scipy.optimize import brentq

from pendulab.controllers import PID
from pendulab.simulation import actuator_limit_sweep, continuous_loop_initial_response

FIRST_ORDER = ct.tf([1.0], [1.0, 1.0])


# =========================================================================== actuator_limit_sweep
def test_sweep_columns_and_rows():
    sweep = actuator_limit_sweep(FIRST_ORDER, [0.5, 3.0, 10.0])
    assert list(sweep.columns) == ["kp", "stable", "bandwidth", "su_peak"]
    assert list(sweep["kp"]) == [0.5, 3.0, 10.0]
    assert sweep["stable"].dtype == bool


@pytest.mark.parametrize("kp", [3.0, 10.0, 50.0])
def test_sweep_bandwidth_of_a_first_order_loop(kp):
    # T = kp / (s + 1 + kp); |T(jw)| = 1/sqrt(2) at w^2 = 2 kp^2 - (1 + kp)^2. The bandwidth is the
    # last grid frequency with |T| >= 1/sqrt(2), so it lies within one grid step below the exact value.
    w = np.logspace(-1, 3, 4000)
    exact = np.sqrt(2 * kp**2 - (1 + kp) ** 2)
    sweep = actuator_limit_sweep(FIRST_ORDER, [kp], frequencies=w)
    bandwidth = sweep["bandwidth"].iloc[0]
    step = exact * (w[1] / w[0] - 1)
    assert exact - step <= bandwidth <= exact + 1e-12
    assert bool(sweep["stable"].iloc[0])


def test_sweep_bandwidth_is_nan_when_T_never_reaches_minus_3_db():
    # kp = 1: |T| <= 1/2 at every frequency (absolute -3 dB is never reached).
    sweep = actuator_limit_sweep(FIRST_ORDER, [1.0])
    assert np.isnan(sweep["bandwidth"].iloc[0])


@pytest.mark.parametrize("kp", [0.5, 3.0, 10.0])
def test_sweep_su_peak_positive_gain(kp):
    # |S_u| = kp |jw + 1| / |jw + 1 + kp| grows with w towards kp: the peak is at the top of the grid.
    w = np.logspace(-1, 3, 4000)
    top = w[-1]
    expected = kp * np.sqrt((top**2 + 1) / (top**2 + (1 + kp) ** 2))
    su_peak = actuator_limit_sweep(FIRST_ORDER, [kp], frequencies=w)["su_peak"].iloc[0]
    assert su_peak == pytest.approx(expected, rel=1e-12)
    assert su_peak == pytest.approx(kp, rel=1e-4)


def test_sweep_su_peak_negative_gain_and_stability():
    # kp = -0.5: |S_u| = 0.5 |jw + 1| / |jw + 0.5| decreases with w: the peak is at the bottom of the grid.
    w = np.logspace(-1, 3, 400)
    sweep = actuator_limit_sweep(FIRST_ORDER, [-0.5, -2.0], frequencies=w)
    assert sweep["su_peak"].iloc[0] == pytest.approx(
        0.5 * np.sqrt((0.01 + 1) / (0.01 + 0.25)), rel=1e-12
    )
    # Closed-loop pole s = -1 - kp: stable for kp > -1.
    assert list(sweep["stable"]) == [True, False]


def _critical_gain(delay: float) -> tuple[float, float]:
    """Gain and frequency at which 1/(s+1) e^{-s delay} under proportional feedback loses stability."""
    w180 = brentq(lambda w: np.arctan(w) + w * delay - np.pi, 1e-6, np.pi / delay)
    return float(np.hypot(1.0, w180)), float(w180)


def test_sweep_delay_makes_a_large_gain_unstable():
    delay = 0.1
    critical, _ = _critical_gain(delay)
    sweep = actuator_limit_sweep(FIRST_ORDER, [0.9 * critical, 1.1 * critical, 50.0], delay=delay)
    assert list(sweep["stable"]) == [True, False, False]
    # Without the delay every positive gain is stable.
    assert actuator_limit_sweep(FIRST_ORDER, [1.1 * critical, 50.0])["stable"].all()


def test_sweep_frequency_response_includes_the_exact_delay():
    # |S_u| at chosen frequencies: kp / |1 + kp e^{-jw tau} / (1 + jw)|, by hand.
    delay, kp = 0.1, 5.0
    for w0 in (1.0, 8.0, 14.0):
        expected = kp / abs(1 + kp * np.exp(-1j * w0 * delay) / (1 + 1j * w0))
        got = actuator_limit_sweep(FIRST_ORDER, [kp], delay=delay, frequencies=[w0])[
            "su_peak"
        ].iloc[0]
        assert got == pytest.approx(expected, rel=1e-12)
    # The delay matters: e^{+jw tau} (the wrong sign) gives a different magnitude at 14 rad/s.
    wrong = kp / abs(1 + kp * np.exp(1j * 14.0 * delay) / (1 + 14j))
    got = actuator_limit_sweep(FIRST_ORDER, [kp], delay=delay, frequencies=[14.0])["su_peak"].iloc[
        0
    ]
    assert abs(got - wrong) > 0.1 * wrong


def test_sweep_su_peak_grows_near_the_stability_limit():
    delay = 0.1
    critical, w180 = _critical_gain(delay)
    w = np.logspace(-1, 3, 4000)
    peaks = actuator_limit_sweep(
        FIRST_ORDER, [0.5 * critical, 0.9 * critical, 0.99 * critical], delay=delay, frequencies=w
    )["su_peak"]
    assert np.all(np.diff(peaks) > 0)
    # Near the critical gain |1 + L| -> 0 at w180: |S_u| ~ kp / (1 - kp / critical).
    assert peaks.iloc[-1] > 20 * critical


# =========================================================================== continuous loop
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
    # u = -(kp theta + kd theta_dot); C B = 0, so theta_dot = C A x and A_cl = A - B (kp C + kd C A).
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
    """theta' = -theta + u, u(t) = -kp theta(t - delay) (u = 0 before the delay), stepped exactly."""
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
