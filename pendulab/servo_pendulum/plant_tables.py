"""Tables of the full-plant identification (chapter 3): the gain ``K`` by method and by step.

Values are written for reading (:func:`pendulab.display.number`: fixed decimals,
Unicode minus); steps are named by
:func:`~pendulab.servo_pendulum.step_labels.step_label`.
"""

from __future__ import annotations

import re

import control as ct
import numpy as np
import pandas as pd

from ..display import number
from .plant_gain import PlantIdentification, dead_time_errors
from .step_labels import step_label

__all__ = ["gain_table", "plant_step_table", "state_space_entries"]


def gain_table(plants: dict, truth_gain: float) -> pd.DataFrame:
    """``K``, ``K gamma`` and the pendulum damping of several plant fits, against a known ``K``.

    Parameters
    ----------
    plants : dict
        ``name -> PlantIdentification``, e.g. one per pendulum model.
    truth_gain : float
        The true ``K`` (dimensionless, nonzero), known for synthetic data.

    Returns
    -------
    pandas.DataFrame
        One row per fit, indexed by its name. Columns ``K`` (4 decimals),
        ``Kγ (1/s²)`` (2), ``pendulum ζ`` (4) and ``error against the truth's
        K (%)`` (2), as text.

    Raises
    ------
    ValueError
        If ``truth_gain`` is zero or not finite.
    """
    if not (np.isfinite(truth_gain) and truth_gain != 0):
        raise ValueError(f"the true plant gain must be a nonzero number, got {truth_gain}")
    fits = list(plants.values())
    return pd.DataFrame(
        {
            "K": [number(p.plant_gain, 4) for p in fits],
            "Kγ (1/s²)": [number(p.numerator_gain, 2) for p in fits],
            "pendulum ζ": [number(p.damping_ratio, 4) for p in fits],
            "error against the truth's K (%)": [
                number(100 * (p.plant_gain / truth_gain - 1), 2) for p in fits
            ],
        },
        index=list(plants),
    )


def plant_step_table(
    plant: PlantIdentification, true_delays: dict, window: float = 5.0
) -> pd.DataFrame:
    """Per step: fitted and true dead time, the step's own ``K``, and the common model's error.

    Parameters
    ----------
    plant : PlantIdentification
        The plant fit.
    true_delays : dict
        ``recording stem -> dead time`` (s), known for synthetic data (see
        :func:`~pendulab.servo_pendulum.plant_gain.dead_time_errors`).
    window : float, default 5.0
        Seconds from the step over which the common model's error is measured
        (:meth:`PlantIdentification.table`).

    Returns
    -------
    pandas.DataFrame
        One row per step, indexed by its label. Columns: ``fitted τ (ms)``,
        ``truth's τ (ms)``, ``τ error (ms)`` (1 decimal), ``this step's K``
        (4) and ``common model's error, <window> s (%)`` (2), as text.
    """
    errors = dead_time_errors(plant, true_delays)
    common = plant.table(window).iloc[:, -1]
    return pd.DataFrame(
        {
            "fitted τ (ms)": [number(1000 * v, 1) for v in errors.fitted],
            "truth's τ (ms)": [number(1000 * v, 1) for v in errors.true],
            "τ error (ms)": [number(1000 * v, 1) for v in errors.error],
            "this step's K": [number(s.gain, 4) for s in plant.steps],
            f"common model's error, {window:g} s (%)": [number(v, 2) for v in common],
        },
        index=[step_label(s.step.amplitude) for s in plant.steps],
    )


def state_space_entries(system: ct.StateSpace, keys) -> dict:
    """Entries of a state-space model named as the report's keys name them: ``ss.A23``, ``ss.B4``.

    Parameters
    ----------
    system : control.StateSpace
        The model.
    keys : iterable of str
        Names ending in a matrix letter (A, B, C or D) and its 1-based row and
        column (one digit each; the column may be left out for B and C's
        single column or row), e.g. the ``ss.*`` keys of
        :data:`pendulab.published.VALUES`.

    Returns
    -------
    dict
        ``key -> entry`` (float, in the model's units).

    Raises
    ------
    ValueError
        If a key does not name an entry of the model.
    """
    entries = {}
    for key in keys:
        match = re.fullmatch(r"(?:.*\.)?([ABCD])(\d)(\d)?", key)
        if match is None:
            raise ValueError(f"{key!r} does not name a state-space entry such as 'ss.A21'")
        matrix = np.atleast_2d(getattr(system, match[1]))
        row, column = int(match[2]) - 1, int(match[3] or 1) - 1
        if match[1] == "C" and match[3] is None:
            row, column = 0, int(match[2]) - 1
        if not (0 <= row < matrix.shape[0] and 0 <= column < matrix.shape[1]):
            raise ValueError(
                f"{key!r}: the model's {match[1]} is {matrix.shape[0]}×{matrix.shape[1]}"
            )
        entries[key] = float(matrix[row, column])
    return entries
