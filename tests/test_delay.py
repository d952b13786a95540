"""Dead time (:mod:`pendulab.delay`): exact delayed step responses, Padé, its validity, the phase
budget.

Every expected value is written out by hand: the Padé approximants of orders
1 and 2 are known in closed form, and the phase of an all-pass ``D(-s)/D(s)``
is ``-2 arg D(jw)``. Delayed step responses are compared with python-control's step response
and with the closed-form step response of a double pole.
"""

from __future__ import annotations

import control as ct
import numpy as np
import pytest
import scipy.linalg
from scipy.optimize import brentq

from pendulab.delay import (
    crossover_limit,
    delay_samples,
    delayed_step_response,
    design_delay,
    pade,
    pade_phase_error,
    pade_validity_frequency,
)
from pendulab.published import get
from pendulab.servo_pendulum.models import critically_damped_servo_tf, full_plant_tf, servo_tf

TAU = 0.065  # the report's design delay: 0.06 s dead time + half of a 0.01 s sample
FREQUENCIES = np.array([0.1, 1.0, 8.0, 15.38, 40.0, 300.0])


def first_order_error(w, tau):
    """Phase error of ``(1 - s tau/2)/(1 + s tau/2)``: ``-2 atan(w tau/2) + w tau`` (rad)."""
    return -2.0 * np.arctan(w * tau / 2.0) + w * tau


def second_order_error(w, tau):
    """Phase error of ``(1 - x/2 + x^2/12)/(1 + x/2 + x^2/12)`` at ``x = j w tau`` (rad).

    The denominator at ``s = jw`` is ``1 - (w tau)^2/12 + j w tau/2``; its
    imaginary part is positive for ``w > 0``, so ``atan2`` gives its
    continuous argument in ``(0, pi)``.
    """
    x = w * tau
    return -2.0 * np.arctan2(x / 2.0, 1.0 - x**2 / 12.0) + x


def exact_pade_error(tau, order, w):
    """Phase error of the Padé approximant from its poles, continuous in ``w`` (rad).

    ``P = D(-s)/D(s)`` with every root ``p`` of ``D`` in the left half plane,
    so ``arg P(jw) = -2 sum arg(jw - p)``, each term ``atan((w - Im p)/(-Re p))``
    (continuous, no unwrapping); the conjugate pairs cancel at ``w = 0``.
    """
    poles = np.roots(np.asarray(ct.pade(tau, order)[1], float))
    assert np.all(poles.real < 0)
    w = np.atleast_1d(np.asarray(w, float))
    phase = -2.0 * np.sum(np.arctan((w[:, None] - poles.imag) / (-poles.real)), axis=1)
    return phase + w * tau


# --------------------------------------------------------------------------- Padé
def test_first_order_pade_is_the_textbook_formula():
    P = pade(TAU, 1)
    assert isinstance(P, ct.TransferFunction)
    assert P.isctime()
    num = np.asarray(P.num[0][0], float)
    den = np.asarray(P.den[0][0], float)
    # (1 - s tau/2) / (1 + s tau/2), normalized so the constant terms are 1.
    np.testing.assert_allclose(num / den[-1], [-TAU / 2, 1.0], rtol=1e-12)
    np.testing.assert_allclose(den / den[-1], [TAU / 2, 1.0], rtol=1e-12)
    for w in FREQUENCIES:
        s = 1j * w
        assert complex(P(s)) == pytest.approx((1 - s * TAU / 2) / (1 + s * TAU / 2), rel=1e-12)


def test_second_order_pade_is_the_textbook_formula():
    P = pade(TAU, 2)
    for w in FREQUENCIES:
        x = 1j * w * TAU
        assert complex(P(1j * w)) == pytest.approx(
            (1 - x / 2 + x**2 / 12) / (1 + x / 2 + x**2 / 12), rel=1e-10
        )


@pytest.mark.parametrize("order", [1, 2, 3, 4, 6])
def test_pade_is_all_pass_with_unit_dc_gain(order):
    P = pade(TAU, order)
    magnitude = np.abs(np.asarray(P(1j * FREQUENCIES), complex).ravel())
    np.testing.assert_allclose(magnitude, 1.0, rtol=1e-10)
    assert complex(P(0)) == pytest.approx(1.0, rel=1e-12)
    assert np.all(np.real(P.poles()) < 0)  # stable, and the zeros are their mirror images
    np.testing.assert_allclose(np.sort_complex(P.zeros()), np.sort_complex(-P.poles()), rtol=1e-8)


def test_pade_rejects_bad_arguments():
    with pytest.raises(ValueError, match="non-negative"):
        pade(-0.01, 1)
    with pytest.raises(ValueError, match="order"):
        pade(TAU, 0)


# --------------------------------------------------------------------------- phase error
def test_first_order_phase_error_closed_form():
    w = np.linspace(0.0, 200.0, 401)
    np.testing.assert_allclose(
        pade_phase_error(TAU, 1, w), first_order_error(w, TAU), rtol=0, atol=1e-12
    )
    # Positive (the approximant lags less than the delay) and increasing.
    assert np.all(np.diff(pade_phase_error(TAU, 1, w)) > 0)


@pytest.mark.parametrize("order", [2, 3, 6])
def test_phase_error_on_a_dense_grid_from_zero(order):
    w = np.linspace(0.0, 400.0, 4001)
    expected = exact_pade_error(TAU, order, w)
    np.testing.assert_allclose(pade_phase_error(TAU, order, w), expected, rtol=0, atol=1e-9)
    if order == 2:
        np.testing.assert_allclose(expected, second_order_error(w, TAU), rtol=0, atol=1e-12)


@pytest.mark.parametrize("order, w", [(2, 200.0), (6, 100.0)])
def test_phase_error_at_a_single_high_frequency(order, w):
    # Order 2 at 200 rad/s: 13 - 2 atan2(6.5, 1 - 169/12) = 7.639 rad; the code returns 13.92 (= +
    # 2 pi).
    expected = exact_pade_error(TAU, order, [w])
    np.testing.assert_allclose(pade_phase_error(TAU, order, [w]), expected, rtol=0, atol=1e-9)


def test_report_pade_validity_is_one_over_the_delay():
    # The report: the Padé approximation of the 0.065 s delay is "valid up to 15.38 rad/s" =
    # 1/0.065.
    published = get("limits.pade_validity").value
    assert 1.0 / TAU == pytest.approx(15.3846, abs=1e-4)
    assert abs(published - 1.0 / TAU) < 0.005  # 15.38 is 1/0.065 rounded to two decimals
    # There w tau = 1, and the first-order error is 1 - 2 atan(1/2) = 0.07270 rad = 4.1657 degrees.
    error = float(pade_phase_error(TAU, 1, [1.0 / TAU])[0])
    assert error == pytest.approx(1.0 - 2.0 * np.arctan(0.5), rel=1e-12)
    assert np.rad2deg(error) == pytest.approx(4.1657, abs=1e-4)
    # So 15.38 rad/s is inside the 5-degree validity band, and is the 4.1657-degree one.
    assert pade_validity_frequency(TAU, 1, 5.0) > published
    assert pade_validity_frequency(TAU, 1, np.rad2deg(error)) == pytest.approx(1.0 / TAU, rel=1e-6)


# --------------------------------------------------------------------------- validity frequency
@pytest.mark.parametrize("tolerance_deg", [1.0, 5.0, 10.0])
@pytest.mark.parametrize("tau", [TAU, 0.01])
def test_first_order_validity_frequency_solves_the_closed_form(tau, tolerance_deg):
    tolerance = np.deg2rad(tolerance_deg)
    # 2 atan(w tau/2) - w tau = -tolerance, solved independently.
    expected = brentq(
        lambda w: 2 * np.arctan(w * tau / 2) - w * tau + tolerance,
        1e-6 / tau,
        1e3 / tau,
        xtol=1e-14 / tau,
        rtol=1e-14,
    )
    assert pade_validity_frequency(tau, 1, tolerance_deg) == pytest.approx(expected, rel=1e-6)


def test_second_order_validity_frequency_solves_the_closed_form():
    tolerance = np.deg2rad(5.0)
    expected = brentq(
        lambda w: second_order_error(w, TAU) - tolerance, 1.0, 1e4 / TAU, xtol=1e-12, rtol=1e-14
    )
    assert pade_validity_frequency(TAU, 2, 5.0) == pytest.approx(expected, rel=1e-6)


def test_report_design_delay_validity_at_5_degrees():
    # x - 2 atan(x/2) = x^3/12 - x^5/80 + x^7/448 - ... = 5 deg = 0.0872665 rad
    # has the root x = w tau = 1.06898, so w = 16.446 rad/s.
    assert pade_validity_frequency(TAU, 1, 5.0) == pytest.approx(16.4459, abs=1e-3)


def test_higher_orders_are_valid_to_higher_frequencies():
    frequencies = [pade_validity_frequency(TAU, n, 5.0) for n in (1, 2, 3, 4, 6)]
    assert np.all(np.diff(frequencies) > 0)
    # And each is where the exact phase error of that order reaches 5 degrees.
    for n, w in zip((1, 2, 3, 4, 6), frequencies, strict=False):
        assert exact_pade_error(TAU, n, [w])[0] == pytest.approx(np.deg2rad(5.0), rel=1e-6)
        assert exact_pade_error(TAU, n, [0.99 * w])[0] < np.deg2rad(5.0)


def test_no_delay_is_valid_everywhere():
    assert pade_validity_frequency(0.0, 1) == float("inf")


# --------------------------------------------------------------------------- budget and samples
def test_crossover_limit_report_value():
    # (pi/6) / 0.065 = 0.5235988 / 0.065 = 8.0554 rad/s (the report rounds to 8).
    assert crossover_limit(0.065, 30.0) == pytest.approx(8.0554, abs=1e-4)
    assert crossover_limit(0.065, 30.0) == pytest.approx((np.pi / 6) / 0.065, rel=1e-14)
    assert crossover_limit(0.065) == crossover_limit(0.065, 30.0)
    assert crossover_limit(0.1, 45.0) == pytest.approx((np.pi / 4) / 0.1, rel=1e-14)
    # At that frequency the delay's phase -w tau is exactly the budget.
    assert np.rad2deg(crossover_limit(0.065, 30.0) * 0.065) == pytest.approx(30.0, rel=1e-12)


@pytest.mark.parametrize("delay", [0.0, -0.01])
def test_crossover_limit_needs_a_positive_delay(delay):
    with pytest.raises(ValueError, match="positive"):
        crossover_limit(delay, 30.0)


def test_design_delay_adds_half_a_sample():
    assert design_delay(0.06, 0.01) == pytest.approx(0.065, abs=1e-15)
    assert design_delay(0.0, 0.02) == pytest.approx(0.01, abs=1e-15)


@pytest.mark.parametrize("delay, expected", [(0.06, 6), (0.0, 0), (0.01, 1), (0.07, 7), (0.03, 3)])
def test_delay_samples_whole_multiples(delay, expected):
    n = delay_samples(delay, 0.01)
    assert n == expected
    assert isinstance(n, int)


@pytest.mark.parametrize("delay", [0.065, 0.0649, 0.005])
def test_delay_samples_rejects_fractions_of_a_sample(delay):
    with pytest.raises(ValueError, match="whole number"):
        delay_samples(delay, 0.01)


# --------------------------------------------------------------------------- delayed step
# responses A full plant that is not the report's: K, gamma, p, omega_n, zeta.
K, GAMMA, P, WN, ZETA = -0.7, 150.0, -12.0, np.sqrt(60.0), 0.3 / (2 * np.sqrt(60.0))
SERVO = critically_damped_servo_tf(GAMMA, P)
PLANT = full_plant_tf(K, GAMMA, P, WN, ZETA)


@pytest.mark.parametrize(
    "system",
    [SERVO, PLANT, servo_tf(50.0, 2.0, 40.0)],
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
    plant = PLANT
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


def test_delayed_step_response_equals_the_sample_by_sample_recursion():
    # The block-of-powers propagation against the plain recursion x_{k+1} = Φ x_k + Γ over
    # 700 samples of a third-order plant, with Γ from A^-1 (e^{Ah} - I) B rather than the
    # augmented exponential: measured 2.8e-15 absolute, 6.5e-14 of the peak.
    system = ct.ss(ct.tf([209.4], [1, 14.7, 62.5, 900]))
    t = np.arange(0.0, 7.0, 0.01)
    y = delayed_step_response(system, t, step_time=1.0, amplitude=0.1, delay=0.0337)
    A, B = np.asarray(system.A), np.asarray(system.B)[:, 0]
    C = np.asarray(system.C)[0]
    phi = scipy.linalg.expm(A * 0.01)
    gamma = np.linalg.solve(A, (phi - np.eye(3)) @ B)
    first = int(np.argmax(t >= 1.0337))
    offset = t[first] - 1.0337
    state = np.linalg.solve(A, (scipy.linalg.expm(A * offset) - np.eye(3)) @ B)
    expected = np.zeros_like(t)
    for k in range(first, t.size):
        expected[k] = 0.1 * (C @ state)
        state = phi @ state + gamma
    assert np.max(np.abs(y - expected)) < 2e-13 * np.max(np.abs(expected))
