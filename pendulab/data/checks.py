"""What a method needs of a recording: enough samples, one step in the command, a response."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np

from ..signals import crossing_indices, oscillation_centre
from .errors import (
    NoOscillationError,
    NoResponseError,
    NoStepError,
    NotAStepError,
    TooFewSamplesError,
)


class RecordingLike(Protocol):
    """What these checks need of a recording (:class:`pendulab.data.Recording` has it)."""

    source: str

    @property
    def t(self) -> np.ndarray:
        """Time (s)."""

    def __getitem__(self, column: str) -> np.ndarray: ...

    def __len__(self) -> int: ...


__all__ = [
    "STEP_LEVEL_TOLERANCE",
    "StepEvent",
    "require_samples",
    "find_step",
    "require_oscillation",
    "require_response",
]

#: A step command holds its levels within this fraction of the step's size.
STEP_LEVEL_TOLERANCE = 0.05


@dataclass(frozen=True)
class StepEvent:
    """A step found in a command signal.

    Attributes
    ----------
    time : float
        Time of the first sample at the new level (s).
    index : int
        Index of that sample.
    initial, final : float
        Command before and after the step (rad).
    """

    time: float
    index: int
    initial: float
    final: float

    @property
    def amplitude(self) -> float:
        """Size of the step, ``final - initial`` (rad)."""
        return self.final - self.initial


def require_samples(recording: RecordingLike, minimum: int, method: str) -> None:
    """Raise :class:`TooFewSamplesError` if ``recording`` has fewer than ``minimum`` rows.

    Parameters
    ----------
    recording : Recording
        The recording.
    minimum : int
        Samples the method needs.
    method : str
        The method's name, for the message.

    Raises
    ------
    TooFewSamplesError
        If the recording is shorter.
    """
    if len(recording) < minimum:
        raise TooFewSamplesError(
            f"{recording.source}: {len(recording)} samples; {method} needs at least {minimum}"
        )


def find_step(recording: RecordingLike, column: str = "u") -> StepEvent:
    """Locate the single step in a command column.

    The step is the first sample whose distance from the initial level exceeds
    half of the largest distance. The initial and final levels are the medians
    of the samples before and after it. A step holds one level before it and
    one after it: apart from one transition sample on either side, the command
    must stay within ``STEP_LEVEL_TOLERANCE`` (5 %) of the step's size of these
    levels. A closed-loop command, which varies continuously, is not a step.

    Parameters
    ----------
    recording : Recording
        The recording.
    column : str
        The command column (rad).

    Returns
    -------
    StepEvent
        Where the step is (s) and its levels (rad).

    Raises
    ------
    NoStepError
        If the column is constant (within 1e-9 rad) or starts at its new level,
        or the step is at the last sample.
    NotAStepError
        If the column jumps but does not hold a level before and after the
        jump (a subclass of both :class:`NoStepError` and :class:`WrongKindError`).
    """
    u = recording[column]
    deviation = np.abs(u - u[0])
    largest = float(deviation.max())
    where = f"{recording.source}: column '{column}'"
    if largest <= 1e-9 * max(1.0, abs(float(u[0]))):
        raise NoStepError(f"{where}: no step found (the command is constant at {u[0]:g})")
    index = int(np.argmax(deviation > 0.5 * largest))
    if index < 2:
        raise NoStepError(
            f"{where}: no step found (the command changes at the first samples; "
            "record some time before the step)"
        )
    if len(u) - index < 2:
        raise NoStepError(f"{where}: the step is at the last sample; nothing recorded after it")
    initial = float(np.median(u[:index]))
    final = float(np.median(u[index:]))
    jump = float(u[index]) - initial
    tolerance = STEP_LEVEL_TOLERANCE * abs(final - initial) + 1e-9 * max(1.0, abs(initial))
    before = float(np.max(np.abs(u[: index - 1] - initial)))
    after = float(np.max(np.abs(u[index + 1 :] - final), initial=0.0))
    if before > tolerance or after > tolerance:
        side, spread = ("before", before) if before > tolerance else ("after", after)
        raise NotAStepError(
            f"{where}: not a single step (it jumps by {jump:+.3g} rad at "
            f"{recording.t[index]:g} s but varies by up to {spread:.3g} rad {side} the jump, "
            f"where a step holds one level; a closed-loop command?)"
        )
    return StepEvent(time=float(recording.t[index]), index=index, initial=initial, final=final)


def require_oscillation(
    recording: RecordingLike,
    column: str = "theta",
    minimum_crossings: int = 4,
    maximum_irregularity: float = 0.3,
) -> None:
    """Raise :class:`NoOscillationError` unless ``column`` oscillates.

    It must cross its rest value (:func:`~pendulab.signals.oscillation_centre`, so a record
    cut mid-swing counts) at least ``minimum_crossings`` times, at
    regular intervals: the coefficient of variation of the first ten
    intervals between crossings must not exceed ``maximum_irregularity``.
    Sensor noise on a pendulum at rest crosses often but irregularly; a free
    response crosses every half period.

    Parameters
    ----------
    recording : Recording
        The recording.
    column : str
        The angle column (rad).
    minimum_crossings : int
        Crossings of the rest value needed.
    maximum_irregularity : float
        Largest coefficient of variation of the intervals between crossings.

    Raises
    ------
    NoOscillationError
        If the column does not oscillate.
    """
    x = recording[column]
    crossings = crossing_indices(x, rest=oscillation_centre(x))
    where = f"{recording.source}: column '{column}'"
    if len(crossings) < minimum_crossings:
        raise NoOscillationError(
            f"{where}: no oscillation found ({len(crossings)} crossings of the rest value; "
            f"a free response needs at least {minimum_crossings})"
        )
    # The first crossings: late ones, near the band, may skip a half period.
    intervals = np.diff(crossings[:11])
    irregularity = float(np.std(intervals) / np.mean(intervals))
    if irregularity > maximum_irregularity:
        raise NoOscillationError(
            f"{where}: no oscillation found ({len(crossings)} crossings of the rest value at "
            f"irregular intervals, coefficient of variation {irregularity:.2f}; "
            "is it only noise?)"
        )


def require_response(recording: RecordingLike, column: str, step: StepEvent) -> None:
    """Raise :class:`NoResponseError` unless ``column`` moves after the step.

    The output must leave its pre-step level by more than six times the
    pre-step noise (and by more than 1e-6 rad) somewhere after the step.

    Parameters
    ----------
    recording : Recording
        The recording.
    column : str
        The output column (rad).
    step : StepEvent
        The step, from :func:`find_step`.

    Raises
    ------
    NoResponseError
        If the output does not move.
    """
    y = recording[column]
    before = y[: step.index]
    rest = float(np.mean(before))
    spread = float(np.std(before)) if len(before) > 1 else 0.0
    change = float(np.max(np.abs(y[step.index :] - rest)))
    threshold = max(6.0 * spread, 1e-6)
    if change <= threshold:
        raise NoResponseError(
            f"{recording.source}: column '{column}' does not respond to the step in 'u' at "
            f"{step.time:g} s (largest change {change:.3g} rad, pre-step noise {spread:.3g} rad)"
        )
