"""Several controllers' responses to the force pulse, side by side, as the book prints them.

:func:`disturbance_table` turns the
:class:`~pendulab.cartpole.angle_loop.DisturbanceRejection` of each controller
into one row of text: the closed-loop poles, the largest angle and when it
occurs, the settling time (or why there is none), the largest control force,
and where the cart is going at the end. Numbers are written as the book writes
them (:mod:`pendulab.notation`: Unicode minus signs, never a negative zero).
"""

from __future__ import annotations

from collections.abc import Mapping

import pandas as pd

from ..notation import number, roots
from .angle_loop import DisturbanceRejection

__all__ = ["DISTURBANCE_COLUMNS", "settling_text", "disturbance_table"]

#: The columns of :func:`disturbance_table`, in order, with their units.
DISTURBANCE_COLUMNS = (
    "closed-loop poles (rad/s)",
    "peak θ (rad)",
    "at t (s)",
    "settling time (s)",
    "peak force (N)",
    "final cart velocity (m/s)",
    "largest |x| (m)",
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
        cart's final velocity (m/s, 3) and its largest excursion ``|x|`` (m, 3).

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
            number(result.cart_velocity, 3),
            number(result.cart_excursion, 3),
        ]
    frame = pd.DataFrame.from_dict(rows, orient="index", columns=list(DISTURBANCE_COLUMNS))
    frame.index.name = "controller"
    return frame
