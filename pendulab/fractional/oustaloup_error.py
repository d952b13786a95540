"""How far an Oustaloup filter is from the exact s^γ, over frequency, order and band.

The standard filter of :func:`~pendulab.fractional.oustaloup` puts 2N + 1
zero–pole pairs evenly in log ω over (ω_b, ω_h), each zero a fraction γ of a
spacing ahead of its pole. As N → ∞ the product becomes an integral (a
midpoint rule in log ω), and the filter tends to

    G_∞(s) = ω_h^γ ((s + ω_b) / (s + ω_h))^γ,

the exact operator with a corner at each band edge (:func:`limit_response`).
So the error has two parts:

* a ripple, the filter against G_∞, which shrinks as N grows;
* the band-limitation, G_∞ against s^γ (:func:`limit_error`), which does not
  depend on N: at each edge, for ω_h ≫ ω_b, ±10γ log₁₀ 2 ≈ ±3.01γ dB and
  −45γ° in phase; a decade inside the band still about
  10γ log₁₀ 1.01 dB and −γ(atan 0.1)·180/π ≈ −5.7γ°.

The filter's gain is ω_b^γ at DC and K = ω_h^γ at high frequency, where the
exact |s^γ| goes to 0 and to infinity.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from .oustaloup import oustaloup, oustaloup_zpk

if TYPE_CHECKING:
    import pandas as pd

__all__ = [
    "frequency_error",
    "limit_response",
    "limit_error",
    "OustaloupError",
    "error_summary",
    "error_table",
]


def _band(gamma: float, omega_low: float, omega_high: float, where: str) -> None:
    if not (math.isfinite(gamma) and -1 < gamma < 1):
        raise ValueError(f"{where}: gamma must be in (-1, 1), got {gamma}")
    if not (math.isfinite(omega_low) and math.isfinite(omega_high) and 0 < omega_low < omega_high):
        raise ValueError(
            f"{where}: need 0 < omega_low < omega_high (rad/s), got {omega_low}, {omega_high}"
        )


def _frequencies(omega: ArrayLike, where: str) -> np.ndarray:
    omega = np.asarray(omega, dtype=float)
    if not (np.all(np.isfinite(omega)) and np.all(omega > 0)):
        raise ValueError(f"{where}: frequencies must be finite and > 0 (rad/s)")
    return omega


def _errors(response: np.ndarray, reference: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    ratio = response / reference
    return 20 * np.log10(np.abs(ratio)), np.degrees(np.angle(ratio))


def frequency_error(system, gamma: float, omega: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    """Magnitude and phase error of a system against the exact (jω)^γ.

    Parameters
    ----------
    system : control.LTI or callable
        Evaluated at s = jω (e.g. :func:`~pendulab.fractional.oustaloup`'s filter).
    gamma : float
        Order γ of the exact operator (principal branch, phase γ·90°).
    omega : array_like
        Frequencies (rad/s), > 0.

    Returns
    -------
    magnitude_db : numpy.ndarray
        20 log₁₀ |G(jω)/(jω)^γ| (dB).
    phase_deg : numpy.ndarray
        arg G(jω) − γ·90° (degrees, in (−180, 180]).
    """
    omega = _frequencies(omega, "frequency_error")
    response = np.asarray(system(1j * omega), dtype=complex).reshape(omega.shape)
    return _errors(response, (1j * omega) ** float(gamma))


def limit_response(
    gamma: float, omega_low: float, omega_high: float, omega: ArrayLike
) -> np.ndarray:
    """The N → ∞ limit of the standard filter, ω_h^γ ((jω + ω_b)/(jω + ω_h))^γ.

    Parameters
    ----------
    gamma : float
        Order γ, −1 < γ < 1.
    omega_low, omega_high : float
        Band ω_b < ω_h (rad/s).
    omega : array_like
        Frequencies (rad/s), > 0.

    Returns
    -------
    numpy.ndarray
        G_∞(jω), complex.
    """
    _band(gamma, omega_low, omega_high, "limit_response")
    s = 1j * _frequencies(omega, "limit_response")
    return omega_high**gamma * np.exp(gamma * (np.log(s + omega_low) - np.log(s + omega_high)))


def limit_error(
    gamma: float, omega_low: float, omega_high: float, omega: ArrayLike
) -> tuple[np.ndarray, np.ndarray]:
    """The error that no order N removes: G_∞ against (jω)^γ, in closed form.

    Magnitude 10γ log₁₀((1 + (ω_b/ω)²)/(1 + (ω/ω_h)²)) dB and phase
    −γ(atan(ω_b/ω) + atan(ω/ω_h)) rad.

    Parameters
    ----------
    gamma : float
        Order γ, −1 < γ < 1.
    omega_low, omega_high : float
        Band ω_b < ω_h (rad/s).
    omega : array_like
        Frequencies (rad/s), > 0.

    Returns
    -------
    magnitude_db : numpy.ndarray
        dB.
    phase_deg : numpy.ndarray
        Degrees.
    """
    _band(gamma, omega_low, omega_high, "limit_error")
    w = _frequencies(omega, "limit_error")
    magnitude = 10 * gamma * np.log10((1 + (omega_low / w) ** 2) / (1 + (w / omega_high) ** 2))
    phase = -gamma * (np.arctan(omega_low / w) + np.arctan(w / omega_high))
    return magnitude, np.degrees(phase)


@dataclass(frozen=True)
class OustaloupError:
    """Error summary of one standard Oustaloup filter against s^γ.

    Attributes
    ----------
    order : int or float
        N (2N + 1 zero–pole pairs); ``inf`` for the limit G_∞.
    inside_magnitude_db, inside_phase_deg : float
        Largest |error| over the working range (dB, °).
    ripple_magnitude_db, ripple_phase_deg : float
        Largest |error| against the limit G_∞ over the same range (dB, °): the
        part that N controls.
    edge_magnitude_db, edge_phase_deg : float
        Signed error at ω = ω_b (dB, °); at ω_h the phase error is the same and
        the magnitude error has the opposite sign.
    dc_gain, high_frequency_gain : float
        |G(0)| = ω_b^γ and lim |G(jω)| = K = ω_h^γ (units of s^γ).
    """

    order: int | float
    inside_magnitude_db: float
    inside_phase_deg: float
    ripple_magnitude_db: float
    ripple_phase_deg: float
    edge_magnitude_db: float
    edge_phase_deg: float
    dc_gain: float
    high_frequency_gain: float


def _working(
    omega_low: float, omega_high: float, working: tuple[float, float] | None, where: str
) -> np.ndarray:
    if working is None:
        if omega_high <= 100 * omega_low:
            raise ValueError(f"{where}: a band under two decades needs an explicit working range")
        working = (10 * omega_low, omega_high / 10)
    low, high = (float(w) for w in working)
    if not (math.isfinite(low) and math.isfinite(high) and 0 < low < high):
        raise ValueError(f"{where}: working range must be 0 < low < high (rad/s), got {working}")
    return np.logspace(math.log10(low), math.log10(high), 201)


def error_summary(
    gamma: float,
    omega_low: float,
    omega_high: float,
    order: int | float,
    working: tuple[float, float] | None = None,
) -> OustaloupError:
    """Errors of the standard Oustaloup filter of order N over a working range and at ω_b.

    Parameters
    ----------
    gamma : float
        Order γ, −1 < γ < 1, γ ≠ 0.
    omega_low, omega_high : float
        Band ω_b < ω_h (rad/s).
    order : int or float
        N ≥ 0, or ``math.inf`` for the limit G_∞ (closed form, no ripple).
    working : (float, float), optional
        Frequencies (rad/s) where the filter is to be used; default the band
        less one decade at each end (201 points, log-spaced).

    Returns
    -------
    OustaloupError
    """
    _band(gamma, omega_low, omega_high, "error_summary")
    w = _working(omega_low, omega_high, working, "error_summary")
    if order == math.inf:
        magnitude, phase = limit_error(gamma, omega_low, omega_high, w)
        edge = limit_error(gamma, omega_low, omega_high, [omega_low])
        return OustaloupError(
            math.inf,
            float(np.max(np.abs(magnitude))),
            float(np.max(np.abs(phase))),
            0.0,
            0.0,
            float(edge[0][0]),
            float(edge[1][0]),
            float(omega_low**gamma),
            float(omega_high**gamma),
        )
    system = oustaloup(gamma, omega_low, omega_high, order)
    magnitude, phase = frequency_error(system, gamma, w)
    ripple = _errors(system(1j * w), limit_response(gamma, omega_low, omega_high, w))
    edge_magnitude, edge_phase = frequency_error(system, gamma, [omega_low])
    return OustaloupError(
        order=int(order),
        inside_magnitude_db=float(np.max(np.abs(magnitude))),
        inside_phase_deg=float(np.max(np.abs(phase))),
        ripple_magnitude_db=float(np.max(np.abs(ripple[0]))),
        ripple_phase_deg=float(np.max(np.abs(ripple[1]))),
        edge_magnitude_db=float(edge_magnitude[0]),
        edge_phase_deg=float(edge_phase[0]),
        dc_gain=float(abs(system.dcgain())),
        high_frequency_gain=float(oustaloup_zpk(gamma, omega_low, omega_high, order)[2]),
    )


def error_table(
    gamma: float,
    bands: list[tuple[float, float]],
    orders: list[int | float],
    working: tuple[float, float] | None = None,
) -> pd.DataFrame:
    """Error summaries of the standard filter for every band and order.

    Parameters
    ----------
    gamma : float
        Order γ, −1 < γ < 1, γ ≠ 0.
    bands : list of (float, float)
        Bands (ω_b, ω_h) in rad/s.
    orders : list of int or float
        Orders N; ``math.inf`` adds the limit G_∞.
    working : (float, float), optional
        One working range (rad/s) for every band; default each band less a
        decade at each end.

    Returns
    -------
    pandas.DataFrame
        One row per band and order: ``omega_low``, ``omega_high`` and the
        fields of :class:`OustaloupError` (dB, degrees).
    """
    rows = [
        {
            "omega_low": omega_low,
            "omega_high": omega_high,
            **vars(error_summary(gamma, omega_low, omega_high, order, working)),
        }
        for omega_low, omega_high in bands
        for order in orders
    ]
    import pandas as pd  # only this table needs it; the fractional package loads without it

    return pd.DataFrame.from_records(rows)
