"""Bode and Nyquist plots of fractional transfer functions, in the book's shared style.

The responses are exact (:meth:`FractionalTF.frequency_response`); python-control
LTI objects and :class:`control.FrequencyResponseData` can be drawn beside
them, so that an Oustaloup approximation is compared with what it
approximates on one figure.
"""

from __future__ import annotations

import control as ct
import numpy as np

from .. import plotting
from .transfer_function import FractionalTF

__all__ = ["bode_plot", "nyquist_plot", "frequency_response"]


def frequency_response(system, omega) -> np.ndarray:
    """Complex frequency response of a fractional or python-control SISO system.

    Parameters
    ----------
    system : FractionalTF, control.LTI or control.FrequencyResponseData
        The system. A FrequencyResponseData must hold exactly the frequencies
        ``omega``.
    omega : array_like
        Frequencies ω > 0 (rad/s).

    Returns
    -------
    numpy.ndarray
        H(jω), complex.
    """
    w = np.asarray(omega, dtype=float)
    if w.ndim != 1 or w.size < 2 or not np.all(np.isfinite(w)) or np.any(w <= 0):
        raise ValueError(
            "frequency plot: omega must be a 1-D array of positive frequencies (rad/s)"
        )
    if isinstance(system, FractionalTF):
        return system(1j * w)
    if isinstance(system, ct.FrequencyResponseData):
        if system.omega.shape != w.shape or not np.allclose(system.omega, w, rtol=1e-12):
            raise ValueError("frequency plot: the FrequencyResponseData is on other frequencies")
        return np.asarray(system.complex).reshape(-1)
    if isinstance(system, ct.LTI):
        if not system.isctime() or system.ninputs != 1 or system.noutputs != 1:
            raise ValueError("frequency plot: python-control systems must be continuous SISO")
        return np.asarray(system(1j * w)).reshape(-1)
    raise ValueError(
        f"frequency plot: expected a FractionalTF or a python-control system, "
        f"got {type(system).__name__}"
    )


def _responses(systems, omega) -> dict:
    if not isinstance(systems, dict):
        systems = {"H": systems}
    return {label: frequency_response(system, omega) for label, system in systems.items()}


def bode_plot(systems, omega, *, name: str = "H", marks: dict | None = None):
    """Bode diagram of one or several systems; returns the figure.

    Parameters
    ----------
    systems : FractionalTF, control.LTI or dict
        A system, or ``label -> system`` (drawn in order: the first solid,
        the others dashed).
    omega : array_like
        Frequencies ω > 0 (rad/s), e.g. ``np.logspace(-2, 2, 400)``.
    name : str, default "H"
        The function's name in the axis labels.
    marks : dict, optional
        ``label -> frequencies`` (rad/s) drawn as vertical dotted lines.

    Returns
    -------
    matplotlib.figure.Figure
        Magnitude (dB) above phase (deg), from :func:`pendulab.plotting.plot_bode`.
    """
    return plotting.plot_bode(omega, _responses(systems, omega), marks=marks, name=name)


def nyquist_plot(systems, omega, *, name: str = "L", critical_point: bool = True):
    """Nyquist plot of one or several systems; returns the figure.

    Parameters
    ----------
    systems : FractionalTF, control.LTI or dict
        A system, or ``label -> system``.
    omega : array_like
        Increasing frequencies ω > 0 (rad/s).
    name : str, default "L"
        The function's name in the axis labels.
    critical_point : bool, default True
        Mark −1 + 0j.

    Returns
    -------
    matplotlib.figure.Figure
        From :func:`pendulab.plotting.plot_nyquist`.
    """
    return plotting.plot_nyquist(
        _responses(systems, omega), name=name, critical_point=critical_point
    )
