"""Recordings: load and validate them, and check what a method needs of them.

* :mod:`~pendulab.data.recording`: the kinds of recording, :class:`Recording`,
  reading and validating CSV files;
* :mod:`~pendulab.data.checks`: a step in the command, a response, an
  oscillation, enough samples;
* :mod:`~pendulab.data.errors`: one error class per problem, each with a
  one-line message naming the file.
"""

from .checks import (
    STEP_LEVEL_TOLERANCE,
    StepEvent,
    find_step,
    require_oscillation,
    require_response,
    require_samples,
)
from .errors import (
    ColumnError,
    EmptyFileError,
    MalformedFileError,
    MissingFileError,
    MissingValueError,
    NonNumericError,
    NoOscillationError,
    NoResponseError,
    NoStepError,
    NotAStepError,
    RecordingError,
    SamplingError,
    TimeAxisError,
    TooFewSamplesError,
    WrongKindError,
)
from .recording import (
    COLUMNS,
    FREE_RESPONSE_START_FRACTION,
    KIND_NAMES,
    SAMPLING_TOLERANCE,
    Recording,
    guess_kind,
    load_recording,
    sampling_summary,
    write_csv,
)

__all__ = [
    "COLUMNS",
    "Recording",
    "RecordingError",
    "MissingFileError",
    "EmptyFileError",
    "ColumnError",
    "MalformedFileError",
    "NonNumericError",
    "NoResponseError",
    "MissingValueError",
    "TimeAxisError",
    "SamplingError",
    "TooFewSamplesError",
    "NoStepError",
    "NoOscillationError",
    "WrongKindError",
    "NotAStepError",
    "KIND_NAMES",
    "STEP_LEVEL_TOLERANCE",
    "FREE_RESPONSE_START_FRACTION",
    "SAMPLING_TOLERANCE",
    "StepEvent",
    "load_recording",
    "guess_kind",
    "find_step",
    "require_response",
    "require_samples",
    "require_oscillation",
    "sampling_summary",
    "write_csv",
]
