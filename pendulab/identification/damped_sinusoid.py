"""The damped-sinusoid fit of a free response: an output-error estimate unbiased by white noise.

Unlike the AR(2) regression, whose regressors are noisy measurements, this
fit puts the noise only on the measured side.

A pendulum released at 20 degrees is not a linear oscillator: through
``sin(theta)`` its frequency falls with the amplitude ``a`` of the swing's
fundamental, ``omega(a) = omega_0 (1 - a^2/16 + a^4/1024)`` (Lindstedt–Poincaré;
in the peak amplitude ``A = a - a^3/192`` the same law reads
``1 - A^2/16 + A^4/3072``), and its waveform gains a third harmonic
``-a^3/192 cos(3 phi)``. A linear fit
averages the chirp into a frequency biased by tens of its own standard
deviations. The model fitted here carries both corrections, and the slightly
amplitude-dependent viscous decay, with the swing amplitude taken from the
fitted envelope, so it has no more free
parameters than the linear one and ``omega_n`` keeps its meaning: the
small-amplitude natural frequency ``sqrt(g/l)``.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np
from scipy.optimize import curve_fit
from scipy.signal import fftconvolve

from ..signals import oscillation_centre

__all__ = ["DampedSinusoidFit", "fit_damped_sinusoid"]

#: Name of the model fitted by :func:`fit_damped_sinusoid` (``DampedSinusoidFit.model``).
MODEL = "pendulum-lindstedt"

#: Name of the linear model, fitted with ``amplitude_law=False``: a constant frequency.
LINEAR_MODEL = "linear"

# Coefficients of omega(a) / omega_0 = 1 - a^2/16 + a^4/1024 and of the third
# harmonic -a^3/192 cos(3 phi) of the pendulum theta'' = -omega_0^2 sin(theta),
# in the amplitude ``a`` of the fundamental (checked against the exact period
# 4 K(sin(A/2)) / omega_0 and a numerical Fourier series).
_C2 = 1.0 / 16.0
_C4 = 1.0 / 1024.0
_C3 = 1.0 / 192.0

#: Lag window of the HAC covariance (s): three times the correlation time of
#: the rig's complementary filter (``Ts / (1 - a) = 0.5 s``).
HAC_WINDOW = 1.5

#: Relative uncertainty of the ``a^2`` coefficient of the frequency law as seen
#: through the sensor, whose amplitude scale is not exactly 1: ``|H(omega)|^2 - 1``
#: of the rig's complementary filter is 0.8 % at 8 rad/s and 1.8 % at 12 rad/s
#: (and moves a 20-degree fit by ~9 of its noise-only sigmas at 12 rad/s); 4 %
#: leaves room for an IMU's calibration error.
AMPLITUDE_LAW_UNCERTAINTY = 0.04


@dataclass(frozen=True)
class DampedSinusoidFit:
    """Fit of a pendulum's free response with its amplitude-dependent frequency.

    The model is ``theta(t) = a(t) cos(psi(t) - phi0) - a(t)^3/192 cos(3 (psi(t) - phi0)) + c``
    with ``tau = t - t0``, ``R cos(phi0) = A``, ``R sin(phi0) = B``; the swing
    amplitude ``a(t) = R e^{-sigma tau} / sqrt(1 + R^2 (1 - e^{-2 sigma tau}) / 16)``
    (viscous decay of a pendulum, ``a' = -sigma a (1 + a^2/16)``) and the phase
    ``psi`` is the integral of ``omega_d (1 - a^2/16 + a^4/1024)``, in closed
    form. For small ``R`` it is the linear
    ``exp(-sigma tau)(A cos omega_d tau + B sin omega_d tau) + c``.

    Attributes
    ----------
    natural_frequency, damping_ratio : float
        Small-amplitude ``omega_n = hypot(sigma, omega_d)`` (rad/s) and
        ``zeta = sigma / omega_n``. With amplitude-dependent damping (drag)
        ``zeta`` is an average over the recorded swing amplitudes.
    natural_frequency_std, damping_ratio_std : float
        One standard deviation (rad/s, dimensionless): curve_fit's covariance,
        corrected for autocorrelated residuals (HAC, Newey–West weights),
        plus the effect of a 4 % error in the amplitude law.
    decay_rate, damped_frequency : float
        ``sigma = zeta omega_n`` (1/s) and small-amplitude ``omega_d`` (rad/s).
    amplitude_cos, amplitude_sin, offset : float
        ``A``, ``B`` and ``c`` (rad) of the fundamental.
    residual_std : float
        Root mean square of the residuals (rad).
    t0 : float
        Time origin of the fit (s): the first sample.
    model : str
        Which model was fitted: ``"pendulum-lindstedt"``, or ``"linear"`` (the
        linearized pendulum's ``exp(-sigma tau)(A cos omega_d tau + B sin omega_d tau) + c``,
        whose frequency does not depend on the amplitude).
    decay_rate_std, damped_frequency_std : float
        One standard deviation of ``sigma`` (1/s) and ``omega_d`` (rad/s).
    white_natural_frequency_std : float
        curve_fit's own ``omega_n`` standard deviation (rad/s), valid only for
        white residuals; ``natural_frequency_std`` over it measures the
        residuals' colour.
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
    model: str = MODEL
    decay_rate_std: float = float("nan")
    damped_frequency_std: float = float("nan")
    white_natural_frequency_std: float = float("nan")

    @property
    def amplitude(self) -> float:
        """``R = hypot(A, B)``: the fundamental's amplitude at ``t0`` (rad)."""
        return float(np.hypot(self.amplitude_cos, self.amplitude_sin))

    @property
    def poles(self) -> np.ndarray:
        """``-sigma +/- j omega_d`` (rad/s) of the small-amplitude model, upper first."""
        return np.array(
            [
                complex(-self.decay_rate, self.damped_frequency),
                complex(-self.decay_rate, -self.damped_frequency),
            ]
        )

    def evaluate(self, t: np.ndarray) -> np.ndarray:
        """The fitted curve, amplitude corrections included.

        Parameters
        ----------
        t : array_like
            Times (s).

        Returns
        -------
        numpy.ndarray
            The fitted angle at ``t`` (rad).
        """
        model = _linear_model if self.model == LINEAR_MODEL else _pendulum_model
        return model(
            np.asarray(t, float) - self.t0,
            self.decay_rate,
            self.damped_frequency,
            self.amplitude_cos,
            self.amplitude_sin,
            self.offset,
        )

    def to_dict(self) -> dict:
        """Plain numbers (and the model's name) for JSON output.

        Returns
        -------
        dict
            Every attribute (rad, rad/s, 1/s as above), plus ``poles`` as
            ``[[re, im], ...]`` (rad/s).
        """
        out = {k: (v if isinstance(v, str) else float(v)) for k, v in asdict(self).items()}
        out["poles"] = [[float(p.real), float(p.imag)] for p in self.poles]
        return out


def _pendulum_model(tau, sigma, wd, a, b, c, kappa=1.0):
    """The model of :class:`DampedSinusoidFit`; ``kappa`` scales ``a^2`` in the frequency law."""
    r2 = a * a + b * b
    sigma = max(float(sigma), 1e-9)
    u = np.exp(-sigma * tau)
    # Squared amplitude y = a^2 obeys y' = -2 sigma y (1 + y/16) (the viscous
    # decay of a pendulum's fundamental, from its energy balance):
    # y = r2 u^2 / d with d = 1 + r2 (1 - u^2) / 16, and int_0^tau y = 8 ln(d) / sigma.
    growth = -np.expm1(-2.0 * sigma * tau)  # 1 - u^2, accurate for small sigma tau
    d = 1.0 + _C2 * r2 * growth
    integral_y = np.log1p(_C2 * r2 * growth) / (2.0 * _C2 * sigma)
    # 1 - u^4 = growth (2 - growth), without a second expm1
    integral_y2 = r2 * r2 * growth * (2.0 - growth) / (4.0 * sigma)
    psi = wd * (tau - kappa * _C2 * integral_y + kappa**2 * _C4 * integral_y2)
    scale = u / np.sqrt(d)
    cos1, sin1 = np.cos(psi), np.sin(psi)
    # (A + jB)^3 = P + jQ: the third harmonic's coefficients at t0; cos 3psi and sin 3psi by
    # the triple-angle formulas.
    p = a**3 - 3.0 * a * b * b
    q = 3.0 * a * a * b - b**3
    cos3 = cos1 * (4.0 * cos1 * cos1 - 3.0)
    sin3 = sin1 * (3.0 - 4.0 * sin1 * sin1)
    harmonic = -_C3 * scale**3 * (p * cos3 + q * sin3)
    return scale * (a * cos1 + b * sin1) + harmonic + c


def _linear_model(tau, sigma, wd, a, b, c):
    """The linearized pendulum's free response: a damped sinusoid of constant frequency."""
    u = np.exp(-sigma * tau)
    return u * (a * np.cos(wd * tau) + b * np.sin(wd * tau)) + c


def _linear_jacobian(tau, params):
    """Jacobian (n, 5) of :func:`_linear_model`, in closed form."""
    sigma, wd, a, b, _ = np.asarray(params, dtype=float)
    u = np.exp(-sigma * tau)
    cos1, sin1 = np.cos(wd * tau), np.sin(wd * tau)
    first = u * (a * cos1 + b * sin1)
    return np.column_stack(
        [
            -tau * first,
            u * tau * (b * cos1 - a * sin1),
            u * cos1,
            u * sin1,
            np.ones_like(tau),
        ]
    )


def _jacobian(tau, params, kappa: float | None = 1.0):
    """Jacobian (n, 5) of :func:`_pendulum_model` and ``dx/dkappa`` (n,), in closed form.

    The chain rule through the model's intermediate quantities (one pass, where central
    differences took eight model evaluations); ``tests/identification`` checks it against
    central differences. The offset c enters linearly (its column is 1). ``kappa=None``
    skips ``dx/dkappa`` (returns None in its place), which the fit's iterations do not need.
    """
    # numpy scalars, not floats: an absurd scale then overflows to inf (refused by the
    # caller as not finite), not to OverflowError.
    sigma, wd, a, b, _ = np.asarray(params, dtype=float)
    k = 1.0 if kappa is None else float(kappa)
    sigma = np.maximum(sigma, 1e-9)
    r2 = a * a + b * b
    u = np.exp(-sigma * tau)
    growth = -np.expm1(-2.0 * sigma * tau)
    d = 1.0 + _C2 * r2 * growth
    integral_y = np.log1p(_C2 * r2 * growth) / (2.0 * _C2 * sigma)
    g2 = growth * (2.0 - growth)
    integral_y2 = r2 * r2 * g2 / (4.0 * sigma)
    phase_time = tau - k * _C2 * integral_y + k**2 * _C4 * integral_y2
    psi = wd * phase_time
    scale = u / np.sqrt(d)
    cos1, sin1 = np.cos(psi), np.sin(psi)
    cos3 = cos1 * (4.0 * cos1 * cos1 - 3.0)
    sin3 = sin1 * (3.0 - 4.0 * sin1 * sin1)
    p = a**3 - 3.0 * a * b * b
    q = 3.0 * a * a * b - b**3
    first = a * cos1 + b * sin1  # the fundamental's bracket, and its derivative in psi
    first_psi = b * cos1 - a * sin1
    third = p * cos3 + q * sin3  # the third harmonic's
    third_psi = 3.0 * (q * cos3 - p * sin3)
    s3 = scale**3

    def through(d_scale, d_psi, d_a=0.0, d_b=0.0, d_p=0.0, d_q=0.0):
        fundamental = d_scale * first + scale * (d_a * cos1 + d_b * sin1 + first_psi * d_psi)
        harmonic = 3.0 * scale**2 * d_scale * third + s3 * (
            d_p * cos3 + d_q * sin3 + third_psi * d_psi
        )
        return fundamental - _C3 * harmonic

    # sigma: through u, d (growth), and both integrals.
    d_growth = 2.0 * tau * (1.0 - growth)
    d_d = _C2 * r2 * d_growth
    d_iy = d_d / d / (2.0 * _C2 * sigma) - integral_y / sigma
    d_iy2 = r2 * r2 * d_growth * (2.0 - 2.0 * growth) / (4.0 * sigma) - integral_y2 / sigma
    d_psi = wd * (-k * _C2 * d_iy + k**2 * _C4 * d_iy2)
    column_sigma = through(scale * (-tau - d_d / (2.0 * d)), d_psi)
    columns = [column_sigma, through(0.0, phase_time)]
    # a and b: through r2 (d and both integrals), the coefficients and p, q.
    for dr2, da, db, dp, dq in (
        (2.0 * a, 1.0, 0.0, 3.0 * (a * a - b * b), 6.0 * a * b),
        (2.0 * b, 0.0, 1.0, -6.0 * a * b, 3.0 * (a * a - b * b)),
    ):
        d_d = _C2 * dr2 * growth
        d_iy = d_d / d / (2.0 * _C2 * sigma)
        d_iy2 = 2.0 * r2 * dr2 * g2 / (4.0 * sigma)
        d_psi = wd * (-k * _C2 * d_iy + k**2 * _C4 * d_iy2)
        columns.append(through(-scale * d_d / (2.0 * d), d_psi, da, db, dp, dq))
    columns.append(np.ones_like(tau))
    jacobian = np.column_stack(columns)
    if kappa is None:
        return jacobian, None
    return jacobian, through(0.0, wd * (-_C2 * integral_y + 2.0 * k * _C4 * integral_y2))


def _initial_frequency(
    t: np.ndarray, x: np.ndarray, centre: float | None = None
) -> tuple[float, float]:
    """Rough (sigma, omega_d) from the spectrum peak and the decay of the peaks.

    ``centre`` is :func:`~pendulab.signals.oscillation_centre` of ``x``, if already known.
    """
    dt = t[1] - t[0]
    # About the swing's centre, not the last tenth's median: a record cut mid-swing would
    # leave a step whose leakage near 0 Hz outweighs the swing's own peak.
    x = x - (oscillation_centre(x) if centre is None else centre)
    n = 1 << int(np.ceil(np.log2(len(x) * 8)))
    spectrum = np.abs(np.fft.rfft(x * np.hanning(len(x)), n))
    frequency = np.fft.rfftfreq(n, dt)
    # A free response holds at least two half periods (require_oscillation): slower is leakage.
    spectrum[frequency < 1.0 / (len(x) * dt)] = 0.0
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


def _hac_meat(jac: np.ndarray, residuals: np.ndarray, lags: int) -> np.ndarray:
    """``J^T Omega J`` with ``Omega`` Toeplitz of the residuals' autocovariance, Bartlett-tapered.

    The autocovariance is averaged over the whole record (stationary noise),
    which, unlike the score products of the textbook Newey–West estimator,
    is not biased low when the signal decays within a few lags' length. ``Omega J`` is
    the convolution of each column of ``J`` with the tapered autocovariance
    (:func:`scipy.signal.fftconvolve`): 4x faster than a loop over the lags at 1 kHz
    (1500 lags), equal to 3e-15.
    """
    n = len(residuals)
    spectrum = np.fft.rfft(residuals, 2 * n)
    autocovariance = np.fft.irfft(spectrum * np.conj(spectrum))[: lags + 1] / n
    top = min(lags, n - 1)
    taper = np.r_[1.0, 1.0 - np.arange(1, top + 1) / (lags + 1.0)] * autocovariance[: top + 1]
    kernel = np.r_[taper[:0:-1], taper]  # lags -top..top
    return jac.T @ fftconvolve(jac, kernel[:, None], mode="same", axes=0)


def fit_damped_sinusoid(
    t: np.ndarray, theta: np.ndarray, *, amplitude_law: bool = True
) -> DampedSinusoidFit:
    """Fit a pendulum's free response by nonlinear least squares (``curve_fit``).

    The model (see :class:`DampedSinusoidFit`) is a damped sinusoid whose
    frequency follows the pendulum's amplitude dependence, so large releases
    do not bias ``omega_n``. Unlike :func:`ar2_least_squares`, this
    output-error fit puts the noise only on the measured side, so sensor
    noise does not bias it either.

    Parameters
    ----------
    t : array_like
        Sample times (s), uniformly spaced.
    theta : array_like
        Measured angle (rad).
    amplitude_law : bool, default True
        Fit the frequency's amplitude dependence. ``False`` fits the linear model, a
        constant frequency (what a linear second-order model of the pendulum assumes;
        biased beyond small swings, chapter 1).

    Returns
    -------
    DampedSinusoidFit
        Estimates with standard deviations that account for coloured
        residuals (a filtered sensor, unmodelled drag).
    """
    t = np.asarray(t, dtype=float)
    x = np.asarray(theta, dtype=float)
    tau = t - t[0]
    centre = oscillation_centre(x)
    sigma0, wd0 = _initial_frequency(t, x, centre)
    if amplitude_law:
        # The spectrum's peak is the swing's mean frequency; the model's omega_d is the
        # small-amplitude one. Start from it through the amplitude law, at the window-weighted
        # mean square amplitude: without this, large swings started the least squares far off,
        # which cost ~45 iterations and at 80-160 deg ended in wrong minima (-19 % at 130 deg).
        centred = x - centre
        window = np.hanning(len(x))
        with np.errstate(over="ignore", invalid="ignore"):
            r2 = 2.0 * float(np.sum(window * centred**2) / np.sum(window))
        if r2 < np.pi**2:  # a swing short of the top (not NaN, not absurd units)
            wd0 = wd0 / (1.0 - _C2 * r2 + _C4 * r2 * r2)
    envelope = np.exp(-sigma0 * tau)
    basis = np.column_stack(
        [envelope * np.cos(wd0 * tau), envelope * np.sin(wd0 * tau), np.ones_like(tau)]
    )
    (a0, b0, c0), *_ = np.linalg.lstsq(basis, x, rcond=None)

    def model(tau_, *p):
        if not amplitude_law:
            return _linear_model(tau_, *p)
        return _pendulum_model(tau_, *p)

    def jac(tau_, *p):
        if not amplitude_law:
            return _linear_jacobian(tau_, p)
        return _jacobian(tau_, p, kappa=None)[0]

    params, pcov = curve_fit(
        model, tau, x, p0=[sigma0, wd0, a0, b0, c0], jac=jac, method="lm", maxfev=2000
    )
    sigma, wd, a, b, c = params
    if wd < 0:  # the same curve with the phase reversed
        wd, b = -wd, -b
        params = np.array([sigma, wd, a, b, c])
        flip = np.diag([1.0, -1.0, 1.0, -1.0, 1.0])
        pcov = flip @ pcov @ flip
    if amplitude_law:
        jacobian, d_kappa = _jacobian(tau, params)
    else:  # no amplitude law, so no error in it
        jacobian, d_kappa = _linear_jacobian(tau, params), np.zeros_like(tau)
    residuals = x - model(tau, *params)
    dof = max(1, len(x) - 5)
    variance = float(residuals @ residuals) / dof
    # curve_fit's pcov is (J^T J)^-1 s^2: right for white residuals only. The
    # rig's IMU is a complementary filter (noise correlated over ~0.5 s) and
    # drag makes the envelope non-exponential (structured residuals), so the
    # sandwich (J^T J)^-1 J^T Omega J (J^T J)^-1, with Omega from the
    # residuals' autocovariance (a HAC estimate, Newey–West weights), replaces
    # it. scipy has no HAC option, hence this custom step; it starts from
    # pcov, so with white residuals it is curve_fit's own covariance.
    bread = pcov / variance
    lags = max(1, min(len(x) // 10, int(round(HAC_WINDOW / (t[1] - t[0])))))
    covariance = bread @ _hac_meat(jacobian, residuals, lags) @ bread
    # The tapered autocovariances make the HAC estimate ~7 % low for white
    # residuals (measured over 60 seeds); never claim less than pcov.
    if np.trace(covariance[:2, :2] @ np.linalg.inv(pcov[:2, :2])) < 2.0:
        covariance = pcov.copy()
    # Model error: the frequency law is in the *true* swing amplitude, and a
    # sensor's scale error (the complementary filter's gain at omega_d is off
    # by ~1-2 %) rescales the measured one. A relative error delta in the
    # coefficient of a^2 moves the estimates by -(J^T J)^-1 J^T (dx/dkappa) delta.
    sensitivity = bread @ (jacobian.T @ d_kappa)
    shift = AMPLITUDE_LAW_UNCERTAINTY * sensitivity
    covariance = covariance + np.outer(shift, shift)
    wn = float(np.hypot(sigma, wd))
    zeta = float(sigma / wn)
    # Gradients of omega_n and zeta with respect to (sigma, omega_d).
    grad_wn = np.array([sigma / wn, wd / wn])
    grad_zeta = np.array([1 / wn - sigma**2 / wn**3, -sigma * wd / wn**3])
    cov2 = covariance[:2, :2]
    white2 = pcov[:2, :2]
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
        model=MODEL if amplitude_law else LINEAR_MODEL,
        decay_rate_std=float(np.sqrt(cov2[0, 0])),
        damped_frequency_std=float(np.sqrt(cov2[1, 1])),
        white_natural_frequency_std=float(np.sqrt(grad_wn @ white2 @ grad_wn)),
    )
