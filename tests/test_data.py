"""Bad input, through the API of :mod:`pendulab.data` (and the methods that check sample counts).

Every error must be the specific :class:`~pendulab.data.RecordingError`
subclass, and its message one line naming the file and the problem.
"""

from __future__ import annotations

import numpy as np
import pytest
from helpers import csv_text, mentions_line, one_line

from pendulab import data as D
from pendulab.data import (
    ColumnError,
    EmptyFileError,
    MissingFileError,
    MissingValueError,
    NonNumericError,
    NoOscillationError,
    NoStepError,
    Recording,
    RecordingError,
    SamplingError,
    TimeAxisError,
    TooFewSamplesError,
    find_step,
    guess_kind,
    load_recording,
)
from pendulab.identification import fit_critically_damped_step, fit_two_pole_step
from pendulab.servo_pendulum import identify_pendulum, identify_servo
from pendulab.signals import count_oscillations

TS = 0.01


def times(n: int, ts: float = TS) -> list[str]:
    return [f"{k * ts:.2f}" for k in range(n)]


def check_message(error: Exception, path, *fragments: str) -> str:
    message = str(error)
    assert one_line(message), repr(message)
    assert str(path) in message
    for fragment in fragments:
        assert fragment in message, (fragment, message)
    return message


# --------------------------------------------------------------------------- files and headers
def test_missing_file(tmp_path):
    path = tmp_path / "no_such_recording.csv"
    with pytest.raises(MissingFileError) as info:
        load_recording(path, "pendulum")
    check_message(info.value, path, "not found")
    # It is also a FileNotFoundError and a ValueError, so generic handlers catch it.
    assert isinstance(info.value, FileNotFoundError)
    assert isinstance(info.value, RecordingError)


def test_folder_instead_of_file(tmp_path):
    with pytest.raises(MissingFileError) as info:
        load_recording(tmp_path)
    check_message(info.value, tmp_path, "folder")


def test_empty_file(make_csv):
    path = make_csv("empty.csv", "")
    assert path.stat().st_size == 0
    with pytest.raises(EmptyFileError) as info:
        load_recording(path, "pendulum")
    check_message(info.value, path, "empty")


def test_whitespace_only_file(make_csv):
    path = make_csv("blank.csv", "\n  \n\n")
    with pytest.raises(EmptyFileError) as info:
        load_recording(path)
    check_message(info.value, path, "empty")


@pytest.mark.parametrize("text", ["t,theta\n", "t,theta"])
def test_header_only_file(make_csv, text):
    path = make_csv("header_only.csv", text)
    with pytest.raises(EmptyFileError) as info:
        load_recording(path, "pendulum")
    check_message(info.value, path, "no data")


@pytest.mark.parametrize(
    "kind, header, missing",
    [
        ("pendulum", "t,phi", "theta"),
        ("servo", "t,phi", "u"),
        ("servo", "t,u", "phi"),
        ("plant", "t,u", "theta"),
    ],
)
def test_missing_column(make_csv, kind, header, missing):
    columns = header.split(",")
    path = make_csv(
        "missing.csv", csv_text({c: times(5) if c == "t" else [0.0] * 5 for c in columns})
    )
    with pytest.raises(ColumnError) as info:
        load_recording(path, kind)
    message = check_message(info.value, path, f"'{missing}'", kind)
    assert "missing" in message


def test_misnamed_column_case(make_csv):
    path = make_csv("Theta.csv", csv_text({"t": times(5), "Theta": [0.1] * 5}))
    with pytest.raises(ColumnError) as info:
        load_recording(path, "pendulum")
    # Names the expected column and what was found instead.
    check_message(info.value, path, "'theta'", "Theta", "case-sensitive")


@pytest.mark.parametrize("kind", [None, "pendulum"])
def test_misnamed_time_column(make_csv, kind):
    path = make_csv("time.csv", csv_text({"time": times(5), "theta": [0.1] * 5}))
    with pytest.raises(ColumnError) as info:
        load_recording(path, kind)
    check_message(info.value, path, "'t'", "time")


def test_unknown_kind_is_a_programming_error(make_csv):
    path = make_csv("ok.csv", csv_text({"t": times(5), "theta": [0.1] * 5}))
    with pytest.raises(ValueError, match="unknown recording kind"):
        load_recording(path, "cart")


# --------------------------------------------------------------------------- cells
def test_non_numeric_cell_reports_file_line(make_csv):
    theta = ["0.1"] * 8
    theta[4] = "abc"  # data row 4 (from 0) is file line 6: the header is line 1
    path = make_csv("abc.csv", csv_text({"t": times(8), "theta": theta}))
    with pytest.raises(NonNumericError) as info:
        load_recording(path, "pendulum")
    message = check_message(info.value, path, "'abc'", "theta")
    assert mentions_line(message, 6), message


def test_non_numeric_time_cell(make_csv):
    t = times(6)
    t[1] = "0.01s"  # file line 3
    path = make_csv("units.csv", csv_text({"t": t, "theta": [0.0] * 6}))
    with pytest.raises(NonNumericError) as info:
        load_recording(path, "pendulum")
    message = check_message(info.value, path, "0.01s", "'t'")
    assert mentions_line(message, 3), message


@pytest.mark.parametrize("cell", ["", "nan", "NaN", " "])
def test_missing_value_cell(make_csv, cell):
    u = ["0.5"] * 7
    u[5] = cell  # file line 7
    path = make_csv("gap.csv", csv_text({"t": times(7), "u": u, "phi": [0.0] * 7}))
    with pytest.raises(MissingValueError) as info:
        load_recording(path, "servo")
    message = check_message(info.value, path, "'u'")
    assert mentions_line(message, 7), message


def test_short_row_is_a_missing_value(make_csv):
    text = "t,theta\n0.00,1\n0.01\n0.02,3\n0.03,4\n"
    path = make_csv("short_row.csv", text)
    with pytest.raises(MissingValueError) as info:
        load_recording(path, "pendulum")
    message = check_message(info.value, path, "theta")
    assert mentions_line(message, 3), message


def test_infinite_value(make_csv):
    path = make_csv("inf.csv", csv_text({"t": times(4), "theta": ["1", "inf", "1", "1"]}))
    with pytest.raises(MissingValueError) as info:
        load_recording(path, "pendulum")
    message = check_message(info.value, path, "theta")
    assert mentions_line(message, 3), message


def test_line_number_counts_blank_lines(make_csv):
    text = "t,theta\n0.00,1\n\n0.01,2\n0.02,abc\n0.03,1\n"  # 'abc' is on file line 5
    path = make_csv("blank_line.csv", text)
    with pytest.raises(NonNumericError) as info:
        load_recording(path, "pendulum")
    assert mentions_line(str(info.value), 5), str(info.value)


@pytest.mark.parametrize(
    "content",
    [
        b"t,theta \xb0\n0,1\n0.01,2\n0.02,3\n",
        b"PK\x03\x04\x14\x00\x08\x08\x00\x00\x8c\x9e\xff\xfe\n",
    ],
    ids=["latin-1 header", "binary file"],
)
def test_non_utf8_file_is_a_recording_error(tmp_path, content):
    path = tmp_path / "encoded.csv"
    path.write_bytes(content)
    with pytest.raises(RecordingError) as info:
        load_recording(path)
    check_message(info.value, path)


# --------------------------------------------------------------------------- time axis
def test_time_not_increasing(make_csv):
    t = ["0.00", "0.01", "0.02", "0.03", "0.025", "0.05"]  # 0.025 on file line 6
    path = make_csv("backwards.csv", csv_text({"t": t, "theta": [0.0] * 6}))
    with pytest.raises(TimeAxisError) as info:
        load_recording(path, "pendulum")
    message = check_message(info.value, path, "0.03", "0.025", "increasing")
    assert mentions_line(message, 6), message


def test_repeated_time(make_csv):
    t = ["0.00", "0.01", "0.01", "0.02"]
    path = make_csv("repeated.csv", csv_text({"t": t, "theta": [0.0] * 4}))
    with pytest.raises(TimeAxisError) as info:
        load_recording(path, "pendulum")
    message = check_message(info.value, path, "0.01 s followed by 0.01 s")
    assert mentions_line(message, 4), message


def test_non_uniform_sampling(make_csv):
    t = [
        "0.00",
        "0.01",
        "0.02",
        "0.03",
        "0.04",
        "0.07",
        "0.08",
        "0.09",
    ]  # gap of 0.03 ends on line 7
    path = make_csv("gap_in_time.csv", csv_text({"t": t, "theta": [0.0] * len(t)}))
    with pytest.raises(SamplingError) as info:
        load_recording(path, "pendulum")
    message = check_message(info.value, path, "0.03 s", "median is 0.01 s")
    assert mentions_line(message, 7), message


def test_jitter_below_tolerance_is_accepted(make_csv):
    # 0.5 % jitter is below the documented 1 % tolerance on the interval.
    t = [f"{0.01 * k + (0.00005 if k % 2 else 0.0):.5f}" for k in range(10)]
    path = make_csv("jitter.csv", csv_text({"t": t, "theta": [0.0] * 10}))
    recording = load_recording(path, "pendulum")
    assert recording.sample_time == pytest.approx(0.01, rel=0.01)


def test_two_samples_are_too_few(make_csv):
    path = make_csv("two.csv", csv_text({"t": times(2), "theta": [0.0, 0.0]}))
    with pytest.raises(TooFewSamplesError) as info:
        load_recording(path, "pendulum")
    check_message(info.value, path, "2 samples")


def test_from_arrays_reports_rows():
    with pytest.raises(TimeAxisError) as info:
        Recording.from_arrays(
            "mem", kind="pendulum", t=[0.0, 0.01, 0.02, 0.02], theta=[0, 0, 0, 0]
        )
    message = check_message(info.value, "mem", "row 3")
    with pytest.raises(MissingValueError) as info:
        Recording.from_arrays("mem", kind="pendulum", t=[0.0, 0.01, 0.02], theta=[0, np.nan, 0])
    check_message(info.value, "mem", "row 1", "theta")
    assert "line" not in message


# --------------------------------------------------------------------------- a good file
def test_good_file_round_trip(make_csv, tmp_path):
    t = np.arange(50) * 0.02
    theta = 0.1 * np.cos(3 * t)
    text = "t,theta\n" + "".join(f"{a:.2f},{b:.8g}\n" for a, b in zip(t, theta, strict=False))
    path = make_csv("good.csv", text)
    recording = load_recording(path)
    assert recording.kind == "pendulum"
    assert recording.name == "good.csv"
    assert len(recording) == 50
    assert recording.sample_time == pytest.approx(0.02, rel=1e-12)
    np.testing.assert_allclose(recording["theta"], theta, rtol=1e-7, atol=1e-12)
    # to_csv writes what load_recording reads back.
    copy = tmp_path / "copy.csv"
    recording.to_csv(copy)
    again = load_recording(copy)
    np.testing.assert_array_equal(again["theta"], recording["theta"])
    np.testing.assert_array_equal(again.t, recording.t)


def test_header_spaces_are_stripped(make_csv):
    path = make_csv("spaces.csv", "t, u, phi\n0.00, 0, 0\n0.01, 0, 0\n0.02, 1, 0\n")
    recording = load_recording(path, "servo")
    assert list(recording.frame.columns) == ["t", "u", "phi"]


def test_guess_kind():
    assert guess_kind(["t", "theta"]) == "pendulum"
    assert guess_kind(["t", "u", "phi"]) == "servo"
    assert guess_kind(["t", "u", "theta"]) == "plant"
    assert guess_kind(["t", "u", "phi", "theta"]) == "servo"  # most specific first
    assert guess_kind(["t", "Theta"]) is None


# --------------------------------------------------------------------------- method requirements
def _oscillation(n: int, ts: float = TS) -> Recording:
    t = np.arange(n) * ts
    return Recording.from_arrays(
        "osc", kind="pendulum", t=t, theta=0.2 * np.exp(-0.1 * t) * np.cos(8 * t)
    )


def test_too_few_samples_for_pendulum_identification(make_csv):
    n = 120  # a valid file with 12 oscillations, but shorter than the method's minimum
    t = np.arange(n) * TS
    theta = 0.2 * np.exp(-0.1 * t) * np.cos(60 * t)
    path = make_csv(
        "short_free.csv",
        "t,theta\n" + "".join(f"{a:.2f},{b:.8g}\n" for a, b in zip(t, theta, strict=False)),
    )
    recording = load_recording(path, "pendulum")
    assert (
        count_oscillations(recording["theta"]) >= 4
    )  # it does oscillate: only its length is wrong
    with pytest.raises(TooFewSamplesError) as info:
        identify_pendulum(recording)
    check_message(info.value, path, f"{n} samples", "pendulum identification")


def _servo_file(make_csv, name, n, step_index, final=0.5):
    t = np.arange(n) * TS
    u = np.where(np.arange(n) >= step_index, final, 0.0)
    elapsed = np.clip(t - t[step_index], 0, None)
    phi = u * (1 - (1 + 12 * elapsed) * np.exp(-12 * elapsed))
    text = "t,u,phi\n" + "".join(
        f"{a:.2f},{b:.8g},{c:.8g}\n" for a, b, c in zip(t, u, phi, strict=False)
    )
    return make_csv(name, text)


@pytest.mark.parametrize(
    "fit", [fit_critically_damped_step, fit_two_pole_step, lambda r: identify_servo([r])]
)
def test_too_few_samples_after_the_step(make_csv, fit):
    path = _servo_file(make_csv, "late_step.csv", n=60, step_index=45)  # 15 samples after the step
    recording = load_recording(path, "servo")
    assert find_step(recording).index == 45
    with pytest.raises(TooFewSamplesError) as info:
        fit(recording)
    check_message(info.value, path, "60 samples", "after the step")


def test_enough_samples_after_the_step(make_csv):
    # The same kind of file with a long enough tail is accepted (the check is not always raising).
    path = _servo_file(make_csv, "ok_step.csv", n=150, step_index=45)
    fit = fit_critically_damped_step(load_recording(path, "servo"))
    assert fit.pole == pytest.approx(-12.0, rel=1e-4)
    assert fit.dc_gain == pytest.approx(1.0, rel=1e-4)


@pytest.mark.parametrize(
    "fit", [find_step, fit_critically_damped_step, lambda r: identify_servo([r])]
)
def test_constant_command_has_no_step(make_csv, fit):
    n = 100
    path = make_csv("no_step.csv", csv_text({"t": times(n), "u": [0.3] * n, "phi": [0.33] * n}))
    recording = load_recording(path, "servo")
    with pytest.raises(NoStepError) as info:
        fit(recording)
    check_message(info.value, path, "'u'", "no step", "0.3")


def test_step_at_first_sample(make_csv):
    n = 100
    u = [0.0] + [0.5] * (n - 1)
    path = make_csv("early_step.csv", csv_text({"t": times(n), "u": u, "phi": [0.0] * n}))
    with pytest.raises(NoStepError) as info:
        find_step(load_recording(path, "servo"))
    check_message(info.value, path, "'u'")


def test_find_step_levels():
    t = np.arange(100) * TS
    u = np.where(t >= 0.3 - 1e-12, -0.4, 0.1)
    step = find_step(Recording.from_arrays("s", kind="servo", t=t, u=u, phi=np.zeros_like(t)))
    assert step.index == 30
    assert step.time == pytest.approx(0.3)
    assert step.initial == pytest.approx(0.1)
    assert step.final == pytest.approx(-0.4)
    assert step.amplitude == pytest.approx(-0.5)


def test_monotone_decay_has_no_oscillation(make_csv):
    n = 400
    t = np.arange(n) * TS
    theta = 0.3 * np.exp(-t / 0.7)
    path = make_csv(
        "creep.csv",
        "t,theta\n" + "".join(f"{a:.2f},{b:.8g}\n" for a, b in zip(t, theta, strict=False)),
    )
    recording = load_recording(path, "pendulum")
    with pytest.raises(NoOscillationError) as info:
        identify_pendulum(recording)
    check_message(info.value, path, "'theta'", "no oscillation")


def test_count_oscillations_on_known_signals():
    t = np.arange(2000) * TS
    # cos(2 pi t) crosses zero twice per second: 39 or 40 sign changes in 20 s.
    assert count_oscillations(np.cos(2 * np.pi * t + 0.3)) in (39, 40)
    assert count_oscillations(np.exp(-t)) == 0
    assert count_oscillations(np.zeros_like(t)) == 0


@pytest.mark.parametrize("offset", [0.0, 0.01])
def test_pendulum_at_rest_has_no_oscillation(offset):
    rng = np.random.default_rng(7)
    t = np.arange(2000) * TS
    theta = offset + rng.normal(0.0, np.deg2rad(0.1), t.size)  # never released: sensor noise only
    recording = Recording.from_arrays("at_rest.csv", kind="pendulum", t=t, theta=theta)
    with pytest.raises(NoOscillationError):
        identify_pendulum(recording)


@pytest.mark.parametrize("noise", [0.0, np.deg2rad(0.1)])
def test_servo_without_response_is_a_recording_error(noise):
    rng = np.random.default_rng(3)
    t = np.arange(300) * TS
    u = np.where(t >= 1.0 - 1e-12, 0.5, 0.0)
    phi = rng.normal(0.0, noise, t.size) if noise else np.zeros_like(t)
    recording = Recording.from_arrays("dead_servo.csv", kind="servo", t=t, u=u, phi=phi)
    with pytest.raises(RecordingError):
        identify_servo([recording])


def test_every_error_is_a_recording_error():
    for name in D.__all__:
        obj = getattr(D, name)
        if isinstance(obj, type) and name.endswith("Error"):
            assert issubclass(obj, RecordingError)
            assert issubclass(obj, ValueError)


def test_duplicate_column_names_are_rejected(make_csv):
    path = make_csv(
        "dup.csv", "t,theta,theta\n" + "".join(f"{k * TS:.2f},0.1,0.2\n" for k in range(10))
    )
    with pytest.raises(ColumnError) as info:
        load_recording(path, "pendulum")
    check_message(info.value, path, "duplicate", "theta", "line 1")


def test_ragged_row_is_a_malformed_file(make_csv):
    rows = [f"{k * TS:.2f},0.1\n" for k in range(10)]
    rows[4] = "0.04,0.1,7\n"  # one field too many, on file line 6
    path = make_csv("ragged.csv", "t,theta\n" + "".join(rows))
    with pytest.raises(D.MalformedFileError) as info:
        load_recording(path, "pendulum")
    check_message(info.value, path, "line 6")


def test_noise_crossings_are_irregular_but_a_decay_is_regular():
    rng = np.random.default_rng(5)
    t = np.arange(3000) * TS
    oscillation = 0.3 * np.exp(-0.05 * t) * np.cos(7.0 * t) + rng.normal(
        0, np.deg2rad(0.1), t.size
    )
    D.require_oscillation(
        Recording.from_arrays("osc.csv", kind="pendulum", t=t, theta=oscillation)
    )
    noise = np.cumsum(rng.normal(0, 1e-3, t.size))  # a random walk crosses its median, irregularly
    with pytest.raises(NoOscillationError) as info:
        D.require_oscillation(Recording.from_arrays("walk.csv", kind="pendulum", t=t, theta=noise))
    assert "irregular" in str(info.value) or "crossings" in str(info.value)


def test_servo_that_does_not_move_names_the_column(make_csv):
    lines = "".join(f"{k * TS:.2f},{0.5 if k >= 100 else 0.0},0.0\n" for k in range(300))
    path = make_csv("stuck.csv", "t,u,phi\n" + lines)
    with pytest.raises(D.NoResponseError) as info:
        fit_critically_damped_step(load_recording(path, "servo"))
    check_message(info.value, path, "'phi'", "does not respond")
