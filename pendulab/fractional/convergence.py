"""Errors of a discretized fractional operator against its exact value, and their observed order.

A discretization of step h has error ≈ C h^p; :func:`observed_order` fits p
to the errors of a sequence of steps (least squares in log–log), and
:func:`discretization_errors` measures those errors for an operator of
:mod:`~pendulab.fractional.operators` applied to a
:class:`~pendulab.fractional.power_functions.PowerSum`, whose exact
derivative is known.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
from numpy.typing import ArrayLike

from .power_functions import PowerSum

__all__ = ["observed_order", "discretization_errors"]


def observed_order(steps: ArrayLike, errors: ArrayLike) -> float:
    """The slope p of log |error| against log h: the observed order of accuracy.

    Parameters
    ----------
    steps : array_like
        Steps h (s), > 0, at least two distinct.
    errors : array_like
        Errors at those steps, nonzero and finite.

    Returns
    -------
    float
        p, dimensionless (1 for a first-order method).
    """
    steps = np.asarray(steps, dtype=float)
    errors = np.abs(np.asarray(errors, dtype=float))
    if steps.shape != errors.shape or steps.ndim != 1 or np.unique(steps).size < 2:
        raise ValueError("observed_order: need 1-D steps and errors of the same length (>= 2)")
    if np.any(steps <= 0) or not np.all(np.isfinite(errors)) or np.any(errors == 0):
        raise ValueError("observed_order: steps must be > 0 and errors finite and nonzero")
    return float(np.polyfit(np.log(steps), np.log(errors), 1)[0])


def discretization_errors(
    operator: Callable[..., np.ndarray],
    f: PowerSum,
    t_end: float,
    steps: ArrayLike,
    *,
    order: float,
    exact: float | None = None,
    **options,
) -> np.ndarray:
    """Errors at t_end of ``operator(samples, order, h, **options)`` for several steps h.

    Parameters
    ----------
    operator : callable
        E.g. :func:`~pendulab.fractional.grunwald_letnikov`; called with the
        samples f(n h), n = 0 … t_end/h, the order and h; its last value is
        compared.
    f : PowerSum
        The function.
    t_end : float
        Where the error is measured (s), > 0; a whole number of every step.
    steps : array_like
        Steps h (s).
    order : float
        Passed to the operator.
    exact : float, optional
        The exact value at t_end; by default ``f.differintegral(order)(t_end)``
        (right for operators where a negative order is an integral, such as
        :func:`~pendulab.fractional.grunwald_letnikov`).
    **options
        Passed to the operator (e.g. ``method="bdf2"``).

    Returns
    -------
    numpy.ndarray
        Signed errors (operator − exact), one per step.
    """
    t_end = float(t_end)
    if not (math.isfinite(t_end) and t_end > 0):
        raise ValueError(f"discretization_errors: t_end must be finite and > 0, got {t_end}")
    if exact is None:
        exact = float(f.differintegral(order)(t_end))
    errors = []
    for h in np.asarray(steps, dtype=float):
        n = round(t_end / h)
        if n < 1 or abs(n * h - t_end) > 1e-9 * t_end:
            raise ValueError(
                f"discretization_errors: t_end = {t_end} is not a multiple of h = {h}"
            )
        samples = f(np.arange(n + 1) * h)
        errors.append(operator(samples, order, h, **options)[-1] - exact)
    return np.asarray(errors)
