"""Identification of the pendulum, the servo and the full plant (lab report §2.2–2.4).

Each ``identify_*`` function takes validated :class:`~pendulab.data.Recording`
objects and returns a result object holding python-control models and the
fitted numbers. The report's own methods are here (AR(2) least squares, the
free two-pole fit, the settling-time rule) beside estimators that do not share
their weaknesses (a damped-sinusoid fit, a critically damped fit that also
estimates the dead time).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from pathlib import Path

import control as ct
import numpy as np
import pandas as pd
from scipy.ndimage import median_filter
from scipy.optimize import least_squares

from .data import (
    MissingFileError,
    Recording,
    StepEvent,
    find_step,
    require_oscillation,
    require_response,
    require_samples,
)
from .delay import delayed_step_response
from .metrics import percent_error
from .plants import (
    critically_damped_servo_tf,
    full_plant_ss,
    full_plant_tf,
    pendulum_tf,
    poles_to_natural_frequency,
    servo_tf,
)

__all__ = [
    "ar2_least_squares",
    "ar2_instrumental_variables",
    "ar_discrete_poles",
    "discrete_to_continuous_poles",
    "DampedSinusoidFit",
    "fit_damped_sinusoid",
    "PendulumIdentification",
    "identify_pendulum",
    "simulate_free_response",
    "noise_sensitivity",
    "peak_envelope",
    "rest_value",
    "local_damping",
    "AmplitudeDamping",
    "fit_amplitude_damping",
    "critical_settling_constant",
    "FreeServoFit",
    "CriticalServoFit",
    "SettlingTimeFit",
    "ServoStep",
    "ServoIdentification",
    "fit_free_servo",
    "fit_critically_damped_servo",
    "settling_time",
    "fit_settling_time_rule",
    "identify_servo",
    "PlantStepFit",
    "PlantIdentification",
    "identify_plant",
    "CRITICAL_SETTLING_CONSTANT",
    "RigIdentification",
    "identify_rig",
]

#: Minimum samples for a free-response fit (two periods of a 1 Hz pendulum at 100 Hz).
MIN_FREE_RESPONSE_SAMPLES = 200
#: Minimum samples after the step for a step-response fit.
MIN_STEP_SAMPLES = 30



def critical_settling_constant(band: float = 0.02) -> float:
    """``x`` solving ``(1 + x) e^{-x} = band``.

    A critically damped pair ``omega^2 / (s + omega)^2`` settles into
    ``+/- band`` of its final value at ``t_s = x / omega``. For the 2 % band
    ``x = 5.834``; the report's ``t_s = 4 / omega`` is the rule for the
    envelope ``e^{-zeta omega_n t}`` of an *underdamped* pair.
    """
    from scipy.optimize import brentq

    if not 0 < band < 1:
        raise ValueError(f"band must be between 0 and 1, got {band:g}")
    return float(brentq(lambda x: (1 + x) * np.exp(-x) - band, 1e-9, 100.0))


#: ``critical_settling_constant(0.02)``: the 2 % settling time of a double pole is ``5.834 / omega``.
CRITICAL_SETTLING_CONSTANT = critical_settling_constant(0.02)


# --------------------------------------------------------------------------- pendulum
def ar2_least_squares(theta: np.ndarray) -> np.ndarray:
    """Ordinary least squares for ``theta(k+2) = c1 theta(k+1) + c2 theta(k)`` (report §2.2.1).

    Returns ``[c1, c2] = [-a, -b]`` in the report's notation, where the
    discrete characteristic polynomial is ``z^2 + a z + b``.

    Notes
    -----
    The regressors are measured angles, so sensor noise sits on both sides of
    the regression and the estimate is biased ("errors in variables"). At
    small sample times ``theta(k+1) ~ theta(k)`` and the bias is large; see
    :func:`ar2_instrumental_variables` and :func:`fit_damped_sinusoid`.
    """
    y = np.asarray(theta, dtype=float)
    X = np.column_stack([y[1:-1], y[:-2]])
    coefficients, *_ = np.linalg.lstsq(X, y[2:], rcond=None)
    return coefficients


def ar2_instrumental_variables(theta: np.ndarray, lag: int = 2) -> np.ndarray:
    """Instrumental-variable estimate of the AR(2) coefficients ``[c1, c2]``.

    The instruments are the measurements ``lag`` and ``lag + 1`` samples older
    than the regressors; white sensor noise in them is uncorrelated with the
    equation error, so the estimate is consistent where least squares is not.
    """
    y = np.asarray(theta, dtype=float)
    if lag < 1:
        raise ValueError("lag must be at least 1")
    start = lag + 1  # first k for which y(k - lag - 1) exists
    k = np.arange(start, len(y) - 2)
    X = np.column_stack([y[k + 1], y[k]])
    Z = np.column_stack([y[k - lag], y[k - lag - 1]])
    return np.linalg.solve(Z.T @ X, Z.T @ y[k + 2])


def ar_discrete_poles(coefficients: np.ndarray) -> np.ndarray:
    """Roots of ``z^2 - c1 z - c2``, upper half-plane first."""
    c1, c2 = coefficients
    poles = np.roots([1.0, -c1, -c2]).astype(complex)
    return poles[np.argsort(-poles.imag)]


def discrete_to_continuous_poles(poles: np.ndarray, sample_time: float) -> np.ndarray:
    """Map discrete poles to continuous ones with ``s = ln(z) / Ts`` (rad/s)."""
    return np.log(np.asarray(poles, dtype=complex)) / sample_time


@dataclass(frozen=True)
class DampedSinusoidFit:
    """Nonlinear least-squares fit of ``theta(t) = exp(-sigma t)(A cos wd t + B sin wd t) + c``.

    Attributes
    ----------
    natural_frequency, damping_ratio : float
        ``omega_n`` (rad/s) and ``zeta``.
    natural_frequency_std, damping_ratio_std : float
        One standard deviation, from the Jacobian at the optimum and the
        residual variance (valid if the residuals are white).
    decay_rate, damped_frequency : float
        ``sigma = zeta omega_n`` (1/s) and ``omega_d`` (rad/s).
    amplitude_cos, amplitude_sin, offset : float
        ``A``, ``B`` and ``c`` (rad); ``A + c`` is the initial angle.
    residual_std : float
        Root mean square of the residuals (rad).
    t0 : float
        Time origin of the fit (s): the first sample.
    """

    natural_frequency: float
    damping_ratio: float
    natural_frequency_std: float
    damping_ratio_std: float
    decay_rate: float
    damped_frequency: float
    amplitude_cos: float
    amplitude_sin: float
    offset: float
    residual_std: float
    t0: float

    @property
    def poles(self) -> np.ndarray:
        """``-sigma +/- j omega_d`` (rad/s), upper first."""
        return np.array([complex(-self.decay_rate, self.damped_frequency),
                         complex(-self.decay_rate, -self.damped_frequency)])

    def evaluate(self, t: np.ndarray) -> np.ndarray:
        """The fitted curve at times ``t`` (s)."""
        return _damped_sinusoid(
            np.asarray(t, float) - self.t0, self.decay_rate, self.damped_frequency,
            self.amplitude_cos, self.amplitude_sin, self.offset)


def _damped_sinusoid(tau, sigma, wd, a, b, c):
    envelope = np.exp(-sigma * tau)
    return envelope * (a * np.cos(wd * tau) + b * np.sin(wd * tau)) + c


def _initial_frequency(t: np.ndarray, x: np.ndarray) -> tuple[float, float]:
    """Rough (sigma, omega_d) from the spectrum peak and the decay of the peaks."""
    dt = t[1] - t[0]
    x = x - np.median(x[-max(1, len(x) // 10):])
    n = 1 << int(np.ceil(np.log2(len(x) * 8)))
    spectrum = np.abs(np.fft.rfft(x * np.hanning(len(x)), n))
    spectrum[0] = 0.0
    frequency = np.fft.rfftfreq(n, dt)
    omega_d = 2 * np.pi * frequency[int(np.argmax(spectrum))]
    # Envelope: peak magnitude in each half period, fitted in log scale.
    half = max(2, int(round(np.pi / omega_d / dt)))
    starts = range(0, max(0, len(x) - half), half)
    peaks = np.array([np.abs(x[i:i + half]).max() for i in starts])
    times = np.array([t[i] for i in starts])
    sigma = 0.1
    keep = peaks > 0.2 * peaks.max() if len(peaks) else np.zeros(0, bool)
    if keep.sum() >= 3:
        slope = np.polyfit(times[keep] - t[0], np.log(peaks[keep]), 1)[0]
        sigma = max(-slope, 1e-4)
    return sigma, omega_d


def fit_damped_sinusoid(t: np.ndarray, theta: np.ndarray) -> DampedSinusoidFit:
    """Fit a damped sinusoid to a free response by nonlinear least squares.

    Unlike :func:`ar2_least_squares`, this output-error fit puts the noise
    only on the measured side, so white sensor noise does not bias it.

    Parameters
    ----------
    t : array_like
        Sample times (s), uniformly spaced.
    theta : array_like
        Measured angle (rad).

    Returns
    -------
    DampedSinusoidFit
    """
    t = np.asarray(t, dtype=float)
    x = np.asarray(theta, dtype=float)
    tau = t - t[0]
    sigma0, wd0 = _initial_frequency(t, x)

    def linear_part(sigma, wd):
        envelope = np.exp(-sigma * tau)
        basis = np.column_stack([envelope * np.cos(wd * tau), envelope * np.sin(wd * tau), np.ones_like(tau)])
        coefficients, *_ = np.linalg.lstsq(basis, x, rcond=None)
        return coefficients

    a0, b0, c0 = linear_part(sigma0, wd0)

    def residuals(p):
        return _damped_sinusoid(tau, *p) - x

    solution = least_squares(residuals, [sigma0, wd0, a0, b0, c0], method="lm", x_scale="jac")
    sigma, wd, a, b, c = solution.x
    if wd < 0:
        wd, b = -wd, -b
    dof = max(1, len(x) - 5)
    variance = float(solution.fun @ solution.fun) / dof
    jac = solution.jac
    covariance = np.linalg.pinv(jac.T @ jac) * variance
    wn = float(np.hypot(sigma, wd))
    zeta = float(sigma / wn)
    # Gradients of omega_n and zeta with respect to (sigma, omega_d).
    grad_wn = np.array([sigma / wn, wd / wn])
    grad_zeta = np.array([1 / wn - sigma**2 / wn**3, -sigma * wd / wn**3])
    cov2 = covariance[:2, :2]
    return DampedSinusoidFit(
        natural_frequency=wn,
        damping_ratio=zeta,
        natural_frequency_std=float(np.sqrt(grad_wn @ cov2 @ grad_wn)),
        damping_ratio_std=float(np.sqrt(grad_zeta @ cov2 @ grad_zeta)),
        decay_rate=float(sigma),
        damped_frequency=float(wd),
        amplitude_cos=float(a),
        amplitude_sin=float(b),
        offset=float(c),
        residual_std=float(np.sqrt(variance)),
        t0=float(t[0]),
    )


@dataclass(frozen=True)
class PendulumIdentification:
    """Result of :func:`identify_pendulum`.

    Attributes
    ----------
    source : str
        The recording's file.
    sample_time : float
        Ts (s).
    ar_coefficients : numpy.ndarray
        ``[-a, -b]`` from the report's AR(2) least squares.
    ar_discrete_poles, ar_continuous_poles : numpy.ndarray
        Roots of ``z^2 + a z + b`` and their images ``ln(z)/Ts`` (rad/s).
    fit : DampedSinusoidFit
        The unbiased estimate; ``natural_frequency`` and ``damping_ratio``
        come from it.
    """

    source: str
    sample_time: float
    ar_coefficients: np.ndarray
    ar_discrete_poles: np.ndarray
    ar_continuous_poles: np.ndarray
    fit: DampedSinusoidFit

    @property
    def natural_frequency(self) -> float:
        """omega_n (rad/s) from the damped-sinusoid fit."""
        return self.fit.natural_frequency

    @property
    def damping_ratio(self) -> float:
        """zeta from the damped-sinusoid fit."""
        return self.fit.damping_ratio

    @property
    def continuous_poles(self) -> np.ndarray:
        """Continuous poles from the damped-sinusoid fit (rad/s)."""
        return self.fit.poles

    @property
    def denominator(self) -> tuple[float, float]:
        """``(a1, a0)`` of ``s^2 + a1 s + a0`` from the damped-sinusoid fit."""
        return 2 * self.damping_ratio * self.natural_frequency, self.natural_frequency**2

    @property
    def ar_denominator(self) -> tuple[float, float]:
        """``(a1, a0)`` from the AR(2) poles, as the report builds its model."""
        p = self.ar_continuous_poles
        return float(-2 * p[0].real), float(abs(p[0]) ** 2)

    @property
    def model(self) -> ct.TransferFunction:
        """``1 / (s^2 + a1 s + a0)`` from the damped-sinusoid fit."""
        return pendulum_tf(self.natural_frequency, self.damping_ratio)

    @property
    def ar_model(self) -> ct.TransferFunction:
        """``1 / (s^2 + a1 s + a0)`` from the AR(2) poles."""
        wn, zeta = poles_to_natural_frequency(self.ar_continuous_poles)
        return pendulum_tf(wn, zeta)

    def to_dict(self) -> dict:
        """Plain numbers for JSON output."""
        return {
            "source": self.source,
            "sample_time": self.sample_time,
            "continuous_poles": _pairs(self.continuous_poles),
            "natural_frequency": self.natural_frequency,
            "natural_frequency_std": self.fit.natural_frequency_std,
            "damping_ratio": self.damping_ratio,
            "damping_ratio_std": self.fit.damping_ratio_std,
            "estimator": "damped-sinusoid nonlinear least squares",
            "ar_coefficients": [float(c) for c in self.ar_coefficients],
            "ar_discrete_poles": _pairs(self.ar_discrete_poles),
            "ar_continuous_poles": _pairs(self.ar_continuous_poles),
        }


def _format_complex(p: complex) -> str:
    return f"{p.real:.3f} {'+' if p.imag >= 0 else '-'} {abs(p.imag):.3f}j"


def _pairs(values) -> list[list[float]]:
    return [[float(np.real(v)), float(np.imag(v))] for v in values]


def identify_pendulum(recording: Recording) -> PendulumIdentification:
    """Identify the pendulum from a free response (report §2.2.1).

    Raises
    ------
    TooFewSamplesError, NoOscillationError
        If the recording is too short or does not oscillate.
    """
    require_samples(recording, MIN_FREE_RESPONSE_SAMPLES, "pendulum identification")
    require_oscillation(recording, "theta")
    theta = recording["theta"]
    coefficients = ar2_least_squares(theta)
    z = ar_discrete_poles(coefficients)
    return PendulumIdentification(
        source=recording.source,
        sample_time=recording.sample_time,
        ar_coefficients=coefficients,
        ar_discrete_poles=z,
        ar_continuous_poles=discrete_to_continuous_poles(z, recording.sample_time),
        fit=fit_damped_sinusoid(recording.t, theta),
    )


def simulate_free_response(
    model: ct.LTI, t: np.ndarray, angle: float, rate: float = 0.0
) -> np.ndarray:
    """Free response of ``1/(s^2 + a1 s + a0)`` from ``theta(0) = angle``, ``theta_dot(0) = rate``.

    Uses :func:`control.initial_response` on the phase-variable realization
    whose states are ``[theta, theta_dot]`` (rad, rad/s).
    """
    den = np.asarray(model.den[0][0], dtype=float)
    den = den / den[0]
    a1, a0 = den[1], den[2]
    sys = ct.ss([[0.0, 1.0], [-a0, -a1]], [[0.0], [1.0]], [[1.0, 0.0]], [[0.0]])
    t = np.asarray(t, dtype=float)
    response = ct.initial_response(sys, T=t - t[0], X0=[angle, rate])
    return np.asarray(response.outputs, dtype=float)


def noise_sensitivity(
    t: np.ndarray,
    clean_theta: np.ndarray,
    noise_levels,
    repetitions: int = 5,
    seed: int = 0,
) -> pd.DataFrame:
    """How white sensor noise moves each pendulum estimator.

    For each noise standard deviation, ``repetitions`` noisy copies of
    ``clean_theta`` are made and the natural frequency and damping ratio
    are estimated by the report's AR(2) least squares, by instrumental
    variables and by the damped-sinusoid fit.

    Parameters
    ----------
    t : array_like
        Sample times (s).
    clean_theta : array_like
        A noiseless free response (rad).
    noise_levels : iterable of float
        Noise standard deviations (rad).
    repetitions : int
        Noisy copies per level.
    seed : int
        Seed of the noise.

    Returns
    -------
    pandas.DataFrame
        One row per (noise level, estimator, repetition), with columns
        ``noise_std``, ``estimator``, ``natural_frequency`` (rad/s; NaN-free:
        real AR poles are reported through ``omega_n = sqrt(p1 p2)``) and
        ``damping_ratio``.
    """
    t = np.asarray(t, float)
    clean = np.asarray(clean_theta, float)
    dt = float(t[1] - t[0])
    rng = np.random.default_rng(seed)
    rows = []
    for level in noise_levels:
        for repetition in range(repetitions):
            y = clean + rng.normal(0.0, level, len(clean))
            for name, coefficients in (("AR(2) least squares", ar2_least_squares(y)),
                                       ("AR(2) instrumental variables", ar2_instrumental_variables(y))):
                poles = discrete_to_continuous_poles(ar_discrete_poles(coefficients), dt)
                try:
                    wn, zeta = poles_to_natural_frequency(poles)
                except ValueError:
                    wn, zeta = 0.0, 1.0
                rows.append({"noise_std": level, "estimator": name, "repetition": repetition,
                             "natural_frequency": wn, "damping_ratio": zeta})
            fit = fit_damped_sinusoid(t, y)
            rows.append({"noise_std": level, "estimator": "damped-sinusoid fit", "repetition": repetition,
                         "natural_frequency": fit.natural_frequency, "damping_ratio": fit.damping_ratio})
    return pd.DataFrame.from_records(rows)


def _extrema(t: np.ndarray, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Times and signed values of the largest ``|x|`` between consecutive zero crossings of ``x``."""
    crossings = np.flatnonzero(np.signbit(x[1:]) != np.signbit(x[:-1])) + 1
    times, values = [], []
    for start, stop in zip(crossings[:-1], crossings[1:]):
        if stop - start < 3:
            continue
        i = start + int(np.argmax(np.abs(x[start:stop])))
        times.append(t[i])
        values.append(x[i])
    return np.array(times), np.array(values)


def rest_value(t: np.ndarray, theta: np.ndarray) -> float:
    """The angle a free response oscillates about (rad), from its extrema.

    The extrema of ``c + e^{-sigma t}(A cos wd t + B sin wd t)`` form a
    geometric sequence about ``c``, so three consecutive ones ``P0, P1, P2``
    give it exactly: ``c = (P0 P2 - P1^2) / (P0 + P2 - 2 P1)``. The median
    over the recording is returned. A first guess, the median of the last
    tenth, only serves to find the extrema.
    """
    t = np.asarray(t, float)
    x = np.asarray(theta, float)
    guess = float(np.median(x[-max(1, len(x) // 10):]))
    _, values = _extrema(t, x - guess)
    if len(values) < 3:
        return guess
    p0, p1, p2 = values[:-2], values[1:-1], values[2:]
    return guess + float(np.median((p0 * p2 - p1**2) / (p0 + p2 - 2 * p1)))


def peak_envelope(t: np.ndarray, theta: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Times (s) and magnitudes (rad) of the local extrema of ``|theta - rest|``.

    One extremum per half period: the largest ``|theta - rest|`` between two
    consecutive crossings of the rest value (:func:`rest_value`).
    """
    t = np.asarray(t, float)
    x = np.asarray(theta, float)
    times, values = _extrema(t, x - rest_value(t, x))
    return times, np.abs(values)


def local_damping(t: np.ndarray, theta: np.ndarray) -> pd.DataFrame:
    """Damping ratio between consecutive peaks of the same sign, against amplitude.

    For peaks ``A_k`` and ``A_{k+2}`` one period apart the logarithmic
    decrement is ``delta = ln(A_k / A_{k+2})`` and, for light damping,
    ``zeta = delta / (2 pi)``. Comparing peaks of the same sign cancels a
    small offset of the rest value. A linear model has the same ``zeta`` at
    every amplitude; a ``zeta`` that grows with amplitude is the signature
    of aerodynamic (quadratic) drag.

    Returns
    -------
    pandas.DataFrame
        Columns ``time`` (s), ``amplitude`` (rad, geometric mean of the two
        peaks) and ``damping_ratio``.
    """
    times, peaks = peak_envelope(t, theta)
    ratio = peaks[:-2] / peaks[2:]
    return pd.DataFrame({
        "time": 0.5 * (times[:-2] + times[2:]),
        "amplitude": np.sqrt(peaks[:-2] * peaks[2:]),
        "damping_ratio": np.log(ratio) / (2 * np.pi),
    })


@dataclass(frozen=True)
class AmplitudeDamping:
    """Damping ratio as a straight line in amplitude, ``zeta(A) = viscous + 4 c A / (3 pi)``.

    Attributes
    ----------
    viscous_damping_ratio : float
        ``zeta`` extrapolated to zero amplitude.
    quadratic_drag : float
        ``c`` (1/rad) of a drag torque ``c |theta_dot| theta_dot`` per unit inertia,
        from the slope: an aerodynamic term dissipates, per cycle, as much as a
        viscous one of damping ratio ``4 c A / (3 pi)``.
    """

    viscous_damping_ratio: float
    quadratic_drag: float

    def damping_ratio(self, amplitude):
        """The fitted line at ``amplitude`` (rad)."""
        return self.viscous_damping_ratio + 4.0 * self.quadratic_drag * np.asarray(amplitude) / (3.0 * np.pi)


def fit_amplitude_damping(local: pd.DataFrame) -> AmplitudeDamping:
    """Fit :class:`AmplitudeDamping` to the output of :func:`local_damping`.

    Weighted least squares: each squared residual is weighted by the
    squared amplitude, because the log decrement of small swings is
    dominated by sensor noise.
    """
    amplitude = local["amplitude"].to_numpy()
    zeta = local["damping_ratio"].to_numpy()
    if len(amplitude) < 3:
        raise ValueError("need at least three peak pairs to fit damping against amplitude")
    weights = amplitude / amplitude.max()
    X = np.column_stack([np.ones_like(amplitude), amplitude]) * weights[:, None]
    (intercept, slope), *_ = np.linalg.lstsq(X, zeta * weights, rcond=None)
    return AmplitudeDamping(float(intercept), float(slope * 3.0 * np.pi / 4.0))


# --------------------------------------------------------------------------- servo
@dataclass(frozen=True)
class FreeServoFit:
    """Unconstrained ``gamma / (s^2 + beta s + alpha)`` without dead time (the report's ``tfest``)."""

    gain: float
    beta: float
    alpha: float
    rms_error: float

    @property
    def model(self) -> ct.TransferFunction:
        return servo_tf(self.gain, self.beta, self.alpha)

    @property
    def poles(self) -> np.ndarray:
        p = np.roots([1.0, self.beta, self.alpha]).astype(complex)
        return p[np.argsort(-p.imag)]

    @property
    def dc_gain(self) -> float:
        return self.gain / self.alpha

    @property
    def damping_ratio(self) -> float:
        return self.beta / (2 * np.sqrt(self.alpha))

    @property
    def overshoot(self) -> float:
        """Percent overshoot of the model's step response (0 if not underdamped)."""
        zeta = self.damping_ratio
        if zeta >= 1:
            return 0.0
        return float(100 * np.exp(-np.pi * zeta / np.sqrt(1 - zeta**2)))


class _CriticallyDamped:
    """Shared by fits that end in ``gamma / (s - p)^2``; needs ``pole`` and ``dc_gain``."""

    pole: float
    dc_gain: float

    @property
    def gain(self) -> float:
        """gamma = dc_gain p^2 (rad/s^2 per rad)."""
        return self.dc_gain * self.pole**2

    @property
    def model(self) -> ct.TransferFunction:
        """``gamma / (s - p)^2``."""
        return critically_damped_servo_tf(self.gain, self.pole)


@dataclass(frozen=True)
class CriticalServoFit(_CriticallyDamped):
    """``gamma / (s - p)^2`` with dead time ``delay``, fitted by least squares."""

    pole: float
    dc_gain: float
    delay: float
    rms_error: float


@dataclass(frozen=True)
class SettlingTimeFit(_CriticallyDamped):
    """The report's rule: a critically damped pole from the settling time.

    ``pole = -4 / settling_time`` (the report's rule, which holds for the
    envelope of an underdamped pair) and ``pole_exact = -5.834 / settling_time``
    (the 2 % settling time of an exact double pole). ``gain`` matches the
    final value: ``gamma = dc_gain p^2``.
    """

    settling_time: float
    dc_gain: float
    pole: float
    pole_exact: float


@dataclass(frozen=True)
class ServoStep:
    """Everything fitted on one servo step recording."""

    source: str
    step: StepEvent
    free: FreeServoFit
    critical: CriticalServoFit
    settling: SettlingTimeFit

    def to_dict(self) -> dict:
        return {
            "source": self.source,
            "step_time": self.step.time,
            "step_amplitude": self.step.amplitude,
            "free": {"gain": self.free.gain, "beta": self.free.beta, "alpha": self.free.alpha,
                     "poles": _pairs(self.free.poles), "dc_gain": self.free.dc_gain,
                     "overshoot_percent": self.free.overshoot},
            "critical": {"pole": self.critical.pole, "gain": self.critical.gain,
                         "dc_gain": self.critical.dc_gain, "delay": self.critical.delay},
            "settling_rule": {"settling_time": self.settling.settling_time, "pole": self.settling.pole,
                              "pole_exact": self.settling.pole_exact, "gain": self.settling.gain},
        }


@dataclass(frozen=True)
class ServoIdentification:
    """Per-step fits and their averages, as the report averages them (§2.3.1)."""

    steps: list[ServoStep] = field(default_factory=list)

    @property
    def pole(self) -> float:
        """Average critically damped pole (rad/s)."""
        return float(np.mean([s.critical.pole for s in self.steps]))

    @property
    def gain(self) -> float:
        """Average gamma (rad/s^2 per rad)."""
        return float(np.mean([s.critical.gain for s in self.steps]))

    @property
    def dc_gain(self) -> float:
        """DC gain of the averaged model, ``gamma / p^2``."""
        return self.gain / self.pole**2

    @property
    def delay(self) -> float:
        """Worst (largest) dead time over the steps (s)."""
        return float(max(s.critical.delay for s in self.steps))

    @property
    def model(self) -> ct.TransferFunction:
        """The averaged critically damped model ``gamma / (s - p)^2``."""
        return critically_damped_servo_tf(self.gain, self.pole)

    @property
    def settling_time(self) -> float:
        """Average 2 % settling time, measured from the step (s)."""
        return float(np.mean([s.settling.settling_time for s in self.steps]))

    def table(self) -> pd.DataFrame:
        """One row per step: command, the three fits, and the dead time."""
        rows = []
        for s in self.steps:
            rows.append({
                "recording": Path(s.source).stem,
                "u (rad)": round(s.step.amplitude, 4),
                "free poles (rad/s)": _format_complex(s.free.poles[0]),
                "free overshoot (%)": round(s.free.overshoot, 2),
                "t_s (s)": round(s.settling.settling_time, 3),
                "-4/t_s (rad/s)": round(s.settling.pole, 3),
                "critical p (rad/s)": round(s.critical.pole, 3),
                "gamma": round(s.critical.gain, 2),
                "DC gain": round(s.critical.dc_gain, 4),
                "dead time (s)": round(s.critical.delay, 4),
            })
        return pd.DataFrame.from_records(rows)

    def to_dict(self) -> dict:
        free = [s.free for s in self.steps]
        return {
            "critical": {"pole": self.pole, "gain": self.gain, "dc_gain": self.dc_gain},
            "free": {"poles": [_pairs(f.poles) for f in free],
                     "overshoot_percent": [f.overshoot for f in free]},
            "delay": self.delay,
            "settling_rule": {
                "settling_time": self.settling_time,
                "pole": float(np.mean([s.settling.pole for s in self.steps])),
                "pole_exact": float(np.mean([s.settling.pole_exact for s in self.steps])),
            },
            "per_step": [s.to_dict() for s in self.steps],
        }


def _step_signals(recording: Recording, output: str) -> tuple[StepEvent, np.ndarray, np.ndarray]:
    step = find_step(recording, "u")
    require_samples(recording, step.index + MIN_STEP_SAMPLES, "a step-response fit (30 samples after the step)")
    require_response(recording, output, step)
    return step, recording.t, recording[output]


def _rest_level(y: np.ndarray, step: StepEvent) -> float:
    return float(np.mean(y[: step.index]))


def fit_free_servo(recording: Recording, delay: float = 0.0) -> FreeServoFit:
    """Fit ``gamma/(s^2 + beta s + alpha)`` by output-error least squares.

    With ``delay = 0`` (the default) this is the analogue of MATLAB's
    ``tfest`` with two poles, no zeros and no dead time: the fit the report
    rejects (§2.3.1) because its poles come out complex. Give the dead time
    (s) found by :func:`fit_critically_damped_servo` to see what the same
    free fit does once the delay is accounted for.
    """
    step, t, phi = _step_signals(recording, "phi")
    rest = _rest_level(phi, step)
    target = phi - rest
    critical = fit_critically_damped_servo(recording, estimate_delay=False)
    omega0 = -critical.pole

    def model(p):
        gain, beta, alpha = p
        return delayed_step_response(servo_tf(gain, beta, alpha), t, step.time, step.amplitude, delay)

    start = [critical.dc_gain * omega0**2, 2 * omega0, omega0**2]
    # The gain may be negative (a potentiometer wired the other way); beta and alpha may not.
    solution = least_squares(lambda p: model(p) - target, start, x_scale="jac",
                             bounds=([-np.inf, 0, 0], [np.inf, np.inf, np.inf]))
    gain, beta, alpha = solution.x
    return FreeServoFit(gain=float(gain), beta=float(beta), alpha=float(alpha),
                        rms_error=float(np.sqrt(np.mean(solution.fun**2))))


def _critical_step(t, step_time, amplitude, dc_gain, omega, delay):
    elapsed = np.clip(t - step_time - delay, 0.0, None)
    return amplitude * dc_gain * (1.0 - (1.0 + omega * elapsed) * np.exp(-omega * elapsed))


def fit_critically_damped_servo(recording: Recording, estimate_delay: bool = True) -> CriticalServoFit:
    """Fit ``gamma e^{-s tau} / (s - p)^2`` to a servo step by least squares.

    The step response of a double pole is known in closed form,
    ``phi = dc u (1 - (1 + omega t') e^{-omega t'})`` with ``t' = t - t_step - tau``,
    so the fit is exact for any dead time, not only whole samples.

    Parameters
    ----------
    recording : Recording
        A servo step (columns ``t, u, phi``).
    estimate_delay : bool
        If False, the dead time is fixed at zero.
    """
    step, t, phi = _step_signals(recording, "phi")
    rest = _rest_level(phi, step)
    target = phi - rest
    tail = target[-max(3, (len(target) - step.index) // 5):]
    dc0 = float(np.mean(tail)) / step.amplitude
    ts = settling_time(t, target, step)
    omega0 = CRITICAL_SETTLING_CONSTANT / max(ts, 5 * recording.sample_time)
    # Multi-start over the delay: the cost is not convex in it.
    best = None
    delays = np.linspace(0.0, 0.15, 7) if estimate_delay else [0.0]
    for tau0 in delays:
        if estimate_delay:
            def residual(p):
                return _critical_step(t, step.time, step.amplitude, p[0], p[1], p[2]) - target
            x0, lower, upper = [dc0, omega0, tau0], [-np.inf, 1e-3, 0.0], [np.inf, np.inf, 0.5]
        else:
            def residual(p):
                return _critical_step(t, step.time, step.amplitude, p[0], p[1], 0.0) - target
            x0, lower, upper = [dc0, omega0], [-np.inf, 1e-3], [np.inf, np.inf]
        solution = least_squares(residual, x0, bounds=(lower, upper), x_scale="jac")
        if best is None or solution.cost < best.cost:
            best = solution
    dc, omega = best.x[0], best.x[1]
    delay = float(best.x[2]) if estimate_delay else 0.0
    return CriticalServoFit(pole=-float(omega), dc_gain=float(dc), delay=delay,
                            rms_error=float(np.sqrt(np.mean(best.fun**2))))


def settling_time(t: np.ndarray, response: np.ndarray, step: StepEvent, band: float = 0.02) -> float:
    """Time from the step until the response last leaves ``final +/- band |final|`` (s).

    The final value is the mean of the last 20 % of the samples after the step.
    The response is first smoothed by a 5-sample running median.
    """
    after = slice(step.index, None)
    # A 5-sample running median keeps single noisy or quantized samples from
    # counting as leaving the band.
    y = median_filter(np.asarray(response, float), size=5, mode="nearest")[after]
    tt = np.asarray(t, float)[after]
    final = float(np.mean(y[-max(3, len(y) // 5):]))
    outside = np.flatnonzero(np.abs(y - final) > band * abs(final))
    if len(outside) == 0:
        return float(tt[0] - step.time)
    last = outside[-1]
    return float(tt[min(last + 1, len(tt) - 1)] - step.time)


def fit_settling_time_rule(recording: Recording, band: float = 0.02) -> SettlingTimeFit:
    """The report's rule: ``p = -4 / t_s`` from the 2 % settling time of the step (§2.3.1)."""
    step, t, phi = _step_signals(recording, "phi")
    target = phi - _rest_level(phi, step)
    # A response already inside the band at the first sample settles within one sample.
    ts = max(settling_time(t, target, step, band), recording.sample_time)
    final = float(np.mean(target[-max(3, (len(target) - step.index) // 5):]))
    return SettlingTimeFit(settling_time=ts, dc_gain=final / step.amplitude,
                           pole=-4.0 / ts, pole_exact=-CRITICAL_SETTLING_CONSTANT / ts)


def identify_servo(recordings: list[Recording]) -> ServoIdentification:
    """Fit every servo step and average, as the report does (§2.3.1)."""
    if not recordings:
        raise ValueError("identify_servo needs at least one recording")
    steps = []
    for recording in recordings:
        steps.append(ServoStep(
            source=recording.source,
            step=find_step(recording, "u"),
            free=fit_free_servo(recording),
            critical=fit_critically_damped_servo(recording),
            settling=fit_settling_time_rule(recording),
        ))
    return ServoIdentification(steps=steps)


# --------------------------------------------------------------------------- full plant
@dataclass(frozen=True)
class PlantStepFit:
    """One full-plant step: the dead time that fits it best and its own gain."""

    source: str
    step: StepEvent
    delay: float
    gain: float
    t: np.ndarray
    measured: np.ndarray
    unit_response: np.ndarray

    def simulated(self, plant_gain: float) -> np.ndarray:
        """Model response for a given ``K`` (rad)."""
        return plant_gain * self.unit_response


@dataclass(frozen=True)
class PlantIdentification:
    """Result of :func:`identify_plant`: the gain ``K`` and the models built from it."""

    plant_gain: float
    servo_gain: float
    servo_pole: float
    pendulum_a1: float
    pendulum_a0: float
    steps: list[PlantStepFit]

    @property
    def transfer_function(self) -> ct.TransferFunction:
        """``G(s) = K gamma s^2 / ((s - p)^2 (s^2 + a1 s + a0))`` without the delay."""
        return full_plant_tf(self.plant_gain, self.servo_gain, self.servo_pole,
                             self.pendulum_a1, self.pendulum_a0)

    @property
    def state_space(self) -> ct.StateSpace:
        """The four-state model of §2.4.2 from the same numbers."""
        return full_plant_ss(self.plant_gain, self.servo_gain, -2 * self.servo_pole,
                             self.servo_pole**2, self.pendulum_a1, self.pendulum_a0)

    @property
    def numerator_gain(self) -> float:
        """``K gamma``, the report's -222.15."""
        return self.plant_gain * self.servo_gain

    @property
    def delay(self) -> float:
        """Worst dead time over the steps (s)."""
        return float(max(s.delay for s in self.steps))

    def table(self, window: float = 5.0) -> pd.DataFrame:
        """One row per step: best dead time, the step's own K, and the error of the common model.

        The error is :func:`pendulab.metrics.percent_error` over ``window``
        seconds from the step, for the model with the common ``K``.
        """
        rows = []
        for s in self.steps:
            inside = (s.t >= s.step.time) & (s.t < s.step.time + window)
            rows.append({
                "recording": Path(s.source).stem,
                "u (rad)": round(s.step.amplitude, 4),
                "dead time (s)": round(s.delay, 4),
                "own K": round(s.gain, 4),
                f"error over {window:g} s (%)": round(
                    percent_error(s.measured[inside], s.simulated(self.plant_gain)[inside]), 2),
            })
        return pd.DataFrame.from_records(rows)


def _best_delays(recordings, unit_ss, max_delay):
    """For each plant step: the dead time on a quarter-sample grid whose own best gain fits best."""
    fits = []
    for recording in recordings:
        step, t, theta = _step_signals(recording, "theta")
        y = theta - _rest_level(theta, step)
        grid = np.arange(0.0, max_delay + 1e-12, recording.sample_time / 4)
        best = None
        for delay in grid:
            y1 = delayed_step_response(unit_ss, t, step.time, step.amplitude, delay)
            gain = float(y @ y1) / float(y1 @ y1)
            cost = float(np.sum((y - gain * y1) ** 2))
            if best is None or cost < best[0]:
                best = (cost, delay, gain, y1)
        _, delay, gain, y1 = best
        fits.append(PlantStepFit(source=recording.source, step=step, delay=float(delay), gain=gain,
                                 t=t, measured=y, unit_response=y1))
    return fits


def _common_gain(fits) -> float:
    numerator = sum(float(f.measured @ f.unit_response) for f in fits)
    denominator = sum(float(f.unit_response @ f.unit_response) for f in fits)
    return numerator / denominator


def identify_plant(
    recordings: list[Recording],
    servo_gain: float,
    servo_pole: float,
    pendulum_a1: float,
    pendulum_a0: float,
    max_delay: float = 0.15,
    fit_pendulum_damping: bool = False,
) -> PlantIdentification:
    """Estimate ``K`` by regression on all full-plant steps (report §2.4.1).

    For each step, the model with ``K = 1`` is simulated exactly
    (:func:`~pendulab.delay.delayed_step_response`, equivalent to ZOH
    discretization for the sampled step) for dead times on a grid of a
    quarter sample; the dead time whose best per-step gain leaves the
    smallest residual is kept. ``K`` is then the least-squares gain over all
    steps at once, ``K = sum <y, y1> / sum <y1, y1>``.

    Parameters
    ----------
    recordings : list of Recording
        Full-plant steps (columns ``t, u, theta``).
    servo_gain, servo_pole : float
        ``gamma`` (rad/s^2) and ``p`` (rad/s) of the critically damped servo.
    pendulum_a1, pendulum_a0 : float
        Pendulum denominator ``s^2 + a1 s + a0`` (1/s, 1/s^2).
    max_delay : float
        Largest dead time searched (s).
    fit_pendulum_damping : bool
        Also re-estimate ``a1`` from the step recordings. The resonant part
        of each step response scales like ``K / a1``, so ``K`` inherits any
        error in the pendulum's damping; when the damping depends on the
        amplitude (chapter 1), the free response's ``a1`` is not the one that
        applies to the steps.
    """
    if not recordings:
        raise ValueError("identify_plant needs at least one recording")

    def unit_model(a1):
        return ct.ss(full_plant_tf(1.0, servo_gain, servo_pole, a1, pendulum_a0))

    fits = _best_delays(recordings, unit_model(pendulum_a1), max_delay)
    if fit_pendulum_damping:
        from scipy.optimize import minimize_scalar

        def refit(a1):
            sys = unit_model(a1)
            return [replace(f, unit_response=delayed_step_response(sys, f.t, f.step.time, f.step.amplitude, f.delay))
                    for f in fits]

        def cost(log_a1):
            trial = refit(np.exp(log_a1))
            gain = _common_gain(trial)
            return sum(float(np.sum((f.measured - gain * f.unit_response) ** 2)) for f in trial)

        centre = np.log(pendulum_a1)
        solution = minimize_scalar(cost, bounds=(centre - np.log(5.0), centre + np.log(5.0)), method="bounded",
                                   options={"xatol": 1e-4})
        pendulum_a1 = float(np.exp(solution.x))
        fits = _best_delays(recordings, unit_model(pendulum_a1), max_delay)
    return PlantIdentification(plant_gain=_common_gain(fits), servo_gain=servo_gain,
                               servo_pole=servo_pole, pendulum_a1=pendulum_a1,
                               pendulum_a0=pendulum_a0, steps=fits)


@dataclass(frozen=True)
class RigIdentification:
    """The whole identification chain of chapters 1–3 on one folder of recordings."""

    pendulum: PendulumIdentification
    servo: ServoIdentification
    plant: PlantIdentification


def identify_rig(folder: str | Path, fit_pendulum_damping: bool = True) -> RigIdentification:
    """Identify pendulum, servo and full plant from a folder laid out like ``data/``.

    Expects ``pendulum_free_response.csv``, ``servo_step_*.csv`` and
    ``plant_step_*.csv``. The plant uses the damped-sinusoid pendulum and,
    by default, refits its damping on the steps (chapter 3).
    """
    from .data import load_recording

    folder = Path(folder)
    servo_files = sorted(folder.glob("servo_step_*.csv"))
    plant_files = sorted(folder.glob("plant_step_*.csv"))
    for pattern, files in (("servo_step_*.csv", servo_files), ("plant_step_*.csv", plant_files)):
        if not files:
            raise MissingFileError(f"{folder}: no files matching {pattern}")
    pendulum = identify_pendulum(load_recording(folder / "pendulum_free_response.csv", "pendulum"))
    servo = identify_servo([load_recording(p, "servo") for p in servo_files])
    plant = identify_plant([load_recording(p, "plant") for p in plant_files], servo.gain, servo.pole,
                           *pendulum.denominator, fit_pendulum_damping=fit_pendulum_damping)
    return RigIdentification(pendulum, servo, plant)
