"""The settling-time rule on a settling time read from the start of the recording
(:func:`pendulab.identification.step_response.rule_pole_after_dead_time`), the hypothesis of
chapter 2 that explains the lab report's printed servo pole.

Servo steps come from known critically damped truths with white potentiometer noise of
0.1 degree (``NOISE_SD``); each accuracy tolerance is about three times the largest error
measured, stated next to it.
"""

from __future__ import annotations

import numpy as np
import pytest
from helpers import servo_recording

from pendulab import published
from pendulab.identification import fit_critically_damped_step, fit_settling_time_rule
from pendulab.identification.step_response import rule_pole_after_dead_time
from pendulab.second_order import CRITICAL_SETTLING_CONSTANT


def test_the_hypothesis_gives_the_published_pole_from_the_published_settling_time():
    settling = published.get("servo.settling_time").value  # 1.3025 s
    pole = rule_pole_after_dead_time(settling, 1.0, 0.03)
    assert pole == pytest.approx(published.get("servo.pole").value, abs=5e-5)


def test_without_the_step_and_the_dead_time_the_rule_misses_the_published_pole():
    settling = published.get("servo.settling_time").value
    assert -4.0 / settling == pytest.approx(-3.071, abs=1e-3)
    assert rule_pole_after_dead_time(settling, 1.0, 0.0) == pytest.approx(-13.22, abs=0.01)


def test_rule_constant_is_used():
    assert rule_pole_after_dead_time(1.5, 1.0, 0.1, rule_constant=2.0) == pytest.approx(-5.0)


@pytest.mark.parametrize("start", [1.0, 1.02])
def test_settling_before_the_dead_time_has_elapsed_is_refused(start):
    with pytest.raises(ValueError, match="not after the step"):
        rule_pole_after_dead_time(start, 1.0, 0.03)


@pytest.mark.parametrize(
    ("pole", "delay", "sample_time"), [(-14.68, 0.047, 0.01), (-9.0, 0.02, 0.005)]
)
def test_on_a_double_pole_only_the_exact_constant_recovers_the_pole(pole, delay, sample_time):
    recording = servo_recording(pole, 1.0, delay, sample_time, np.pi / 6, seed=3)
    settling = fit_settling_time_rule(recording, "phi")
    critical = fit_critically_damped_step(recording, "phi")
    start = 1.0 + settling.settling_time  # the step is at 1 s, the recording starts at 0
    exact = rule_pole_after_dead_time(start, 1.0, critical.delay, CRITICAL_SETTLING_CONSTANT)
    # Measured 6.1 % and 2.4 %: the settling time is read on the sample grid, after a median.
    assert exact == pytest.approx(pole, rel=0.18)
    rule = rule_pole_after_dead_time(start, 1.0, critical.delay)
    # The report's constant 4 is the underdamped envelope's: 31 % too slow for a double pole.
    assert rule / exact == pytest.approx(4.0 / CRITICAL_SETTLING_CONSTANT, rel=1e-12)
    assert rule == pytest.approx(pole * 4.0 / CRITICAL_SETTLING_CONSTANT, rel=0.18)
