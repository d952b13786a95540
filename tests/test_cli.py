"""Bad input through the command line: exit code 2 and one line ``error: <file>: <problem>``."""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import pendulab
from pendulab.cli import main

TS = 0.01
REPOSITORY = Path(pendulab.__file__).resolve().parent.parent


def mentions_line(message: str, number: int) -> bool:
    """True if ``message`` says ``line <number>`` (not ``line <number>0``...)."""
    return re.search(rf"\bline {number}\b", message) is not None


def _rows(t, *columns) -> str:
    rows = zip(t, *columns, strict=True)
    return "".join(",".join(f"{v:.8g}" for v in values) + "\n" for values in rows)


def _free(n=400, frequency=8.0, decay=0.1):
    t = np.arange(n) * TS
    return t, 0.2 * np.exp(-decay * t) * np.cos(frequency * t)


def _servo_rows(n=300, step_index=100, final=0.5):
    t = np.arange(n) * TS
    u = np.where(np.arange(n) >= step_index, final, 0.0)
    elapsed = np.clip(t - t[step_index] - 0.03, 0, None)
    phi = u * (1 - (1 + 12 * elapsed) * np.exp(-12 * elapsed))
    return t, u, phi


def good_pendulum_text() -> str:
    return "t,theta\n" + _rows(*_free())


def good_servo_text() -> str:
    return "t,u,phi\n" + _rows(*_servo_rows())


def _with_cell(header: str, columns, row: int, column: int, cell: str) -> str:
    lines = _rows(*columns).splitlines()
    cells = lines[row].split(",")
    cells[column] = cell
    lines[row] = ",".join(cells)
    return header + "\n" + "\n".join(lines) + "\n"


def _t_axis(t):
    return "t,theta\n" + _rows(t, np.zeros(len(t)))


# name -> (command, file text or None for a missing file, fragments the error line must contain)
CASES = {
    "missing file": ("pendulum", None, ["not found"]),
    "empty file": ("pendulum", "", ["empty"]),
    "header only": ("pendulum", "t,theta\n", ["no data"]),
    "missing column": ("servo", "t,phi\n" + _rows(*_servo_rows()[::2]), ["'u'"]),
    "misnamed Theta": ("pendulum", "t,Theta\n" + _rows(*_free()), ["'theta'", "Theta"]),
    "misnamed time": ("pendulum", "time,theta\n" + _rows(*_free()), ["'t'", "time"]),
    # data row 4 is file line 6 (the header is line 1)
    "non-numeric cell": (
        "pendulum",
        _with_cell("t,theta", _free(), 4, 1, "abc"),
        ["'abc'", "theta", "line 6"],
    ),
    "empty cell": ("pendulum", _with_cell("t,theta", _free(), 9, 1, ""), ["theta", "line 11"]),
    "nan cell": ("servo", _with_cell("t,u,phi", _servo_rows(), 20, 2, "nan"), ["phi", "line 22"]),
    "time not increasing": (
        "pendulum",
        _t_axis([0.0, 0.01, 0.02, 0.03, 0.025, 0.05]),
        ["0.03 s followed by 0.025 s", "line 6"],
    ),
    "non-uniform sampling": (
        "pendulum",
        _t_axis([0.0, 0.01, 0.02, 0.03, 0.05, 0.06, 0.07]),
        ["interval 0.02 s", "median is 0.01 s", "line 6"],
    ),
    "too few samples": (
        "pendulum",
        "t,theta\n" + _rows(*_free(n=120, frequency=60.0)),
        ["120 samples"],
    ),
    "too few after the step": (
        "servo",
        "t,u,phi\n" + _rows(*_servo_rows(n=60, step_index=45)),
        ["after the step"],
    ),
    "constant command": (
        "servo",
        "t,u,phi\n" + _rows(np.arange(100) * TS, np.full(100, 0.3), np.zeros(100)),
        ["'u'", "no step"],
    ),
    "monotone decay": (
        "pendulum",
        "t,theta\n" + _rows(np.arange(400) * TS, 0.3 * np.exp(-np.arange(400) * TS)),
        ["'theta'", "no oscillation"],
    ),
}


def _argv(command: str, path: Path) -> list[str]:
    return ["identify", command, str(path)]


def assert_one_error_line(err: str, path, *fragments):
    assert "Traceback" not in err
    lines = err.splitlines()
    assert len(lines) == 1, err
    line = lines[0]
    assert line.startswith("error:"), line
    assert str(path) in line, line
    for fragment in fragments:
        if fragment.startswith("line "):
            assert mentions_line(line, int(fragment.split()[1])), (fragment, line)
        else:
            assert fragment in line, (fragment, line)


@pytest.mark.parametrize("case", sorted(CASES))
def test_bad_input_exits_2_with_one_error_line(tmp_path, capsys, case):
    command, text, fragments = CASES[case]
    path = tmp_path / f"{case.replace(' ', '_')}.csv"
    if text is not None:
        path.write_text(text)
    code = main(_argv(command, path))
    captured = capsys.readouterr()
    assert code == 2
    assert captured.out == ""
    assert_one_error_line(captured.err, path, *fragments)


def test_the_good_files_used_above_are_accepted(tmp_path, capsys):
    # The bad files are variations of these; without this check the cases above could pass
    # for the wrong reason.
    pendulum = tmp_path / "free.csv"
    pendulum.write_text(good_pendulum_text())
    servo = tmp_path / "servo.csv"
    servo.write_text(good_servo_text())
    assert main(["identify", "pendulum", str(pendulum)]) == 0
    assert main(["identify", "servo", str(servo)]) == 0
    captured = capsys.readouterr()
    assert captured.err == ""
    assert "natural frequency" in captured.out


def test_plant_command_names_the_bad_plant_file(tmp_path, capsys):
    pendulum = pendulab.data_path("pendulum_free_response.csv")
    servo = pendulab.data_path("servo_step_plus_pi_6.csv")
    bad = tmp_path / "plant_bad.csv"
    bad.write_text(_with_cell("t,u,theta", _servo_rows(), 150, 2, "x1"))
    code = main(
        [
            "identify",
            "plant",
            "--pendulum",
            str(pendulum),
            "--servo",
            str(servo),
            "--plant",
            str(bad),
        ]
    )
    captured = capsys.readouterr()
    assert code == 2
    assert_one_error_line(captured.err, bad, "'x1'", "line 152")


def test_servo_command_with_one_bad_file_among_good(tmp_path, capsys):
    good = pendulab.data_path("servo_step_plus_pi_9.csv")
    bad = tmp_path / "servo_bad.csv"
    bad.write_text("t,u\n0,0\n0.01,0\n0.02,1\n")
    code = main(["identify", "servo", str(good), str(bad)])
    captured = capsys.readouterr()
    assert code == 2
    assert_one_error_line(captured.err, bad, "'phi'")


# --------------------------------------------------------------------------- check-data
def test_check_data_good_and_bad(tmp_path, capsys):
    folder = tmp_path / "recordings"
    folder.mkdir()
    (folder / "a_good.csv").write_text(good_pendulum_text())
    bad = folder / "b_bad.csv"
    bad.write_text(_with_cell("t,theta", _free(), 4, 1, "abc"))
    (folder / "notes.txt").write_text("not a recording")  # ignored: only *.csv
    code = main(["check-data", str(folder)])
    captured = capsys.readouterr()
    assert code == 2
    out = captured.out.splitlines()
    assert len(out) == 1
    assert out[0].startswith("ok")
    assert "a_good.csv" in out[0]
    assert "pendulum" in out[0] and "400 samples" in out[0]
    assert_one_error_line(captured.err, bad, "'abc'", "line 6")


def test_check_data_all_good(tmp_path, capsys):
    (tmp_path / "free.csv").write_text(good_pendulum_text())
    (tmp_path / "servo.csv").write_text(good_servo_text())
    code = main(["check-data", str(tmp_path)])
    captured = capsys.readouterr()
    assert code == 0
    assert captured.err == ""
    assert [line.split()[0] for line in captured.out.splitlines()] == ["ok", "ok"]


def test_check_data_servo_without_step(tmp_path, capsys):
    path = tmp_path / "servo.csv"
    path.write_text(CASES["constant command"][1])
    assert main(["check-data", str(path)]) == 2
    assert_one_error_line(capsys.readouterr().err, path, "no step")


def test_check_data_free_response_without_oscillation(tmp_path, capsys):
    path = tmp_path / "free.csv"
    path.write_text(CASES["monotone decay"][1])
    assert main(["check-data", str(path)]) == 2
    assert_one_error_line(capsys.readouterr().err, path, "no oscillation")


def test_check_data_empty_folder(tmp_path, capsys):
    code = main(["check-data", str(tmp_path)])
    captured = capsys.readouterr()
    assert code == 2
    assert_one_error_line(captured.err, tmp_path, "no CSV")


def test_check_data_shipped_recordings(capsys):
    assert main(["check-data", str(pendulab.DATA_DIR)]) == 0
    captured = capsys.readouterr()
    assert captured.err == ""
    names = sorted(p.name for p in pendulab.DATA_DIR.glob("*.csv"))
    lines = captured.out.splitlines()
    assert len(lines) == len(names) > 0
    for line, name in zip(lines, names, strict=False):
        assert line.startswith("ok") and name in line


@pytest.mark.parametrize("header", ["t,Theta", "t"])
def test_check_data_rejects_unknown_columns(tmp_path, capsys, header):
    t, theta = _free()
    path = tmp_path / "misnamed.csv"
    path.write_text(header + "\n" + (_rows(t, theta) if "," in header else _rows(t)))
    code = main(["check-data", str(path)])
    captured = capsys.readouterr()
    assert code == 2
    assert_one_error_line(captured.err, path, "theta")


def test_check_data_survives_a_non_utf8_file(tmp_path, capsys):
    (tmp_path / "a_good.csv").write_text(good_pendulum_text())
    bad = tmp_path / "b_latin1.csv"
    bad.write_bytes(b"t,theta \xb0\n0,1\n0.01,2\n0.02,3\n")
    code = main(["check-data", str(tmp_path)])  # must not raise
    captured = capsys.readouterr()
    assert code == 2
    assert captured.out.startswith("ok")
    assert_one_error_line(captured.err, bad)


# --------------------------------------------------------------------------- other failures
def test_numerical_failure_names_the_file(tmp_path, capsys):
    t, theta = _free(n=2000)
    path = tmp_path / "wrong_units.csv"
    path.write_text("t,theta\n" + _rows(t, 1e160 * theta))  # absurd scale: the fit overflows
    code = main(["identify", "pendulum", str(path)])
    captured = capsys.readouterr()
    assert code == 2
    assert_one_error_line(captured.err, path)


def test_reversed_servo_does_not_crash(tmp_path, capsys):
    t, u, phi = _servo_rows()
    path = tmp_path / "reversed.csv"
    path.write_text("t,u,phi\n" + _rows(t, u, -phi))
    code = main(["identify", "servo", str(path), "--json"])  # must not raise
    captured = capsys.readouterr()
    assert code == 0 and captured.err == ""
    critical = json.loads(captured.out)["critical"]
    # A potentiometer wired the other way: the same servo with a negative gain (noise-free
    # synthetic step: pole -12 rad/s and dead time 0.03 s recovered to 3e-9 relative).
    assert critical["dc_gain"] == pytest.approx(-1.0, rel=1e-6)
    assert critical["pole"] == pytest.approx(-12.0, rel=1e-6)


def test_pendulum_at_rest_is_rejected(tmp_path, capsys):
    rng = np.random.default_rng(7)
    t = np.arange(2000) * TS
    path = tmp_path / "at_rest.csv"
    path.write_text("t,theta\n" + _rows(t, rng.normal(0.0, np.deg2rad(0.1), t.size)))
    code = main(["identify", "pendulum", str(path)])
    captured = capsys.readouterr()
    assert code == 2
    assert_one_error_line(captured.err, path, "no oscillation")


# --------------------------------------------------------------------------- good input
def test_identify_pendulum_json(capsys):
    path = pendulab.data_path("pendulum_free_response.csv")
    assert main(["identify", "pendulum", str(path), "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["source"] == str(path)
    assert result["sample_time"] == pytest.approx(0.01)
    wn = result["natural_frequency"]
    zeta = result["damping_ratio"]
    real, imag = result["continuous_poles"][0]
    # Internal consistency of the printed numbers: poles -zeta wn +/- j wn sqrt(1 - zeta^2).
    assert real == pytest.approx(-zeta * wn, rel=1e-9)
    assert imag == pytest.approx(wn * np.sqrt(1 - zeta**2), rel=1e-9)
    c1, c2 = result["ar_coefficients"]
    zr, zi = result["ar_discrete_poles"][0]
    assert zr == pytest.approx(c1 / 2, rel=1e-9)
    assert zi == pytest.approx(np.sqrt(-c2 - c1**2 / 4), rel=1e-9)


def test_identify_servo_text(capsys):
    paths = [
        str(pendulab.data_path(n))
        for n in ("servo_step_plus_pi_6.csv", "servo_step_minus_pi_6.csv")
    ]
    assert main(["identify", "servo", *paths]) == 0
    out = capsys.readouterr().out
    for p in paths:
        assert p in out
    assert "worst dead time" in out


# --------------------------------------------------------------------------- real process
def _run(*args):
    env = dict(os.environ, PYTHONPATH=str(REPOSITORY), MPLBACKEND="Agg")
    return subprocess.run(
        [sys.executable, "-m", "pendulab", *args],
        cwd=REPOSITORY,
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
    )


def test_subprocess_bad_file(tmp_path):
    path = tmp_path / "bad.csv"
    path.write_text(_with_cell("t,theta", _free(), 4, 1, "abc"))
    result = _run("identify", "pendulum", str(path))
    assert result.returncode == 2
    assert result.stdout == ""
    assert_one_error_line(result.stderr, path, "'abc'", "line 6")


def test_subprocess_check_data(tmp_path):
    (tmp_path / "good.csv").write_text(good_pendulum_text())
    bad = tmp_path / "servo_nan.csv"
    bad.write_text(CASES["nan cell"][1])
    result = _run("check-data", str(tmp_path / "good.csv"), str(bad), str(tmp_path / "absent.csv"))
    assert result.returncode == 2
    assert "Traceback" not in result.stderr
    assert result.stdout.startswith("ok")
    errors = result.stderr.splitlines()
    assert len(errors) == 2
    assert all(line.startswith("error:") for line in errors)
    assert str(bad) in errors[0] and mentions_line(errors[0], 22)
    assert str(tmp_path / "absent.csv") in errors[1] and "not found" in errors[1]
