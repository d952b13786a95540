"""Fractional derivatives and integrals of uniformly sampled signals.

Every operator acts on samples f_n = f(t_n), t_n = n h, n = 0 … N−1, and
returns the operator at every t_n. The non-local ones are discrete
convolutions of f (or of its differences) with a weight sequence, evaluated by
zero-padded FFT (:func:`scipy.signal.fftconvolve`, O(N log N), nothing wraps
around) or, with ``convolution="direct"``, by :func:`numpy.convolve` (O(N²),
for checking). ``memory`` is the short-memory length L in seconds: only the
history t_n − L ≤ t ≤ t_n enters (Podlubny's short-memory principle), i.e. the
weights are cut after ⌊L/h⌋ lags; L ≥ t_{N−1} gives the full result.

Relations used (0 < α < 1, m = 1):

* Riemann–Liouville D^α f = d/dt I^{1−α} f; Caputo ᶜD^α f = I^{1−α} f';
* ᴿᴸD^α f(t) = ᶜD^α f(t) + f(0) t^{−α}/Γ(1−α), so the two differ exactly by
  the initial value's term (RL of a constant is not zero, Caputo's is);
* Grünwald–Letnikov equals Riemann–Liouville for functions regular enough.
"""

from __future__ import annotations

import math
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike
from scipy.signal import fftconvolve
from scipy.special import binom, gamma

__all__ = [
    "caputo",
    "conformable",
    "fractional_integral",
    "grunwald_letnikov",
    "grunwald_letnikov_weights",
    "riemann_liouville",
]

Convolution = Literal["fft", "direct"]

#: lag from which the power-difference weights use their binomial series.
_SERIES_LAG = 64


def grunwald_letnikov_weights(alpha: float, n: int) -> np.ndarray:
    """Grünwald–Letnikov weights w_k = (−1)^k binom(α, k), k = 0 … n−1.

    Computed by the recurrence w_0 = 1, w_k = w_{k−1} (1 − (α + 1)/k), which is
    stable (a product of factors in (−1, 1] for k > α + 1).

    Parameters
    ----------
    alpha : float
        Order α (any real; α < 0 gives the weights of the integral of order −α).
    n : int
        Number of weights (≥ 1).

    Returns
    -------
    numpy.ndarray
        The n weights, dimensionless.
    """
    alpha = _order(alpha, "grunwald_letnikov_weights", allow_negative=True)
    if int(n) != n or n < 1:
        raise ValueError(f"grunwald_letnikov_weights: n must be a positive integer, got {n}")
    factors = np.ones(int(n))
    k = np.arange(1, int(n))
    factors[1:] = 1 - (alpha + 1) / k
    return np.cumprod(factors)


def grunwald_letnikov(
    f: ArrayLike,
    alpha: float,
    h: float,
    memory: float | None = None,
    convolution: Convolution = "fft",
) -> np.ndarray:
    """Grünwald–Letnikov derivative (α > 0) or integral (α < 0) of a sampled signal.

    ᴳᴸD^α f(t_n) ≈ h^{−α} Σ_{k=0}^{n} w_k f(t_{n−k}), w_k = (−1)^k binom(α, k).
    First order in h (the error at fixed t is O(h) for smooth f). It is
    the left-sided operator with lower terminal t = 0, equal in the limit to the
    Riemann–Liouville derivative or integral.

    Parameters
    ----------
    f : array_like
        Samples f(t_n) at t_n = n h, 1-D, finite (units of f).
    alpha : float
        Order: α > 0 a derivative, α < 0 an integral of order −α, α = 0 the
        identity.
    h : float
        Sampling step (s), > 0.
    memory : float, optional
        Short-memory length L (s); None (default) keeps the whole history.
    convolution : {"fft", "direct"}, optional
        Zero-padded FFT convolution (default, O(N log N)) or direct (O(N²)).

    Returns
    -------
    numpy.ndarray
        ᴳᴸD^α f at every t_n (units of f per s^α).
    """
    f, h = _signal(f, h, "grunwald_letnikov")
    alpha = _order(alpha, "grunwald_letnikov", allow_negative=True, allow_zero=True)
    lags = _lags(memory, h, f.size, "grunwald_letnikov")
    weights = grunwald_letnikov_weights(alpha, lags)
    return _convolve(weights, f, convolution) * h ** (-alpha)


def fractional_integral(
    f: ArrayLike,
    alpha: float,
    h: float,
    memory: float | None = None,
    convolution: Convolution = "fft",
) -> np.ndarray:
    """Riemann–Liouville fractional integral I^α f(t) = ∫_0^t (t−τ)^{α−1} f(τ) dτ / Γ(α).

    Product trapezoidal rule: f is interpolated linearly between samples and
    the weakly singular kernel integrated exactly (Diethelm's weights), so the
    rule is exact for piecewise-linear f and second order for smooth f.

    Parameters
    ----------
    f : array_like
        Samples f(t_n) at t_n = n h, 1-D, finite (units of f).
    alpha : float
        Order α > 0 of the integral.
    h : float
        Sampling step (s), > 0.
    memory : float, optional
        Short-memory length L (s); None (default) keeps the whole history.
    convolution : {"fft", "direct"}, optional
        Zero-padded FFT convolution (default) or direct.

    Returns
    -------
    numpy.ndarray
        I^α f at every t_n (units of f times s^α); I^α f(0) = 0.
    """
    f, h = _signal(f, h, "fractional_integral")
    alpha = _order(alpha, "fractional_integral")
    n = f.size
    lags = _lags(memory, h, n, "fractional_integral")
    a = alpha + 1
    weights = np.empty(lags)
    weights[0] = 1.0
    weights[1:] = _second_difference(np.arange(1, lags, dtype=float), a)
    out = _convolve(weights, f, convolution)
    # Endpoint j = 0 has its own weight (n−1)^{α+1} − (n−α−1) n^α instead of c_n.
    m = np.arange(1, min(n, lags))
    endpoint = (m - 1.0) ** a - (m - a) * m**alpha
    out[m] += (endpoint - weights[m]) * f[0]
    out[0] = 0.0
    return out * h**alpha / gamma(alpha + 2)


def caputo(
    f: ArrayLike,
    alpha: float,
    h: float,
    memory: float | None = None,
    method: Literal["l1", "bdf2"] = "l1",
    convolution: Convolution = "fft",
) -> np.ndarray:
    """Caputo derivative ᶜD^α f = I^{1−α} f' of a sampled signal, 0 < α < 1.

    ``method="l1"``: the L1 scheme (f piecewise linear, kernel integrated
    exactly), ᶜD^α f(t_n) ≈ h^{−α}/Γ(2−α) Σ_{k=0}^{n−1} b_k (f_{n−k} − f_{n−k−1}),
    b_k = (k+1)^{1−α} − k^{1−α}; order 2 − α for smooth f.
    ``method="bdf2"``: Lubich's convolution quadrature generated by BDF2,
    weights of ((3/2)(1−ζ)(1−ζ/3))^α applied to f − f(0); second order when
    f − f(0) behaves like t or smoother near 0 (e.g. f ∈ C² on [0, T]).

    Parameters
    ----------
    f : array_like
        Samples f(t_n) at t_n = n h, 1-D, finite (units of f).
    alpha : float
        Order, 0 < α < 1.
    h : float
        Sampling step (s), > 0.
    memory : float, optional
        Short-memory length L (s); None (default) keeps the whole history.
    method : {"l1", "bdf2"}, optional
        Discretization (default "l1").
    convolution : {"fft", "direct"}, optional
        Zero-padded FFT convolution (default) or direct.

    Returns
    -------
    numpy.ndarray
        ᶜD^α f at every t_n (units of f per s^α); 0 at t = 0.
    """
    f, h = _signal(f, h, "caputo")
    alpha = _order(alpha, "caputo")
    if alpha >= 1:
        raise ValueError(f"caputo: alpha must be in (0, 1), got {alpha}")
    lags = _lags(memory, h, f.size, "caputo")
    if method == "l1":
        differences = np.diff(f, prepend=f[0])
        weights = _first_difference(np.arange(lags, dtype=float), 1 - alpha)
        out = _convolve(weights, differences, convolution) / gamma(2 - alpha)
    elif method == "bdf2":
        gl = grunwald_letnikov_weights(alpha, lags)
        shifted = gl * (1.0 / 3.0) ** np.arange(lags)
        weights = (1.5**alpha) * fftconvolve(gl, shifted)[:lags]
        out = _convolve(weights, f - f[0], convolution)
    else:
        raise ValueError(f"caputo: method must be 'l1' or 'bdf2', got {method!r}")
    out[0] = 0.0
    return out * h ** (-alpha)


def riemann_liouville(
    f: ArrayLike,
    alpha: float,
    h: float,
    memory: float | None = None,
    method: Literal["l1", "bdf2"] = "l1",
    convolution: Convolution = "fft",
) -> np.ndarray:
    """Riemann–Liouville derivative (0 < α < 1) or integral (α < 0) of a sampled signal.

    For 0 < α < 1, ᴿᴸD^α f(t) = ᶜD^α f(t) + f(0) t^{−α}/Γ(1−α): the Caputo
    derivative (:func:`caputo` with the same ``method``, order 2 − α for L1)
    plus the exact term of the initial value. At t = 0 that term is infinite
    when f(0) ≠ 0, and the value returned there is ±inf (0 if f(0) = 0).
    For α < 0 it is the fractional integral of order −α
    (:func:`fractional_integral`).

    Parameters
    ----------
    f : array_like
        Samples f(t_n) at t_n = n h, 1-D, finite (units of f).
    alpha : float
        Order: 0 < α < 1 a derivative, α < 0 an integral of order −α.
    h : float
        Sampling step (s), > 0.
    memory : float, optional
        Short-memory length L (s); None (default) keeps the whole history.
        The initial-value term is kept only while t_n ≤ L.
    method : {"l1", "bdf2"}, optional
        Discretization of the Caputo part (default "l1").
    convolution : {"fft", "direct"}, optional
        Zero-padded FFT convolution (default) or direct.

    Returns
    -------
    numpy.ndarray
        ᴿᴸD^α f at every t_n (units of f per s^α).
    """
    alpha = _order(alpha, "riemann_liouville", allow_negative=True)
    if alpha < 0:
        return fractional_integral(f, -alpha, h, memory=memory, convolution=convolution)
    if alpha >= 1:
        raise ValueError(f"riemann_liouville: derivative order must be in (0, 1), got {alpha}")
    out = caputo(f, alpha, h, memory=memory, method=method, convolution=convolution)
    f = np.asarray(f, dtype=float)
    t = np.arange(f.size) * float(h)
    start = np.zeros(f.size)
    if f[0] != 0:
        start[0] = math.copysign(math.inf, f[0])
        start[1:] = f[0] * t[1:] ** (-alpha) / gamma(1 - alpha)
        if memory is not None:
            start[t > memory * (1 + 1e-12)] = 0.0
    return out + start


def conformable(f: ArrayLike, alpha: float, t: ArrayLike) -> np.ndarray:
    """Conformable derivative T_α f(t) = t^{1−α} f'(t), 0 < α ≤ 1.

    It is local: T_α f(t) depends only on f near t (no memory, no convolution),
    so it is a rescaled first derivative, not a fractional operator in the
    Riemann–Liouville/Caputo sense. f' is estimated by second-order central
    differences (:func:`numpy.gradient`, second-order one-sided at the ends).

    Parameters
    ----------
    f : array_like
        Samples f(t), 1-D, finite (units of f).
    alpha : float
        Order, 0 < α ≤ 1.
    t : array_like
        Sample times (s), 1-D, strictly increasing, ≥ 0, same length as f (≥ 3).

    Returns
    -------
    numpy.ndarray
        T_α f at every t (units of f per s^α).
    """
    alpha = _order(alpha, "conformable")
    if alpha > 1:
        raise ValueError(f"conformable: alpha must be in (0, 1], got {alpha}")
    f = np.asarray(f, dtype=float)
    t = np.asarray(t, dtype=float)
    if f.ndim != 1 or t.shape != f.shape or f.size < 3:
        raise ValueError("conformable: f and t must be 1-D arrays of the same length (≥ 3)")
    if not (np.all(np.isfinite(f)) and np.all(np.isfinite(t))):
        raise ValueError("conformable: f or t contains NaN or inf")
    if t[0] < 0 or np.any(np.diff(t) <= 0):
        raise ValueError("conformable: t must be ≥ 0 and strictly increasing")
    return t ** (1 - alpha) * np.gradient(f, t, edge_order=2)


def _signal(f: ArrayLike, h: float, name: str) -> tuple[np.ndarray, float]:
    f = np.asarray(f, dtype=float)
    if f.ndim != 1 or f.size < 1:
        raise ValueError(f"{name}: f must be a non-empty 1-D array, got shape {f.shape}")
    if not np.all(np.isfinite(f)):
        raise ValueError(f"{name}: f contains NaN or inf")
    h = float(h)
    if not (math.isfinite(h) and h > 0):
        raise ValueError(f"{name}: step h must be finite and > 0, got {h}")
    return f, h


def _order(
    alpha: float, name: str, allow_negative: bool = False, allow_zero: bool = False
) -> float:
    alpha = float(alpha)
    if not math.isfinite(alpha):
        raise ValueError(f"{name}: alpha must be finite, got {alpha}")
    if alpha < 0 and not allow_negative or alpha == 0 and not allow_zero:
        wanted = "nonzero" if allow_negative else "> 0"
        raise ValueError(f"{name}: alpha must be {wanted}, got {alpha}")
    return alpha


def _lags(memory: float | None, h: float, n: int, name: str) -> int:
    """Number of weights kept: all n, or ⌊L/h⌋ + 1 for a memory of L seconds."""
    if memory is None:
        return n
    memory = float(memory)
    if not (math.isfinite(memory) and memory > 0):
        raise ValueError(f"{name}: memory must be finite and > 0 (s), got {memory}")
    return int(min(n, math.floor(memory / h * (1 + 1e-12)) + 1))


def _convolve(weights: np.ndarray, f: np.ndarray, convolution: str) -> np.ndarray:
    """The first len(f) terms of the linear convolution, Σ_{k ≤ min(n, K−1)} w_k f_{n−k}."""
    if convolution == "fft":
        return fftconvolve(weights, f)[: f.size]
    if convolution == "direct":
        return np.convolve(weights, f)[: f.size]
    raise ValueError(f"convolution must be 'fft' or 'direct', got {convolution!r}")


def _first_difference(k: np.ndarray, a: float) -> np.ndarray:
    """(k+1)^a − k^a without cancellation: k^a expm1(a log1p(1/k)) for k ≥ 1."""
    out = np.ones_like(k)
    big = k >= 1
    kk = k[big]
    out[big] = kk**a * np.expm1(a * np.log1p(1 / kk))
    return out


def _second_difference(k: np.ndarray, a: float) -> np.ndarray:
    """(k+1)^a − 2k^a + (k−1)^a for k ≥ 1, by a binomial series for large k."""
    out = np.empty_like(k)
    one = k == 1
    out[one] = 2.0**a - 2.0
    small = (k > 1) & (k < _SERIES_LAG)
    ks = k[small]
    out[small] = ks**a * (np.expm1(a * np.log1p(1 / ks)) + np.expm1(a * np.log1p(-1 / ks)))
    small |= one
    kb = k[~small]
    # 2 Σ_{m even ≥ 2} binom(a, m) k^{a−m}; seven terms reach 64^{-14} relative.
    total = np.zeros_like(kb)
    for m in range(14, 0, -2):
        total = total + 2 * binom(a, m) * kb ** (-float(m))
    out[~small] = kb**a * total
    return out
