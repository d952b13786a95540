"""Matignon's stability test for commensurate-order systems.

A commensurate system has a denominator Σ a_k s^(k q) = P(λ) with λ = s^q.
Matignon's theorem: the system is stable if and only if every root λ_i of the
pseudo-polynomial P satisfies |arg λ_i| > q π / 2. The condition holds as
stated for 0 < q < 2 (for 1 ≤ q < 2 it is the usual extension of the
theorem); for q ≥ 2 it can never hold, which is right: some pole then lies
in the closed right half-plane of the principal sheet.
"""

from __future__ import annotations

import numpy as np

__all__ = ["MATIGNON_MARGIN", "matignon_stable", "pseudo_polynomial_roots"]

MATIGNON_MARGIN = 1e-9
"""Roots closer than this (rad) to the boundary |arg λ| = qπ/2 count as not stable."""


def _coefficients(coefficients_in_lambda) -> np.ndarray:
    c = np.atleast_1d(np.asarray(coefficients_in_lambda, dtype=float))
    if c.ndim != 1 or c.size == 0 or not np.all(np.isfinite(c)):
        raise ValueError("matignon: coefficients must be a non-empty 1-D array of finite numbers")
    nonzero = np.flatnonzero(c)
    if nonzero.size == 0:
        raise ValueError("matignon: the pseudo-polynomial is identically zero")
    return c[nonzero[0] :]


def pseudo_polynomial_roots(coefficients_in_lambda) -> np.ndarray:
    """Roots λ_i of the pseudo-polynomial P(λ) = Σ c_k λ^(n - k).

    Parameters
    ----------
    coefficients_in_lambda : array_like
        Coefficients of P in λ = s^q, highest power first (numpy.roots order).

    Returns
    -------
    numpy.ndarray
        The complex roots in λ.
    """
    return np.roots(_coefficients(coefficients_in_lambda)).astype(complex)


def matignon_stable(coefficients_in_lambda, q: float) -> bool:
    """Matignon's verdict for the denominator P(s^q).

    Parameters
    ----------
    coefficients_in_lambda : array_like
        Coefficients of P in λ = s^q, highest power first.
    q : float
        Commensurate order q > 0.

    Returns
    -------
    bool
        True when every root satisfies |arg λ_i| > q π / 2 (with the margin
        :data:`MATIGNON_MARGIN`); a root at λ = 0 (a pole at s = 0) is not
        stable.
    """
    if not np.isfinite(q) or q <= 0:
        raise ValueError(f"matignon: commensurate order q must be positive, got {q!r}")
    roots = pseudo_polynomial_roots(coefficients_in_lambda)
    if roots.size == 0:
        return True
    scale = max(1.0, float(np.max(np.abs(roots))))
    if np.any(np.abs(roots) <= 1e-14 * scale):
        return False
    return bool(np.all(np.abs(np.angle(roots)) > q * np.pi / 2 + MATIGNON_MARGIN))
