"""Load and validate recordings.

A *recording* is a CSV file with a header row and one row per sample.
Three kinds are used by the book (see ``data/README.md``):

========== ====================== ==========================================
kind       columns                meaning
========== ====================== ==========================================
pendulum   ``t, theta``           free response of the pendulum (s, rad)
servo      ``t, u, phi``          servo step: command and arm angle (s, rad)
plant      ``t, u, theta``        full-plant step: command and pendulum angle
loop       ``t, r, u, theta``     closed loop: reference, command, angle
========== ====================== ==========================================

Every check raises a subclass of :class:`RecordingError` whose message is a
single line naming the file and what is wrong, so that the command-line
interface can print it as it is.
"""

from __future__ import annotations

import csv
import io
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from .signals import crossing_indices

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
    "StepEvent",
    "load_recording",
    "guess_kind",
    "find_step",
    "require_response",
    "require_samples",
    "require_oscillation",
]

#: Required columns of each kind of recording.
COLUMNS: dict[str, tuple[str, ...]] = {
    "pendulum": ("t", "theta"),
    "servo": ("t", "u", "phi"),
    "plant": ("t", "u", "theta"),
    "loop": ("t", "r", "u", "theta"),
}

#: Relative tolerance on the sampling interval before sampling counts as non-uniform.
SAMPLING_TOLERANCE = 0.01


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


@dataclass(frozen=True)
class Recording:
    """A validated recording.

    Attributes
    ----------
    source : str
        Where the data came from (a file path, or a label for in-memory data).
    frame : pandas.DataFrame
        The samples, one column per signal, all ``float64`` and finite.
    sample_time : float
        The uniform sampling interval (s).
    kind : str or None
        ``"pendulum"``, ``"servo"``, ``"plant"`` or ``None`` if not known.
    """

    source: str
    frame: pd.DataFrame
    sample_time: float
    kind: str | None = None

    @property
    def name(self) -> str:
        """The file name without its folder (or the source label)."""
        return Path(self.source).name

    @property
    def t(self) -> np.ndarray:
        """Time (s)."""
        return self.frame["t"].to_numpy()

    def __getitem__(self, column: str) -> np.ndarray:
        return self.frame[column].to_numpy()

    def __len__(self) -> int:
        return len(self.frame)

    @classmethod
    def from_arrays(
        cls, source: str = "<arrays>", kind: str | None = None, **columns: np.ndarray
    ) -> Recording:
        """Build and validate a recording from arrays, e.g. ``t=..., theta=...``."""
        frame = pd.DataFrame({k: np.asarray(v, dtype=float) for k, v in columns.items()})
        return _validate_frame(frame, source, kind, line_numbers=None)

    def to_csv(self, path: str | Path) -> None:
        """Write the recording as CSV with a fixed float format (byte-reproducible)."""
        write_csv(self.frame, path)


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


def write_csv(frame: pd.DataFrame, path: str | Path) -> None:
    """Write a frame as CSV with 8 significant decimals and Unix line endings."""
    frame.to_csv(path, index=False, float_format="%.8g", lineterminator="\n")


def guess_kind(columns) -> str | None:
    """Return the kind whose columns are all present, most specific first."""
    names = set(columns)
    for kind in ("servo", "loop", "plant", "pendulum"):
        if set(COLUMNS[kind]) <= names:
            return kind
    return None


def load_recording(path: str | Path, kind: str | None = None) -> Recording:
    """Read and validate a CSV recording.

    Parameters
    ----------
    path : str or pathlib.Path
        CSV file (UTF-8) with a header row.
    kind : {"pendulum", "servo", "plant"}, optional
        Which columns are required. If omitted, the kind is guessed from
        the header; a header that matches no kind is an error.

    Returns
    -------
    Recording

    Raises
    ------
    RecordingError
        One of its subclasses, with a one-line message naming the file.
        Line numbers in messages are the file's own (the header is line 1
        if the file starts with it).
    """
    path = Path(path)
    if kind is not None and kind not in COLUMNS:
        raise ValueError(f"unknown recording kind {kind!r}; expected one of {sorted(COLUMNS)}")
    if not path.exists():
        raise MissingFileError(f"{path}: file not found")
    if path.is_dir():
        raise MissingFileError(f"{path}: is a folder, not a CSV file")
    raw = path.read_bytes()
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as error:
        line = raw[: error.start].count(b"\n") + 1
        raise MalformedFileError(
            f"{path}: line {line}: not UTF-8 text (is it a CSV file?)"
        ) from None
    if "\x00" in text:
        raise MalformedFileError(f"{path}: contains NUL bytes; not a CSV text file")
    lines = text.splitlines()
    content = [number for number, line in enumerate(lines, start=1) if line.strip()]
    if not content:
        raise EmptyFileError(f"{path}: file is empty")
    header = next(csv.reader([lines[content[0] - 1]]))
    names = [name.strip() for name in header]
    duplicates = sorted({name for name in names if names.count(name) > 1})
    if duplicates:
        raise ColumnError(
            f"{path}: line {content[0]}: duplicate column name(s) {', '.join(duplicates)}"
        )
    try:
        frame = pd.read_csv(
            io.StringIO(text), dtype=str, keep_default_na=False, skipinitialspace=True
        )
    except pd.errors.EmptyDataError:
        raise EmptyFileError(f"{path}: file is empty") from None
    except pd.errors.ParserError as error:
        first = str(error).strip().splitlines()[0]
        raise MalformedFileError(f"{path}: not a valid CSV table ({first})") from None
    frame.columns = [str(c).strip() for c in frame.columns]
    if len(frame) == 0:
        raise EmptyFileError(f"{path}: header but no data rows")
    line_numbers = np.array(content[1 : 1 + len(frame)]) if len(content) > len(frame) else None
    return _validate_frame(frame, str(path), kind, line_numbers)


def _validate_frame(
    frame: pd.DataFrame, source: str, kind: str | None, line_numbers: np.ndarray | None
) -> Recording:
    """Check columns, numbers and the time axis; return a :class:`Recording`."""
    if kind is None:
        kind = guess_kind(frame.columns)
        if kind is None:
            # Report against the kind the header is closest to (case-insensitively).
            lower = {str(c).lower() for c in frame.columns}
            closest = max(
                COLUMNS, key=lambda k: (sum(c in lower for c in COLUMNS[k]), -len(COLUMNS[k]))
            )
            _check_columns(frame, COLUMNS[closest], source, closest)
    required = COLUMNS[kind]
    _check_columns(frame, required, source, kind)

    def where(i: int) -> str:
        return f"line {line_numbers[i]}" if line_numbers is not None else f"row {i}"

    numeric = {}
    for column in frame.columns:
        raw = frame[column]
        if raw.dtype == object or pd.api.types.is_string_dtype(raw):
            stripped = raw.astype(str).str.strip()
            empty = stripped.eq("") | stripped.str.lower().isin(["nan", "na", "null", "none"])
            if empty.any():
                i = int(np.flatnonzero(empty.to_numpy())[0])
                raise MissingValueError(
                    f"{source}: {where(i)}, column '{column}': missing value (empty or NaN)"
                )
            values = pd.to_numeric(stripped, errors="coerce")
            bad = values.isna().to_numpy()
            if bad.any():
                i = int(np.flatnonzero(bad)[0])
                raise NonNumericError(
                    f"{source}: {where(i)}, column '{column}': {stripped.iloc[i]!r} is not a number"
                )
            values = values.to_numpy(dtype=float)
        else:
            values = raw.to_numpy(dtype=float)
        bad = ~np.isfinite(values)
        if bad.any():
            i = int(np.flatnonzero(bad)[0])
            raise MissingValueError(
                f"{source}: {where(i)}, column '{column}': value is NaN or infinite"
            )
        numeric[column] = values
    frame = pd.DataFrame(numeric)
    sample_time = _check_time(frame["t"].to_numpy(), source, where)
    return Recording(source=source, frame=frame, sample_time=sample_time, kind=kind)


def _check_columns(frame: pd.DataFrame, required, source: str, kind: str | None) -> None:
    present = list(frame.columns)
    lower = {c.lower(): c for c in present}
    for column in required:
        if column in present:
            continue
        hint = ""
        if column.lower() in lower:
            hint = f"; found '{lower[column.lower()]}' (names are case-sensitive)"
        what = f"{kind} recording" if kind else "recording"
        raise ColumnError(
            f"{source}: missing column '{column}' for a {what} "
            f"(expected {', '.join(required)}; found {', '.join(present) or 'none'}){hint}"
        )


def _check_time(t: np.ndarray, source: str, where) -> float:
    if len(t) < 3:
        raise TooFewSamplesError(
            f"{source}: {len(t)} samples; at least 3 are needed to check the sampling"
        )
    steps = np.diff(t)
    nonpositive = steps <= 0
    if nonpositive.any():
        i = int(np.flatnonzero(nonpositive)[0]) + 1
        raise TimeAxisError(
            f"{source}: {where(i)}, column 't': time is not strictly increasing "
            f"({t[i - 1]:g} s followed by {t[i]:g} s)"
        )
    sample_time = float(np.median(steps))
    off = np.abs(steps - sample_time) > SAMPLING_TOLERANCE * sample_time
    if off.any():
        i = int(np.flatnonzero(off)[0]) + 1
        raise SamplingError(
            f"{source}: {where(i)}, column 't': sampling is not uniform "
            f"(interval {steps[i - 1]:g} s where the median is {sample_time:g} s; "
            f"intervals range from {steps.min():g} to {steps.max():g} s)"
        )
    return sample_time


def require_samples(recording: Recording, minimum: int, method: str) -> None:
    """Raise :class:`TooFewSamplesError` if ``recording`` has fewer than ``minimum`` rows."""
    if len(recording) < minimum:
        raise TooFewSamplesError(
            f"{recording.source}: {len(recording)} samples; {method} needs at least {minimum}"
        )


def find_step(recording: Recording, column: str = "u") -> StepEvent:
    """Locate the single step in a command column.

    The step is the first sample whose distance from the initial level exceeds
    half of the largest distance. The initial and final levels are the medians
    of the samples before and after it.

    Raises
    ------
    NoStepError
        If the column is constant (within 1e-9 rad) or starts at its new level.
    """
    u = recording[column]
    deviation = np.abs(u - u[0])
    largest = float(deviation.max())
    if largest <= 1e-9 * max(1.0, abs(float(u[0]))):
        raise NoStepError(
            f"{recording.source}: column '{column}': no step found (the command is constant at {u[0]:g})"
        )
    index = int(np.argmax(deviation > 0.5 * largest))
    if index < 2:
        raise NoStepError(
            f"{recording.source}: column '{column}': no step found (the command changes at the first samples; "
            "record some time before the step)"
        )
    if len(u) - index < 2:
        raise NoStepError(
            f"{recording.source}: column '{column}': the step is at the last sample; nothing recorded after it"
        )
    return StepEvent(
        time=float(recording.t[index]),
        index=index,
        initial=float(np.median(u[:index])),
        final=float(np.median(u[index:])),
    )


def require_oscillation(
    recording: Recording,
    column: str = "theta",
    minimum_crossings: int = 4,
    maximum_irregularity: float = 0.3,
) -> None:
    """Raise :class:`NoOscillationError` unless ``column`` oscillates.

    It must cross its rest value at least ``minimum_crossings`` times, at
    regular intervals: the coefficient of variation of the first ten
    intervals between crossings must not exceed ``maximum_irregularity``. Sensor noise on a
    pendulum at rest crosses often but irregularly; a free response crosses
    every half period.
    """
    crossings = crossing_indices(recording[column])
    if len(crossings) < minimum_crossings:
        raise NoOscillationError(
            f"{recording.source}: column '{column}': no oscillation found "
            f"({len(crossings)} crossings of the rest value; a free response needs at least {minimum_crossings})"
        )
    # The first crossings: late ones, near the band, may skip a half period.
    intervals = np.diff(crossings[:11])
    irregularity = float(np.std(intervals) / np.mean(intervals))
    if irregularity > maximum_irregularity:
        raise NoOscillationError(
            f"{recording.source}: column '{column}': no oscillation found ({len(crossings)} crossings of the "
            f"rest value at irregular intervals, coefficient of variation {irregularity:.2f}; is it only noise?)"
        )


def sampling_summary(recording: Recording, short: bool = False) -> str:
    """One line describing a valid recording (``short``: file name only, not its folder)."""
    t = recording.t
    return (
        f"{recording.name if short else recording.source}: {recording.kind or 'recording'} with {len(recording)} samples, "
        f"Ts = {recording.sample_time:g} s, {t[0]:g} to {t[-1]:g} s, columns {', '.join(recording.frame.columns)}"
    )


def require_response(recording: Recording, column: str, step: StepEvent) -> None:
    """Raise :class:`NoResponseError` unless ``column`` moves after the step.

    The output must leave its pre-step level by more than six times the
    pre-step noise (and by more than 1e-6 rad) somewhere after the step.
    """
    y = recording[column]
    before = y[: step.index]
    rest = float(np.mean(before))
    spread = float(np.std(before)) if len(before) > 1 else 0.0
    change = float(np.max(np.abs(y[step.index :] - rest)))
    threshold = max(6.0 * spread, 1e-6)
    if change <= threshold:
        raise NoResponseError(
            f"{recording.source}: column '{column}' does not respond to the step in 'u' at {step.time:g} s "
            f"(largest change {change:.3g} rad, pre-step noise {spread:.3g} rad)"
        )
