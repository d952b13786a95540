"""Recordings of the wrong kind are refused, through the API and through the command line.

Columns alone do not tell every kind apart (a closed-loop recording has all the columns of a
full-plant step), so :func:`pendulab.data.load_recording` also looks at the content. Every
confusion that can be built from the shipped files in ``data/`` is tried here.

Before the fix (``PYTHONPATH=/tmp/old python -m pendulab identify plant ... --plant
data/loop_p_tap.csv``, the pre-restructure code of commit 2755745) a closed-loop recording was
accepted as a full-plant step: K = -335 (the issue saw -322) with exit 0; a plant step was
accepted as a free response; and ``find_step`` accepted a closed-loop command as a step.
Every test below marked
"failed before the fix" was checked against that code.
"""

from __future__ import annotations

import pandas as pd
import pytest

import pendulab
from pendulab.cli import main
from pendulab.data import (
    KIND_NAMES,
    NoStepError,
    NotAStepError,
    RecordingError,
    WrongKindError,
    find_step,
    load_recording,
)

DATA = pendulab.DATA_DIR
FILES = {
    "pendulum": ["pendulum_free_response.csv"],
    "servo": [
        f"servo_step_{s}.csv" for s in ("plus_pi_6", "minus_pi_6", "plus_pi_9", "minus_pi_9")
    ],
    "plant": [
        f"plant_step_{s}.csv" for s in ("plus_pi_6", "minus_pi_6", "plus_pi_9", "minus_pi_9")
    ],
    "loop": ["loop_p_tap.csv", "loop_pd_backward_tap.csv", "loop_pd_tustin_tap.csv"],
}
CONFUSIONS = [
    (actual, name, asked)
    for actual, names in FILES.items()
    for name in names
    for asked in FILES
    if asked != actual
]


def one_error_line(err: str, path) -> str:
    assert "Traceback" not in err
    lines = err.splitlines()
    assert len(lines) == 1, err
    assert lines[0].startswith("error: ") and str(path) in lines[0], lines[0]
    return lines[0]


# --------------------------------------------------------------------------- shipped files, API
@pytest.mark.parametrize("actual, name, asked", CONFUSIONS)
def test_every_shipped_file_is_refused_as_another_kind(actual, name, asked):
    """Failed before the fix for loop files asked as plant/pendulum/servo... and plant files
    asked as pendulum (the old code accepted them: extra columns were ignored)."""
    path = DATA / name
    with pytest.raises(WrongKindError) as info:
        load_recording(path, asked)
    message = str(info.value)
    assert "\n" not in message
    assert message.startswith(f"{path}: a {KIND_NAMES[actual]} (columns ")
    assert f"not a {KIND_NAMES[asked]}" in message
    assert "column" in message


@pytest.mark.parametrize("kind, name", [(k, n) for k, names in FILES.items() for n in names])
def test_every_shipped_file_is_accepted_as_its_own_kind(kind, name):
    # Without this, the refusals above could pass for the wrong reason.
    assert load_recording(DATA / name, kind).kind == kind
    assert load_recording(DATA / name).kind == kind


def test_a_closed_loop_recording_is_not_a_plant_step():
    """Failed before the fix: the old load_recording accepted it (K = -322 followed)."""
    path = DATA / "loop_p_tap.csv"
    with pytest.raises(WrongKindError, match=r"closed-loop recording.*column 'r'"):
        load_recording(path, "plant")


def test_a_step_recording_is_not_a_free_response():
    """Failed before the fix: a full-plant step loaded as a pendulum recording."""
    with pytest.raises(WrongKindError, match="column 'u'"):
        load_recording(DATA / "plant_step_plus_pi_6.csv", "pendulum")


# --------------------------------------------------------------------------- content, not columns
def _rewrite(tmp_path, name, new_name, drop=(), rename=None):
    frame = pd.read_csv(DATA / name).drop(columns=list(drop)).rename(columns=rename or {})
    path = tmp_path / new_name
    frame.to_csv(path, index=False)
    return path


@pytest.mark.parametrize("kind", ["plant", None])
def test_a_loop_command_without_its_reference_is_not_a_step(tmp_path, kind):
    """Failed before the fix: with 'r' dropped, the columns are a plant step's, and find_step
    accepted the controller's command as a step."""
    path = _rewrite(tmp_path, "loop_p_tap.csv", "loop_no_r.csv", drop=["r"])
    with pytest.raises(NotAStepError) as info:
        load_recording(path, kind)
    message = str(info.value)
    assert str(path) in message and "column 'u'" in message and "not a single step" in message
    assert isinstance(info.value, WrongKindError) and isinstance(info.value, NoStepError)


def test_find_step_refuses_a_closed_loop_command():
    """Failed before the fix: find_step returned a 'step' of the loop's command."""
    recording = load_recording(DATA / "loop_p_tap.csv", "loop")
    with pytest.raises(NotAStepError, match="not a single step"):
        find_step(recording, "u")


def test_find_step_accepts_the_shipped_steps():
    for name in FILES["servo"] + FILES["plant"]:
        step = find_step(load_recording(DATA / name))
        assert step.time == pytest.approx(1.0)
        assert abs(step.amplitude) in (
            pytest.approx(0.5235988, rel=1e-6),
            pytest.approx(0.34906585, rel=1e-6),
        )


@pytest.mark.parametrize("name", ["plant_step_plus_pi_6.csv", "loop_p_tap.csv"])
def test_an_angle_that_starts_at_rest_is_not_a_free_response(tmp_path, name):
    """Failed before the fix: the pendulum angle of a step or tap, alone, passed as a free
    response."""
    path = _rewrite(tmp_path, name, "theta_only.csv", drop=["u", "r"] if "loop" in name else ["u"])
    for kind in ("pendulum", None):
        with pytest.raises(WrongKindError, match="column 'theta' starts at rest"):
            load_recording(path, kind)


def test_a_pendulum_angle_is_not_a_servo_arm(tmp_path):
    """Failed before the fix: a plant step with theta renamed phi passed as a servo step."""
    path = _rewrite(
        tmp_path, "plant_step_plus_pi_6.csv", "fake_servo.csv", rename={"theta": "phi"}
    )
    with pytest.raises(WrongKindError, match="column 'phi'.*not a servo step"):
        load_recording(path, "servo")


def test_a_servo_arm_is_not_a_pendulum(tmp_path):
    """Failed before the fix: a servo step with phi renamed theta passed as a full-plant step."""
    path = _rewrite(
        tmp_path, "servo_step_plus_pi_6.csv", "fake_plant.csv", rename={"phi": "theta"}
    )
    with pytest.raises(WrongKindError, match="column 'theta'.*not a full-plant step"):
        load_recording(path, "plant")


def test_misspelled_columns_are_still_column_errors(tmp_path):
    # A case-insensitive match keeps its "names are case-sensitive" hint, not a kind message.
    path = _rewrite(tmp_path, "plant_step_plus_pi_6.csv", "Theta.csv", rename={"theta": "Theta"})
    with pytest.raises(RecordingError, match="case-sensitive"):
        load_recording(path, "plant")


# --------------------------------------------------------------------------- the command line
PENDULUM = str(DATA / FILES["pendulum"][0])
SERVO = [str(DATA / n) for n in FILES["servo"]]
PLANT = [str(DATA / n) for n in FILES["plant"]]


def _plant_argv(pendulum=PENDULUM, servo=SERVO, plant=PLANT):
    return ["identify", "plant", "--pendulum", pendulum, "--servo", *servo, "--plant", *plant]


CLI_CASES = {
    "loop as plant": (_plant_argv(plant=[str(DATA / "loop_p_tap.csv")]), "loop_p_tap.csv"),
    "loop as pendulum": (_plant_argv(pendulum=str(DATA / "loop_p_tap.csv")), "loop_p_tap.csv"),
    "loop as servo": (_plant_argv(servo=[str(DATA / "loop_pd_tustin_tap.csv")]), "loop_pd_tustin"),
    "plant as pendulum": (_plant_argv(pendulum=PLANT[0]), PLANT[0]),
    "plant as servo": (_plant_argv(servo=[PLANT[1]]), PLANT[1]),
    "servo as plant": (_plant_argv(plant=[SERVO[2]]), SERVO[2]),
    "servo as pendulum": (["identify", "pendulum", SERVO[0]], SERVO[0]),
    "pendulum as servo": (["identify", "servo", PENDULUM], PENDULUM),
    "loop file to identify pendulum": (
        ["identify", "pendulum", str(DATA / "loop_pd_backward_tap.csv")],
        "loop_pd_backward_tap.csv",
    ),
    "plant file to identify servo": (["identify", "servo", SERVO[0], PLANT[3]], PLANT[3]),
}


@pytest.mark.parametrize("case", sorted(CLI_CASES))
def test_cli_refuses_the_wrong_kind(capsys, case):
    """'loop as plant' failed before the fix (K = -335, exit 0), as did 'plant as pendulum'
    and 'loop file to identify pendulum' (accepted, exit 0: the old code ignored extra
    columns); the others were refused, but without saying what kind the file is."""
    argv, named = CLI_CASES[case]
    code = main(argv)
    captured = capsys.readouterr()
    assert code == 2
    assert captured.out == ""
    line = one_error_line(captured.err, named)
    assert "not a " in line and "column" in line


def test_cli_refuses_a_loop_command_as_a_plant_step(tmp_path, capsys):
    """Failed before the fix: exit 0 with a K from a closed-loop recording."""
    path = _rewrite(tmp_path, "loop_p_tap.csv", "plant_step_really_a_loop.csv", drop=["r"])
    code = main(_plant_argv(plant=[str(path)]))
    captured = capsys.readouterr()
    assert code == 2 and captured.out == ""
    assert "not a single step" in one_error_line(captured.err, path)


def test_check_data_refuses_a_loop_command_as_a_plant_step(tmp_path, capsys):
    """Failed before the fix: check-data printed "ok" for it (guessed as a plant step)."""
    path = _rewrite(tmp_path, "loop_p_tap.csv", "loop_no_r.csv", drop=["r"])
    assert main(["check-data", str(path)]) == 2
    assert "not a single step" in one_error_line(capsys.readouterr().err, path)
