"""Sensor models (:mod:`pendulab.sensors`): the vectorized IMU against its sample-by-sample
recursion, the complementary filter on exactly known motions, and the quantized potentiometer.
"""

from __future__ import annotations

import numpy as np
import pytest

from pendulab.sensors import Imu, ImuStream, Potentiometer

TS = 0.01


def motion(n=600, ts=TS):
    t = np.arange(n) * ts
    return (
        t,
        0.3 * np.exp(-0.2 * t) * np.cos(4.0 * t),
        -0.3 * np.exp(-0.2 * t) * (0.2 * np.cos(4.0 * t) + 4.0 * np.sin(4.0 * t)),
    )


def by_recursion(imu, theta, rate, ts, rng, initial_estimate=None):
    stream = imu.stream(ts, rng, initial_estimate)
    assert isinstance(stream, ImuStream)
    return np.array([stream.update(a, r) for a, r in zip(theta, rate, strict=True)])


@pytest.mark.parametrize("bias", [0.0, 0.03])
def test_measure_equals_the_stream_recursion(bias):
    # With only accelerometer noise both draw one normal per sample, in the same order. measure()
    # starts its filter from the first accelerometer angle; the stream is given that same start.
    _, theta, rate = motion()
    imu = Imu(accelerometer_noise=0.004, gyro_bias=bias, filter_coefficient=0.97)
    first_accelerometer = theta[0] + np.random.default_rng(9).normal(0.0, 0.004)
    vectorized = imu.measure(theta, rate, TS, np.random.default_rng(9))
    recursive = by_recursion(imu, theta, rate, TS, np.random.default_rng(9), first_accelerometer)
    np.testing.assert_allclose(vectorized, recursive, rtol=0, atol=1e-13)
    assert np.std(vectorized - theta) > 1e-4  # the noise is there


def test_measure_without_filter_is_the_angle_plus_white_noise():
    _, theta, rate = motion()
    imu = Imu(white_noise=0.002, complementary_filter=False)
    measured = imu.measure(theta, rate, TS, np.random.default_rng(3))
    expected = theta + np.random.default_rng(3).normal(0.0, 0.002, len(theta))
    np.testing.assert_allclose(measured, expected, rtol=0, atol=1e-15)
    np.testing.assert_allclose(
        by_recursion(imu, theta, rate, TS, np.random.default_rng(3)), expected, atol=1e-15
    )


def test_noiseless_filter_on_a_ramp():
    # theta = c t, rate = c: the gyro's Euler step is exact, so the error only decays, e[k] = a
    # e[k-1]. measure() starts from estimate[-1] = theta[0], so e[0] = a c Ts and e[k] = a^(k+1) c
    # Ts.
    a, c = 0.98, 0.7
    t = np.arange(500) * TS
    measured = Imu(filter_coefficient=a).measure(
        c * t + 0.1, np.full(t.size, c), TS, np.random.default_rng(0)
    )
    k = np.arange(t.size)
    np.testing.assert_allclose(measured - (c * t + 0.1), a ** (k + 1) * c * TS, rtol=0, atol=1e-12)
    # The stream starts from the first accelerometer angle itself: exact from the first sample.
    stream = by_recursion(Imu(filter_coefficient=a), c * t + 0.1, np.full(t.size, c), TS, None)
    np.testing.assert_allclose(stream, c * t + 0.1, rtol=0, atol=1e-12)


def test_noiseless_filter_tracks_an_oscillation():
    # The Euler step of the gyro errs by theta'' Ts^2 / 2 per sample; the filter accumulates
    # that over Ts / (1 - a) = 0.05 s at Ts = 1 ms: below 1 % of the swing.
    t, theta, rate = motion(n=6000, ts=0.001)
    measured = Imu().measure(theta, rate, 0.001, np.random.default_rng(0))
    assert np.max(np.abs(measured - theta)) < 0.01 * np.max(np.abs(theta))
    # Noise-free and without a draw: the generator is untouched.
    rng = np.random.default_rng(0)
    Imu().measure(theta, rate, 0.001, rng)
    assert rng.normal() == np.random.default_rng(0).normal()


def test_calibration_returns_the_accelerometer_then_filters_without_the_bias():
    imu = Imu(gyro_bias=0.05, calibration_samples=20)
    stream = imu.stream(TS, np.random.default_rng(0))
    readings = [stream.update(0.1, 0.0) for _ in range(60)]
    assert stream.bias_estimate == pytest.approx(0.05, rel=1e-12)
    # At rest at 0.1 rad: the accelerometer during calibration, then the bias-free filter.
    np.testing.assert_allclose(readings, 0.1, rtol=0, atol=1e-12)
    assert not stream.calibrating


def test_potentiometer_quantizes_to_multiples_of_its_resolution():
    resolution = np.deg2rad(300.0) / 1024
    phi = np.linspace(-0.6, 0.6, 1001)
    reading = Potentiometer(noise=0.0015, resolution=resolution).measure(
        phi, np.random.default_rng(1)
    )
    steps = reading / resolution
    np.testing.assert_allclose(steps, np.round(steps), rtol=0, atol=1e-9)
    assert len(np.unique(reading)) < len(phi)
    # Without noise the reading is the nearest level: within half a step.
    exact = Potentiometer(resolution=resolution).measure(phi, np.random.default_rng(1))
    assert np.max(np.abs(exact - phi)) <= resolution / 2 + 1e-15
    # Without resolution and noise it is the angle itself.
    np.testing.assert_array_equal(Potentiometer().measure(phi, np.random.default_rng(1)), phi)


@pytest.mark.parametrize(
    "fields, name",
    [
        ({"filter_coefficient": 1.0}, "filter_coefficient"),
        ({"filter_coefficient": -0.1}, "filter_coefficient"),
        ({"gyro_noise": -1e-3}, "gyro_noise"),
        ({"calibration_samples": -1}, "calibration_samples"),
    ],
)
def test_imu_rejects_bad_fields(fields, name):
    with pytest.raises(ValueError, match=name):
        Imu(**fields)
