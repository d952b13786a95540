"""Where a free swing begins: a recording that starts with the pendulum held still.

Starting the recording *before* the release is good practice on a real rig:
the release is then in the record, and so is the reading at the release
angle. The samples before the release are not a free swing, though, and a
model of one cannot fit them: they must be left out.

A released pendulum leaves its starting angle ``A`` quadratically,
``|theta - A| ~ a t^2 / 2`` with ``a = omega_n^2 |sin(A - theta_0)|``, so it
leaves a band of half-width ``b`` (five noise levels or 1.5 encoder steps)
after ``t_b = sqrt(2 b / a)``. A record whose first samples stay inside the
band for more than :data:`HOLD_FACTOR` ``t_b`` was held, and the swing is
taken to start half a ``t_b`` before it leaves the band (after the release:
dry friction only makes the true departure slower). A record that starts in
motion leaves the band at once; one that starts exactly at an extremum stays
in it for at most ``2 t_b``.
"""

from __future__ import annotations

import math

import numpy as np

from .friction_law import SwingHalfCycles

__all__ = ["HOLD_FACTOR", "held_samples"]

#: A start that stays within the band this many departure times ``t_b`` was held.
HOLD_FACTOR = 3.0


def held_samples(t: np.ndarray, theta: np.ndarray, cycles: SwingHalfCycles) -> int:
    """How many leading samples show the pendulum held still before its release.

    Parameters
    ----------
    t : numpy.ndarray
        Sample times (s), uniformly spaced.
    theta : numpy.ndarray
        Measured angle (rad).
    cycles : SwingHalfCycles
        The record's half cycles (:func:`~pendulab.identification.friction_law.
        measure_half_cycles`), for ``omega_n``, the offset, the noise level and
        the quantization step.

    Returns
    -------
    int
        The number of samples to leave out: 0 if the record starts in motion.
    """
    dt = float(t[1] - t[0])
    start = float(np.median(theta[: min(5, len(theta))]))
    band = max(5.0 * cycles.noise_std, 1.5 * cycles.quantization, 1e-9)
    outside = np.flatnonzero(np.abs(theta - start) > band)
    if len(outside) == 0:
        return 0
    leave = int(outside[0])
    with np.errstate(over="ignore", invalid="ignore"):
        # numpy scalars, so that absurd units overflow to inf instead of raising
        acceleration = np.float64(cycles.natural_frequency) ** 2 * abs(
            np.sin(start - cycles.offset)
        )
        departure = np.sqrt(2.0 * band / acceleration) if acceleration > 0.0 else np.inf
    if not np.isfinite(departure):  # no pull to tell a hold by (or absurd units)
        return 0
    if t[leave] - t[0] <= HOLD_FACTOR * departure + 2.0 * dt:
        return 0
    return max(0, leave - int(math.floor(0.5 * departure / dt)))
