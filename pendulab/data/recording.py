"""Load and validate recordings.

A *recording* is a CSV file with a header row and one row per sample.
Four kinds are used by the book (see ``data/README.md``):

========== ====================== ==========================================
kind       columns                meaning
========== ====================== ==========================================
pendulum   ``t, theta``           free response of the pendulum (s, rad)
servo      ``t, u, phi``          servo step: command and arm angle (s, rad)
plant      ``t, u, theta``        full-plant step: command and pendulum angle
loop       ``t, r, u, theta``     closed loop: reference, command, angle
========== ====================== ==========================================

Columns alone do not tell every kind apart (a closed-loop recording has all
the columns of a full-plant step), so loading a recording *as* a kind also
refuses a file whose columns or content identify another kind
(:class:`WrongKindError`): a reference ``r`` marks a closed loop, a command
``u`` a driven (not free) pendulum, a command that is not one step a closed
loop, and a pendulum angle that starts at rest a step or tap response.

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

from .checks import StepEvent, find_step
from .errors import (
    ColumnError,
    EmptyFileError,
    MalformedFileError,
    MissingFileError,
    MissingValueError,
    NonNumericError,
    NoStepError,
    NotAStepError,
    SamplingError,
    TimeAxisError,
    TooFewSamplesError,
    WrongKindError,
)

__all__ = [
    "COLUMNS",
    "KIND_NAMES",
    "FREE_RESPONSE_START_FRACTION",
    "SAMPLING_TOLERANCE",
    "Recording",
    "write_csv",
    "guess_kind",
    "load_recording",
    "sampling_summary",
]

#: Required columns of each kind of recording.
COLUMNS: dict[str, tuple[str, ...]] = {
    "pendulum": ("t", "theta"),
    "servo": ("t", "u", "phi"),
    "plant": ("t", "u", "theta"),
    "loop": ("t", "r", "u", "theta"),
}

#: What each kind of recording is, in words (for messages).
KIND_NAMES: dict[str, str] = {
    "pendulum": "pendulum free response",
    "servo": "servo step",
    "plant": "full-plant step",
    "loop": "closed-loop recording",
}

#: A free response starts displaced: over its first 5 % of samples it must reach at least this
#: fraction of its largest swing from the median.
FREE_RESPONSE_START_FRACTION = 0.1

#: Relative tolerance on the sampling interval before sampling counts as non-uniform.
SAMPLING_TOLERANCE = 0.01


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
        ``"pendulum"``, ``"servo"``, ``"plant"``, ``"loop"`` or ``None`` if not known.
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
        """Build and validate a recording from arrays, e.g. ``t=..., theta=...``.

        Parameters
        ----------
        source : str
            A label used in messages in place of a file name.
        kind : {"pendulum", "servo", "plant", "loop"}, optional
            As for :func:`load_recording`.
        **columns : array_like
            One 1-D array per column: ``t`` (s) and the signals (rad).

        Returns
        -------
        Recording
            The validated recording.

        Raises
        ------
        RecordingError
            As :func:`load_recording` does.
        """
        frame = pd.DataFrame({k: np.asarray(v, dtype=float) for k, v in columns.items()})
        return _validate_frame(frame, source, kind, line_numbers=None)

    def to_csv(self, path: str | Path) -> None:
        """Write the recording as CSV with a fixed float format (byte-reproducible).

        Parameters
        ----------
        path : str or pathlib.Path
            The file to write.
        """
        write_csv(self.frame, path)


def write_csv(frame: pd.DataFrame, path: str | Path) -> None:
    """Write a frame as CSV with 8 significant decimals and Unix line endings.

    Parameters
    ----------
    frame : pandas.DataFrame
        One column per signal (s, rad).
    path : str or pathlib.Path
        The file to write.
    """
    frame.to_csv(path, index=False, float_format="%.8g", lineterminator="\n")


def guess_kind(columns) -> str | None:
    """Return the kind whose columns are all present, most specific first.

    Parameters
    ----------
    columns : iterable of str
        Column names.

    Returns
    -------
    str or None
        ``"servo"``, ``"loop"``, ``"plant"`` or ``"pendulum"``, or ``None`` if
        no kind's columns are all present.
    """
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
        CSV file (UTF-8) with a header row; time in s, angles in rad.
    kind : {"pendulum", "servo", "plant", "loop"}, optional
        Which kind of recording is expected. Its columns are required, and a
        file whose columns or content identify another kind is refused
        (:class:`WrongKindError`). If omitted, the kind is guessed from the
        header; a header that matches no kind is an error.

    Returns
    -------
    Recording
        The validated recording, with its ``kind`` set.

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
    """Check columns, numbers, the time axis and the kind; return a :class:`Recording`."""
    if kind is None:
        kind = guess_kind(frame.columns)
        if kind is None:
            # Report against the kind the header is closest to (case-insensitively).
            lower = {str(c).lower() for c in frame.columns}
            closest = max(
                COLUMNS, key=lambda k: (sum(c in lower for c in COLUMNS[k]), -len(COLUMNS[k]))
            )
            _check_columns(frame, COLUMNS[closest], source, closest)
    else:
        _check_kind_columns(list(frame.columns), kind, source)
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
                    f"{source}: {where(i)}, column '{column}': "
                    f"{stripped.iloc[i]!r} is not a number"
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
    recording = Recording(source=source, frame=frame, sample_time=sample_time, kind=kind)
    _check_kind_content(recording)
    return recording


def _columns_phrase(names) -> str:
    return f"columns {', '.join(names) or 'none'}"


def _check_kind_columns(names: list[str], kind: str, source: str) -> None:
    """Refuse a header that identifies another kind than ``kind`` (:class:`WrongKindError`)."""
    wanted = KIND_NAMES[kind]
    if kind != "loop" and "r" in names:
        raise WrongKindError(
            f"{source}: a closed-loop recording ({_columns_phrase(names)}), not a {wanted}: "
            "column 'r' is the loop's reference"
        )
    if kind == "pendulum" and "u" in names:
        other = guess_kind(names)
        what = KIND_NAMES[other] if other not in (None, "pendulum") else "step recording"
        raise WrongKindError(
            f"{source}: a {what} ({_columns_phrase(names)}), not a {wanted}: "
            "column 'u' is a command, so the pendulum was driven, not released"
        )
    lower = {name.lower() for name in names}
    # Misspelled columns (a case-insensitive match) are reported by _check_columns instead.
    missing = [c for c in COLUMNS[kind] if c not in names and c.lower() not in lower]
    other = guess_kind(names)
    if missing and other is not None and other != kind:
        listed = ", ".join(f"'{c}'" for c in missing)
        raise WrongKindError(
            f"{source}: a {KIND_NAMES[other]} ({_columns_phrase(names)}), not a {wanted}: "
            f"no column{'s' if len(missing) > 1 else ''} {listed}"
        )


def _check_kind_content(recording: Recording) -> None:
    """Refuse content that identifies another kind than the recording's own."""
    kind = recording.kind
    if kind in ("servo", "plant"):
        try:
            step = find_step(recording, "u")
        except NotAStepError as error:
            raise NotAStepError(f"{error}; so not a {KIND_NAMES[kind]}") from None
        except NoStepError:
            return  # no step at all: reported by the methods that need one
        _check_step_output(recording, kind, step)
    elif kind == "pendulum":
        theta = recording["theta"]
        swing = np.abs(theta - np.median(theta))
        largest = float(swing.max())
        start = float(swing[: max(3, len(theta) // 20)].max())
        if largest > 0 and start < FREE_RESPONSE_START_FRACTION * largest:
            raise WrongKindError(
                f"{recording.source}: column 'theta' starts at rest (within {start:.3g} rad of "
                f"its median over the first 5 % of samples, then swings by {largest:.3g} rad): "
                f"a response to a step or a tap, not a {KIND_NAMES[kind]}, which starts displaced"
            )


def _check_step_output(recording: Recording, kind: str, step: StepEvent) -> None:
    """A servo arm settles at a new angle after a step; a hanging pendulum swings back to rest."""
    column = "phi" if kind == "servo" else "theta"
    y = recording[column]
    before = y[: step.index]
    rest = float(np.mean(before))
    noise = float(np.std(before))
    change = np.abs(y[step.index :] - rest)
    largest = float(change.max())
    if largest <= max(6.0 * noise, 1e-6):
        return  # no response: reported by require_response
    # The last 10 % of the samples (after the step).
    tail = y[max(step.index, len(y) - max(3, len(y) // 10)) :]
    settled = abs(float(np.mean(tail)) - rest)
    if kind == "servo" and settled < 0.5 * largest:
        raise WrongKindError(
            f"{recording.source}: column 'phi' swings by up to {largest:.3g} rad after the step "
            f"in 'u' but ends within {settled:.3g} rad of its rest value: a pendulum angle "
            "(a full-plant step), not a servo step, whose arm settles at a new angle"
        )
    if kind == "plant" and settled > 0.5 * largest and float(np.std(tail)) < 0.1 * settled:
        raise WrongKindError(
            f"{recording.source}: column 'theta' settles {settled:.3g} rad away from its rest "
            "value after the step in 'u': an arm angle (a servo step), not a full-plant step, "
            "whose pendulum swings back to rest"
        )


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


def sampling_summary(recording: Recording, short: bool = False) -> str:
    """One line describing a valid recording.

    Parameters
    ----------
    recording : Recording
        The recording.
    short : bool
        Name the file only, not its folder.

    Returns
    -------
    str
        Source, kind, number of samples, sampling interval (s), time span (s)
        and columns.
    """
    t = recording.t
    name = recording.name if short else recording.source
    return (
        f"{name}: {recording.kind or 'recording'}, {len(recording)} samples, "
        f"Ts = {recording.sample_time:g} s, {t[0]:g}–{t[-1]:g} s, "
        f"columns {', '.join(recording.frame.columns)}"
    )
