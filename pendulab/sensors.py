"""Sensor models: an IMU angle from a complementary filter, a quantized potentiometer, an encoder.

One model of each sensor serves both the synthesis of recordings and the
closed-loop simulator, so that what the simulated controller sees is what the
recordings were made with. Noise is drawn from a caller's
:class:`numpy.random.Generator` (accelerometer first, then gyro, then the
final white noise), and only for noise levels above zero.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.signal import lfilter

__all__ = ["Imu", "ImuStream", "Potentiometer", "Encoder"]


def _noise(rng: np.random.Generator, std: float, size=None):
    """White noise of standard deviation ``std``, or exact zeros without a draw if ``std`` is 0."""
    if std > 0:
        return rng.normal(0.0, std, size)
    return 0.0 if size is None else np.zeros(size)


@dataclass(frozen=True)
class Imu:
    """An IMU whose angle estimate is a complementary filter of gyro and accelerometer.

    ``estimate[k] = a (estimate[k-1] + (gyro[k] - bias_estimate) Ts) + (1 - a) accel[k]``,
    with ``accel[k] = theta[k] + noise`` and ``gyro[k] = theta_dot[k] + gyro_bias + noise``.

    Attributes
    ----------
    accelerometer_noise : float
        Standard deviation of the accelerometer angle (rad).
    gyro_noise : float
        Standard deviation of the gyro rate (rad/s).
    gyro_bias : float
        Gyro bias (rad/s).
    filter_coefficient : float
        ``a`` of the complementary filter (dimensionless, 0 to 1).
    white_noise : float
        Standard deviation of white noise added to the final angle (rad).
    complementary_filter : bool
        If False, the angle is the true angle plus ``white_noise`` only: an
        idealized sensor.
    calibration_samples : int
        If positive, the first this many samples estimate the gyro bias as the
        mean gyro reading; meanwhile the accelerometer angle is returned, and
        the filter restarts from it when calibration ends (the report's
        start-up routine uses 100 samples).
    """

    accelerometer_noise: float = 0.0
    gyro_noise: float = 0.0
    gyro_bias: float = 0.0
    filter_coefficient: float = 0.98
    white_noise: float = 0.0
    complementary_filter: bool = True
    calibration_samples: int = 0

    def __post_init__(self):
        if not 0.0 <= self.filter_coefficient < 1.0:
            raise ValueError(
                f"filter_coefficient must be in [0, 1), got {self.filter_coefficient:g}"
            )
        for name in ("accelerometer_noise", "gyro_noise", "white_noise"):
            if getattr(self, name) < 0:
                raise ValueError(f"{name} must be >= 0, got {getattr(self, name):g}")
        if self.calibration_samples < 0:
            raise ValueError(f"calibration_samples must be >= 0, got {self.calibration_samples}")

    def measure(
        self,
        theta: np.ndarray,
        rate: np.ndarray,
        sample_time: float,
        rng: np.random.Generator,
    ) -> np.ndarray:
        """The angle estimate for a whole record at once (no calibration, bias not removed).

        The filter is the first-order recursion above, run by
        :func:`scipy.signal.lfilter` and started from the first accelerometer
        sample.

        Parameters
        ----------
        theta : array_like
            True angle at each sample (rad).
        rate : array_like
            True angular velocity at each sample (rad/s).
        sample_time : float
            Ts (s).
        rng : numpy.random.Generator
            Source of the noise.

        Returns
        -------
        numpy.ndarray
            The estimated angle at each sample (rad).
        """
        theta = np.asarray(theta, dtype=float)
        n = len(theta)
        if not self.complementary_filter:
            return theta + _noise(rng, self.white_noise, n)
        accelerometer = theta + _noise(rng, self.accelerometer_noise, n)
        gyro = np.asarray(rate, dtype=float) + self.gyro_bias + _noise(rng, self.gyro_noise, n)
        a = self.filter_coefficient
        drive = a * sample_time * gyro + (1.0 - a) * accelerometer
        estimate, _ = lfilter([1.0], [1.0, -a], drive, zi=[a * accelerometer[0]])
        return estimate + _noise(rng, self.white_noise, n)

    def stream(
        self, sample_time: float, rng: np.random.Generator, initial_estimate: float | None = None
    ) -> ImuStream:
        """A sample-by-sample estimator, for closed loops.

        Parameters
        ----------
        sample_time : float
            Ts (s).
        rng : numpy.random.Generator
            Source of the noise.
        initial_estimate : float, optional
            The filter's state before the first sample (rad); by default the
            filter starts from the first accelerometer angle.

        Returns
        -------
        ImuStream
            The estimator, before its first sample; each update returns the
            estimated angle (rad).
        """
        return ImuStream(self, sample_time, rng, initial_estimate)


class ImuStream:
    """The state of an :class:`Imu` running one sample at a time.

    A closed loop needs each estimate before the next state exists, so this
    recursion cannot be vectorized as :meth:`Imu.measure` is.

    Parameters
    ----------
    imu : Imu
        The sensor.
    sample_time : float
        Ts (s).
    rng : numpy.random.Generator
        Source of the noise.
    initial_estimate : float, optional
        The filter's state before the first sample (rad).
    """

    def __init__(
        self,
        imu: Imu,
        sample_time: float,
        rng: np.random.Generator,
        initial_estimate: float | None = None,
    ):
        self.imu = imu
        self.sample_time = float(sample_time)
        self.rng = rng
        self.estimate = initial_estimate
        self.bias_estimate = 0.0
        self._gyro_sum = 0.0
        self.samples = 0

    @property
    def calibrating(self) -> bool:
        """True while the start-up calibration of the gyro bias is still running."""
        return self.samples < self.imu.calibration_samples

    def update(self, theta: float, rate: float) -> float:
        """Measure one sample.

        Parameters
        ----------
        theta : float
            True angle (rad).
        rate : float
            True angular velocity (rad/s).

        Returns
        -------
        float
            The angle estimate (rad); the raw accelerometer angle during calibration.
        """
        imu, rng = self.imu, self.rng
        if not imu.complementary_filter:
            self.samples += 1
            return float(theta + _noise(rng, imu.white_noise))
        accelerometer = theta + _noise(rng, imu.accelerometer_noise)
        gyro = rate + imu.gyro_bias + _noise(rng, imu.gyro_noise)
        if self.calibrating:
            self._gyro_sum += gyro
            self.samples += 1
            if not self.calibrating:
                self.bias_estimate = self._gyro_sum / imu.calibration_samples
                self.estimate = None  # restart the filter from the accelerometer
            return float(accelerometer)
        self.samples += 1
        a = imu.filter_coefficient
        if self.estimate is None:
            self.estimate = accelerometer
        else:
            corrected = gyro - self.bias_estimate
            self.estimate = (
                a * (self.estimate + corrected * self.sample_time) + (1 - a) * accelerometer
            )
        return float(self.estimate + _noise(rng, imu.white_noise))


@dataclass(frozen=True)
class Potentiometer:
    """An angle potentiometer read by an analogue-to-digital converter.

    Its reading is the angle plus white noise, then quantized.

    Attributes
    ----------
    noise : float
        Standard deviation of the noise (rad).
    resolution : float
        One converter step (rad); 0 for no quantization.
    """

    noise: float = 0.0
    resolution: float = 0.0

    def measure(self, phi: np.ndarray, rng: np.random.Generator) -> np.ndarray:
        """Read a record of arm angles.

        Parameters
        ----------
        phi : array_like
            True angle at each sample (rad).
        rng : numpy.random.Generator
            Source of the noise.

        Returns
        -------
        numpy.ndarray
            The reading (rad), a multiple of ``resolution`` if it is positive.
        """
        phi = np.asarray(phi, dtype=float)
        noisy = phi + _noise(rng, self.noise, len(phi))
        if self.resolution <= 0:
            return noisy
        return np.round(noisy / self.resolution) * self.resolution


@dataclass(frozen=True)
class Encoder:
    """An incremental angle encoder: counts of whole steps from where it was powered up.

    Its reading is ``floor((theta - zero_angle + noise) / resolution) * resolution``:
    the angle it counts from is wherever the shaft was at power-up, so a
    pendulum hanging at rest reads about ``-zero_angle - resolution / 2``
    (its sensor offset), and the steps quantize every reading.

    Attributes
    ----------
    resolution : float
        One step (rad), e.g. ``deg2rad(0.09)`` for 4000 steps per turn; > 0.
    zero_angle : float
        True angle (rad, from the hanging rest) at which the count is zero.
    noise : float
        Standard deviation of white noise on the angle before counting (rad),
        e.g. shaft play; 0 for an ideal encoder (then no random draw is made).
    """

    resolution: float
    zero_angle: float = 0.0
    noise: float = 0.0

    def __post_init__(self):
        if not self.resolution > 0:
            raise ValueError(f"resolution must be > 0, got {self.resolution:g}")
        if self.noise < 0:
            raise ValueError(f"noise must be >= 0, got {self.noise:g}")

    def measure(self, theta: np.ndarray, rng: np.random.Generator | None = None) -> np.ndarray:
        """Read a record of angles.

        Parameters
        ----------
        theta : array_like
            True angle at each sample (rad).
        rng : numpy.random.Generator, optional
            Source of the noise; needed only if ``noise > 0``.

        Returns
        -------
        numpy.ndarray
            The reading (rad), a whole number of ``resolution`` steps.
        """
        theta = np.asarray(theta, dtype=float)
        if self.noise > 0:
            if rng is None:
                raise ValueError("an encoder with noise needs a random generator")
            theta = theta + _noise(rng, self.noise, len(theta))
        return np.floor((theta - self.zero_angle) / self.resolution) * self.resolution
