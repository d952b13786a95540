"""The errors a recording can have: one class per problem, each with a one-line message."""

from __future__ import annotations

__all__ = [
    "RecordingError",
    "MissingFileError",
    "EmptyFileError",
    "ColumnError",
    "MalformedFileError",
    "NonNumericError",
    "MissingValueError",
    "TimeAxisError",
    "SamplingError",
    "TooFewSamplesError",
    "NoStepError",
    "NoOscillationError",
    "NoResponseError",
    "WrongKindError",
    "NotAStepError",
]


class RecordingError(ValueError):
    """Base class of every problem found in a recording (one-line message)."""


class MissingFileError(RecordingError, FileNotFoundError):
    """The file does not exist."""


class EmptyFileError(RecordingError):
    """The file has no header or no data rows."""


class ColumnError(RecordingError):
    """A required column is missing or misnamed."""


class MalformedFileError(RecordingError):
    """The file is not a readable CSV text table (encoding, ragged rows)."""


class NonNumericError(RecordingError):
    """A cell could not be read as a number."""


class MissingValueError(RecordingError):
    """A cell is empty or NaN."""


class TimeAxisError(RecordingError):
    """The time column is not strictly increasing."""


class SamplingError(RecordingError):
    """The sampling interval is not uniform."""


class TooFewSamplesError(RecordingError):
    """The recording is too short for the method asked of it."""


class NoStepError(RecordingError):
    """No step was found in the command ``u``."""


class NoOscillationError(RecordingError):
    """A free response does not oscillate."""


class NoResponseError(RecordingError):
    """The output does not respond to the step in ``u``."""


class WrongKindError(RecordingError):
    """The recording is of another kind than the one asked for (by its columns or content)."""


class NotAStepError(NoStepError, WrongKindError):
    """The command ``u`` jumps but is not one step (e.g. a closed-loop command)."""
