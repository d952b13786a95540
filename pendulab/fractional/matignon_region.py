"""The regions of the λ-plane (λ = s^q) that Matignon's theorem and the principal sheet define.

For a commensurate system H(s) = N(s^q)/D(s^q), each root λ_i of D lies in
one of three regions (the thesis' Fig. 42):

* ``"unstable"``: |arg λ| < qπ/2. On the principal sheet of s (−π < arg s ≤ π)
  the root is a pole s = λ^{1/q} with Re s ≥ 0: the response grows (or does
  not decay).
* ``"stable"``: qπ/2 < |arg λ| < qπ. The pole s = λ^{1/q} is in the open left
  half-plane: a decaying, oscillating mode, as an integer-order pole.
* ``"hyper-damped"``: |arg λ| ≥ qπ, possible only when q < 1. No s on the
  principal sheet has s^q = λ: the root is a pole of no physical mode, and it
  adds only a slow, algebraically decaying, non-oscillating term.

Roots within :data:`~pendulab.fractional.matignon.MATIGNON_MARGIN` of
|arg λ| = qπ/2 are ``"marginal"`` (not stable, as
:func:`~pendulab.fractional.matignon.matignon_stable` counts them).
"""

from __future__ import annotations

import math

import numpy as np

from .matignon import MATIGNON_MARGIN

__all__ = [
    "REGIONS",
    "region_angles",
    "root_regions",
    "principal_sheet_poles",
    "region_polygons",
]

#: The region names :func:`root_regions` returns, from the positive real axis outwards.
REGIONS = ("unstable", "marginal", "stable", "hyper-damped")


def _order(q: float) -> float:
    try:
        value = float(q)
    except (TypeError, ValueError):
        raise ValueError(f"matignon region: order q must be a number, got {q!r}") from None
    if not (math.isfinite(value) and 0 < value < 2):
        raise ValueError(f"matignon region: order q must be in (0, 2), got {q!r}")
    return value


def _roots(roots) -> np.ndarray:
    r = np.atleast_1d(np.asarray(roots, dtype=complex))
    if r.ndim != 1 or not np.all(np.isfinite(r)):
        raise ValueError("matignon region: roots must be a 1-D array of finite numbers")
    return r


def region_angles(q: float) -> tuple[float, float]:
    """The two boundaries of the λ-plane regions, as angles |arg λ| (rad).

    Parameters
    ----------
    q : float
        Commensurate order, 0 < q < 2.

    Returns
    -------
    stability : float
        qπ/2: the unstable sector is |arg λ| < qπ/2 (rad).
    sheet : float
        min(qπ, π): beyond it (only for q < 1) lies the hyper-damped region (rad).
    """
    q = _order(q)
    return q * math.pi / 2, min(q * math.pi, math.pi)


def root_regions(roots, q: float) -> np.ndarray:
    """The region of each root in λ: one of :data:`REGIONS`.

    Parameters
    ----------
    roots : array_like
        Roots λ_i of the pseudo-polynomial, or eigenvalues of A (1/s^q).
    q : float
        Commensurate order, 0 < q < 2.

    Returns
    -------
    numpy.ndarray
        One region name per root (dtype object). A root at λ = 0 is
        ``"marginal"``.
    """
    r = _roots(roots)
    stability, sheet = region_angles(q)
    angle = np.abs(np.angle(r))
    out = np.empty(r.shape, dtype=object)
    out[:] = "stable"
    out[angle >= sheet - 1e-12] = "hyper-damped" if sheet < math.pi else "stable"
    out[angle < stability + MATIGNON_MARGIN] = "marginal"
    out[angle < stability - MATIGNON_MARGIN] = "unstable"
    out[r == 0] = "marginal"
    return out


def principal_sheet_poles(roots, q: float) -> np.ndarray:
    """The poles in s on the principal sheet: s = |λ|^{1/q} e^{i arg(λ)/q} for |arg λ| < qπ.

    Roots in the hyper-damped region (|arg λ| ≥ qπ, q < 1) have no such s and
    are left out.

    Parameters
    ----------
    roots : array_like
        Roots λ_i in λ = s^q (1/s^q).
    q : float
        Commensurate order, 0 < q < 2.

    Returns
    -------
    numpy.ndarray
        The poles s (rad/s), complex, in the order of ``roots``.
    """
    r = _roots(roots)
    q = _order(q)
    angle = np.angle(r)
    keep = np.abs(angle) < min(q * math.pi, math.pi) - 1e-12 if q < 1 else np.ones(r.shape, bool)
    return (np.abs(r[keep]) ** (1 / q) * np.exp(1j * angle[keep] / q)).astype(complex)


def _wedge(start: float, stop: float, radius: float, points: int) -> np.ndarray:
    arc = radius * np.exp(1j * np.linspace(start, stop, points))
    return np.concatenate([[0.0], arc, [0.0]]).astype(complex)


def region_polygons(q: float, radius: float = 1.0, points: int = 65) -> dict[str, list]:
    """The λ-plane regions inside |λ| ≤ radius, as polygons to fill (the thesis' Fig. 42).

    Parameters
    ----------
    q : float
        Commensurate order, 0 < q < 2.
    radius : float, optional
        Radius of the drawn disc in the λ-plane (1/s^q).
    points : int, optional
        Points on each arc (at least 2).

    Returns
    -------
    dict
        ``"unstable"``, ``"stable"`` and ``"hyper-damped"`` (empty for q ≥ 1),
        each a list of wedges: complex vertices from the origin along the arc
        and back to the origin. The unstable wedge spans |arg λ| ≤ qπ/2, the
        stable ones qπ/2 ≤ |arg λ| ≤ min(qπ, π), the hyper-damped one
        qπ ≤ arg λ ≤ 2π − qπ.
    """
    stability, sheet = region_angles(q)
    if not (math.isfinite(radius) and radius > 0):
        raise ValueError(f"matignon region: radius must be positive, got {radius!r}")
    if int(points) != points or points < 2:
        raise ValueError(f"matignon region: points must be an integer >= 2, got {points!r}")
    n = int(points)
    polygons = {
        "unstable": [_wedge(-stability, stability, radius, n)],
        "stable": [_wedge(stability, sheet, radius, n), _wedge(-sheet, -stability, radius, n)],
        "hyper-damped": [],
    }
    if sheet < math.pi:
        polygons["hyper-damped"].append(_wedge(sheet, 2 * math.pi - sheet, radius, n))
    return polygons
