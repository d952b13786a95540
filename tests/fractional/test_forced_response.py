"""Exact zero-order-hold forced responses against independent routes."""

from __future__ import annotations

import control as ct
import numpy as np
import pytest

from pendulab.fractional.forced_response import zoh_forced_response
from pendulab.fractional.transfer_function import FractionalTF

T = np.linspace(0, 8, 8001)  # h = 1e-3 s
HALF = FractionalTF([(1, 0)], [(1, 0.5), (1, 0)])  # 1/(s^0.5 + 1)


def test_unit_step_input_is_the_step_response():
    response = HALF.forced_response(T, np.ones_like(T))
    assert isinstance(response, ct.TimeResponseData)
    np.testing.assert_array_equal(response.inputs, np.ones_like(T))
    # measured 7.8e-16 (FFT rounding)
    np.testing.assert_allclose(response.outputs, HALF.step_response(T).outputs, rtol=0, atol=1e-14)


@pytest.mark.parametrize(
    ("system", "tol"),
    [
        (ct.tf([1], [1, 3, 2]), 6e-11),  # measured 1.7e-11
        (ct.tf([1, 3], [1, 0.4, 1]), 3e-10),  # measured 9.8e-11
        (ct.tf([2, 1, 3], [1, 0.4, 1]), 3e-10),  # biproper (feedthrough 2); measured 1.0e-10
    ],
)
def test_integer_order_matches_zoh_discretization(system, tol):
    # Independent route: python-control's exact ZOH discretization (matrix exponential),
    # simulated by recursion, is exact at the samples for a held input.
    # ct.tf([1], [1, 2, 1]) is not used: its double root in λ = s is refused by step_response.
    h = T[1] - T[0]
    U = np.sin(2 * T) + 0.3 * np.cos(7 * T)
    y = FractionalTF.from_lti(system).forced_response(T, U).outputs
    expected = ct.forced_response(ct.sample_system(system, h, "zoh"), T, U).outputs
    assert np.max(np.abs(y - expected)) < tol


def test_coarse_grid_is_exact_at_the_samples_not_a_quadrature():
    # h = 0.5 s: the held input is reproduced exactly at the samples. Measured 3.1e-15.
    system = ct.tf([1], [1, 3, 2])
    t = np.arange(0, 20.5, 0.5)
    U = np.where(np.arange(t.size) % 4 < 2, 1.0, -0.5)
    y = FractionalTF.from_lti(system).forced_response(t, U).outputs
    expected = ct.forced_response(ct.sample_system(system, 0.5, "zoh"), t, U).outputs
    np.testing.assert_allclose(y, expected, rtol=0, atol=1e-14)
    # the continuous-time simulation interpolates U linearly (not a hold): measured 0.092 off
    linear = ct.forced_response(system, t, U).outputs
    assert np.max(np.abs(linear - expected)) > 0.05


def test_fractional_delayed_step_is_the_shifted_step_response():
    k = 37
    U = (np.arange(T.size) >= k).astype(float)
    y = HALF.forced_response(T, U).outputs
    step = HALF.step_response(T).outputs
    # measured 6.7e-16 after the delay, 2.8e-16 before it (FFT rounding)
    np.testing.assert_allclose(y[k:], step[:-k], rtol=0, atol=3e-15)
    np.testing.assert_allclose(y[:k], 0.0, rtol=0, atol=1e-15)


def test_fractional_pulse_is_step_minus_delayed_step():
    # a held pulse of width m samples: y = s(t) - s(t - m h), by linearity and time invariance
    m = 250
    U = (np.arange(T.size) < m).astype(float)
    y = HALF.forced_response(T, U).outputs
    step = HALF.step_response(T).outputs
    expected = step.copy()
    expected[m:] -= step[:-m]
    # measured 1.0e-15
    np.testing.assert_allclose(y, expected, rtol=0, atol=3e-15)


def test_fft_agrees_with_direct_convolution():
    rng = np.random.default_rng(9)
    U = rng.standard_normal(T.size)
    step = HALF.step_response(T).outputs
    fft = zoh_forced_response(step, U)
    direct = zoh_forced_response(step, U, method="direct")
    # measured 2.0e-13 absolute on max|y| = 0.17 over 8001 samples (issue: 1e-12)
    assert np.max(np.abs(fft - direct)) < 1e-12


@pytest.mark.parametrize(
    ("T_bad", "U_bad", "match"),
    [
        (np.linspace(0, 1, 11), np.ones(10), "shaped like T"),
        (np.linspace(0, 1, 11), np.r_[np.ones(10), np.nan], "finite"),
        (np.linspace(1, 2, 11), np.ones(11), "starting at 0"),
        (np.r_[0.0, 0.1, 0.3, 0.4], np.ones(4), "uniform"),
        (np.linspace(0, 1, 11)[:, None], np.ones((11, 1)), "1-D"),
    ],
)
def test_bad_input_raises(T_bad, U_bad, match):
    with pytest.raises(ValueError, match=match):
        HALF.forced_response(T_bad, U_bad)


def test_bad_hold_and_method_raise():
    with pytest.raises(ValueError, match="hold"):
        HALF.forced_response(T, np.ones_like(T), hold="foh")
    with pytest.raises(ValueError, match="method"):
        zoh_forced_response(np.ones(3), np.ones(3), method="sum")
    with pytest.raises(ValueError, match="not finite"):
        zoh_forced_response(np.array([0.0, np.inf]), np.ones(2))


def test_direct_convolution_keeps_an_unstable_response_accurate():
    # 1/(s - 1) on [0, 20] s grows like e^t: FFT rounding (about 1e-7 absolute at the start,
    # measured) scales with the largest value; direct convolution matches python-control's ZOH
    # discretization to 2e-13 relative (measured), bound 6e-13.
    h = 0.01
    T = np.arange(0.0, 20.0 + h / 2, h)
    U = np.sin(T)
    G = FractionalTF.from_lti(ct.tf([1.0], [1.0, -1.0]))
    direct = G.forced_response(T, U, method="direct").outputs
    reference = ct.forced_response(ct.sample_system(ct.tf([1.0], [1.0, -1.0]), h, "zoh"), T, U)
    expected = np.asarray(reference.outputs)
    inside = np.abs(expected) > 1e-6
    assert np.max(np.abs(direct[inside] - expected[inside]) / np.abs(expected[inside])) < 6e-13
