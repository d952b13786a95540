"""Oustaloup's recursive approximation of the fractional operator s^γ.

The filter is built from its zeros, poles and gain (zpk), never from expanded
polynomial coefficients: :func:`oustaloup_zpk` gives the factors,
:func:`oustaloup` converts them with :func:`control.zpk` into a
:class:`control.TransferFunction` (the default, for frequency responses) and
:func:`oustaloup_ss` (or ``oustaloup(..., form="ss")``) realizes them as a
:class:`control.StateSpace` in modal form, which is the form to simulate.

Why two forms: python-control stores a transfer function as expanded
polynomials, and simulating one converts it to a companion-form state space
whose entries span the product of all the corner frequencies (1e30 and more
on 1e-4…1e6 rad/s). The frequency response of the transfer function stays
accurate (2e-15 against the factors), but ``control.step_response`` of it
returns NaN on wide bands. The modal realization has a diagonal A (the poles
themselves) and residues computed from the factors; its step response
matches the rational filter's to 4e-14 on 1e-4…1e6 rad/s with N = 10
(tests/fractional/test_oustaloup.py). A cascade of first-order sections
(s + z)/(s + p) with an upper-triangular A was measured too: the same
frequency-response accuracy, but step responses only to 1e-13…1e-7 of their
largest value (the off-diagonal entries of A reach the fast poles), so it is
not offered.
"""

from __future__ import annotations

import control as ct
import numpy as np

__all__ = ["oustaloup", "oustaloup_ss", "oustaloup_zpk"]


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


def _modal_residues(zeros, poles, gain: float) -> np.ndarray:
    """Residues r_j of ``K ∏(s - z)/∏(s - p) = K + Σ r_j / (s - p_j)``, from the factors.

    Each residue is ``K (p_j - z_j) ∏_{i≠j} (p_j - z_i)/(p_j - p_i)`` with
    zeros and poles sorted by magnitude, so the factors are paired and each
    ratio stays of order one (no overflow for any N).

    Parameters
    ----------
    zeros, poles : array_like
        As many real zeros as distinct real poles, in rad/s.
    gain : float
        The gain K.

    Returns
    -------
    numpy.ndarray
        The residues, in the order of ``poles`` sorted by magnitude.
    """
    z = np.asarray(zeros, dtype=float)
    p = np.asarray(poles, dtype=float)
    z = z[np.argsort(np.abs(z), kind="stable")]
    p = p[np.argsort(np.abs(p), kind="stable")]
    if z.shape != p.shape or z.ndim != 1:
        raise ValueError("oustaloup: the modal form needs as many zeros as poles")
    scale = np.maximum(np.abs(p[:, None]), np.abs(p[None, :]))
    gaps = np.abs(p[:, None] - p[None, :]) + np.eye(len(p)) * np.max(scale, initial=1.0)
    if len(p) > 1 and np.min(gaps / np.where(scale > 0, scale, 1.0)) < 1e-9:
        raise ValueError("oustaloup: the modal form needs distinct poles")
    residues = np.empty(len(p))
    for j in range(len(p)):
        others = np.arange(len(p)) != j
        residues[j] = gain * (p[j] - z[j]) * np.prod((p[j] - z[others]) / (p[j] - p[others]))
    return residues


def oustaloup_ss(
    gamma: float,
    omega_low: float,
    omega_high: float,
    order: int,
    refined: bool = False,
) -> ct.StateSpace:
    r"""Oustaloup approximation of s^γ as a modal state space (the form to simulate).

    The filter of :func:`oustaloup_zpk` is written as ``K + Σ_j r_j/(s - p_j)``,
    each residue computed from the paired factors (never from polynomials), and
    realized with a diagonal A = diag(p_j), B_j = √|r_j|, C_j = sign(r_j) √|r_j|
    (the two Gramians then have equal diagonals, |r_j|/(2|p_j|)) and D = K.
    For γ < 0 all r_j have one sign (poles and zeros interlace, a pole first)
    and nothing cancels: the frequency response matches the factors to 2e-15.
    For γ > 0 the output D u + C x cancels towards the small low-frequency
    gain, which no state space can avoid (D is the gain at infinity): the
    relative error at ω is a few times 1e-16 K/|H(jω)|, 1.2e-12 at the band
    edge for γ = 0.5 on 1e-4…1e4 rad/s. :func:`control.forced_response` of it
    is exact to rounding (the exponential of a diagonal A is): its step
    response matches the rational filter's to 4e-14 of its largest value on
    1e-4…1e6 rad/s with N = 10, where the transfer function's returns NaN.

    Parameters
    ----------
    gamma : float
        Order γ, -1 < γ < 1 (γ < 0: fractional integrator).
    omega_low, omega_high : float
        Band ω_b < ω_h, in rad/s.
    order : int
        N; 2N + 1 states (2N + 3 for the refined filter).
    refined : bool, optional
        Use the refined filter (b = 10, d = 9).

    Returns
    -------
    control.StateSpace
        The continuous-time filter; no states for γ = 0 (the gain 1).
    """
    zeros, poles, gain = oustaloup_zpk(gamma, omega_low, omega_high, order, refined)
    if len(poles) == 0:
        return ct.ss(np.zeros((0, 0)), np.zeros((0, 1)), np.zeros((1, 0)), [[gain]])
    residues = _modal_residues(zeros, poles, gain)
    p = poles[np.argsort(np.abs(poles), kind="stable")]
    b = np.sqrt(np.abs(residues))
    return ct.ss(np.diag(p), b[:, None], (np.sign(residues) * b)[None, :], [[gain]])


def oustaloup(
    gamma: float,
    omega_low: float,
    omega_high: float,
    order: int,
    refined: bool = False,
    form: str = "tf",
) -> ct.TransferFunction | ct.StateSpace:
    """Oustaloup approximation of s^γ as a transfer function or a state space.

    ``form="tf"`` (the default) builds it with :func:`control.zpk` from the
    factors of :func:`oustaloup_zpk` (see there for the formulas): good for
    frequency responses, poles and zeros, but python-control expands it into
    polynomials, and its time responses (``control.step_response``, which
    converts it to a companion form) overflow on wide bands. To simulate,
    use ``form="ss"``, the modal realization of :func:`oustaloup_ss`; do not
    call ``control.ss`` on the transfer function.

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
    form : {"tf", "ss"}, optional
        Transfer function (default) or modal state space.

    Returns
    -------
    control.TransferFunction or control.StateSpace
        The continuous-time filter.
    """
    if form not in ("tf", "ss"):
        raise ValueError(f"oustaloup: form must be 'tf' or 'ss', got {form!r}")
    if form == "ss":
        return oustaloup_ss(gamma, omega_low, omega_high, order, refined)
    zeros, poles, gain = oustaloup_zpk(gamma, omega_low, omega_high, order, refined)
    return ct.zpk(zeros, poles, gain)
