"""How white sensor noise biases the pendulum estimators, on the book's truth (chapter 1).

The free-response experiment is simulated without sensor noise on a truth
model, at several sample times, and
:func:`pendulab.identification.noise_sensitivity` re-estimates the natural
frequency from noisy copies of it. The bias of each estimator is the median
over the copies, relative to the damped-sinusoid fit without noise.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..display import number
from ..identification.noise_study import noise_sensitivity
from .experiments import REFERENCE_EXPERIMENTS, Experiment, simulate_experiment
from .truth import REFERENCE_TRUTH, TruthModel, noiseless

__all__ = ["noise_sweep", "noise_free_value", "median_relative_error", "relative_error_table"]


def noise_sweep(
    levels,
    sample_times=(0.01, 0.005),
    repetitions: int = 5,
    seed: int = 1,
    truth: TruthModel = REFERENCE_TRUTH,
    experiment: Experiment | None = None,
) -> pd.DataFrame:
    """The estimators on noisy copies of a noiseless free response, at each sample time.

    Parameters
    ----------
    levels : array_like
        Standard deviations of the white noise (rad), e.g. 0 to 0.3°.
    sample_times : iterable of float, default (0.01, 0.005)
        Sample times of the simulated recordings (s).
    repetitions : int, default 5
        Noisy copies per level.
    seed : int, default 1
        Seed of the noise (the same for every sample time).
    truth : TruthModel, default REFERENCE_TRUTH
        The rig simulated, with its sensors made noiseless.
    experiment : Experiment, optional
        The free response; by default the book's, ``pendulum_free_response``.

    Returns
    -------
    pandas.DataFrame
        The rows of :func:`~pendulab.identification.noise_sensitivity` for every
        sample time, with a column ``sample_time`` (s).
    """
    if experiment is None:
        experiment = REFERENCE_EXPERIMENTS[0]
    sweeps = []
    for sample_time in sample_times:
        clean = simulate_experiment(noiseless(truth, sample_time=sample_time), experiment)
        sweep = noise_sensitivity(
            clean["t"], clean["theta"], levels, repetitions=repetitions, seed=seed
        )
        sweeps.append(sweep.assign(sample_time=sample_time))
    return pd.concat(sweeps, ignore_index=True)


def noise_free_value(
    sweeps: pd.DataFrame,
    estimator: str = "damped-sinusoid fit",
    quantity: str = "natural_frequency",
) -> float:
    """An estimator's result without noise, at the first sample time of the sweep.

    Parameters
    ----------
    sweeps : pandas.DataFrame
        The output of :func:`noise_sweep`.
    estimator : str, default "damped-sinusoid fit"
        Which estimator.
    quantity : str, default "natural_frequency"
        Which column (rad/s for the natural frequency).

    Returns
    -------
    float
        The value (in the column's unit).

    Raises
    ------
    ValueError
        If the sweep has no noise-free row of that estimator.
    """
    rows = sweeps[(sweeps["noise_std"] == 0) & (sweeps["estimator"] == estimator)]
    if rows.empty:
        raise ValueError(f"the sweep has no noise-free row of {estimator!r}")
    return float(rows[quantity].iloc[0])


def median_relative_error(
    sweeps: pd.DataFrame, reference: float, quantity: str = "natural_frequency"
) -> pd.Series:
    """Median over the noisy copies of each estimate, relative to ``reference`` (%).

    Parameters
    ----------
    sweeps : pandas.DataFrame
        The output of :func:`noise_sweep`.
    reference : float
        The value to compare with, nonzero (the column's unit), e.g.
        :func:`noise_free_value`.
    quantity : str, default "natural_frequency"
        Which column.

    Returns
    -------
    pandas.Series
        ``100 (median / reference - 1)`` (%), indexed by ``sample_time`` (s),
        ``estimator`` and ``noise_std`` (rad).

    Raises
    ------
    ValueError
        If ``reference`` is zero or not finite.
    """
    if not (np.isfinite(reference) and reference != 0):
        raise ValueError(f"the reference must be a nonzero number, got {reference}")
    medians = sweeps.groupby(["sample_time", "estimator", "noise_std"])[quantity].median()
    return 100 * (medians / reference - 1)


def relative_error_table(relative: pd.Series) -> pd.DataFrame:
    """:func:`median_relative_error` for reading: one row per sample time and estimator.

    Parameters
    ----------
    relative : pandas.Series
        The output of :func:`median_relative_error` (%).

    Returns
    -------
    pandas.DataFrame
        Rows ``Tₛ = <ms> ms, <estimator>``, columns ``σₙ = <degrees>°``; the
        errors with 2 decimals and a Unicode minus, as text.
    """
    table = relative.unstack("noise_std")
    table.columns = [f"σₙ\u00a0=\u00a0{np.rad2deg(c):g}°" for c in table.columns]
    table.index = [f"Tₛ\u00a0=\u00a0{1000 * ts:g}\u00a0ms, {name}" for ts, name in table.index]
    return table.map(lambda v: number(v, 2))
