"""Damping against amplitude: the signature of aerodynamic drag in a free response.

A linear model has the same damping ratio at every amplitude. Drag
``c |theta_dot| theta_dot`` dissipates, per cycle, as much as a viscous term
of damping ratio ``4 c A / (3 pi)`` at swing amplitude ``A``, so the local
damping ratio measured between peaks grows linearly with the amplitude.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from ..signals import peak_envelope

__all__ = ["local_damping", "AmplitudeDamping", "fit_amplitude_damping"]


def local_damping(t: np.ndarray, theta: np.ndarray) -> pd.DataFrame:
    """Damping ratio between consecutive peaks of the same sign, against amplitude.

    For peaks ``A_k`` and ``A_{k+2}`` one period apart the logarithmic
    decrement is ``delta = ln(A_k / A_{k+2})`` and, for light damping,
    ``zeta = delta / (2 pi)``. Comparing peaks of the same sign cancels a
    small offset of the rest value. A linear model has the same ``zeta`` at
    every amplitude; a ``zeta`` that grows with amplitude is the signature
    of aerodynamic (quadratic) drag.

    Parameters
    ----------
    t : array_like
        Sample times (s).
    theta : array_like
        Free response, about its rest value (rad).

    Returns
    -------
    pandas.DataFrame
        Columns ``time`` (s), ``amplitude`` (rad, geometric mean of the two
        peaks) and ``damping_ratio`` (dimensionless).
    """
    times, peaks = peak_envelope(t, theta)
    ratio = peaks[:-2] / peaks[2:]
    return pd.DataFrame(
        {
            "time": 0.5 * (times[:-2] + times[2:]),
            "amplitude": np.sqrt(peaks[:-2] * peaks[2:]),
            "damping_ratio": np.log(ratio) / (2 * np.pi),
        }
    )


@dataclass(frozen=True)
class AmplitudeDamping:
    """Damping ratio as a straight line in amplitude, ``zeta(A) = viscous + 4 c A / (3 pi)``.

    Attributes
    ----------
    viscous_damping_ratio : float
        ``zeta`` extrapolated to zero amplitude (dimensionless).
    quadratic_drag : float
        ``c`` (1/rad) of a drag torque ``c |theta_dot| theta_dot`` per unit inertia,
        from the slope: an aerodynamic term dissipates, per cycle, as much as a
        viscous one of damping ratio ``4 c A / (3 pi)``.
    """

    viscous_damping_ratio: float
    quadratic_drag: float

    def damping_ratio(self, amplitude):
        """The fitted line at ``amplitude`` (rad).

        Parameters
        ----------
        amplitude : float or array_like
            Swing amplitude ``A`` (rad).

        Returns
        -------
        float or numpy.ndarray
            Damping ratio ``zeta(A)`` (dimensionless), shaped like ``amplitude``.
        """
        return self.viscous_damping_ratio + 4.0 * self.quadratic_drag * np.asarray(amplitude) / (
            3.0 * np.pi
        )

    def to_dict(self) -> dict:
        """Plain numbers for JSON output.

        Returns
        -------
        dict
            ``viscous_damping_ratio`` (dimensionless) and ``quadratic_drag`` (1/rad).
        """
        return {
            "viscous_damping_ratio": self.viscous_damping_ratio,
            "quadratic_drag": self.quadratic_drag,
        }


def fit_amplitude_damping(local: pd.DataFrame) -> AmplitudeDamping:
    """Fit :class:`AmplitudeDamping` to the output of :func:`local_damping`.

    Weighted least squares: each squared residual is weighted by the
    squared amplitude, because the log decrement of small swings is
    dominated by sensor noise.

    Parameters
    ----------
    local : pandas.DataFrame
        Columns ``amplitude`` (rad) and ``damping_ratio`` (dimensionless), as
        returned by :func:`local_damping`; at least three rows.

    Returns
    -------
    AmplitudeDamping
        The fitted viscous damping ratio (dimensionless) and quadratic drag
        coefficient (1/rad).

    Raises
    ------
    ValueError
        If ``local`` has fewer than three rows.
    """
    amplitude = local["amplitude"].to_numpy()
    zeta = local["damping_ratio"].to_numpy()
    if len(amplitude) < 3:
        raise ValueError("need at least three peak pairs to fit damping against amplitude")
    # np.polyfit weights multiply the residuals (not their squares).
    slope, intercept = np.polyfit(amplitude, zeta, 1, w=amplitude / amplitude.max())
    return AmplitudeDamping(float(intercept), float(slope * 3.0 * np.pi / 4.0))
