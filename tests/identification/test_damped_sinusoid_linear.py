"""The damped-sinusoid fit's linear model (``fit_damped_sinusoid(..., amplitude_law=False)``).

The linear model ``exp(-sigma tau)(a cos wd tau + b sin wd tau) + c`` has a constant frequency:
on a large swing it fits the swing's average frequency, which lies between the frequencies of
the largest and smallest recorded swings (``omega_n`` over the exact period ratio), below
``omega_n``. Measured on 5 s, 1 kHz free responses of a viscous pendulum (omega_n = 10.9 rad/s,
zeta = 0.01, 0.1 degree of white noise): released at 45 and 60 degrees the linear fit is 2.4 %
and 4.1 % low (35 of its own standard deviations), the amplitude-law fit 1.7e-6 and 1.8e-5.
Whole file: ~0.5 s.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from helpers import pendulum_recording

from pendulab.identification.damped_sinusoid import (
    LINEAR_MODEL,
    MODEL,
    _linear_jacobian,
    _linear_model,
    fit_damped_sinusoid,
)
from pendulab.servo_pendulum.models import pendulum_period_ratio
from pendulab.signals import peak_envelope

SIGMA, WD, A, B, C = 0.08, 9.3, 0.25, -0.1, 0.03


@pytest.fixture(scope="module")
def noiseless():
    """A linear damped sinusoid, 8 s at 500 Hz, starting at t = 1.3 s, and its linear fit."""
    t = np.arange(0.0, 8.0, 0.002) + 1.3
    x = _linear_model(t - t[0], SIGMA, WD, A, B, C)
    return t, x, fit_damped_sinusoid(t, x, amplitude_law=False)


def test_the_linear_fit_recovers_a_linear_damped_sinusoid_exactly(noiseless):
    # Measured: every parameter to 1.4e-17 (roundoff: the curve is the model, the start
    # guess is close); 1e-12 leaves room for Levenberg-Marquardt stopping one step earlier.
    t, _, fit = noiseless
    assert fit.model == LINEAR_MODEL == "linear"
    assert fit.t0 == t[0]
    for name, truth in [
        ("decay_rate", SIGMA),
        ("damped_frequency", WD),
        ("amplitude_cos", A),
        ("amplitude_sin", B),
        ("offset", C),
    ]:
        assert getattr(fit, name) == pytest.approx(truth, abs=1e-12), name
    assert fit.natural_frequency == pytest.approx(np.hypot(SIGMA, WD), abs=1e-12)
    assert fit.damping_ratio == pytest.approx(SIGMA / np.hypot(SIGMA, WD), abs=1e-12)
    assert fit.residual_std < 1e-12
    assert fit.to_dict()["model"] == "linear"


def test_evaluate_of_a_linear_fit_is_the_linear_curve(noiseless):
    # Measured 5.6e-17 rad (roundoff on a 0.3 rad signal). The same parameters read as the
    # amplitude-law model bend the frequency: 0.027 rad apart within the record.
    t, x, fit = noiseless
    np.testing.assert_allclose(fit.evaluate(t), x, rtol=0, atol=1e-15)
    as_pendulum = replace(fit, model=MODEL)
    assert np.max(np.abs(as_pendulum.evaluate(t) - x)) > 0.01


def test_the_linear_jacobian_is_central_differences():
    # Measured at most 3.6e-10 of each column's largest value (differencing error).
    tau = np.arange(0.0, 5.0, 0.01)
    p = np.array([SIGMA, WD, A, B, C])
    jacobian = _linear_jacobian(tau, p)
    assert jacobian.shape == (len(tau), 5)
    for i in range(5):
        d = 1e-6 * max(1.0, abs(p[i]))
        plus, minus = p.copy(), p.copy()
        plus[i] += d
        minus[i] -= d
        difference = (_linear_model(tau, *plus) - _linear_model(tau, *minus)) / (2 * d)
        scale = np.abs(jacobian[:, i]).max()
        np.testing.assert_allclose(difference, jacobian[:, i], rtol=0, atol=1e-9 * scale)


@pytest.mark.parametrize(
    "degrees, amplitude_law_error",
    # measured 1.7e-6 at 45 deg and 1.8e-5 at 60 deg (relative); tolerances 3x
    [(45.0, 5e-6), (60.0, 5.5e-5)],
)
def test_on_large_swings_the_linear_model_is_biased_low(degrees, amplitude_law_error):
    wn = 10.9
    recording = pendulum_recording(wn, 0.01, 1e-3, angle=np.deg2rad(degrees), duration=5.0)
    t, theta = recording.t, recording["theta"]
    linear = fit_damped_sinusoid(t, theta, amplitude_law=False)
    law = fit_damped_sinusoid(t, theta)
    assert linear.model == "linear" and law.model == MODEL
    # The average swing frequency: between those of the largest and smallest recorded swings
    # (measured 10.64 in [10.51, 10.75] at 45 deg, 10.45 in [10.21, 10.65] at 60 deg)...
    _, peaks = peak_envelope(t, theta)
    assert (
        wn / pendulum_period_ratio(peaks.max())
        < linear.natural_frequency
        < wn / pendulum_period_ratio(peaks.min())
    )
    # ...so biased low, by tens of its own standard deviations (measured 35)...
    assert linear.natural_frequency < wn - 10 * linear.natural_frequency_std
    # ...where the amplitude law recovers omega_n.
    assert law.natural_frequency == pytest.approx(wn, rel=amplitude_law_error)
