"""Oustaloup's recursive approximation of the fractional operator s^γ.

The filter is built from its zeros, poles and gain (zpk), never from expanded
polynomial coefficients, so that wide bands stay well conditioned:
:func:`oustaloup_zpk` gives the factors and :func:`oustaloup` converts them
with :func:`control.zpk` into a :class:`control.TransferFunction`. Measured:
over 1e-4…1e4 rad/s with N up to 20 the transfer function matches the
factored form to 2e-15 on the jω axis, and its unity loop has only
left-half-plane poles (tests/fractional/test_oustaloup.py). A cascade of
first-order state-space sections was tried and was less accurate (1e-10,
and 1e-1 for the refined filter, from cancellation in the accumulated
feedthrough), so it is not offered.
"""

from __future__ import annotations

import control as ct
import numpy as np

__all__ = ["oustaloup", "oustaloup_zpk"]


def _check(gamma: float, omega_low: float, omega_high: float, order: int) -> None:
    if not np.isfinite(gamma) or not -1.0 < gamma < 1.0:
        raise ValueError(f"oustaloup: gamma must be in (-1, 1), got {gamma!r}")
    if not (np.isfinite(omega_low) and np.isfinite(omega_high)) or not 0 < omega_low < omega_high:
        raise ValueError(
            "oustaloup: need 0 < omega_low < omega_high (rad/s), "
            f"got {omega_low!r}, {omega_high!r}"
        )
    if isinstance(order, bool) or not isinstance(order, (int, np.integer)) or order < 0:
        raise ValueError(f"oustaloup: order must be a non-negative integer, got {order!r}")


def oustaloup_zpk(
    gamma: float,
    omega_low: float,
    omega_high: float,
    order: int,
    refined: bool = False,
    b: float = 10.0,
    d: float = 9.0,
) -> tuple[np.ndarray, np.ndarray, float]:
    r"""Zeros, poles and gain of the (refined) Oustaloup filter for s^γ.

    Standard filter (FOMCON ``oustapp``, 2N + 1 zero–pole pairs)::

        s^γ ≈ K ∏_{k=-N}^{N} (s + ω'_k) / (s + ω_k),   K = ω_h^γ,
        ω'_k = ω_b (ω_h/ω_b)^((k + N + (1 - γ)/2) / (2N + 1)),
        ω_k  = ω_b (ω_h/ω_b)^((k + N + (1 + γ)/2) / (2N + 1)).

    Its gain is ω_b^γ at DC and ω_h^γ at high frequency. Refined filter
    (Xue, Chen and Atherton; FOMCON ``new_fod``), for 0 < γ < 1::

        s^γ ≈ (d ω_h / b)^γ (d s² + b ω_h s) / (d (1 - γ) s² + b ω_h s + d γ)
              ∏_{k=-N}^{N} (s + ω'_k) / (s + ω_k)

    with the same ω'_k, ω_k; it adds two zeros (one at s = 0) and two real
    poles. For γ < 0 the refined filter is the reciprocal of the refined
    filter of -γ (the direct formula would put a pole in the right
    half-plane), so it has a pole at s = 0. γ = 0 gives the constant 1.

    Parameters
    ----------
    gamma : float
        Order γ of the operator, -1 < γ < 1.
    omega_low, omega_high : float
        Band of the approximation ω_b < ω_h, in rad/s.
    order : int
        N; the standard filter has 2N + 1 zero–pole pairs.
    refined : bool, optional
        Use the refined Oustaloup filter.
    b, d : float, optional
        Parameters of the refined filter (FOMCON defaults 10 and 9).

    Returns
    -------
    zeros, poles : numpy.ndarray
        Real zeros and poles, in rad/s (all ≤ 0).
    gain : float
        Gain K of ``K ∏(s - z) / ∏(s - p)``.
    """
    _check(gamma, omega_low, omega_high, order)
    if refined and not (b > 0 and d > 0):
        raise ValueError(f"oustaloup: refined parameters b, d must be positive, got {b!r}, {d!r}")
    if gamma == 0:
        return np.zeros(0), np.zeros(0), 1.0
    if refined and gamma < 0:
        z, p, k = oustaloup_zpk(-gamma, omega_low, omega_high, order, True, b, d)
        return p, z, 1.0 / k
    n = int(order)
    ratio = omega_high / omega_low
    k = np.arange(-n, n + 1)
    zeros = -omega_low * ratio ** ((k + n + 0.5 * (1 - gamma)) / (2 * n + 1))
    poles = -omega_low * ratio ** ((k + n + 0.5 * (1 + gamma)) / (2 * n + 1))
    gain = omega_high**gamma
    if refined:
        # (d s^2 + b wh s) / (d(1-γ) s^2 + b wh s + d γ): zeros 0 and -b wh / d,
        # poles the real roots of the quadratic (discriminant > 0 for b wh > d).
        quad = np.roots([d * (1 - gamma), b * omega_high, d * gamma])
        if np.any(np.abs(quad.imag) > 0) or np.any(quad.real >= 0):
            raise ValueError("oustaloup: refined filter needs b*omega_high > d (complex poles)")
        zeros = np.concatenate([zeros, [0.0, -b * omega_high / d]])
        poles = np.concatenate([poles, np.sort(quad.real)])
        gain = (d * omega_high / b) ** gamma / (1 - gamma)
    return zeros, poles, float(gain)


def oustaloup(
    gamma: float,
    omega_low: float,
    omega_high: float,
    order: int,
    refined: bool = False,
) -> ct.TransferFunction:
    """Oustaloup approximation of s^γ as a transfer function.

    Built with :func:`control.zpk` from the factors of :func:`oustaloup_zpk`
    (see there for the formulas), so the coefficients are products of the
    exact corner frequencies; ``control.ss`` of it gives a state-space form.

    Parameters
    ----------
    gamma : float
        Order γ, -1 < γ < 1.
    omega_low, omega_high : float
        Band ω_b < ω_h, in rad/s.
    order : int
        N; 2N + 1 zero–pole pairs.
    refined : bool, optional
        Use the refined filter (b = 10, d = 9).

    Returns
    -------
    control.TransferFunction
        The continuous-time filter.
    """
    zeros, poles, gain = oustaloup_zpk(gamma, omega_low, omega_high, order, refined)
    return ct.zpk(zeros, poles, gain)
