"""How far a Padé approximation of a dead time can be trusted: its valid frequency range.

A Padé approximation of ``e^{-s tau}`` has the right phase at low frequency
only. :func:`pade_validity_table` gives, for several orders and accepted phase
errors, the frequency up to which the approximation stays within that error
(:func:`pendulab.delay.pade_validity_frequency`).
"""

from __future__ import annotations

import pandas as pd

from ..delay import pade_validity_frequency

__all__ = ["pade_validity_table"]


def pade_validity_table(
    delay: float, orders=(1, 2, 3, 4), tolerances_deg=(1, 5, 10)
) -> pd.DataFrame:
    """The frequency up to which each Padé order stays within each phase tolerance.

    Parameters
    ----------
    delay : float
        Dead time ``tau`` (s), ``> 0``.
    orders : iterable of int, default (1, 2, 3, 4)
        Orders of the approximation, each ``>= 1``.
    tolerances_deg : iterable of float, default (1, 5, 10)
        Accepted phase errors (degrees), each ``> 0``.

    Returns
    -------
    pandas.DataFrame
        One row per order, indexed ``order n``; one column per tolerance,
        ``valid to <t>° (rad/s)``: the frequency (rad/s) at which the phase
        error first reaches the tolerance.

    Raises
    ------
    ValueError
        If ``delay``, an order or a tolerance is out of range.
    """
    orders, tolerances = list(orders), list(tolerances_deg)
    if not delay > 0:
        raise ValueError(f"delay must be positive, got {delay} s")
    if not orders or any(int(n) != n or n < 1 for n in orders):
        raise ValueError(f"orders must be whole numbers >= 1, got {orders}")
    if not tolerances or any(not t > 0 for t in tolerances):
        raise ValueError(f"tolerances must be positive (degrees), got {tolerances}")
    return pd.DataFrame(
        {
            f"valid to {t}° (rad/s)": [pade_validity_frequency(delay, n, t) for n in orders]
            for t in tolerances
        },
        index=pd.Index([f"order {n}" for n in orders]),
    )
