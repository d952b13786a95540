"""AR(2) estimators (:mod:`pendulab.identification.autoregressive`): exact on noise-free damped
cosines, biased by white noise as the report's least squares is, less so with instrumental
variables.
"""

from __future__ import annotations

import numpy as np
import pytest
from helpers import NOISE_SD, pendulum_recording

from pendulab.identification import (
    ar2_instrumental_variables,
    ar2_least_squares,
    ar_discrete_poles,
    discrete_to_continuous_poles,
)
from pendulab.second_order import second_order_poles
from pendulab.servo_pendulum import identify_pendulum


def natural_frequency_and_damping(poles):
    """omega_n = sqrt(p1 p2), zeta = -(p1 + p2) / (2 omega_n): valid for complex or real pairs."""
    p1, p2 = np.asarray(poles, complex)
    wn = float(np.sqrt(np.real(p1 * p2)))
    return wn, float(-np.real(p1 + p2) / (2 * wn))


def ar_estimate(theta, sample_time, estimator):
    return natural_frequency_and_damping(
        discrete_to_continuous_poles(ar_discrete_poles(estimator(theta)), sample_time)
    )


@pytest.mark.parametrize("wn, zeta, angle", [(7.9, 0.01, 0.1), (3.0, 0.005, 0.2)])
def test_ar_least_squares_is_badly_biased_by_white_noise(wn, zeta, angle):
    ts = 0.01
    recording = pendulum_recording(wn, zeta, ts, angle=angle, noise=NOISE_SD, seed=21)
    theta = recording["theta"]
    wn_ols, zeta_ols = ar_estimate(theta, ts, ar2_least_squares)
    assert abs(wn_ols / wn - 1) > 0.20
    assert zeta_ols > 2 * zeta
    # identify_pendulum keeps the report's AR(2) numbers beside the unbiased fit.
    result = identify_pendulum(recording)
    np.testing.assert_allclose(result.ar_coefficients, ar2_least_squares(theta), rtol=1e-12)
    wn_report, _ = natural_frequency_and_damping(result.ar_continuous_poles)
    assert wn_report == pytest.approx(wn_ols, rel=1e-9)
    assert abs(result.natural_frequency / wn - 1) < 0.005
    # Instrumental variables are much less biased than ordinary least squares.
    wn_iv, zeta_iv = ar_estimate(theta, ts, ar2_instrumental_variables)
    assert abs(wn_iv - wn) < abs(wn_ols - wn) / 2
    assert abs(zeta_iv - zeta) < abs(zeta_ols - zeta)


@pytest.mark.parametrize(
    "wn, zeta, ts", [(5.0, 0.05, 0.02), (12.0, 0.01, 0.005), (3.0, 0.005, 0.01)]
)
def test_ar_without_noise_recovers_exact_poles(wn, zeta, ts):
    # Tiny swing: sin(theta) = theta to ~1e-7; the integrator is accurate to ~1e-10.
    recording = pendulum_recording(wn, zeta, ts, angle=1e-3, noise=0.0, duration=10.0)
    poles = discrete_to_continuous_poles(
        ar_discrete_poles(ar2_least_squares(recording["theta"])), ts
    )
    truth = second_order_poles(wn, zeta)
    truth = truth[np.argsort(-truth.imag)]
    np.testing.assert_allclose(poles, truth, rtol=0, atol=1e-5 * wn)
    # The exact discrete poles are exp(p Ts) (zero-order hold of a free response).
    np.testing.assert_allclose(
        ar_discrete_poles(ar2_least_squares(recording["theta"])), np.exp(truth * ts), atol=1e-7
    )


@pytest.mark.parametrize(
    "sigma, wd, ts", [(0.18, 7.87, 0.01), (0.5, 20.0, 0.002), (0.02, 3.0, 0.05)]
)
def test_ar2_is_exact_on_a_sampled_damped_cosine(sigma, wd, ts):
    t = np.arange(3000) * ts
    x = np.exp(-sigma * t) * np.cos(wd * t)
    c1_true = 2 * np.exp(-sigma * ts) * np.cos(wd * ts)
    c2_true = -np.exp(-2 * sigma * ts)
    for estimator in (ar2_least_squares, ar2_instrumental_variables):
        c1, c2 = estimator(x)
        assert c1 == pytest.approx(c1_true, abs=1e-9)
        assert c2 == pytest.approx(c2_true, abs=1e-9)
    z = ar_discrete_poles([c1_true, c2_true])
    assert z[0].imag > 0 > z[1].imag
    np.testing.assert_allclose(z[0], np.exp(complex(-sigma, wd) * ts), rtol=1e-12)
    s = discrete_to_continuous_poles(z, ts)
    np.testing.assert_allclose(s, [complex(-sigma, wd), complex(-sigma, -wd)], rtol=1e-9)


def test_ar2_instrumental_variables_rejects_bad_lag():
    with pytest.raises(ValueError):
        ar2_instrumental_variables(np.cos(np.arange(100) * 0.1), lag=0)
