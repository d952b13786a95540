"""Memory of the fractional derivative: how the past enters, and what forgetting it costs.

The Grünwald–Letnikov weights w_l = (−1)^l binom(α, l) of
:func:`~pendulab.fractional.grunwald_letnikov_weights` decay like
l^{−1−α}/Γ(−α) (:func:`weight_asymptote`): every past sample enters the
derivative at t, less and less. Podlubny's short-memory principle keeps only
the last L seconds (the ``memory`` argument of the operators); for
0 < α < 1 and |f| ≤ M its error at t ≥ L is at most

    M (L^{−α} − t^{−α}) / Γ(1 − α)  <  M L^{−α} / Γ(1 − α),

with equality for a constant f (:func:`short_memory_error_bound`), so a
tolerance ε needs L ≥ (M / (ε Γ(1 − α)))^{1/α} (:func:`memory_for_accuracy`).
For an integral the kernel grows instead, and no memory length is enough.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike
from scipy.special import gamma

__all__ = ["weight_asymptote", "short_memory_error_bound", "memory_for_accuracy"]


def _derivative_order(alpha: float, where: str) -> float:
    alpha = float(alpha)
    if not (math.isfinite(alpha) and 0 < alpha < 1):
        raise ValueError(f"{where}: alpha must be in (0, 1), got {alpha}")
    return alpha


def _positive(value: float, name: str, where: str) -> float:
    value = float(value)
    if not (math.isfinite(value) and value > 0):
        raise ValueError(f"{where}: {name} must be finite and > 0, got {value}")
    return value


def weight_asymptote(alpha: float, lags: ArrayLike) -> np.ndarray:
    """The large-lag form l^{−1−α}/Γ(−α) of the Grünwald–Letnikov weights.

    Parameters
    ----------
    alpha : float
        Order, positive and not an integer (for an integer the weights end).
    lags : array_like
        l ≥ 1.

    Returns
    -------
    numpy.ndarray
        The asymptote, dimensionless; the relative error is O(1/l).
    """
    alpha = float(alpha)
    if not math.isfinite(alpha) or alpha <= 0 or float(alpha).is_integer():
        raise ValueError(f"weight_asymptote: alpha must be > 0 and not an integer, got {alpha}")
    lags = np.asarray(lags, dtype=float)
    if np.any(lags < 1):
        raise ValueError("weight_asymptote: lags must be >= 1")
    return lags ** (-1 - alpha) / gamma(-alpha)


def short_memory_error_bound(
    alpha: float, t: ArrayLike, memory: ArrayLike, sup_f: float = 1.0
) -> np.ndarray:
    """Largest error of the short-memory derivative: M (L^{−α} − t^{−α})/Γ(1 − α), t ≥ L.

    Parameters
    ----------
    alpha : float
        Order of the derivative, 0 < α < 1.
    t : array_like
        Times (s), ≥ 0; the error is 0 for t ≤ L.
    memory : array_like
        L (s), > 0 (broadcast against t).
    sup_f : float, optional
        M, a bound on |f| over [0, t − L] (units of f).

    Returns
    -------
    numpy.ndarray
        The bound (units of f per s^α), attained by f ≡ M.
    """
    alpha = _derivative_order(alpha, "short_memory_error_bound")
    memory = np.asarray(memory, dtype=float)
    if not (np.all(np.isfinite(memory)) and np.all(memory > 0)):
        raise ValueError("short_memory_error_bound: memory must be finite and > 0 (s)")
    sup_f = _positive(sup_f, "sup_f", "short_memory_error_bound")
    t = np.asarray(t, dtype=float)
    if np.any(t < 0):
        raise ValueError("short_memory_error_bound: times must be >= 0")
    later = np.maximum(t, memory)
    return sup_f * (memory**-alpha - later**-alpha) / gamma(1 - alpha)


def memory_for_accuracy(alpha: float, tolerance: float, sup_f: float = 1.0) -> float:
    """The memory length L = (M / (ε Γ(1 − α)))^{1/α} that keeps the error below ε at all t.

    Parameters
    ----------
    alpha : float
        Order of the derivative, 0 < α < 1.
    tolerance : float
        ε, > 0 (units of f per s^α).
    sup_f : float, optional
        M, a bound on |f| (units of f).

    Returns
    -------
    float
        L (s).
    """
    alpha = _derivative_order(alpha, "memory_for_accuracy")
    tolerance = _positive(tolerance, "tolerance", "memory_for_accuracy")
    sup_f = _positive(sup_f, "sup_f", "memory_for_accuracy")
    return float((sup_f / (tolerance * gamma(1 - alpha))) ** (1 / alpha))
