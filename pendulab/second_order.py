"""Second-order systems: poles, natural frequency, damping ratio, overshoot and settling.

Both documents describe their plants by the standard second-order quantities,
the natural frequency ``omega_n`` (rad/s) and the damping ratio ``zeta`` of
``s^2 + 2 zeta omega_n s + omega_n^2``. This module converts between them and
poles, and gives the closed forms the chapters compare rules of thumb with.
"""

from __future__ import annotations

import control as ct
import numpy as np
from scipy.special import lambertw

__all__ = [
    "second_order_poles",
    "natural_frequency_and_damping",
    "percent_overshoot",
    "critical_settling_constant",
    "CRITICAL_SETTLING_CONSTANT",
    "free_response",
]


def second_order_poles(natural_frequency: float, damping_ratio: float) -> np.ndarray:
    """Poles of ``s^2 + 2 zeta omega_n s + omega_n^2``, upper one first.

    Parameters
    ----------
    natural_frequency : float
        ``omega_n`` (rad/s).
    damping_ratio : float
        ``zeta`` (dimensionless).

    Returns
    -------
    numpy.ndarray
        Two complex poles (rad/s), the one with the larger imaginary part first.
    """
    poles = np.roots([1.0, 2.0 * damping_ratio * natural_frequency, natural_frequency**2])
    poles = poles.astype(complex)
    return poles[np.argsort(-poles.imag, kind="stable")]


def natural_frequency_and_damping(poles) -> tuple[float, float]:
    """Natural frequency and damping ratio of a pair of continuous poles.

    A complex pair goes through :func:`control.damp`. Two real poles have no
    single ``omega_n`` in :func:`control.damp` (it reports one per pole), so
    for them the second-order system with the same characteristic polynomial
    is used: ``omega_n^2 = p1 p2`` and ``2 zeta omega_n = -(p1 + p2)``, which
    gives ``zeta >= 1``.

    Parameters
    ----------
    poles : array_like
        Two poles (rad/s).

    Returns
    -------
    natural_frequency : float
        ``omega_n`` (rad/s).
    damping_ratio : float
        ``zeta`` (dimensionless).

    Raises
    ------
    ValueError
        If there are not two poles, or ``p1 p2 <= 0`` (no positive ``omega_n^2``).
    """
    p = np.asarray(poles, dtype=complex)
    if p.shape != (2,):
        raise ValueError(f"expected two poles, got an array of shape {p.shape}")
    product = float(np.real(p[0] * p[1]))
    if product <= 0:
        raise ValueError("the poles do not form a second-order system with positive omega_n^2")
    polynomial = np.real(np.poly(p))
    if np.all(np.abs(p.imag) > 0):
        wn, zeta, _ = ct.damp(ct.tf([1.0], polynomial), doprint=False)
        return float(wn[0]), float(zeta[0])
    natural_frequency = float(np.sqrt(polynomial[2]))
    return natural_frequency, float(polynomial[1] / (2.0 * natural_frequency))


def percent_overshoot(damping_ratio: float) -> float:
    """Step-response overshoot of a pair of poles without zeros (%).

    Parameters
    ----------
    damping_ratio : float
        ``zeta``.

    Returns
    -------
    float
        ``100 exp(-pi zeta / sqrt(1 - zeta^2))`` for ``zeta < 1``, else 0.
    """
    if damping_ratio >= 1:
        return 0.0
    return float(100.0 * np.exp(-np.pi * damping_ratio / np.sqrt(1.0 - damping_ratio**2)))


def critical_settling_constant(band: float = 0.02) -> float:
    """The ``x`` that solves ``(1 + x) e^{-x} = band``.

    A critically damped pair ``omega^2 / (s + omega)^2`` settles into
    ``+/- band`` of its final value at ``t_s = x / omega``. The closed form is
    ``x = -1 - W_{-1}(-band / e)`` with the lower branch of Lambert's W. For
    the 2 % band ``x = 5.834``; the report's ``t_s = 4 / omega`` is the rule
    for the envelope ``e^{-zeta omega_n t}`` of an *underdamped* pair.

    Parameters
    ----------
    band : float
        Relative width of the settling band, between 0 and 1.

    Returns
    -------
    float
        ``omega t_s`` (dimensionless).
    """
    if not 0 < band < 1:
        raise ValueError(f"band must be between 0 and 1, got {band:g}")
    return float(-1.0 - lambertw(-band / np.e, -1).real)


#: ``critical_settling_constant(0.02)``: a double pole's 2 % settling time is ``5.834 / omega``.
CRITICAL_SETTLING_CONSTANT = critical_settling_constant(0.02)


def free_response(model: ct.LTI, t: np.ndarray, angle: float, rate: float = 0.0) -> np.ndarray:
    """Free response of ``k / (s^2 + a1 s + a0)`` from a given angle and rate.

    Uses :func:`control.initial_response` on the phase-variable realization
    whose states are ``[theta, theta_dot]``.

    Parameters
    ----------
    model : control.TransferFunction
        A second-order model; only its denominator matters.
    t : array_like
        Sample times (s); the response starts at ``t[0]``.
    angle : float
        ``theta(t[0])`` (rad).
    rate : float
        ``theta_dot(t[0])`` (rad/s).

    Returns
    -------
    numpy.ndarray
        ``theta`` at each time (rad).
    """
    den = np.asarray(ct.tf(model).den[0][0], dtype=float)
    if len(den) != 3:
        raise ValueError(f"free_response needs a second-order model, got degree {len(den) - 1}")
    den = den / den[0]
    a1, a0 = den[1], den[2]
    sys = ct.ss([[0.0, 1.0], [-a0, -a1]], [[0.0], [1.0]], [[1.0, 0.0]], [[0.0]])
    t = np.asarray(t, dtype=float)
    response = ct.initial_response(sys, T=t - t[0], X0=[angle, rate])
    return np.asarray(response.outputs, dtype=float)
