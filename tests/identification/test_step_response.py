"""Two-pole step fits (:mod:`pendulab.identification.step_response`) on servo steps of known
truths.

The truths differ from the report's rig. Sensor noise is white with a standard deviation of
0.1 degree (``NOISE_SD``) unless stated otherwise. Each accuracy tolerance is about three
times the largest error measured over the cases of its test, stated next to it.
"""

from __future__ import annotations

import control as ct
import numpy as np
import pytest
from helpers import NOISE_SD, servo_recording
from scipy.optimize import brentq

from pendulab.data import Recording
from pendulab.identification import (
    fit_critically_damped_step,
    fit_settling_time_rule,
    fit_two_pole_step,
)

#: Root of (1 + x) e^{-x} = 0.02, found here independently of the package.
SETTLING_X = brentq(lambda x: (1 + x) * np.exp(-x) - 0.02, 1.0, 20.0, xtol=1e-14)

SERVO_CASES = [
    # pole (rad/s), DC gain, dead time (s), Ts (s)
    (-10.0, 0.95, 0.035, 0.005),
    (-20.0, 1.2, 0.012, 0.02),
    (-8.0, 1.0, 0.08, 0.01),
]
COMMANDS = [np.pi / 6, -np.pi / 9]


@pytest.mark.parametrize("pole, dc, delay, ts", SERVO_CASES)
@pytest.mark.parametrize("command", COMMANDS, ids=["plus_pi_6", "minus_pi_9"])
def test_critically_damped_step_fit(pole, dc, delay, ts, command):
    recording = servo_recording(pole, dc, delay, ts, command, noise=NOISE_SD, seed=31)
    fit = fit_critically_damped_step(recording)
    assert fit.pole == pytest.approx(pole, rel=0.009)  # measured 0.29 % over 3 truths x 2 steps
    assert fit.dc_gain == pytest.approx(dc, rel=0.003)  # measured 0.092 %
    assert abs(fit.delay - delay) <= 0.2 * ts  # measured 0.069 Ts
    # The residual is the sensor noise.
    assert fit.rms_error == pytest.approx(NOISE_SD, rel=0.26)  # measured 8.7 %


def test_step_from_a_non_zero_level():
    # A linear servo holding u0 sits at phi = dc u0; a step of size c from there moves like a step
    # from 0.
    pole, dc, delay, ts, u0, c = -14.0, 1.1, 0.04, 0.01, 0.3, -np.pi / 6
    base = servo_recording(pole, dc, delay, ts, c, seed=33)
    shifted = Recording.from_arrays(
        "shifted", kind="servo", t=base.t, u=base["u"] + u0, phi=base["phi"] + dc * u0
    )
    fit = fit_critically_damped_step(shifted)
    assert fit.pole == pytest.approx(pole, rel=0.009)  # measured 0.30 %
    assert fit.dc_gain == pytest.approx(dc, rel=6e-4)  # measured 0.019 %
    assert abs(fit.delay - delay) <= 0.06 * ts  # measured 0.018 Ts


def test_critically_damped_step_fit_with_negative_gain():
    # A reversed potentiometer: the critically damped fit allows a negative DC gain.
    recording = servo_recording(-12.0, -0.9, 0.03, 0.01, 0.4, seed=32)
    fit = fit_critically_damped_step(recording)
    assert fit.pole == pytest.approx(-12.0, rel=0.006)  # measured 0.20 %
    assert fit.dc_gain == pytest.approx(-0.9, rel=1.2e-3)  # measured 0.040 %
    assert abs(fit.delay - 0.03) <= 1e-4  # measured 2.2e-5 s


def test_two_pole_fit_with_negative_gain():
    recording = servo_recording(-12.0, -0.9, 0.0, 0.01, 0.4, noise=0.0)
    fit = fit_two_pole_step(recording)
    assert fit.dc_gain == pytest.approx(-0.9, rel=1e-9)  # measured 6.7e-11 (noise-free)


def test_critical_fit_without_delay_estimation():
    recording = servo_recording(-12.0, 1.0, 0.0, 0.01, 0.5, noise=0.0)
    fit = fit_critically_damped_step(recording, estimate_delay=False)
    assert fit.delay == 0.0
    assert fit.pole == pytest.approx(-12.0, rel=1e-8)  # measured 1.1e-9 (noise-free)
    assert fit.dc_gain == pytest.approx(1.0, rel=1e-9)  # measured 6.7e-11


@pytest.mark.parametrize("pole, delay", [(-10.0, 0.035), (-8.0, 0.08), (-15.0, 0.05)])
def test_two_pole_fit_of_delayed_critical_response_is_underdamped(pole, delay):
    # The report's observation (§2.3.1): without a dead time the two-pole fit comes out complex.
    recording = servo_recording(pole, 1.0, delay, 0.01, np.pi / 6, seed=51)
    free = fit_two_pole_step(recording)
    p1, p2 = free.poles
    assert p1.imag > 0.5 * abs(p1.real)  # measured 0.60 to 0.79
    assert p2 == pytest.approx(np.conj(p1))
    assert free.damping_ratio < 1
    # The overshoot it reports is that of its own model's step response, simulated here.
    t = np.linspace(0.0, 20.0 / abs(p1.real), 20001)
    y = np.asarray(ct.step_response(free.model, T=t).outputs, float).ravel()
    simulated = 100 * (np.max(y) / free.dc_gain - 1)
    assert simulated > 0
    assert free.overshoot == pytest.approx(simulated, rel=1e-4, abs=1e-6)
    assert free.dc_gain == pytest.approx(1.0, rel=0.025)  # measured 0.82 % over 3 truths


def test_two_pole_fit_without_delay_recovers_the_double_pole():
    pole = -12.0
    recording = servo_recording(pole, 1.1, 0.0, 0.01, 0.5, noise=0.0)
    free = fit_two_pole_step(recording)
    # Noise-free: the double pole comes out real to numerical precision.
    for p in free.poles:
        assert abs(p.imag) <= 1e-6 * abs(pole)  # measured 0
        assert p.real == pytest.approx(pole, rel=5e-8)  # measured 1.4e-8
    assert free.beta == pytest.approx(-2 * pole, rel=5e-9)  # measured 1.1e-9
    assert free.alpha == pytest.approx(pole**2, rel=1e-8)  # measured 2.2e-9
    assert free.dc_gain == pytest.approx(1.1, rel=1e-9)  # measured 6.7e-11
    assert free.overshoot < 1e-6


def test_settling_time_rule_on_a_double_pole():
    pole, ts = -12.0, 0.01
    recording = servo_recording(pole, 1.0, 0.0, ts, 0.5, noise=0.0)
    rule = fit_settling_time_rule(recording)
    # The first sample inside the 2 % band for good: between x/omega and one sample later.
    assert SETTLING_X / -pole <= rule.settling_time <= SETTLING_X / -pole + ts + 1e-12
    # The report's -4/t_s underestimates |p| by the factor 4 / 5.834; 5.834 / t_s recovers it.
    assert rule.pole == pytest.approx(pole * 4 / SETTLING_X, rel=0.025)  # measured 0.78 %
    assert rule.pole_exact == pytest.approx(pole, rel=0.025)  # measured 0.78 %
    assert rule.dc_gain == pytest.approx(1.0, rel=1e-7)  # measured 2.1e-8
    # Another rule constant scales the pole, not the settling time.
    other = fit_settling_time_rule(recording, rule_constant=SETTLING_X)
    assert other.settling_time == rule.settling_time
    assert other.pole == pytest.approx(rule.pole_exact, rel=1e-12)


def test_dead_time_bound_is_a_parameter():
    """A 0.7 s dead time is found once ``max_delay`` allows it.

    The old fit had the search (starts at 0 to 0.15 s, upper bound 0.5 s)
    built in and stopped at 0.5 s on this recording. Measured with
    ``max_delay=1``: 0.70009 s (truth 0.7 s), pole -13.994 (truth -14).
    """
    recording = servo_recording(-14.0, 1.1, 0.7, 0.01, np.pi / 6, duration=4.0)
    default = fit_critically_damped_step(recording, "phi")
    assert default.delay == pytest.approx(0.5)  # at the default bound: the default is documented
    wide = fit_critically_damped_step(
        recording, "phi", delay_starts=np.linspace(0.0, 1.0, 11), max_delay=1.0
    )
    assert wide.delay == pytest.approx(0.7, abs=3 * 0.0009)
    assert wide.pole == pytest.approx(-14.0, rel=3 * 0.0004)
