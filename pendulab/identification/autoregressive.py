"""Autoregressive models of a free response: AR(2) least squares and instrumental variables.

The least-squares fit is the report's; instrumental variables remove its bias.

A sampled free response of a second-order system obeys
``theta(k+2) = c1 theta(k+1) + c2 theta(k)`` exactly; the report fits
``[c1, c2]`` by least squares (§2.2.1) and maps the roots of
``z^2 - c1 z - c2`` to continuous poles with ``s = ln(z) / Ts``.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "ar2_least_squares",
    "ar2_instrumental_variables",
    "ar_discrete_poles",
    "discrete_to_continuous_poles",
]


def ar2_least_squares(theta: np.ndarray) -> np.ndarray:
    """Ordinary least squares for ``theta(k+2) = c1 theta(k+1) + c2 theta(k)`` (report §2.2.1).

    Returns ``[c1, c2] = [-a, -b]`` in the report's notation, where the
    discrete characteristic polynomial is ``z^2 + a z + b``.

    Parameters
    ----------
    theta : array_like
        Uniformly sampled free response (rad).

    Returns
    -------
    numpy.ndarray
        ``[c1, c2]`` (dimensionless).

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

    Parameters
    ----------
    theta : array_like
        Uniformly sampled free response (rad).
    lag : int, default 2
        How many samples older than the regressors the instruments are
        (samples), ``>= 1``.

    Returns
    -------
    numpy.ndarray
        ``[c1, c2]`` (dimensionless).

    Raises
    ------
    ValueError
        If ``lag`` is less than 1.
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
    """Roots of ``z^2 - c1 z - c2``, upper half-plane first.

    Parameters
    ----------
    coefficients : array_like
        ``[c1, c2]``, as returned by :func:`ar2_least_squares` (dimensionless).

    Returns
    -------
    numpy.ndarray
        The two discrete poles ``z`` (complex, dimensionless), sorted by
        decreasing imaginary part.
    """
    c1, c2 = coefficients
    poles = np.roots([1.0, -c1, -c2]).astype(complex)
    return poles[np.argsort(-poles.imag)]


def discrete_to_continuous_poles(poles: np.ndarray, sample_time: float) -> np.ndarray:
    """Map discrete poles to continuous ones with ``s = ln(z) / Ts`` (rad/s).

    Parameters
    ----------
    poles : array_like
        Discrete poles ``z`` (complex, dimensionless).
    sample_time : float
        Sample time ``Ts`` (s).

    Returns
    -------
    numpy.ndarray
        Continuous poles ``s`` (complex, rad/s), principal branch of the
        logarithm.
    """
    return np.log(np.asarray(poles, dtype=complex)) / sample_time
