"""Design limits of a loop: the critical gain, and the actuator's limit through ``|S_u|``."""

from __future__ import annotations

import numbers

import control as ct
import numpy as np
import pandas as pd
from scipy.optimize import brentq

from ..controllers import PID
from ..delay import frequency_response, pade
from ..signals import level_crossings
from .loop_analysis import MARGINAL_TOLERANCE, loop_crossings

__all__ = ["actuator_limit_sweep", "su_peak_gain", "critical_gain"]


def _controller_tf(controller) -> ct.TransferFunction:
    """A gain, a PID or an LTI controller as a continuous ``C(s)``."""
    if isinstance(controller, PID):
        return controller.transfer_function()
    return ct.tf(controller) if isinstance(controller, ct.LTI) else ct.tf(float(controller), 1)


def actuator_limit_sweep(
    plant: ct.LTI,
    gains,
    delay: float = 0.0,
    pade_order: int = 6,
    frequencies: np.ndarray | None = None,
):
    """Controllers (or proportional gains) against closed-loop bandwidth and the peak of ``|S_u|``.

    ``S_u = C / (1 + C G)`` maps the reference to the command. For each
    controller ``C``: whether the continuous loop ``C G e^{-s delay}`` is
    stable (delay by Padé of ``pade_order``; a closed-loop pole on the
    imaginary axis, such as the PI integrator cancelled by the plant's zeros
    at the origin, counts as not stable), the upper -3 dB frequency of
    ``|T| = |C G / (1 + C G)|`` (rad/s) and the peak of ``|S_u|`` over
    frequency. A reference of amplitude ``r`` asks for a command up to
    ``r * max|S_u|``, which must stay within the servo's +/- pi/3.

    Parameters
    ----------
    plant : control.LTI
        Continuous-time plant ``G(s)``, from the command ``u`` (rad) to
        ``theta`` (rad).
    gains : iterable
        Controllers to try. Each is a number (a proportional gain ``kp``, rad
        of command per rad of error), a :class:`pendulab.controllers.PID`
        (its continuous ``C(s)``), or a continuous :class:`control.LTI`
        ``C(s)``; they may be mixed.
    delay : float, default 0.0
        Dead time of the loop (s).
    pade_order : int, default 6
        Order of the Padé approximation of the delay used for the stability
        check.
    frequencies : array_like, optional
        Frequency grid (rad/s); default 4000 points from 0.1 to 1000 rad/s.

    Returns
    -------
    pandas.DataFrame
        Columns ``kp`` (the gain, a PID's ``kp``, NaN for another LTI
        controller), ``stable``, ``bandwidth`` (rad/s: NaN if ``|T|`` never
        reaches -3 dB, infinite if it is still above at the top of the
        frequency grid) and ``su_peak`` (over the grid, rad of command per
        rad of reference); if any controller is not a number, a first column
        ``controller`` names each one.
    """
    w = np.logspace(-1, 3, 4000) if frequencies is None else np.asarray(frequencies, float)
    G = frequency_response(plant, w, delay)
    delayed = ct.tf(plant) * (pade(delay, pade_order) if delay > 0 else 1)
    rows = []
    named = False
    for controller in gains:
        is_gain = isinstance(controller, numbers.Real)
        named |= not is_gain
        C = frequency_response(_controller_tf(controller), w)
        loop = C * G
        T = np.abs(loop / (1 + loop))
        su = np.abs(C / (1 + loop))
        level = 1 / np.sqrt(2)
        if T[-1] >= level:
            bandwidth = float("inf")  # still above -3 dB at the top of the grid
        else:
            falling = level_crossings(w, T, level)
            bandwidth = float(falling[-1]) if len(falling) else float("nan")
        poles = np.atleast_1d(ct.feedback(_controller_tf(controller) * delayed, 1).poles())
        scale = max(1.0, float(np.max(np.abs(poles)))) if len(poles) else 1.0
        if is_gain:
            kp = controller
        elif isinstance(controller, PID):
            kp = controller.kp
        else:
            kp = float("nan")
        rows.append(
            {
                "controller": getattr(controller, "name", None) or str(controller),
                "kp": kp,
                "stable": bool(np.all(poles.real < -MARGINAL_TOLERANCE * scale)),
                "bandwidth": bandwidth,
                "su_peak": float(su.max()),
            }
        )
    frame = pd.DataFrame(rows, columns=["controller", "kp", "stable", "bandwidth", "su_peak"])
    return frame if named else frame.drop(columns="controller")


def su_peak_gain(
    plant: ct.LTI,
    peak: float,
    bracket: tuple[float, float],
    delay: float = 0.0,
    frequencies: np.ndarray | None = None,
) -> float:
    """The proportional gain at which ``max|S_u|`` of :func:`actuator_limit_sweep` is ``peak``.

    Solved by :func:`scipy.optimize.brentq` on the frequency grid of
    :func:`actuator_limit_sweep`, not read off a grid of gains.

    Parameters
    ----------
    plant : control.LTI
        Continuous-time plant ``G(s)``, from the command ``u`` (rad) to
        ``theta`` (rad).
    peak : float
        The value of ``max|S_u|`` sought (rad of command per rad of
        reference), e.g. the command limit over the reference amplitude.
    bracket : tuple of float
        Two proportional gains (rad/rad) with ``max|S_u| - peak`` of opposite
        signs.
    delay : float, default 0.0
        Dead time of the loop (s).
    frequencies : array_like, optional
        Frequency grid (rad/s); default that of :func:`actuator_limit_sweep`.

    Returns
    -------
    float
        The gain ``kp`` (rad/rad), between the two of ``bracket`` (a
        ``ValueError`` if ``max|S_u| - peak`` has the same sign at both).
    """
    w = np.logspace(-1, 3, 4000) if frequencies is None else np.asarray(frequencies, float)
    G = frequency_response(plant, w, delay)

    def excess(kp):
        return float(np.max(np.abs(kp / (1 + kp * G)))) - peak

    low, high = bracket
    if np.sign(excess(low)) == np.sign(excess(high)):
        raise ValueError(f"max|S_u| - {peak:g} does not change sign between {low:g} and {high:g}")
    return float(brentq(excess, low, high, xtol=1e-12, rtol=1e-12))


def critical_gain(
    loop: ct.LTI, delay: float = 0.0, frequencies: np.ndarray | None = None
) -> float:
    """Largest factor ``k`` for which the continuous loop ``k L e^{-s delay}`` stays stable.

    For a loop that is stable in open loop and stable for small ``k``, the
    Nyquist curve of ``k L`` first passes through -1 at the phase crossover
    with the smallest gain margin, so the critical factor is that margin,
    ``min 1/|L(j w180)|``, with each ``w180`` solved exactly by
    :func:`loop_crossings`. The delay is exact (no Padé).

    Parameters
    ----------
    loop : control.LTI
        The loop gain ``L(s)`` without the dead time, stable in open loop.
    delay : float, default 0.0
        Dead time (s).
    frequencies : array_like, optional
        Grid bracketing the phase crossovers (rad/s); default
        :data:`DEFAULT_FREQUENCIES`.

    Returns
    -------
    float
        The critical factor ``k`` (dimensionless; for ``L = G`` it is the
        critical proportional gain), infinite if the phase never reaches
        -180 deg on the grid.
    """
    margins = loop_crossings(loop, delay, frequencies).gain_margins
    return float(np.min(margins)) if len(margins) else float("inf")
