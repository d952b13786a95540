"""Linear models (:mod:`pendulab.plants`) and exact delayed step responses (:mod:`pendulab.delay`).

Expected values come from the formulas of the models written out by hand.
"""

from __future__ import annotations

import control as ct
import numpy as np
import pytest
from pendulab.plants import (
    critically_damped_servo_tf,
    full_plant_ss,
    full_plant_tf,
    pendulum_tf,
    poles_to_natural_frequency,
    second_order_poles,
    servo_tf,
)

from pendulab.delay import delayed_step_response

# A full plant that is not the report's: K, gamma, p, a1, a0.
K, GAMMA, P, A1, A0 = -0.7, 150.0, -12.0, 0.3, 60.0
FREQUENCIES = [0.1, 1.0, 7.7, 12.0, 100.0]


def hand_plant(s, k=K, gamma=GAMMA, p=P, a1=A1, a0=A0):
    """``K gamma s^2 / ((s - p)^2 (s^2 + a1 s + a0))``."""
    return k * gamma * s**2 / ((s - p) ** 2 * (s**2 + a1 * s + a0))


def sorted_complex(values):
    values = np.asarray(values, dtype=complex)
    return values[np.lexsort((np.round(values.imag, 6), np.round(values.real, 6)))]


def pendulum_pole_pair(a1, a0):
    sigma = a1 / 2
    wd = np.sqrt(a0 - sigma**2)
    return np.array([complex(-sigma, wd), complex(-sigma, -wd)])


# --------------------------------------------------------------------------- transfer functions
def test_full_plant_tf_poles_zeros_and_gain():
    G = full_plant_tf(K, GAMMA, P, A1, A0)
    expected_poles = np.concatenate([[P, P], pendulum_pole_pair(A1, A0)])
    # A double pole is only known to ~sqrt(eps) relative after root finding.
    np.testing.assert_allclose(
        sorted_complex(G.poles()), sorted_complex(expected_poles), atol=1e-5
    )
    np.testing.assert_allclose(G.zeros(), [0.0, 0.0], atol=1e-12)
    num = np.trim_zeros(np.asarray(G.num[0][0], float), "f")
    den = np.asarray(G.den[0][0], float)
    np.testing.assert_allclose(num / den[0], [K * GAMMA, 0.0, 0.0], atol=1e-12)
    # Denominator (s - p)^2 (s^2 + a1 s + a0) expanded by hand.
    expected_den = [1.0, A1 - 2 * P, A0 - 2 * P * A1 + P**2, -2 * P * A0 + P**2 * A1, P**2 * A0]
    np.testing.assert_allclose(den / den[0], expected_den, rtol=1e-12)


@pytest.mark.parametrize("w", FREQUENCIES)
def test_full_plant_tf_frequency_response(w):
    G = full_plant_tf(K, GAMMA, P, A1, A0)
    s = 1j * w
    assert complex(G(s)) == pytest.approx(hand_plant(s), rel=1e-10)


def test_full_plant_tf_dc_gain_is_zero():
    # The two zeros at the origin: a constant arm angle does not tilt the pendulum.
    assert abs(complex(full_plant_tf(K, GAMMA, P, A1, A0)(1e-6j))) < 1e-9


def test_full_plant_ss_same_eigenvalues_and_tf():
    beta, alpha = -2 * P, P**2
    S = full_plant_ss(K, GAMMA, beta, alpha, A1, A0)
    G = full_plant_tf(K, GAMMA, P, A1, A0)
    eig = np.linalg.eigvals(np.asarray(S.A, float))
    np.testing.assert_allclose(sorted_complex(eig), sorted_complex(G.poles()), atol=1e-5)
    for w in FREQUENCIES:
        s = 1j * w
        assert complex(S(s)) == pytest.approx(complex(G(s)), rel=1e-9)
        assert complex(S(s)) == pytest.approx(hand_plant(s), rel=1e-9)
    # Same transfer function coefficients once converted.
    converted = ct.ss2tf(S)
    num = np.asarray(converted.num[0][0], float)
    num = np.concatenate([np.zeros(5 - len(num)), num])  # as s^4 ... s^0 coefficients
    den = np.asarray(converted.den[0][0], float)
    np.testing.assert_allclose(den / den[0], np.asarray(G.den[0][0], float), rtol=1e-9)
    np.testing.assert_allclose(num / den[0], [0, 0, K * GAMMA, 0, 0], atol=1e-9 * abs(K * GAMMA))


def test_full_plant_ss_states():
    beta, alpha = -2 * P, P**2
    S = full_plant_ss(K, GAMMA, beta, alpha, A1, A0)
    A, B = np.asarray(S.A, float), np.asarray(S.B, float)
    np.testing.assert_array_equal(np.asarray(S.C, float), [[1, 0, 0, 0]])
    # The third state is phi: from u it is the servo gamma / (s^2 + beta s + alpha).
    for w in FREQUENCIES:
        s = 1j * w
        x = np.linalg.solve(s * np.eye(4) - A, B[:, 0])
        assert x[2] == pytest.approx(GAMMA / (s**2 + beta * s + alpha), rel=1e-9)
        assert x[3] == pytest.approx(s * x[2], rel=1e-9)  # phi_dot
        assert x[1] == pytest.approx(s * x[0], rel=1e-9)  # theta_dot


def test_critically_damped_servo_tf():
    G = critically_damped_servo_tf(200.0, -10.0)
    np.testing.assert_allclose(np.asarray(G.den[0][0], float), [1.0, 20.0, 100.0])
    np.testing.assert_allclose(np.asarray(G.num[0][0], float)[-1], 200.0)
    assert complex(G(0)) == pytest.approx(2.0)


@pytest.mark.parametrize("pole", [0.0, 3.0])
def test_critically_damped_servo_tf_rejects_non_negative_pole(pole):
    with pytest.raises(ValueError, match="negative"):
        critically_damped_servo_tf(200.0, pole)


def test_full_plant_tf_rejects_unstable_servo():
    with pytest.raises(ValueError):
        full_plant_tf(K, GAMMA, 5.0, A1, A0)


def test_servo_and_pendulum_tf():
    assert complex(servo_tf(10.0, 3.0, 2.0)(1j)) == pytest.approx(10.0 / (-1 + 3j + 2))
    G = pendulum_tf(8.0, 0.02, gain=2.5)
    assert complex(G(2j)) == pytest.approx(2.5 / (-4 + 2 * 0.02 * 8.0 * 2j + 64.0))


# --------------------------------------------------------------------------- poles
@pytest.mark.parametrize(
    "wn, zeta", [(7.9, 0.01), (3.0, 0.5), (12.0, 0.99), (5.0, 1.5), (2.0, 3.0)]
)
def test_poles_to_natural_frequency_inverts_second_order_poles(wn, zeta):
    poles = second_order_poles(wn, zeta)
    w, z = poles_to_natural_frequency(poles)
    assert w == pytest.approx(wn, rel=1e-12)
    assert z == pytest.approx(zeta, rel=1e-10)
    # And the poles themselves, by hand: roots of s^2 + 2 zeta wn s + wn^2.
    if zeta < 1:
        expected = [
            complex(-zeta * wn, wn * np.sqrt(1 - zeta**2)),
            complex(-zeta * wn, -wn * np.sqrt(1 - zeta**2)),
        ]
    else:
        r = wn * np.sqrt(zeta**2 - 1)
        expected = [-zeta * wn + r, -zeta * wn - r]
    np.testing.assert_allclose(
        sorted_complex(poles), sorted_complex(expected), rtol=1e-12, atol=1e-12
    )


def test_second_order_poles_upper_first():
    poles = second_order_poles(7.9, 0.01)
    assert poles[0].imag > 0 > poles[1].imag


def test_poles_to_natural_frequency_rejects_bad_input():
    with pytest.raises(ValueError):
        poles_to_natural_frequency([-1.0, -2.0, -3.0])
    with pytest.raises(ValueError):
        poles_to_natural_frequency([1.0, -2.0])  # product negative: no omega_n


# --------------------------------------------------------------------------- delayed step responses
SERVO = critically_damped_servo_tf(GAMMA, P)


@pytest.mark.parametrize(
    "system",
    [SERVO, full_plant_tf(K, GAMMA, P, A1, A0), servo_tf(50.0, 2.0, 40.0)],
    ids=["servo", "full plant", "underdamped"],
)
def test_zero_delay_matches_control_step_response(system):
    t = np.arange(400) * 0.01
    ours = delayed_step_response(system, t, step_time=0.0)
    reference = np.asarray(ct.step_response(system, T=t).outputs, float)
    np.testing.assert_allclose(ours, reference, rtol=0, atol=1e-9 * np.max(np.abs(reference)))


@pytest.mark.parametrize("n", [1, 3, 6])
def test_whole_sample_delay_shifts_by_n_samples(n):
    ts = 0.01
    t = np.arange(300) * ts
    plant = full_plant_tf(K, GAMMA, P, A1, A0)
    base = delayed_step_response(plant, t, step_time=0.5, amplitude=0.4)
    shifted = delayed_step_response(plant, t, step_time=0.5, amplitude=0.4, delay=n * ts)
    np.testing.assert_allclose(shifted[n:], base[:-n], rtol=0, atol=1e-12)
    np.testing.assert_array_equal(shifted[: 50 + n], 0.0)  # at rest until step time + delay
    assert shifted[50 + n + 1] != 0.0


@pytest.mark.parametrize(
    "delay, step_time, amplitude", [(0.0234, 1.0, 0.5), (0.0234, 0.0, -0.3), (0.0567, 0.503, 1.0)]
)
def test_fractional_delay_matches_analytic_response(delay, step_time, amplitude):
    ts = 0.01
    t = np.arange(300) * ts
    dc = GAMMA / P**2
    w = -P
    elapsed = np.clip(t - step_time - delay, 0.0, None)
    expected = amplitude * dc * (1 - (1 + w * elapsed) * np.exp(-w * elapsed))
    ours = delayed_step_response(SERVO, t, step_time, amplitude, delay)
    np.testing.assert_allclose(ours, expected, rtol=0, atol=1e-9)


def test_step_before_the_recording_starts():
    t = 2.0 + np.arange(100) * 0.01  # the step happened at 1.9 s, before the first sample
    w, dc = -P, GAMMA / P**2
    elapsed = t - 1.9
    expected = dc * (1 - (1 + w * elapsed) * np.exp(-w * elapsed))
    np.testing.assert_allclose(delayed_step_response(SERVO, t, 1.9), expected, atol=1e-9)


def test_step_after_the_recording_is_all_zero():
    t = np.arange(50) * 0.01
    np.testing.assert_array_equal(delayed_step_response(SERVO, t, 1.0), 0.0)


def test_feedthrough_is_included():
    # G = (s + 3) / (s + 1) = 1 + 2/(s + 1): step response 1 + 2 (1 - e^{-t}).
    t = np.arange(100) * 0.02
    y = delayed_step_response(ct.tf([1.0, 3.0], [1.0, 1.0]), t, step_time=0.0)
    np.testing.assert_allclose(y, 1 + 2 * (1 - np.exp(-t)), atol=1e-9)


def test_delayed_step_response_rejects_bad_input():
    t = np.arange(10) * 0.01
    with pytest.raises(ValueError, match="non-negative"):
        delayed_step_response(SERVO, t, 0.0, delay=-0.01)
    with pytest.raises(ValueError, match="continuous"):
        delayed_step_response(ct.tf([1.0], [1.0, -0.5], 0.01), t, 0.0)
    with pytest.raises(ValueError, match="single"):
        delayed_step_response(
            ct.ss(np.eye(2) * -1, np.eye(2), np.eye(2), np.zeros((2, 2))), t, 0.0
        )
