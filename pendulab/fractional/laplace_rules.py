"""The Laplace transforms of the Riemann–Liouville and Caputo derivatives, from initial values.

For n − 1 < α ≤ n (n = ⌈α⌉), with F the transform of f (Podlubny 1999, §2.8):

    L{D^α f}(s)  = s^α F(s) − Σ_{k=0}^{n−1} s^k [D^{α−k−1} f](0⁺),
    L{ᶜD^α f}(s) = s^α F(s) − Σ_{k=0}^{n−1} s^{α−k−1} f^{(k)}(0⁺).

The Riemann–Liouville rule needs fractional initial values, the Caputo rule
the ordinary ones. Here f is a
:class:`~pendulab.fractional.power_functions.PowerSum`, whose derivatives and
their transforms are exact, so each rule can be checked against the direct
transform of the derivative (tests/fractional/test_laplace_rules.py).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

from .power_functions import PowerSum

__all__ = [
    "riemann_liouville_initial_values",
    "caputo_initial_values",
    "riemann_liouville_transform",
    "caputo_transform",
]


def _terms(alpha: float, where: str) -> int:
    alpha = float(alpha)
    if not (math.isfinite(alpha) and alpha > 0):
        raise ValueError(f"{where}: alpha must be finite and > 0, got {alpha}")
    return math.ceil(alpha - 1e-12)


def _finite(values: list[float], where: str) -> list[float]:
    for k, value in enumerate(values):
        if not math.isfinite(value):
            raise ValueError(f"{where}: initial value k = {k} is infinite")
    return values


def riemann_liouville_initial_values(f: PowerSum, alpha: float) -> list[float]:
    """The values [D^{α−k−1} f](0⁺), k = 0 … n − 1, of the Riemann–Liouville rule.

    Parameters
    ----------
    f : PowerSum
        The function.
    alpha : float
        Order α > 0.

    Returns
    -------
    list of float
        One value per k (units of f times s^{k+1−α}).

    Raises
    ------
    ValueError
        If one of them is infinite (the rule does not apply).
    """
    n = _terms(alpha, "riemann_liouville_initial_values")
    values = [f.differintegral(alpha - k - 1).value_at_zero() for k in range(n)]
    return _finite(values, "riemann_liouville_initial_values")


def caputo_initial_values(f: PowerSum, alpha: float) -> list[float]:
    """The values f^{(k)}(0⁺), k = 0 … n − 1, of the Caputo rule.

    Parameters
    ----------
    f : PowerSum
        The function.
    alpha : float
        Order α > 0.

    Returns
    -------
    list of float
        One value per k (units of f per s^k).

    Raises
    ------
    ValueError
        If one of them is infinite.
    """
    n = _terms(alpha, "caputo_initial_values")
    values = [f.differintegral(k).value_at_zero() for k in range(n)]
    return _finite(values, "caputo_initial_values")


def riemann_liouville_transform(f: PowerSum, alpha: float, s: ArrayLike) -> np.ndarray:
    """L{D^α f}(s) by the rule s^α F(s) − Σ_{k=0}^{n−1} s^k [D^{α−k−1} f](0⁺).

    Parameters
    ----------
    f : PowerSum
        The function.
    alpha : float
        Order α > 0.
    s : array_like
        Complex frequencies, Re s > 0 (rad/s).

    Returns
    -------
    numpy.ndarray
        The transform, complex (principal branch of s^α).
    """
    s = np.asarray(s, dtype=complex)
    values = riemann_liouville_initial_values(f, alpha)
    out = np.exp(alpha * np.log(s)) * f.laplace(s)
    for k, value in enumerate(values):
        out = out - s**k * value
    return out


def caputo_transform(f: PowerSum, alpha: float, s: ArrayLike) -> np.ndarray:
    """L{ᶜD^α f}(s) by the rule s^α F(s) − Σ_{k=0}^{n−1} s^{α−k−1} f^{(k)}(0⁺).

    Parameters
    ----------
    f : PowerSum
        The function.
    alpha : float
        Order α > 0.
    s : array_like
        Complex frequencies, Re s > 0 (rad/s).

    Returns
    -------
    numpy.ndarray
        The transform, complex (principal branch).
    """
    s = np.asarray(s, dtype=complex)
    values = caputo_initial_values(f, alpha)
    log_s = np.log(s)
    out = np.exp(alpha * log_s) * f.laplace(s)
    for k, value in enumerate(values):
        out = out - np.exp((alpha - k - 1) * log_s) * value
    return out
