"""Figures of merit that compare a model's response with a measurement."""

from __future__ import annotations

import numpy as np

__all__ = ["percent_error", "fit_percent", "rms", "best_scale"]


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
