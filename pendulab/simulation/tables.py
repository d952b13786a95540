"""Tables of loop analyses for the chapters: crossings with their margins, stability per method.

The method is the discretization of the controller.
"""

from __future__ import annotations

import control as ct
import numpy as np
import pandas as pd

from ..controllers import PID
from ..display import number
from .loop_analysis import discrete_loop_poles, loop_crossings, loop_stability

__all__ = ["METHOD_NAMES", "crossings_table", "stability_table", "stability_summary"]

#: How the tables name each discretization method of :data:`pendulab.controllers.METHODS`.
METHOD_NAMES = {"backward_diff": "backward difference", "tustin": "Tustin", "zoh": "ZOH"}


def crossings_table(loop: ct.LTI, delay: float, max_frequency: float = 150.0):
    """Every crossing of a loop's Bode plot up to ``max_frequency``, without and with ``delay``.

    Parameters
    ----------
    loop : control.LTI
        The loop gain ``L(s)`` without the dead time.
    delay : float
        Dead time of the second set of rows (s).
    max_frequency : float, default 150.0
        Top of the frequency grid searched (rad/s); the bottom is 0.01 rad/s.

    Returns
    -------
    pandas.DataFrame
        One row per crossing: delay, kind of crossing, frequency
        (rad/s) and the margin there (phase margin in degrees or gain margin).
    """
    w = np.logspace(-2, np.log10(max_frequency), 20001)
    rows = []
    for name, d in (("no delay", 0.0), (f"delay {delay:g} s", delay)):
        c = loop_crossings(loop, d, frequencies=w)
        for wc, pm in zip(c.gain_crossovers, c.phase_margins, strict=False):
            rows.append(
                {
                    "delay": name,
                    "crossing": "gain crossover",
                    "frequency (rad/s)": round(float(wc), 3),
                    "margin": f"phase margin {number(pm, 1)}°",
                }
            )
        for wp, gm in zip(c.phase_crossovers, c.gain_margins, strict=False):
            rows.append(
                {
                    "delay": name,
                    "crossing": "phase crossover",
                    "frequency (rad/s)": round(float(wp), 3),
                    "margin": f"gain margin {number(gm, 2)} ({number(20 * np.log10(gm), 1)} dB)",
                }
            )
    return pd.DataFrame(rows)


def stability_table(
    pid: PID,
    plants: dict,
    sample_time: float,
    dead_time_samples: int,
    methods=("backward_diff", "tustin"),
):
    """Stability of the sampled loop for each discretization and plant, with and without dead time.

    Parameters
    ----------
    pid : PID
        The continuous controller design, discretized by each method.
    plants : dict
        ``name -> continuous plant`` (:class:`control.LTI`, from the command
        in rad to ``theta`` in rad).
    sample_time : float
        Sample time ``Ts`` (s).
    dead_time_samples : int
        Dead time of the loop (samples).
    methods : iterable of str, default ("backward_diff", "tustin")
        Discretizations to check (ZOH is skipped for an unfiltered derivative).

    Returns
    -------
    pandas.DataFrame
        One row per method and plant: controller, discretization (named for
        reading: "backward difference", "Tustin", "ZOH"), plant, the
        :func:`~pendulab.simulation.loop_analysis.loop_stability` without and
        with the dead time, and ``largest |z| with the dead time``, the largest
        closed-loop pole magnitude with the dead time (dimensionless).
    """
    rows = []
    for method in methods:
        if method == "zoh" and not pid.is_proper:
            continue
        Cz = pid.discretize(sample_time, method)
        for name, plant in plants.items():
            poles = discrete_loop_poles(plant, Cz, dead_time_samples)
            rows.append(
                {
                    "controller": pid.name,
                    "discretization": METHOD_NAMES.get(method, method),
                    "plant": name,
                    "no dead time": loop_stability(plant, Cz, 0),
                    f"{dead_time_samples} samples of dead time": loop_stability(
                        plant, Cz, dead_time_samples
                    ),
                    "largest |z| with the dead time": round(float(np.abs(poles[0])), 6),
                }
            )
    return pd.DataFrame(rows)


def stability_summary(
    pid: PID,
    plants: dict,
    sample_time: float,
    dead_time_samples: int,
    methods=("backward_diff", "tustin"),
    digits: int = 4,
) -> pd.DataFrame:
    """:func:`stability_table` for reading: indexed by what varies, ``|z|`` to ``digits``.

    The controller, discretization and plant columns that take a single value
    are dropped, and those that vary become the (unnamed) row index.

    Parameters
    ----------
    pid : PID
        The continuous controller design.
    plants : dict
        ``name -> continuous plant`` (command in rad to ``theta`` in rad).
    sample_time : float
        Sample time ``Ts`` (s).
    dead_time_samples : int
        Dead time of the loop (samples).
    methods : iterable of str, default ("backward_diff", "tustin")
        Discretizations to check.
    digits : int, default 4
        Decimal places of the largest ``|z|``.

    Returns
    -------
    pandas.DataFrame
        The stability without and with the dead time and the largest ``|z|``
        (as text), indexed by the levels that vary (the plant if none does).
    """
    table = stability_table(pid, plants, sample_time, dead_time_samples, methods=methods)
    largest = table.columns[-1]
    table[largest] = table[largest].map(lambda z: number(z, digits))
    levels = list(table.columns[:3])
    keys = [c for c in levels if table[c].nunique() > 1] or [levels[2]]
    table = table.drop(columns=[c for c in levels if c not in keys])
    return table.set_index(keys).rename_axis([None] * len(keys))
