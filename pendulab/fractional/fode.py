"""Linear fractional differential equations Σ a_j D^{α_j} y = u with Caputo initial conditions.

Caputo's derivative takes the initial conditions of an integer-order
equation: y(0), y'(0), …, y^{(n−1)}(0) with n = ⌈max α_j⌉. Its Laplace
transform is

    L{D^α y} = s^α Y(s) − Σ_{k=0}^{⌈α⌉−1} s^{α−k−1} y^{(k)}(0),

so that Y(s) = [U(s) + Σ_k y^{(k)}(0) Σ_{j: α_j > k} a_j s^{α_j−k−1}] / D(s),
D(s) = Σ a_j s^{α_j}. The free part is inverted exactly
(:func:`~pendulab.fractional.laplace_inversion.inverse_laplace`); the forced
part is the exact step response, or the exact response at the samples to a
zero-order-hold input (:meth:`FractionalTF.forced_response`). Nothing is
time-stepped, so the result does not depend on the grid.
"""

from __future__ import annotations

import math

import control as ct
import numpy as np

from .laplace_inversion import inverse_laplace
from .transfer_function import FractionalTF

__all__ = ["solve_fode"]


def _grid(T) -> np.ndarray:
    t = np.asarray(T, dtype=float)
    if t.ndim != 1 or t.size < 2 or not np.all(np.isfinite(t)) or t[0] != 0:
        raise ValueError("solve_fode: T must be a 1-D time grid starting at 0 s")
    steps = np.diff(t)
    if np.any(steps <= 0) or np.ptp(steps) > 1e-9 * t[-1]:
        raise ValueError("solve_fode: T must be uniform and increasing")
    return t


def solve_fode(lhs, T, initial=(), u=None) -> ct.TimeResponseData:
    """Solve Σ a_j D^{α_j} y(t) = u(t) (Caputo derivatives) with initial conditions.

    Parameters
    ----------
    lhs : list of (float, float)
        ``(a_j, α_j)`` pairs, orders α_j ≥ 0, e.g. ``[(1, 0.5), (1, 0)]`` for
        D^0.5 y + y.
    T : array_like
        Uniform time grid starting at 0, in s.
    initial : sequence of float, optional
        y(0), y'(0), …: at most ⌈max α_j⌉ values (the missing ones are 0), in
        the unit of y per s^k.
    u : None, float or array_like, optional
        None: no input (free response); a number: a step of that height at
        t = 0; an array: samples at ``T``, held constant between samples.

    Returns
    -------
    control.TimeResponseData
        y at ``T`` (and the input).

    Raises
    ------
    ValueError
        For a non-uniform grid, too many initial conditions, non-finite
        values, or an input of the wrong length.
    """
    t = _grid(T)
    system = FractionalTF([(1.0, 0.0)], lhs)  # validates the terms
    terms = system.den
    needed = math.ceil(max(o for _, o in terms) - 1e-12)
    initial = [float(v) for v in np.atleast_1d(np.asarray(initial, dtype=float))]
    if not all(math.isfinite(v) for v in initial):
        raise ValueError("solve_fode: initial conditions must be finite")
    if len(initial) > max(needed, 0):
        raise ValueError(
            f"solve_fode: {len(initial)} initial conditions given, the highest order "
            f"{max(o for _, o in terms):g} takes {needed}"
        )
    y = np.zeros_like(t)
    for k, value in enumerate(initial):
        if value == 0:
            continue
        # s^{α−k−1} over D, times s/s so that every order is >= 0
        num = [(value * a, alpha - k) for a, alpha in terms if alpha > k + 1e-12]
        y += inverse_laplace(num, [(a, alpha + 1.0) for a, alpha in terms], t)
    if u is None:
        inputs = np.zeros_like(t)
    elif np.ndim(u) == 0:
        height = float(u)
        if not math.isfinite(height):
            raise ValueError("solve_fode: the step height u must be finite")
        inputs = np.full_like(t, height)
        if height:
            y += height * system.step_response(t).outputs
    else:
        inputs = np.asarray(u, dtype=float)
        if inputs.shape != t.shape or not np.all(np.isfinite(inputs)):
            raise ValueError(f"solve_fode: u must be {t.size} finite samples, one per time in T")
        y += system.forced_response(t, inputs).outputs
    return ct.TimeResponseData(t, y, inputs=inputs, issiso=True, title="FODE response")
