"""The damped-sinusoid fit of a free response: an output-error estimate that white noise does not bias.

Unlike the AR(2) regression, whose regressors are noisy measurements, this
fit puts the noise only on the measured side.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import least_squares

__all__ = ["DampedSinusoidFit", "fit_damped_sinusoid"]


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
        return np.array(
            [
                complex(-self.decay_rate, self.damped_frequency),
                complex(-self.decay_rate, -self.damped_frequency),
            ]
        )

    def evaluate(self, t: np.ndarray) -> np.ndarray:
        """The fitted curve at times ``t`` (s)."""
        return _damped_sinusoid(
            np.asarray(t, float) - self.t0,
            self.decay_rate,
            self.damped_frequency,
            self.amplitude_cos,
            self.amplitude_sin,
            self.offset,
        )


def _damped_sinusoid(tau, sigma, wd, a, b, c):
    envelope = np.exp(-sigma * tau)
    return envelope * (a * np.cos(wd * tau) + b * np.sin(wd * tau)) + c


def _initial_frequency(t: np.ndarray, x: np.ndarray) -> tuple[float, float]:
    """Rough (sigma, omega_d) from the spectrum peak and the decay of the peaks."""
    dt = t[1] - t[0]
    x = x - np.median(x[-max(1, len(x) // 10) :])
    n = 1 << int(np.ceil(np.log2(len(x) * 8)))
    spectrum = np.abs(np.fft.rfft(x * np.hanning(len(x)), n))
    spectrum[0] = 0.0
    frequency = np.fft.rfftfreq(n, dt)
    omega_d = 2 * np.pi * frequency[int(np.argmax(spectrum))]
    # Envelope: peak magnitude in each half period, fitted in log scale.
    half = max(2, int(round(np.pi / omega_d / dt)))
    starts = range(0, max(0, len(x) - half), half)
    peaks = np.array([np.abs(x[i : i + half]).max() for i in starts])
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
        basis = np.column_stack(
            [envelope * np.cos(wd * tau), envelope * np.sin(wd * tau), np.ones_like(tau)]
        )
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
