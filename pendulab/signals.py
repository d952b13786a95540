"""Features of sampled signals: extrema, rest value, envelope, settling and level crossings.

These work on plain arrays (time in s, signals in their own units) and know
nothing about recordings or plants, so that every layer above can use them.
Peak finding is :func:`scipy.signal.find_peaks`; smoothing is
:func:`scipy.ndimage.median_filter`.
"""

from __future__ import annotations

import numpy as np
from scipy.ndimage import median_filter
from scipy.signal import find_peaks

__all__ = [
    "crossing_indices",
    "oscillation_centre",
    "count_oscillations",
    "extrema",
    "rest_value",
    "peak_envelope",
    "settling_time",
    "level_crossings",
    "reversal_fraction",
    "alternation_amplitude",
]


def _final_value(x: np.ndarray) -> float:
    """Where a signal ends: the median of its last tenth (its unit)."""
    return float(np.median(x[-max(1, len(x) // 10) :]))


def crossing_indices(
    signal: np.ndarray, hysteresis: float = 0.1, rest: float | None = None
) -> np.ndarray:
    """Indices where a signal changes sign about its rest value, ignoring noise.

    The rest value is ``rest`` if given, else the final value: the median of
    the last tenth (right for a step response or a swing that has died out;
    :func:`oscillation_centre` for one cut mid-swing). A sample counts only if
    it lies outside a band of ``hysteresis`` times the largest excursion, so
    sensor noise near the rest value does not count as crossings.

    Parameters
    ----------
    signal : array_like
        The samples (any unit).
    hysteresis : float
        Half-width of the dead band, relative to the largest excursion.
    rest : float, optional
        The value crossed (the signal's unit).

    Returns
    -------
    numpy.ndarray
        Index of the first sample past each crossing.
    """
    x = np.asarray(signal, dtype=float)
    if rest is None:
        rest = _final_value(x)
    x = x - rest
    band = hysteresis * float(np.max(np.abs(x)))
    if band == 0.0:
        return np.zeros(0, dtype=int)
    outside = np.flatnonzero(np.abs(x) > band)
    signs = np.sign(x[outside])
    changes = np.flatnonzero(signs[1:] != signs[:-1]) + 1
    return outside[changes]


def oscillation_centre(signal: np.ndarray, hysteresis: float = 0.1) -> float:
    """The value an oscillation swings about, whether or not it has died out by the end.

    The median of the samples from the first crossing of the overall median
    on: whole swings about the centre, and the rest at the end if the swing
    has stopped. Unlike the final value (the last tenth's median), it holds
    for a record cut mid-swing, and, unlike the overall median, for one that
    starts with the pendulum held at its release angle.

    Parameters
    ----------
    signal : array_like
        The samples (any unit).
    hysteresis : float
        Dead band of the crossing, as for :func:`crossing_indices`.

    Returns
    -------
    float
        The centre (the signal's unit); the final value (the last tenth's median) if the
        overall median is not crossed both ways.
    """
    x = np.asarray(signal, dtype=float)
    median = float(np.median(x))
    crossings = crossing_indices(x, hysteresis, rest=median)
    if len(crossings) < 2:  # no swing back and forth: where it ends
        return _final_value(x)
    return float(np.median(x[crossings[0] :]))


def count_oscillations(signal: np.ndarray) -> int:
    """Number of crossings of the final value, with hysteresis (see :func:`crossing_indices`).

    Parameters
    ----------
    signal : array_like
        The samples.

    Returns
    -------
    int
        Half periods seen.
    """
    return len(crossing_indices(signal))


def extrema(t: np.ndarray, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Times and signed values of the extrema of an oscillation about zero, one per half period.

    The peaks of ``|x|`` are found by :func:`scipy.signal.find_peaks` with a
    minimum distance of three quarters of the half period, so that noise on a
    lobe cannot give it two peaks while consecutive lobes both keep theirs. The
    half period is the median interval between crossings of zero counted with
    :func:`crossing_indices`' dead band: noise about zero, dense at a fast
    sample rate, would otherwise add crossings and halve it. The first and last
    lobes, cut by the ends of the record (its first and last zero crossings),
    are dropped.

    Parameters
    ----------
    t : array_like
        Sample times (s).
    x : array_like
        Signal oscillating about zero.

    Returns
    -------
    times : numpy.ndarray
        Times of the extrema (s).
    values : numpy.ndarray
        ``x`` at those times, with its sign.
    """
    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float)
    zero_crossings = np.flatnonzero(np.signbit(x[1:]) != np.signbit(x[:-1])) + 1
    swings = crossing_indices(x, rest=0.0)
    if len(zero_crossings) < 2 or len(swings) < 2:
        return np.zeros(0), np.zeros(0)
    half_period = float(np.median(np.diff(swings)))
    peaks, _ = find_peaks(np.abs(x), distance=max(1, int(0.75 * half_period)))
    # Keep the peaks of complete lobes: between the first and last zero crossings.
    inside = (peaks > zero_crossings[0]) & (peaks < zero_crossings[-1])
    peaks = peaks[inside]
    return t[peaks], x[peaks]


def rest_value(t: np.ndarray, theta: np.ndarray) -> float:
    """The value a damped oscillation settles to, from its extrema.

    The extrema of ``c + e^{-sigma t}(A cos wd t + B sin wd t)`` form a
    geometric sequence about ``c``, so three consecutive ones ``P0, P1, P2``
    give it exactly: ``c = (P0 P2 - P1^2) / (P0 + P2 - 2 P1)``. The median
    over the record is returned. A first guess (:func:`oscillation_centre`)
    only serves to find the extrema.

    Parameters
    ----------
    t : array_like
        Sample times (s).
    theta : array_like
        A free response (rad).

    Returns
    -------
    float
        The rest value (rad).
    """
    t = np.asarray(t, dtype=float)
    x = np.asarray(theta, dtype=float)
    guess = oscillation_centre(x)
    _, values = extrema(t, x - guess)
    if len(values) < 3:
        return guess
    p0, p1, p2 = values[:-2], values[1:-1], values[2:]
    return guess + float(np.median((p0 * p2 - p1**2) / (p0 + p2 - 2 * p1)))


def peak_envelope(t: np.ndarray, theta: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Times and magnitudes of the extrema of ``|theta - rest|``, one per half period.

    Parameters
    ----------
    t : array_like
        Sample times (s).
    theta : array_like
        A free response (rad).

    Returns
    -------
    times : numpy.ndarray
        Times of the extrema (s).
    magnitudes : numpy.ndarray
        ``|theta - rest|`` there (rad), with the rest value of :func:`rest_value`.
    """
    t = np.asarray(t, dtype=float)
    x = np.asarray(theta, dtype=float)
    times, values = extrema(t, x - rest_value(t, x))
    return times, np.abs(values)


def settling_time(
    t: np.ndarray,
    response: np.ndarray,
    start_time: float,
    band: float = 0.02,
    smoothing: int = 5,
) -> float:
    """Time from ``start_time`` until a response last leaves ``final +/- band |final|``.

    The final value is the mean of the last 20 % of the samples after the
    start. The response is first smoothed by a running median of ``smoothing``
    samples, so that single noisy or quantized samples do not count as leaving
    the band.

    Parameters
    ----------
    t : array_like
        Sample times (s).
    response : array_like
        The response, with its initial rest value removed.
    start_time : float
        When the input stepped (s).
    band : float
        Relative half-width of the settling band.
    smoothing : int
        Length of the running median (samples); 1 for none.

    Returns
    -------
    float
        Settling time (s), measured from ``start_time``.
    """
    t = np.asarray(t, dtype=float)
    after = t >= start_time
    y = median_filter(np.asarray(response, dtype=float), size=smoothing, mode="nearest")[after]
    tt = t[after]
    if len(tt) == 0:
        raise ValueError(f"no samples after the start time {start_time:g} s")
    final = float(np.mean(y[-max(3, len(y) // 5) :]))
    outside = np.flatnonzero(np.abs(y - final) > band * abs(final))
    if len(outside) == 0:
        return float(tt[0] - start_time)
    last = outside[-1]
    return float(tt[min(last + 1, len(tt) - 1)] - start_time)


def level_crossings(
    x: np.ndarray, values: np.ndarray, level: float, log_x: bool = True
) -> np.ndarray:
    """Abscissas where ``values`` crosses ``level``, by linear interpolation.

    Parameters
    ----------
    x : array_like
        Increasing abscissas, e.g. frequencies (rad/s).
    values : array_like
        The curve at ``x``.
    level : float
        The level to cross.
    log_x : bool
        Interpolate in ``log(x)`` (right for frequency axes).

    Returns
    -------
    numpy.ndarray
        One abscissa per crossing, in increasing order.
    """
    w = np.asarray(x, dtype=float)
    v = np.asarray(values, dtype=float) - level
    i = np.flatnonzero(np.sign(v[1:]) != np.sign(v[:-1]))
    axis = np.log(w) if log_x else w
    fraction = v[i] / (v[i] - v[i + 1])
    crossing = axis[i] + fraction * (axis[i + 1] - axis[i])
    return np.exp(crossing) if log_x else crossing


def reversal_fraction(x: np.ndarray) -> float:
    """Fraction of samples at which a signal turns back: its increment changes sign.

    A smooth signal turns back twice per period; a signal that alternates
    every sample (a pole at ``z = -1``) turns back at nearly every sample.

    Parameters
    ----------
    x : array_like
        The samples (at least three).

    Returns
    -------
    float
        Between 0 and 1.
    """
    steps = np.sign(np.diff(np.asarray(x, dtype=float)))
    if len(steps) < 2:
        raise ValueError("reversal_fraction needs at least three samples")
    return float(np.mean(steps[1:] != steps[:-1]))


def alternation_amplitude(t: np.ndarray, x: np.ndarray, start: float, window: float) -> np.ndarray:
    """Size of a sample-to-sample alternation: half the mean step, in consecutive windows.

    A signal that alternates ``c ± a`` every sample (a pole at ``z = -1``)
    steps by ``2a`` each sample, so half its mean absolute step is ``a``; a
    smooth signal's steps are much smaller.

    Parameters
    ----------
    t : array_like
        Sample times (s), increasing.
    x : array_like
        The samples (any unit).
    start : float
        Time the first window starts (s).
    window : float
        Length of each window (s); windows that do not fit before ``t[-1]``
        are dropped.

    Returns
    -------
    numpy.ndarray
        Half the mean absolute step in each window (unit of ``x``).
    """
    t = np.asarray(t, dtype=float)
    half_step = np.abs(np.diff(np.asarray(x, dtype=float))) / 2
    if window <= 0:
        raise ValueError(f"window must be positive, got {window:g} s")
    starts = np.arange(start, t[-1] - window + 1e-9, window)
    if starts.size == 0:
        raise ValueError(f"no window of {window:g} s fits between {start:g} s and {t[-1]:g} s")
    return np.array([half_step[(t[1:] >= a) & (t[1:] < a + window)].mean() for a in starts])
