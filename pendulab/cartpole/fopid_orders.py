"""What the orders λ and μ do: the sweep of the (λ, μ) plane, and the slow pole of λ < 1.

**Why every λ < 1 is unstable.** With P_pend = a s / D(s), a = mℓ/q and
D(0) = −a b g (the cart's friction b), the loop θ/d = P/(1 + C P) has, once
the power of s it shares with C's s^−λ cancels, the denominator

    Δ(s) = D(s) + a (kp s + ki s^{1−λ} + kd s^{1+μ})            (λ ≤ 1).

For real s > 0 every term is real and continuous, Δ(0⁺) = −a b g < 0 when
λ < 1 (the integral term vanishes at s = 0) and Δ(s) → +∞: Δ has a positive
real zero, a pole of the loop on the principal sheet, whatever the gains.
Near s = 0 the two lowest terms balance, ki s^{1−λ} ≈ b g, so the pole is
near (b g / ki)^{1/(1−λ)} (:func:`slow_pole_estimate`): 1.9e-4 rad/s for the
thesis' λ = 0.35 and ki = 260, a time constant of 1.5 hours. With λ = 1 the
constant term is a (ki − b g), and with λ > 1 the lowest term after
cancellation is a ki > 0: only there can the loop be stable.

:func:`order_sweep` computes the figures of merit of
:func:`~pendulab.cartpole.fopid_pulse.pulse_metrics` over a grid of (λ, μ)
with the gains held (the thesis' trial and error of §8, made systematic);
:func:`effect_agreement` counts, along one order, how often a metric moves as
a claim says.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import brentq

from ..fractional.fopid import FOPID
from .fopid_loop import angle_loop_transfer_function
from .fopid_pulse import pulse_grid, pulse_metrics
from .model import THESIS_PARAMETERS, CartPoleParameters

__all__ = [
    "SWEEP_METRICS",
    "SWEEP_DIRECT_STEP",
    "OrderSweep",
    "order_sweep",
    "effect_agreement",
    "slow_pole_estimate",
    "slow_unstable_pole",
]

#: The figures of merit an :class:`OrderSweep` holds, as attributes of
#: :class:`~pendulab.cartpole.fopid_pulse.PulseMetrics` (rad, rad, s, s, rad·s²).
SWEEP_METRICS = ("peak", "undershoot", "rise_time", "settling_time", "itae")

#: The direct solver's step in a sweep (s): 1 ms, the thesis' pulse width.
SWEEP_DIRECT_STEP = 1e-3


@dataclass(frozen=True)
class OrderSweep:
    """Figures of merit over a grid of orders, the gains held.

    Attributes
    ----------
    gains : tuple of float
        ``(kp, ki, kd)`` (N/rad, N/(rad·s^λ), N·s^μ/rad).
    lam : numpy.ndarray
        The integral orders λ (rows).
    mu : numpy.ndarray
        The derivative orders μ (columns).
    values : dict of str to numpy.ndarray
        For each name of :data:`SWEEP_METRICS`, a ``(len(lam), len(mu))``
        array; NaN where the metric is undefined (no settling in the window).
    stable : numpy.ndarray
        Boolean array of the loop's verdicts.
    route : str
        How the responses were computed (``"oustaloup"``, ``"exact"`` or ``"direct"``).
    t_final : float
        The window (s).
    """

    gains: tuple[float, float, float]
    lam: np.ndarray
    mu: np.ndarray
    values: dict = field(repr=False)
    stable: np.ndarray = field(repr=False)
    route: str = "oustaloup"
    t_final: float = 5.0

    def at(self, lam: float, mu: float) -> dict:
        """The metrics of one grid point.

        Parameters
        ----------
        lam, mu : float
            Orders on the grid.

        Returns
        -------
        dict
            Metric name to value, plus ``stable``.
        """
        i = int(np.argmin(np.abs(self.lam - lam)))
        j = int(np.argmin(np.abs(self.mu - mu)))
        if abs(self.lam[i] - lam) > 1e-9 or abs(self.mu[j] - mu) > 1e-9:
            raise ValueError(f"OrderSweep.at: ({lam}, {mu}) is not on the grid")
        out = {name: float(v[i, j]) for name, v in self.values.items()}
        out["stable"] = bool(self.stable[i, j])
        return out


def _check_orders(values, name: str) -> np.ndarray:
    values = np.asarray(values, float)
    if values.ndim != 1 or values.size < 2 or np.any(np.diff(values) <= 0):
        raise ValueError(f"order_sweep: {name} must be an increasing 1-D array of 2+ orders")
    if np.any(values <= 0) or np.any(values >= 2):
        raise ValueError(f"order_sweep: {name} must lie in (0, 2)")
    return values


def order_sweep(
    kp: float,
    ki: float,
    kd: float,
    lam,
    mu,
    params: CartPoleParameters = THESIS_PARAMETERS,
    t=None,
    route: str = "oustaloup",
) -> OrderSweep:
    """The pulse response's figures of merit for every (λ, μ) of a grid, the gains held.

    Each point is one response of θ (:func:`~pendulab.cartpole.fopid_pulse.pulse_metrics`
    without the force), by default on the thesis' own route, the Oustaloup
    filter of §9 (N = 5, 1e-4 to 1e4 rad/s), about 4 ms a point: on a grid
    of λ, μ = 0.25…1.75 it agrees with the direct time solver (0.5 ms) to
    1 % in peak, undershoot and ITAE. The exact inversion is not used here:
    with one order an integer and the other not (μ = 1, λ ≠ 1), the loop has
    a fast real pole just off the principal sheet and the inversion returns
    wrong values (a peak of 0.93 rad for λ = 0.75, μ = 1). Stability is
    decided on the exact loop (Matignon).

    Parameters
    ----------
    kp, ki, kd : float
        The gains (N/rad, N/(rad·s^λ), N·s^μ/rad).
    lam, mu : array_like
        Increasing orders in (0, 2).
    params : CartPoleParameters
        The cart-pole's parameters.
    t : array_like, optional
        The grid of each response (s); default
        :func:`~pendulab.cartpole.fopid_pulse.pulse_grid` (0.5 ms over the
        first 60 ms, then 5 ms, to 5 s).
    route : {"oustaloup", "exact", "direct"}, default "oustaloup"
        How each response is computed.

    Returns
    -------
    OrderSweep
        The metrics on the grid.
    """
    lam, mu = _check_orders(lam, "lam"), _check_orders(mu, "mu")
    t = pulse_grid(slow_step=5e-3) if t is None else t
    shape = (lam.size, mu.size)
    values = {name: np.full(shape, np.nan) for name in SWEEP_METRICS}
    stable = np.zeros(shape, bool)
    for i, order_i in enumerate(lam):
        for j, order_d in enumerate(mu):
            c = FOPID(kp, ki, kd, float(order_i), float(order_d))
            m = pulse_metrics(
                c, params, t, force=False, route=route, direct_step=SWEEP_DIRECT_STEP
            )
            stable[i, j] = m.stable
            for name in SWEEP_METRICS:
                value = getattr(m, name)
                values[name][i, j] = np.nan if value is None else value
    return OrderSweep((kp, ki, kd), lam, mu, values, stable, route, float(np.asarray(t)[-1]))


def effect_agreement(
    sweep: OrderSweep, metric: str, order: str, sign: int, where=None
) -> tuple[int, int]:
    """How often a metric moves with an order as a claim says, between grid neighbours.

    Parameters
    ----------
    sweep : OrderSweep
        The sweep.
    metric : str
        One of :data:`SWEEP_METRICS`.
    order : {"lam", "mu"}
        The order that increases.
    sign : {+1, -1}
        The claimed direction: +1 the metric grows, −1 it falls.
    where : array_like of bool, optional
        Keep only pairs whose two points are both marked (e.g. the stable
        points, or λ < 1).

    Returns
    -------
    agree, total : int
        Neighbour pairs moving as claimed, and pairs compared (both values
        defined; ties count as disagreeing).
    """
    if metric not in SWEEP_METRICS:
        raise ValueError(f"effect_agreement: metric must be one of {SWEEP_METRICS}")
    if order not in ("lam", "mu"):
        raise ValueError(f"effect_agreement: order must be 'lam' or 'mu', got {order!r}")
    if sign not in (1, -1):
        raise ValueError(f"effect_agreement: sign must be +1 or -1, got {sign!r}")
    values = sweep.values[metric]
    mask = np.ones(values.shape, bool) if where is None else np.asarray(where, bool)
    if mask.shape != values.shape:
        raise ValueError("effect_agreement: where must have the sweep's shape")
    axis = 0 if order == "lam" else 1
    n = values.shape[axis]
    difference = np.diff(values, axis=axis)
    both = np.take(mask, range(n - 1), axis=axis) & np.take(mask, range(1, n), axis=axis)
    valid = both & np.isfinite(difference)
    return int(np.sum(np.sign(difference[valid]) == sign)), int(np.sum(valid))


def slow_pole_estimate(controller: FOPID, params: CartPoleParameters = THESIS_PARAMETERS) -> float:
    """The slow unstable pole of a loop with λ < 1 to leading order: (b g / ki)^{1/(1−λ)}.

    Parameters
    ----------
    controller : FOPID
        The controller, with 0 < λ < 1 and ki > 0.
    params : CartPoleParameters
        The cart-pole's parameters.

    Returns
    -------
    float
        The pole (rad/s).
    """
    if not (0 < controller.lam < 1) or controller.ki <= 0:
        raise ValueError("slow_pole_estimate: needs 0 < λ < 1 and ki > 0")
    bg = params.cart_friction * params.gravity
    return float((bg / controller.ki) ** (1.0 / (1.0 - controller.lam)))


def slow_unstable_pole(
    controller: FOPID, params: CartPoleParameters = THESIS_PARAMETERS
) -> float | None:
    """The positive real pole that λ < 1 always leaves, found on the real axis (brentq).

    Parameters
    ----------
    controller : FOPID
        The controller.
    params : CartPoleParameters
        The cart-pole's parameters.

    Returns
    -------
    float or None
        The smallest positive real zero of the loop's denominator (rad/s),
        found between 0 and the first sign change on a logarithmic scan;
        None if λ ≥ 1, ki ≤ 0 or the friction is zero (no sign change is
        then guaranteed), or none is found below 1e6 rad/s.
    """
    if controller.lam >= 1 or params.cart_friction == 0 or controller.ki <= 0:
        return None
    loop = angle_loop_transfer_function(controller, params)

    def denominator(s: float) -> float:
        return float(sum(c * s**o for c, o in loop.den))

    # the pole is near the leading-order estimate, which can be far below any fixed grid
    low = math.log10(slow_pole_estimate(controller, params)) - 3.0 if controller.ki > 0 else -12
    grid = np.logspace(max(low, -300.0), 6.0, 400)
    signs = np.sign([denominator(s) for s in grid])
    change = np.flatnonzero(signs[:-1] * signs[1:] < 0)
    if change.size == 0:
        return None
    k = int(change[0])
    return float(brentq(denominator, grid[k], grid[k + 1], xtol=1e-300, rtol=1e-13))
