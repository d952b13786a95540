"""The damped-sinusoid fit (:mod:`pendulab.identification.damped_sinusoid`) on a known curve.

Its reported uncertainty is tested in ``test_damped_sinusoid_uncertainty.py``.
"""

from __future__ import annotations

import numpy as np
import pytest

from pendulab.identification import fit_damped_sinusoid


def test_damped_sinusoid_fit_on_known_curve():
    t = 0.5 + np.arange(1500) * 0.01  # does not start at 0: the fit's time origin is t[0]
    # A small swing (1.2 mrad): the fit's pendulum corrections, a^2/16 on the frequency and
    # a^3/192 for the third harmonic, are below 1e-7 of the linear damped sinusoid.
    sigma, wd, a, b, c = 0.25, 6.0, 1.2e-3, -3e-4, 4e-5
    tau = t - t[0]
    x = np.exp(-sigma * tau) * (a * np.cos(wd * tau) + b * np.sin(wd * tau)) + c
    fit = fit_damped_sinusoid(t, x)
    assert fit.decay_rate == pytest.approx(sigma, rel=1e-6)
    assert fit.damped_frequency == pytest.approx(wd, rel=1e-7)
    assert fit.natural_frequency == pytest.approx(np.hypot(sigma, wd), rel=1e-7)
    assert fit.damping_ratio == pytest.approx(sigma / np.hypot(sigma, wd), rel=1e-6)
    assert (fit.amplitude_cos, fit.amplitude_sin, fit.offset) == pytest.approx((a, b, c), abs=1e-9)
    np.testing.assert_allclose(fit.evaluate(t), x, atol=1e-9)
    np.testing.assert_allclose(fit.poles, [complex(-sigma, wd), complex(-sigma, -wd)], rtol=1e-6)


@pytest.mark.parametrize(
    "params",
    [
        [0.12, 9.8, 0.4, -0.2, 0.01],  # the shipped pendulum's neighbourhood
        [0.02, 7.0, 1.5, 1.1, -0.3],  # a large swing: the amplitude terms matter
        [1e-12, 5.0, 0.05, 0.0, 0.0],  # sigma below the model's floor of 1e-9
    ],
)
def test_closed_form_jacobian_matches_central_differences(params):
    """The fit's Jacobian against central differences of the model itself (an independent
    route: no chain rule). Measured: at most 1.1e-8 of each column's largest entry, and 1.8e-7
    for d/dkappa, which is the differences' own truncation error; the tolerance is 3e-7 (1e-6
    for d/dkappa)."""
    from pendulab.identification.damped_sinusoid import _jacobian, _pendulum_model

    tau = np.linspace(0.0, 8.0, 2001)
    p = np.asarray(params, float)
    jacobian, d_kappa = _jacobian(tau, p)
    for j in range(4):
        if p[0] < 1e-9 and j == 0:
            continue  # at the floor the model is flat in sigma to one side: no derivative
        h = 1e-6 * max(abs(p[j]), 1e-3)
        step = np.zeros(5)
        step[j] = h
        difference = (_pendulum_model(tau, *(p + step)) - _pendulum_model(tau, *(p - step))) / (
            2 * h
        )
        scale = np.max(np.abs(difference))
        assert np.max(np.abs(jacobian[:, j] - difference)) <= 3e-7 * scale
    assert np.all(jacobian[:, 4] == 1.0)
    difference = (
        _pendulum_model(tau, *p, kappa=1 + 1e-4) - _pendulum_model(tau, *p, kappa=1 - 1e-4)
    ) / 2e-4
    assert np.max(np.abs(d_kappa - difference)) <= 1e-6 * np.max(np.abs(difference))
