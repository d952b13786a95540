"""Why the plant gain ``K`` trades off against the pendulum's damping (chapter 3, §2.4.1).

Scaling the pendulum's damping ratio scales down the resonant peak
``|G(j omega_n)|`` by the same factor, but a step does not drive the pendulum
at resonance: the oscillation it leaves starts almost as large
(:func:`~pendulab.servo_pendulum.plant_gain.step_oscillation_amplitude`) and
only decays faster. Over a few seconds, a larger ``K`` with more damping fits
a step almost as well as a smaller one with less.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .models import full_plant_tf
from .plant_gain import PlantIdentification, step_oscillation_amplitude

__all__ = ["DampingTradeoff", "damping_tradeoff"]


@dataclass(frozen=True)
class DampingTradeoff:
    """What scaling the pendulum's damping ratio does to the full plant.

    Attributes
    ----------
    factor : float
        The damping ratio's scale factor (dimensionless).
    peak_ratio : float
        ``|G(j omega_n)|`` with the fitted damping over that with the scaled
        damping (dimensionless).
    oscillation_change : float
        Relative decrease of the initial amplitude of the oscillation left by
        the step, ``100 (1 - scaled / fitted)`` (%).
    """

    factor: float
    peak_ratio: float
    oscillation_change: float


def damping_tradeoff(
    plant: PlantIdentification, amplitude: float, factor: float = 2.0
) -> DampingTradeoff:
    """The resonant peak and the step's oscillation with the pendulum's damping scaled.

    Parameters
    ----------
    plant : PlantIdentification
        The plant fit (its ``K``, servo and pendulum).
    amplitude : float
        The command step (rad), nonzero.
    factor : float, default 2.0
        Scale factor of the damping ratio (dimensionless), ``> 0``.

    Returns
    -------
    DampingTradeoff
        The peak ratio and the change of the oscillation's initial amplitude.

    Raises
    ------
    ValueError
        If ``amplitude`` is zero or not finite, or ``factor`` is not positive.
    """
    if not (np.isfinite(amplitude) and amplitude != 0):
        raise ValueError(f"the step amplitude must be a nonzero number of rad, got {amplitude}")
    if not (np.isfinite(factor) and factor > 0):
        raise ValueError(f"the damping factor must be positive, got {factor}")
    wn = plant.natural_frequency
    light, heavy = (
        full_plant_tf(
            plant.plant_gain, plant.servo_gain, plant.servo_pole, wn, scale * plant.damping_ratio
        )
        for scale in (1.0, factor)
    )
    light_swing = step_oscillation_amplitude(light, amplitude, wn)
    heavy_swing = step_oscillation_amplitude(heavy, amplitude, wn)
    return DampingTradeoff(
        factor=float(factor),
        peak_ratio=float(abs(light(1j * wn)) / abs(heavy(1j * wn))),
        oscillation_change=float(100 * (1 - heavy_swing / light_swing)),
    )
