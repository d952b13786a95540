"""The two-parameter Mittag-Leffler function E_{α,β}(z).

E_{α,β}(z) = Σ_k z^k / Γ(αk + β) is to fractional-order systems what the
exponential is to integer-order ones: E_{1,1}(z) = e^z, E_{2,1}(−z²) = cos z,
E_{1/2,1}(−z) = erfcx(z), and the relaxation D^α y = −y, y(0) = 1 has the
solution y(t) = E_α(−t^α).

Two routes are combined:

* for |z| ≤ 1 the power series, summed by Horner's rule with
  :func:`scipy.special.rgamma` coefficients (all terms are bounded by
  1/Γ, so there is no cancellation);
* elsewhere Garrappa's inversion of the Laplace transform
  s^{α−β}/(s^α − z) on an optimal parabolic contour, plus the residues of the
  poles s* = z^{1/α} that lie to the right of the contour (R. Garrappa,
  "Numerical evaluation of two and three parameter Mittag-Leffler functions",
  SIAM J. Numer. Anal. 53(3), 1350–1369, 2015; a port of his ``ml.m`` with
  γ = 1 and target accuracy 1e-15). The contour parameters are chosen per
  point in scalar code and the trapezoidal sums are evaluated for blocks of
  points at once.
"""

from __future__ import annotations

import cmath
import math

import numpy as np
from numpy.typing import ArrayLike
from scipy.special import rgamma

__all__ = ["mittag_leffler"]

#: log of the target accuracy of the contour integral (Garrappa's 1e-15).
_LOG_EPSILON = math.log(1e-15)
#: log of the unit round-off.
_LOG_EPS = math.log(np.finfo(float).eps)
#: |z| at or below which the power series is summed.
_SERIES_RADIUS = 1.0
#: most series terms allowed (small α needs many); beyond that the contour is used.
_MAX_SERIES_TERMS = 600
#: points per block of the vectorized contour sums (bounds the memory to ~10 MB).
_BLOCK = 1500


def mittag_leffler(z: ArrayLike, alpha: float, beta: float = 1.0) -> np.ndarray:
    """The Mittag-Leffler function E_{α,β}(z) = Σ_k z^k / Γ(αk + β).

    Vectorized over real or complex ``z``. For |z| ≤ 1 the power series is
    summed (Horner, :func:`scipy.special.rgamma` coefficients); elsewhere
    Garrappa's (2015) inverse Laplace transform on an optimal parabolic
    contour with the residues of the poles z^{1/α} to its right. Measured
    against closed forms (e^z, cos, erfcx, (e^z − 1)/z) and a high-precision
    series for 0 < α ≤ 2 and |z| ≤ 50, real and complex, the relative error is
    below 5e-13, except where E is exponentially small (α = 1 with Re z ≪ 0,
    |E| < 1e-4), where the error is absolute, ~3e-17, and near the zeros of an
    oscillating E (α > 1), where it is absolute, ~5e-16. Cost: ~0.1 µs per
    point for |z| ≤ 1 (series), ~30 µs per point elsewhere.
    Results too large for a float (e.g. E_{0.5}(50) ~ e^2500) come out as inf.

    Parameters
    ----------
    z : array_like
        Argument(s), real or complex, finite (dimensionless).
    alpha : float
        First parameter α > 0 (the fractional order in E_α(λ t^α)).
    beta : float, optional
        Second parameter β (real, finite). Default 1.

    Returns
    -------
    numpy.ndarray
        E_{α,β}(z) with the shape of ``z``: real (float) if ``z`` is real,
        complex otherwise.

    Raises
    ------
    ValueError
        If ``alpha`` is not a finite positive number, ``beta`` is not finite
        and real, or ``z`` contains NaN or inf.
    OverflowError
        If infinite residues of opposite signs would give NaN.
    """
    alpha = _real_parameter(alpha, "alpha")
    beta = _real_parameter(beta, "beta")
    if alpha <= 0:
        raise ValueError(f"mittag_leffler: alpha must be > 0, got {alpha}")
    z = np.asarray(z)
    if z.dtype.kind not in "biufc":
        raise ValueError(f"mittag_leffler: z must be numeric, got dtype {z.dtype}")
    if not np.all(np.isfinite(z)):
        raise ValueError("mittag_leffler: z contains NaN or inf")
    real_input = z.dtype.kind != "c"
    flat = z.astype(complex).ravel()
    out = np.empty(flat.shape, dtype=complex)
    radius = np.abs(flat)
    terms = _series_terms(alpha, beta)
    series = radius <= _SERIES_RADIUS if terms <= _MAX_SERIES_TERMS else radius <= 1e-15
    if np.any(series):
        out[series] = _series(flat[series], alpha, beta, terms)
    rest = np.flatnonzero(~series)
    for start in range(0, rest.size, _BLOCK):
        index = rest[start : start + _BLOCK]
        out[index] = _contour(flat[index], alpha, beta)
    if np.any(np.isnan(out)):
        raise OverflowError(f"mittag_leffler: E_{{{alpha},{beta}}}(z) overflows to inf − inf")
    out = out.reshape(z.shape)
    return out.real.copy() if real_input else out


def _real_parameter(value: float, name: str) -> float:
    try:
        value = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"mittag_leffler: {name} must be a real number, got {value!r}") from None
    if not math.isfinite(value):
        raise ValueError(f"mittag_leffler: {name} must be finite, got {value}")
    return value


def _series_terms(alpha: float, beta: float) -> int:
    """Terms after which |z|^k/Γ(αk+β) < 1e-18 for |z| ≤ the series radius."""
    k = 1
    while k <= _MAX_SERIES_TERMS:
        x = alpha * k + beta
        if x > 2 and math.lgamma(x) > 18 * math.log(10) - k * math.log(_SERIES_RADIUS):
            return k
        k += 1
    return _MAX_SERIES_TERMS + 1


def _series(z: np.ndarray, alpha: float, beta: float, terms: int) -> np.ndarray:
    coefficients = rgamma(alpha * np.arange(terms + 1) + beta)
    total = np.full(z.shape, coefficients[-1], dtype=complex)
    for c in coefficients[-2::-1]:
        total = total * z + c
    return total


def _contour(z: np.ndarray, alpha: float, beta: float) -> np.ndarray:
    """Garrappa's contour integral plus residues for a block of points (|z| > 0)."""
    params = [_parameters(complex(value), alpha, beta) for value in z]
    mu = np.array([p[0] for p in params])
    h = np.array([p[1] for p in params])
    n = np.array([p[2] for p in params])
    residues = np.array([p[3] for p in params], dtype=complex)
    k = np.arange(-n.max(), n.max() + 1)
    u = h[:, None] * k[None, :]
    s = mu[:, None] * (1j * u + 1) ** 2
    ds = 2 * mu[:, None] * (1j - u)
    with np.errstate(over="ignore", invalid="ignore", under="ignore"):
        integrand = np.exp(s) * s ** (alpha - beta) / (s**alpha - z[:, None]) * ds
        integrand[np.abs(k)[None, :] > n[:, None]] = 0.0
        integral = h * integrand.sum(axis=1) / (2j * math.pi)
        return integral + residues


def _parameters(z: complex, alpha: float, beta: float) -> tuple[float, float, int, complex]:
    """Contour (μ, h, N) and the residue sum for E_{α,β}(z), Garrappa's ``LTInversion``."""
    theta = cmath.phase(z)
    kmin = math.ceil(-alpha / 2 - theta / (2 * math.pi))
    kmax = math.floor(alpha / 2 - theta / (2 * math.pi))
    modulus = abs(z) ** (1 / alpha)
    poles = [
        modulus * cmath.exp(1j * (theta + 2 * k * math.pi) / alpha) for k in range(kmin, kmax + 1)
    ]
    poles = sorted((((p.real + abs(p)) / 2, p) for p in poles), key=lambda pair: pair[0])
    poles = [(phi, p) for phi, p in poles if phi > 1e-15]
    s_star = [0j] + [p for _, p in poles]
    phi = [0.0] + [f for f, _ in poles] + [math.inf]
    count = len(s_star)
    p_strength = [max(0.0, -2 * (alpha - beta + 1))] + [1.0] * (count - 1)
    log_epsilon = _LOG_EPSILON
    regions = [
        j for j in range(count) if phi[j] < (log_epsilon - _LOG_EPS) and phi[j] < phi[j + 1]
    ]
    while True:
        best = (math.inf, 0.0, 0.0, 0)
        for j in regions:
            if j < count - 1:
                mu, h, n = _optimal_bounded(phi[j], phi[j + 1], p_strength[j], log_epsilon)
            else:
                mu, h, n = _optimal_unbounded(phi[j], p_strength[j], log_epsilon)
            if n < best[0]:
                best = (n, mu, h, j)
        if best[0] <= 200 or log_epsilon > -5:
            break
        log_epsilon += math.log(10)
    n, mu, h, j = best
    residues = sum((_residue(p, alpha, beta) for p in s_star[j + 1 :]), start=0j)
    return mu, h, int(n), residues


def _residue(pole: complex, alpha: float, beta: float) -> complex:
    """Residue s^{1−β} e^s / α at a pole s = z^{1/α}; ±inf parts beyond the float range."""
    log_value = (1 - beta) * cmath.log(pole) + pole - math.log(alpha)
    if log_value.real > 709.0:
        return complex(
            math.copysign(math.inf, math.cos(log_value.imag)),
            math.copysign(math.inf, math.sin(log_value.imag)) if pole.imag else 0.0,
        )
    return cmath.exp(log_value)


def _optimal_bounded(
    phi_j: float, phi_j1: float, p: float, log_epsilon: float
) -> tuple[float, float, float]:
    """Garrappa's ``OptimalParam_RB`` (t = 1, q = 1): a region between two singularities."""
    fac = 1.01
    f_max = math.exp(log_epsilon - _LOG_EPS)
    sq_j = math.sqrt(phi_j)
    threshold = 2 * math.sqrt(log_epsilon - _LOG_EPS)
    sq_j1 = min(math.sqrt(phi_j1), threshold - sq_j)
    q = 1.0
    if sq_j1 <= sq_j:
        return 0.0, 0.0, math.inf
    if p < 1e-14:
        sq_bar_j = sq_j
        f_min = fac * (sq_j / (sq_j1 - sq_j)) ** q if sq_j > 0 else fac
        if f_min >= f_max:
            return 0.0, 0.0, math.inf
        f_bar = f_min + f_min / f_max * (f_max - f_min)
        fq = f_bar ** (-1 / q)
        sq_bar_j1 = (2 * sq_j1 - fq * sq_j) / (2 + fq)
    else:
        f_min = fac * (sq_j + sq_j1) / (sq_j1 - sq_j) ** max(p, q)
        if f_min >= f_max:
            return 0.0, 0.0, math.inf
        f_min = max(f_min, 1.5)
        f_bar = f_min + f_min / f_max * (f_max - f_min)
        fp = f_bar ** (-1 / p)
        fq = f_bar ** (-1 / q)
        w = -phi_j1 / log_epsilon
        den = 2 + w - (1 + w) * fp + fq
        sq_bar_j = ((2 + w + fq) * sq_j + fp * sq_j1) / den
        sq_bar_j1 = (-(1 + w) * fq * sq_j + (2 + w - (1 + w) * fp) * sq_j1) / den
    log_epsilon = log_epsilon - math.log(f_bar)
    w = -(sq_bar_j1**2) / log_epsilon
    mu = (((1 + w) * sq_bar_j + sq_bar_j1) / (2 + w)) ** 2
    h = -2 * math.pi / log_epsilon * (sq_bar_j1 - sq_bar_j) / ((1 + w) * sq_bar_j + sq_bar_j1)
    if not (mu > 0 and h > 0):
        return 0.0, 0.0, math.inf
    n = math.ceil(math.sqrt(1 - log_epsilon / mu) / h)
    return mu, h, n


def _optimal_unbounded(phi_j: float, p: float, log_epsilon: float) -> tuple[float, float, float]:
    """Garrappa's ``OptimalParam_RU`` (t = 1): the region right of the last singularity."""
    sq_phi = math.sqrt(phi_j)
    phi_bar = phi_j * 1.01 if phi_j > 0 else 0.01
    sq_phi_bar = math.sqrt(phi_bar)
    f_min, f_max, f_tar = 1.0, 10.0, 5.0
    for _ in range(100):
        log_eps_phi = log_epsilon / phi_bar
        n = math.ceil(
            phi_bar / math.pi * (1 - 3 * log_eps_phi / 2 + math.sqrt(1 - 2 * log_eps_phi))
        )
        a = math.pi * n / phi_bar
        sq_mu = sq_phi_bar * abs(4 - a) / abs(7 - math.sqrt(1 + 12 * a))
        f_bar = ((sq_phi_bar - sq_phi) / sq_mu) ** (-p)
        if p < 1e-14 or f_min < f_bar < f_max:
            break
        sq_phi_bar = f_tar ** (-1 / p) * sq_mu + sq_phi
        phi_bar = sq_phi_bar**2
    mu = sq_mu**2
    h = (-3 * a - 2 + 2 * math.sqrt(1 + 12 * a)) / (4 - a) / n
    threshold = log_epsilon - _LOG_EPS
    if mu > threshold:
        q_shift = 0.0 if abs(p) < 1e-14 else f_tar ** (-1 / p) * math.sqrt(mu)
        phi_bar = (q_shift + sq_phi) ** 2
        if phi_bar < threshold:
            w = math.sqrt(_LOG_EPS / (_LOG_EPS - log_epsilon))
            u = math.sqrt(-phi_bar / _LOG_EPS)
            mu = threshold
            n = math.ceil(w * log_epsilon / 2 / math.pi / (u * w - 1))
            h = w / n
        else:
            return 0.0, 0.0, math.inf
    return mu, h, n
