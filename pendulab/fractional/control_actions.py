"""Fractional control actions on the square and trapezoidal error signals (thesis §6.1).

The controller is C(s) = K s^q: an integral action of order α for q = −α, a
derivative action of order α for q = α (so that α = 0 is a proportional
action, and α = 1 the integer integral or derivative). The two error signals
of §6.1 are sums of delayed steps and ramps, so each action is, in closed
form, a :class:`~pendulab.fractional.power_functions.PowerSum`:

* the square wave e(t) = Σ_{k=0}^{N} (−1)^k u₀(t − kT), of level 1 for
  2jT ≤ t < (2j+1)T and 0 in between, gives the integral action
  K Σ (−1)^k (t − kT)₊^α / Γ(1 + α) and the derivative action
  K Σ (−1)^k (t − kT)₊^{−α} / Γ(1 − α);
* the trapezoid e(t) = t u₀(t) − (t − T) u₀(t − T) − (t − 2T) u₀(t − 2T) +
  (t − 3T) u₀(t − 3T), rising to T by t = T, flat until 2T, back to 0 at 3T,
  gives the derivative action K Σ c_j (t − jT)₊^{1−α} / Γ(2 − α).

Sampled, the same actions are what :func:`~pendulab.fractional.grunwald_letnikov`
and :func:`~pendulab.fractional.fractional_integral` compute from the samples
of e; tests/fractional/test_control_actions.py checks the two routes against
each other.
"""

from __future__ import annotations

import math

from .power_functions import PowerSum

__all__ = ["square_wave_error", "trapezoid_error", "integral_action", "derivative_action"]


def _positive(value: float, name: str, where: str) -> float:
    value = float(value)
    if not (math.isfinite(value) and value > 0):
        raise ValueError(f"{where}: {name} must be finite and > 0, got {value}")
    return value


def square_wave_error(half_period: float, switches: int) -> PowerSum:
    """The square-wave error e(t) = Σ_{k=0}^{N} (−1)^k u₀(t − kT) of the thesis' §6.1.

    Parameters
    ----------
    half_period : float
        T (s): the wave is 1 on [0, T), 0 on [T, 2T), 1 on [2T, 3T), …
    switches : int
        N ≥ 0: the last step is at t = NT, after which e stays at 1 (N even)
        or 0 (N odd).

    Returns
    -------
    PowerSum
        N + 1 steps of height ±1 (dimensionless error).
    """
    half_period = _positive(half_period, "half_period", "square_wave_error")
    if isinstance(switches, bool) or int(switches) != switches or switches < 0:
        raise ValueError(f"square_wave_error: switches must be an integer >= 0, got {switches}")
    k = range(int(switches) + 1)
    return PowerSum.terms([(-1.0) ** j for j in k], [j * half_period for j in k], 0.0)


def trapezoid_error(ramp_time: float) -> PowerSum:
    """The trapezoidal error of the thesis' §6.1, with its printed transform's delays.

    e(t) = t u₀(t) − (t − T) u₀(t − T) − (t − 2T) u₀(t − 2T) + (t − 3T) u₀(t − 3T),
    whose transform is the printed (1 − e^{−Ts} − e^{−2Ts} + e^{−3Ts})/s².

    Parameters
    ----------
    ramp_time : float
        T (s): rise on [0, T] to the level T, flat on [T, 2T], fall on [2T, 3T].

    Returns
    -------
    PowerSum
        Four ramps (error in s; divide by T for a unit plateau).
    """
    ramp_time = _positive(ramp_time, "ramp_time", "trapezoid_error")
    return PowerSum.terms([1.0, -1.0, -1.0, 1.0], [j * ramp_time for j in range(4)], 1.0)


def _order(alpha: float, where: str) -> float:
    alpha = float(alpha)
    if not (math.isfinite(alpha) and 0 <= alpha <= 1):
        raise ValueError(f"{where}: alpha must be in [0, 1], got {alpha}")
    return alpha


def integral_action(error: PowerSum, alpha: float, gain: float = 1.0) -> PowerSum:
    """The integral action K I^α e of order α, i.e. C(s) = K / s^α.

    Parameters
    ----------
    error : PowerSum
        The error signal e(t).
    alpha : float
        Order α in [0, 1]; 0 is the proportional action K e.
    gain : float, optional
        K (units of the action per unit error per s^α).

    Returns
    -------
    PowerSum
        u(t), in closed form.
    """
    return gain * error.differintegral(-_order(alpha, "integral_action"))


def derivative_action(error: PowerSum, alpha: float, gain: float = 1.0) -> PowerSum:
    """The derivative action K D^α e of order α, i.e. C(s) = K s^α.

    Riemann–Liouville with lower terminal 0, the inverse transform of
    K s^α E(s) from rest: a step at t = 0 counts as a jump from 0 (for the
    trapezoid, which starts at 0, it is also Caputo's derivative).

    Parameters
    ----------
    error : PowerSum
        The error signal e(t).
    alpha : float
        Order α in [0, 1]; 0 is the proportional action K e.
    gain : float, optional
        K (units of the action per unit error times s^α).

    Returns
    -------
    PowerSum
        u(t), in closed form.

    Raises
    ------
    ValueError
        If the action is an impulse (α = 1 on a step), not a function.
    """
    return gain * error.differintegral(_order(alpha, "derivative_action"))
