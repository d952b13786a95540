"""Several controllers' responses, side by side, as the book prints them.

:func:`disturbance_table` turns the
:class:`~pendulab.cartpole.angle_loop.DisturbanceRejection` of each controller
into one row of text: the closed-loop poles, the largest angle and when it
occurs, the settling time (or why there is none), the largest control force,
and where the cart is going at the end. Numbers are written as the book writes
them (:mod:`pendulab.notation`: Unicode minus signs, never a negative zero).
:func:`survival_table` gives, for each controller and each actuator limit, the
largest initial angle from which it recovers on the nonlinear plant
(:func:`~pendulab.cartpole.lqr_baseline.largest_initial_angle`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import pandas as pd

from ..notation import number, roots
from .angle_loop import DisturbanceRejection
from .lqr_baseline import largest_initial_angle
from .model import THESIS_PARAMETERS, CartPoleParameters

__all__ = ["DISTURBANCE_COLUMNS", "settling_text", "disturbance_table", "survival_table"]

#: The columns of :func:`disturbance_table`, in order, with their units: the poles, the largest
#: angle and its time, the settling time, the largest control force, the cart's drift (its mean
#: velocity over the last second) and its largest excursion ``|x|``.
DISTURBANCE_COLUMNS = (
    "closed-loop poles (rad/s)",
    "peak θ (rad)",
    "at t (s)",
    "settling (s)",
    "peak F (N)",
    "cart drift (m/s)",
    "cart travel (m)",
)


def settling_text(result: DisturbanceRejection, digits: int = 3) -> str:
    """The settling time as text, or why the response has none.

    Parameters
    ----------
    result : DisturbanceRejection
        One run.
    digits : int, default 3
        Decimal places of a settling time (s).

    Returns
    -------
    str
        The settling time (s); ``"unstable"`` if a closed-loop pole has a
        non-negative real part; ``"fell"`` or ``"diverged"`` if the run
        stopped early; ``"not settled"`` if the response of a stable loop is
        still outside the 2 % band at the end of the run.
    """
    if not isinstance(result, DisturbanceRejection):
        raise ValueError(f"expected a DisturbanceRejection, got {type(result).__name__}")
    if not result.stable:
        return "unstable"
    if result.fallen:
        return "fell"
    if result.diverged:
        return "diverged"
    if result.settling_time is None:
        return "not settled"
    return number(result.settling_time, digits)


def disturbance_table(
    results: Mapping[str, DisturbanceRejection], *, pole_digits: int = 4
) -> pd.DataFrame:
    """One row per controller: poles, peak, settling, peak force and the cart's drift.

    Parameters
    ----------
    results : mapping of str to DisturbanceRejection
        Label of each controller (the row's name) and its run, e.g. from
        :func:`~pendulab.cartpole.lqr_baseline.compare_controllers`.
    pole_digits : int, default 4
        Decimal places of the poles (rad/s); a slow pole near the origin needs
        four to be told from zero.

    Returns
    -------
    pandas.DataFrame
        Indexed by the labels (index name ``"controller"``), with the
        :data:`DISTURBANCE_COLUMNS` as text: poles as
        :func:`pendulab.notation.roots` writes them (conjugate pairs once,
        with ``±``), the peak angle (rad, 4 decimals) and its time (s, 3), the
        settling time (:func:`settling_text`), the peak force (N, 1), the
        cart's drift (mean velocity over the last second, m/s, 3) and its
        largest excursion ``|x|`` (m, 3).

    Raises
    ------
    ValueError
        If ``results`` is empty or holds something other than a
        :class:`DisturbanceRejection`.
    """
    if not results:
        raise ValueError("no results to tabulate")
    rows = {}
    for label, result in results.items():
        if not isinstance(result, DisturbanceRejection):
            raise ValueError(f"{label!r}: expected a DisturbanceRejection, got {result!r}")
        rows[str(label)] = [
            roots(result.closed_loop_poles, pole_digits),
            number(result.peak, 4),
            number(result.t_peak, 3),
            settling_text(result),
            number(result.peak_force, 1),
            number(result.cart_drift, 3),
            number(result.cart_excursion, 3),
        ]
    frame = pd.DataFrame.from_dict(rows, orient="index", columns=list(DISTURBANCE_COLUMNS))
    frame.index.name = "controller"
    return frame


def survival_table(
    controllers: Mapping,
    params: CartPoleParameters = THESIS_PARAMETERS,
    *,
    force_limits: Sequence[float | None] = (None,),
    tolerance: float = 0.01,
    grid: int = 4,
) -> pd.DataFrame:
    """The largest initial angle each controller recovers from, for each actuator limit.

    Parameters
    ----------
    controllers : mapping of str to controller
        Label to a law or an angle controller, as
        :func:`~pendulab.cartpole.lqr_baseline.largest_initial_angle` takes them.
    params : CartPoleParameters
        The cart-pole's parameters.
    force_limits : sequence of float or None, default (None,)
        Actuator limits to try (N, positive); ``None`` for an unlimited force.
    tolerance : float, default 0.01
        Width of the final bracket of each search (rad).
    grid : int, default 4
        Intervals of the search's first, coarse grid below pi/2.

    Returns
    -------
    pandas.DataFrame
        One row per controller (index name ``"controller"``), one column per
        limit, ``"any force (rad)"`` or ``"|F| ≤ 20 N (rad)"``: the largest
        initial angle (rad) found to recover, rounded *down* to the decimals
        the tolerance resolves (so the angle shown still recovers).

    Raises
    ------
    ValueError
        If there are no controllers or no limits, or a limit is not positive
        and finite.
    """
    if not controllers:
        raise ValueError("no controllers to search")
    if not force_limits:
        raise ValueError("no force limits: use (None,) for an unlimited force")
    columns = {}
    for limit in force_limits:
        if limit is not None and not (math.isfinite(limit) and limit > 0):
            raise ValueError(f"a force limit must be positive and finite (N), got {limit!r}")
        name = "any force (rad)" if limit is None else f"|F| ≤ {limit:g} N (rad)"
        columns[name] = {
            str(label): largest_initial_angle(
                controller, params, force_limit=limit, tolerance=tolerance, grid=grid
            )
            for label, controller in controllers.items()
        }
    scale = 10.0 ** max(0, math.ceil(-math.log10(tolerance)))
    frame = pd.DataFrame(columns).map(lambda angle: math.floor(angle * scale) / scale)
    frame.index.name = "controller"
    return frame
