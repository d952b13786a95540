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
