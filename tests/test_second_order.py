"""Second-order quantities (:mod:`pendulab.second_order`): poles, natural frequency and damping,
overshoot, the critically damped settling constant, and the free response.

Expected values are hand values, closed forms, or independent numerical checks (the equation
the settling constant solves, a finely sampled python-control step response).
"""

from __future__ import annotations

import control as ct
import numpy as np
import pytest

from pendulab.second_order import (
    CRITICAL_SETTLING_CONSTANT,
    critical_settling_constant,
    free_response,
    natural_frequency_and_damping,
    percent_overshoot,
    second_order_poles,
)
from pendulab.servo_pendulum.models import pendulum_tf


def sorted_complex(values):
    values = np.asarray(values, dtype=complex)
    return values[np.lexsort((np.round(values.imag, 6), np.round(values.real, 6)))]


@pytest.mark.parametrize(
    "wn, zeta", [(7.9, 0.01), (3.0, 0.5), (12.0, 0.99), (5.0, 1.5), (2.0, 3.0)]
)
def test_natural_frequency_and_damping_inverts_second_order_poles(wn, zeta):
    poles = second_order_poles(wn, zeta)
    w, z = natural_frequency_and_damping(poles)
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


def test_natural_frequency_and_damping_rejects_bad_input():
    with pytest.raises(ValueError):
        natural_frequency_and_damping([-1.0, -2.0, -3.0])
    with pytest.raises(ValueError):
        natural_frequency_and_damping([1.0, -2.0])  # product negative: no omega_n


@pytest.mark.parametrize(
    "poles, wn, zeta",
    [
        # s^2 + 2 s + 5: omega_n = sqrt(5), 2 zeta omega_n = 2.
        ([complex(-1, 2), complex(-1, -2)], np.sqrt(5.0), 1 / np.sqrt(5.0)),
        # (s + 1)(s + 4) = s^2 + 5 s + 4: omega_n = 2, zeta = 5/4.
        ([-1.0, -4.0], 2.0, 1.25),
        # (s + 3)^2: critically damped.
        ([-3.0, -3.0], 3.0, 1.0),
        # Undamped: s^2 + 49.
        ([7j, -7j], 7.0, 0.0),
        # Unstable pair s^2 - 0.2 s + 25: negative damping ratio.
        ([complex(0.1, np.sqrt(24.99)), complex(0.1, -np.sqrt(24.99))], 5.0, -0.02),
    ],
    ids=["complex", "real", "double", "undamped", "unstable"],
)
def test_natural_frequency_and_damping_hand_values(poles, wn, zeta):
    w, z = natural_frequency_and_damping(poles)
    assert w == pytest.approx(wn, rel=1e-12)
    assert z == pytest.approx(zeta, rel=1e-10, abs=1e-14)
    assert isinstance(w, float) and isinstance(z, float)


def test_percent_overshoot_hand_values():
    assert percent_overshoot(0.0) == pytest.approx(100.0, rel=1e-15)
    # zeta = 1/2: 100 exp(-pi / sqrt(3)) = 16.303 %.
    assert percent_overshoot(0.5) == pytest.approx(16.3033, abs=1e-4)
    assert percent_overshoot(1.0) == 0.0
    assert percent_overshoot(2.0) == 0.0


def test_critical_settling_constant_solves_its_equation():
    for band in (0.001, 0.02, 0.05, 0.1, 0.5, 0.9):
        x = critical_settling_constant(band)
        assert (1 + x) * np.exp(-x) == pytest.approx(band, rel=1e-9)
        assert x > 0


def test_critical_settling_constant_known_values():
    # 2 %: x = 5.8339 (the root of (1 + x) e^-x = 0.02); the report's 4 is the envelope rule.
    assert critical_settling_constant(0.02) == pytest.approx(5.83392, abs=5e-5)
    assert CRITICAL_SETTLING_CONSTANT == pytest.approx(5.83392, abs=5e-5)
    assert critical_settling_constant() == CRITICAL_SETTLING_CONSTANT
    # Constructed so that the root is exactly 4 (and 1).
    assert critical_settling_constant(5 * np.exp(-4.0)) == pytest.approx(4.0, rel=1e-9)
    assert critical_settling_constant(2 * np.exp(-1.0)) == pytest.approx(1.0, rel=1e-9)


def test_critical_settling_constant_decreases_with_the_band():
    bands = [0.005, 0.01, 0.02, 0.05, 0.1, 0.3]
    values = [critical_settling_constant(b) for b in bands]
    assert np.all(np.diff(values) < 0)


@pytest.mark.parametrize("band", [0.0, 1.0, -0.02, 1.5])
def test_critical_settling_constant_rejects_bands_outside_0_1(band):
    with pytest.raises(ValueError, match="band"):
        critical_settling_constant(band)


@pytest.mark.parametrize("omega", [3.0, 14.6789])
def test_critical_settling_constant_against_control_step_response(omega):
    # The 2 % settling time of omega^2/(s + omega)^2, from a finely sampled python-control step
    # response.
    x = critical_settling_constant(0.02)
    T = np.linspace(0.0, 3 * x / omega, 30001)
    response = ct.step_response(ct.tf([omega**2], [1, 2 * omega, omega**2]), T=T)
    y = np.asarray(response.outputs, float)
    outside = np.flatnonzero(np.abs(y - 1.0) > 0.02)
    settling = T[outside[-1] + 1]
    assert settling == pytest.approx(x / omega, abs=2 * (T[1] - T[0]))


@pytest.mark.parametrize("angle, rate", [(0.3, 0.0), (0.0, 1.0), (-0.2, 0.5)])
def test_free_response_matches_the_closed_form(angle, rate):
    wn, zeta = 7.9, 0.03
    sigma, wd = zeta * wn, wn * np.sqrt(1 - zeta**2)
    t = 5.0 + np.arange(0.0, 4.0, 0.01)  # the time origin is the first sample
    tau = t - t[0]
    expected = np.exp(-sigma * tau) * (
        angle * np.cos(wd * tau) + (rate + sigma * angle) / wd * np.sin(wd * tau)
    )
    got = free_response(pendulum_tf(wn, zeta), t, angle, rate)
    np.testing.assert_allclose(np.ravel(got), expected, atol=1e-8)


def test_free_response_uses_only_the_normalized_denominator():
    # 3 / (2 s^2 + 2 a1 s + 2 a0) has the same free response as 1 / (s^2 + a1 s + a0).
    a1, a0 = 0.4, 50.0
    t = np.arange(0.0, 3.0, 0.01)
    reference = free_response(ct.tf([1.0], [1.0, a1, a0]), t, 0.1, -0.3)
    scaled = free_response(ct.tf([3.0], [2.0, 2 * a1, 2 * a0]), t, 0.1, -0.3)
    np.testing.assert_allclose(scaled, reference, rtol=1e-10, atol=1e-14)


def test_free_response_overdamped():
    # Real poles r1, r2: theta = c1 e^(r1 t) + c2 e^(r2 t) with c1 + c2 = angle, r1 c1 + r2 c2 =
    # rate.
    r1, r2 = -1.0, -4.0
    angle, rate = 0.5, 0.2
    c1 = (rate - r2 * angle) / (r1 - r2)
    c2 = angle - c1
    t = np.arange(0.0, 3.0, 0.005)
    got = free_response(ct.tf([1.0], np.poly([r1, r2])), t, angle, rate)
    np.testing.assert_allclose(np.ravel(got), c1 * np.exp(r1 * t) + c2 * np.exp(r2 * t), atol=1e-9)


def test_free_response_needs_a_second_order_model():
    with pytest.raises(ValueError, match="second-order"):
        free_response(ct.tf([1.0], [1.0, 1.0]), np.arange(10) * 0.01, 0.1)
