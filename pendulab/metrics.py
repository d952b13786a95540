"""Figures of merit: a model against a measurement, and a response against its criteria."""

from __future__ import annotations

import numpy as np

__all__ = [
    "percent_error",
    "fit_percent",
    "rms",
    "best_scale",
    "rise_time",
    "integral_criteria",
]


def rms(x: np.ndarray) -> float:
    """Root mean square.

    Parameters
    ----------
    x : array_like
        Samples of a signal (any unit).

    Returns
    -------
    float
        ``sqrt(mean(x**2))``, in the unit of ``x``.
    """
    x = np.asarray(x, dtype=float)
    return float(np.sqrt(np.mean(x**2)))


def percent_error(measured: np.ndarray, simulated: np.ndarray) -> float:
    """Relative error norm ``100 ||y - y_model||_2 / ||y||_2`` (%).

    This is the error measure used for Table 1 of the lab report; the report
    does not define its own, so the number is ours, not a reproduction.

    Parameters
    ----------
    measured : array_like
        Measured response ``y`` (any unit, e.g. rad).
    simulated : array_like
        Model response ``y_model`` at the same samples, in the same unit.

    Returns
    -------
    float
        The relative error (percent).

    Raises
    ------
    ValueError
        If ``measured`` is identically zero.
    """
    y = np.asarray(measured, dtype=float)
    error = y - np.asarray(simulated, dtype=float)
    norm = float(np.linalg.norm(y))
    if norm == 0:
        raise ValueError("the measured signal is identically zero")
    return 100.0 * float(np.linalg.norm(error)) / norm


def fit_percent(measured: np.ndarray, simulated: np.ndarray) -> float:
    """MATLAB's ``compare`` fit, ``100 (1 - ||y - y_model|| / ||y - mean(y)||)`` (%).

    Parameters
    ----------
    measured : array_like
        Measured response ``y`` (any unit, e.g. rad).
    simulated : array_like
        Model response ``y_model`` at the same samples, in the same unit.

    Returns
    -------
    float
        The fit (percent); 100 for a perfect model, negative for a model
        worse than the mean of the measurement.

    Raises
    ------
    ValueError
        If ``measured`` is constant.
    """
    y = np.asarray(measured, dtype=float)
    error = y - np.asarray(simulated, dtype=float)
    spread = float(np.linalg.norm(y - y.mean()))
    if spread == 0:
        raise ValueError("the measured signal is constant: the fit percentage is undefined")
    return 100.0 * (1.0 - float(np.linalg.norm(error)) / spread)


def best_scale(measured: np.ndarray, unit_response: np.ndarray) -> float:
    """The least-squares ``c`` in ``measured ~ c * unit_response``: ``<y, y1> / <y1, y1>``.

    Used where a response is linear in one unknown, such as the strength of a
    tap on the pendulum.

    Parameters
    ----------
    measured : array_like
        Measured response ``y`` (any unit, e.g. rad).
    unit_response : array_like
        Response ``y1`` of the model to a unit value of the unknown, at the
        same samples.

    Returns
    -------
    float
        The scale ``c`` (unit of ``y`` per unit of ``y1``).

    Raises
    ------
    ValueError
        If ``unit_response`` is identically zero.
    """
    y1 = np.asarray(unit_response, dtype=float)
    energy = float(y1 @ y1)
    if energy == 0:
        raise ValueError("the unit response is identically zero")
    return float(np.asarray(measured, dtype=float) @ y1) / energy


def rise_time(t, y, low: float = 0.1, high: float = 0.9) -> float | None:
    """Time for |y| to climb from ``low`` to ``high`` of its first peak: the 10–90 % rise.

    For a response that starts at rest and is pushed away from zero (a
    regulator hit by a disturbance) this is the usual step-response rise
    time applied to the first excursion: it measures how fast the
    disturbance acts against the controller, whatever the sign, and does
    not depend on the later, slower return. The crossings are interpolated
    linearly between samples.

    Parameters
    ----------
    t : array_like
        Increasing sample times (s).
    y : array_like
        The response (any unit), starting near 0.
    low, high : float, default 0.1 and 0.9
        Fractions of the first peak's magnitude, 0 ≤ low < high ≤ 1.

    Returns
    -------
    float or None
        The rise time (s); None if y never leaves zero.
    """
    t, y = np.asarray(t, float), np.abs(np.asarray(y, float))
    if t.shape != y.shape or t.ndim != 1 or t.size < 2:
        raise ValueError("rise_time: t and y must be 1-D arrays of the same length (>= 2)")
    if not 0 <= low < high <= 1:
        raise ValueError(f"rise_time: need 0 <= low < high <= 1, got {low!r}, {high!r}")
    if not np.all(np.isfinite(y)) or y.max() == 0:
        return None
    falling = np.flatnonzero(np.diff(y) < 0)
    first_peak = int(falling[0]) if falling.size else y.size - 1
    peak = y[first_peak]

    def crossing(level: float) -> float:
        i = int(np.argmax(y[: first_peak + 1] >= level))
        if i == 0:
            return float(t[0])
        return float(t[i - 1] + (level - y[i - 1]) / (y[i] - y[i - 1]) * (t[i] - t[i - 1]))

    return crossing(high * peak) - crossing(low * peak)


def integral_criteria(t, e) -> dict[str, float]:
    """IAE, ISE and ITAE of an error signal, by the trapezoidal rule.

    IAE = ∫ |e| dt, ISE = ∫ e² dt, ITAE = ∫ t |e| dt over the samples' span.
    For the regulator the error is −θ: IAE and ISE weigh the whole response,
    ITAE penalizes what is left late (slow settling, drift).

    Parameters
    ----------
    t : array_like
        Increasing sample times (s).
    e : array_like
        The error (e.g. rad).

    Returns
    -------
    dict
        ``{"iae": rad·s, "ise": rad²·s, "itae": rad·s²}`` (in the error's unit).
    """
    t, e = np.asarray(t, float), np.asarray(e, float)
    if t.shape != e.shape or t.ndim != 1 or t.size < 2:
        raise ValueError("integral_criteria: t and e must be 1-D arrays of the same length (>= 2)")
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(e))):
        raise ValueError("integral_criteria: t and e must be finite")
    magnitude = np.abs(e)
    return {
        "iae": float(np.trapezoid(magnitude, t)),
        "ise": float(np.trapezoid(e * e, t)),
        "itae": float(np.trapezoid((t - t[0]) * magnitude, t)),
    }
