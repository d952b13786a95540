"""The incremental encoder (:class:`pendulab.sensors.Encoder`): whole steps counted from the
angle it was powered up at."""

from __future__ import annotations

import numpy as np
import pytest

from pendulab.sensors import Encoder

STEP = np.deg2rad(0.09)  # 4000 steps per turn


def test_readings_are_whole_steps_below_the_angle():
    theta = np.linspace(-3.0, 3.0, 10_001)
    reading = Encoder(STEP, zero_angle=0.123).measure(theta)
    counts = reading / STEP
    np.testing.assert_allclose(counts, np.round(counts), atol=1e-9)
    # floor: the reading is at most one step below theta - zero, never above
    below = (theta - 0.123) - reading
    assert np.all(below >= -1e-12) and np.all(below < STEP + 1e-12)
    # over many angles the mean error is half a step (the rest reading's bias)
    assert np.mean(below) == pytest.approx(STEP / 2, rel=0.01)
    assert np.array_equal(np.unique(np.diff(np.unique(counts.round()))), [1.0])


def test_noise_is_drawn_from_the_generator():
    theta = np.zeros(2000)
    encoder = Encoder(STEP, noise=3 * STEP)
    first = encoder.measure(theta, np.random.default_rng(4))
    again = encoder.measure(theta, np.random.default_rng(4))
    np.testing.assert_array_equal(first, again)
    # floor of N(0, 3 steps) in steps: standard deviation ~ sqrt(9 + 1/12) steps
    assert np.std(first) / STEP == pytest.approx(np.sqrt(9 + 1 / 12), rel=0.1)
    with pytest.raises(ValueError, match="random generator"):
        encoder.measure(theta)


@pytest.mark.parametrize(
    "fields, message",
    [({"resolution": 0.0}, "resolution"), ({"resolution": 1e-3, "noise": -1}, "noise")],
)
def test_bad_encoders_raise(fields, message):
    with pytest.raises(ValueError, match=message):
        Encoder(**fields)
