"""Linear models of the rig (:mod:`pendulab.servo_pendulum.models`) and the nonlinear pendulum's
period.

Expected values come from the formulas of the models written out by hand, and from an
independent integration of the nonlinear pendulum.
"""

from __future__ import annotations

import control as ct
import numpy as np
import pytest
from scipy.integrate import solve_ivp

from pendulab.servo_pendulum.models import (
    COMMAND_LIMIT,
    critically_damped_servo_tf,
    full_plant_ss,
    full_plant_tf,
    pendulum_period_ratio,
    pendulum_tf,
    servo_tf,
)

# A full plant that is not the report's: K, gamma, p, and the pendulum's a1 = 2 zeta wn, a0 = wn^2.
K, GAMMA, P, A1, A0 = -0.7, 150.0, -12.0, 0.3, 60.0
WN, ZETA = np.sqrt(A0), A1 / (2 * np.sqrt(A0))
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


def test_full_plant_tf_poles_zeros_and_gain():
    G = full_plant_tf(K, GAMMA, P, WN, ZETA)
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
    G = full_plant_tf(K, GAMMA, P, WN, ZETA)
    s = 1j * w
    assert complex(G(s)) == pytest.approx(hand_plant(s), rel=1e-10)


def test_full_plant_tf_dc_gain_is_zero():
    # The two zeros at the origin: a constant arm angle does not tilt the pendulum.
    assert abs(complex(full_plant_tf(K, GAMMA, P, WN, ZETA)(1e-6j))) < 1e-9


def test_full_plant_ss_same_eigenvalues_and_tf():
    S = full_plant_ss(K, GAMMA, P, WN, ZETA)
    G = full_plant_tf(K, GAMMA, P, WN, ZETA)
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
    S = full_plant_ss(K, GAMMA, P, WN, ZETA)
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
        full_plant_tf(K, GAMMA, 5.0, WN, ZETA)


def test_servo_and_pendulum_tf():
    assert complex(servo_tf(10.0, 3.0, 2.0)(1j)) == pytest.approx(10.0 / (-1 + 3j + 2))
    G = pendulum_tf(8.0, 0.02, gain=2.5)
    assert complex(G(2j)) == pytest.approx(2.5 / (-4 + 2 * 0.02 * 8.0 * 2j + 64.0))


def test_full_plant_ss_rejects_unstable_servo():
    with pytest.raises(ValueError, match="negative"):
        full_plant_ss(K, GAMMA, 5.0, WN, ZETA)


def test_command_limit_is_the_servo_range():
    assert COMMAND_LIMIT == pytest.approx(np.pi / 3, rel=1e-15)


def test_period_ratio_is_one_at_zero_amplitude():
    assert pendulum_period_ratio(0.0) == pytest.approx(1.0, abs=1e-15)


@pytest.mark.parametrize("amplitude", [0.01, 0.05, 0.1, 0.2])
def test_period_ratio_small_amplitude_series(amplitude):
    # T/T0 = 1 + a^2/16 + 11 a^4/3072 + O(a^6); the a^6 coefficient is 173/737280.
    series = 1 + amplitude**2 / 16 + 11 * amplitude**4 / 3072
    assert pendulum_period_ratio(amplitude) == pytest.approx(
        series, abs=amplitude**6 * 173 / 737280 * 1.5 + 1e-15
    )
    # The error is really O(a^6): the a^4 term matters at this accuracy.
    assert (
        abs(pendulum_period_ratio(amplitude) - (1 + amplitude**2 / 16))
        > 0.5 * 11 * amplitude**4 / 3072
    )


def _integrated_period_ratio(amplitude: float) -> float:
    """Period of theta'' = -sin(theta) from (amplitude, 0), by integration, over 2 pi."""

    def turn(_t, x):
        return x[1]

    turn.direction = 1.0  # theta_dot goes back up through zero at the far extreme: half a period
    turn.terminal = True
    solution = solve_ivp(
        lambda _t, x: [x[1], -np.sin(x[0])],
        (0.0, 100.0),
        [amplitude, 0.0],
        events=turn,
        rtol=1e-12,
        atol=1e-13,
        method="DOP853",
    )
    half = solution.t_events[0][0]
    return 2 * half / (2 * np.pi)


@pytest.mark.parametrize("amplitude", [0.3, 1.0, np.pi / 2, 2.5, 3.0])
def test_period_ratio_matches_integrated_pendulum(amplitude):
    assert pendulum_period_ratio(amplitude) == pytest.approx(
        _integrated_period_ratio(amplitude), rel=1e-8
    )


def test_period_ratio_known_value_and_symmetry():
    # 90 degrees: 2 K(1/2) / pi with K(1/2) = 1.8540746773013719.
    assert pendulum_period_ratio(np.pi / 2) == pytest.approx(
        2 * 1.8540746773013719 / np.pi, rel=1e-14
    )
    assert pendulum_period_ratio(-0.7) == pytest.approx(pendulum_period_ratio(0.7), rel=1e-15)
    amplitudes = np.linspace(0.0, 3.0, 31)
    ratios = [pendulum_period_ratio(a) for a in amplitudes]
    assert np.all(np.diff(ratios) > 0)
