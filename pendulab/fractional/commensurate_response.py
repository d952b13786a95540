"""Exact time responses of commensurate-order systems by Mittag-Leffler expansion.

With λ = s^q, a commensurate transfer function is a rational H(λ) =
N(λ)/D(λ). When the roots λ_i of D are simple,

    H = c + Σ_i r_i / (s^q - λ_i),    r_i = N(λ_i) / D'(λ_i),

and the inverse Laplace transforms are closed forms (valid for every
complex λ_i, so unstable systems grow as they must):

    impulse:  h(t) = Σ_i r_i t^(q-1) E_{q,q}(λ_i t^q)     (+ c δ(t)),
    step:     y(t) = c + Σ_i r_i t^q E_{q,q+1}(λ_i t^q).

The only error is that of :func:`~pendulab.fractional.mittag_leffler.mittag_leffler`
and of the roots; there is no time step.
"""

from __future__ import annotations

import math

import numpy as np

from .mittag_leffler import mittag_leffler

__all__ = ["commensurate_impulse", "commensurate_step"]

_REPEATED = 1e-6  # roots closer than this (relative) count as repeated


def _expansion(num_lambda, den_lambda) -> tuple[float, np.ndarray, np.ndarray, int]:
    num = np.trim_zeros(np.atleast_1d(np.asarray(num_lambda, dtype=float)), "f")
    den = np.trim_zeros(np.atleast_1d(np.asarray(den_lambda, dtype=float)), "f")
    if den.size == 0:
        raise ValueError("commensurate response: the denominator is zero")
    if num.size == 0:
        return 0.0, np.zeros(0, complex), np.zeros(0, complex), 0
    if num.size > den.size:
        raise ValueError("commensurate response: H(λ) is improper (numerator degree too high)")
    constant = 0.0
    if num.size == den.size:
        constant = num[0] / den[0]
        num = np.trim_zeros(num - constant * den, "f")
    roots = np.roots(den).astype(complex)
    for i in range(roots.size):
        gaps = np.abs(roots[i] - np.delete(roots, i))
        if gaps.size and np.min(gaps) <= _REPEATED * max(1.0, abs(roots[i])):
            raise ValueError("commensurate response: repeated roots in λ = s^q are not supported")
    residues = (
        np.polyval(num, roots) / np.polyval(np.polyder(den), roots) if num.size else roots * 0
    )
    relative_degree = den.size - num.size if num.size else 0
    return float(constant), roots, residues, relative_degree


def _times(t) -> np.ndarray:
    t = np.atleast_1d(np.asarray(t, dtype=float))
    if t.ndim != 1 or not np.all(np.isfinite(t)) or np.any(t < 0):
        raise ValueError("commensurate response: times must be a 1-D array of finite t >= 0 (s)")
    return t


def _real(values: np.ndarray) -> np.ndarray:
    scale = max(1.0, float(np.max(np.abs(values)))) if values.size else 1.0
    if values.size and np.max(np.abs(values.imag)) > 1e-8 * scale:
        raise ValueError("commensurate response: complex result (coefficients not real?)")
    return values.real


def commensurate_step(num_lambda, den_lambda, q: float, t) -> np.ndarray:
    """Exact step response of N(s^q)/D(s^q) from zero initial conditions.

    Parameters
    ----------
    num_lambda, den_lambda : array_like
        Coefficients of N and D in λ = s^q, highest power first.
    q : float
        Commensurate order q > 0.
    t : array_like
        Times t ≥ 0, in s.

    Returns
    -------
    numpy.ndarray
        y(t) = c + Σ r_i t^q E_{q,q+1}(λ_i t^q).
    """
    if not np.isfinite(q) or q <= 0:
        raise ValueError(f"commensurate response: q must be positive, got {q!r}")
    t = _times(t)
    constant, roots, residues, _ = _expansion(num_lambda, den_lambda)
    tq = t**q
    total = np.full(t.shape, constant, dtype=complex)
    for lam, r in zip(roots, residues, strict=True):
        total += r * tq * mittag_leffler(lam * tq.astype(complex), q, q + 1)
    return _real(total)


def commensurate_impulse(num_lambda, den_lambda, q: float, t) -> np.ndarray:
    """Exact impulse response of N(s^q)/D(s^q) (its regular part).

    At t = 0 the value is the limit: 0 when the relative degree m in λ has
    m q > 1, the ratio of leading coefficients when m q = 1, and inf (an
    integrable singularity t^(mq-1)) when m q < 1.

    Parameters
    ----------
    num_lambda, den_lambda : array_like
        Coefficients of N and D in λ = s^q, highest power first; deg N <
        deg D (a direct term c δ(t) cannot be sampled).
    q : float
        Commensurate order q > 0.
    t : array_like
        Times t ≥ 0, in s.

    Returns
    -------
    numpy.ndarray
        h(t) = Σ r_i t^(q-1) E_{q,q}(λ_i t^q).
    """
    if not np.isfinite(q) or q <= 0:
        raise ValueError(f"commensurate response: q must be positive, got {q!r}")
    t = _times(t)
    constant, roots, residues, degree = _expansion(num_lambda, den_lambda)
    if constant != 0:
        raise ValueError("commensurate response: impulse of a biproper H(λ) has a δ(t) term")
    positive = t > 0
    tp = t[positive]
    tq = tp**q
    total = np.zeros(tp.shape, dtype=complex)
    for lam, r in zip(roots, residues, strict=True):
        total += r * tp ** (q - 1) * mittag_leffler(lam * tq.astype(complex), q, q)
    out = np.empty(t.shape)
    out[positive] = _real(total)
    if degree:
        num = np.trim_zeros(np.atleast_1d(np.asarray(num_lambda, dtype=float)), "f")
        den = np.trim_zeros(np.atleast_1d(np.asarray(den_lambda, dtype=float)), "f")
        power = degree * q
        if math.isclose(power, 1.0, rel_tol=1e-12):
            start = num[0] / den[0]
        else:
            start = 0.0 if power > 1 else math.copysign(math.inf, num[0] / den[0])
        out[~positive] = start
    else:
        out[~positive] = 0.0
    return out
