"""How white sensor noise moves each pendulum estimator: a seeded Monte Carlo study."""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..second_order import natural_frequency_and_damping
from .autoregressive import (
    ar2_instrumental_variables,
    ar2_least_squares,
    ar_discrete_poles,
    discrete_to_continuous_poles,
)
from .damped_sinusoid import fit_damped_sinusoid

__all__ = ["noise_sensitivity"]


def noise_sensitivity(
    t: np.ndarray,
    clean_theta: np.ndarray,
    noise_levels,
    repetitions: int = 5,
    seed: int = 0,
) -> pd.DataFrame:
    """How white sensor noise moves each pendulum estimator.

    For each noise standard deviation, ``repetitions`` noisy copies of
    ``clean_theta`` are made and the natural frequency and damping ratio
    are estimated by the report's AR(2) least squares, by instrumental
    variables and by the damped-sinusoid fit.

    Parameters
    ----------
    t : array_like
        Sample times (s).
    clean_theta : array_like
        A noiseless free response (rad).
    noise_levels : iterable of float
        Noise standard deviations (rad).
    repetitions : int
        Noisy copies per level.
    seed : int
        Seed of the noise.

    Returns
    -------
    pandas.DataFrame
        One row per (noise level, estimator, repetition), with columns
        ``noise_std``, ``estimator``, ``natural_frequency`` (rad/s; NaN-free:
        real AR poles are reported through ``omega_n = sqrt(p1 p2)``) and
        ``damping_ratio``.
    """
    t = np.asarray(t, float)
    clean = np.asarray(clean_theta, float)
    dt = float(t[1] - t[0])
    rng = np.random.default_rng(seed)
    rows = []
    for level in noise_levels:
        for repetition in range(repetitions):
            y = clean + rng.normal(0.0, level, len(clean))
            for name, coefficients in (
                ("AR(2) least squares", ar2_least_squares(y)),
                ("AR(2) instrumental variables", ar2_instrumental_variables(y)),
            ):
                poles = discrete_to_continuous_poles(ar_discrete_poles(coefficients), dt)
                try:
                    wn, zeta = natural_frequency_and_damping(poles)
                except ValueError:
                    wn, zeta = 0.0, 1.0
                rows.append(
                    {
                        "noise_std": level,
                        "estimator": name,
                        "repetition": repetition,
                        "natural_frequency": wn,
                        "damping_ratio": zeta,
                    }
                )
            fit = fit_damped_sinusoid(t, y)
            rows.append(
                {
                    "noise_std": level,
                    "estimator": "damped-sinusoid fit",
                    "repetition": repetition,
                    "natural_frequency": fit.natural_frequency,
                    "damping_ratio": fit.damping_ratio,
                }
            )
    return pd.DataFrame.from_records(rows)
