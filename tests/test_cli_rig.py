"""The command line after the restructure: the book's estimator for ``identify plant``, ``identify
rig``, ``--version``, plain help, ``check-data --json``, ``synthesize`` into a file, internal
errors, and the library's own floating-point settings.

"Failed before the fix" in a docstring means: the same command run against the pre-restructure
code (commit 2755745, ``PYTHONPATH=/tmp/old python -m pendulab ...`` from outside the checkout)
behaved as the docstring says, so the test failed there.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import pendulab
from pendulab.cli import build_parser, main
from pendulab.data import load_recording
from pendulab.servo_pendulum import identification
from pendulab.servo_pendulum.identification import (
    identify_pendulum,
    identify_plant,
    identify_rig,
    identify_servo,
)
from pendulab.servo_pendulum.truth import REFERENCE_TRUTH

DATA = pendulab.DATA_DIR
REPOSITORY = Path(pendulab.__file__).resolve().parent.parent
LABELS = ["plus_pi_6", "minus_pi_6", "plus_pi_9", "minus_pi_9"]
PENDULUM = str(DATA / "pendulum_free_response.csv")
SERVO = [str(DATA / f"servo_step_{label}.csv") for label in LABELS]
PLANT = [str(DATA / f"plant_step_{label}.csv") for label in LABELS]
PLANT_COMMAND = ["identify", "plant", "--pendulum", PENDULUM, "--servo", *SERVO, "--plant", *PLANT]
K_LINE = re.compile(r"\s*full plant: K = (\S+), K gamma = (\S+)")


def run(capsys, argv):
    code = main(argv)
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def one_error_line(err: str) -> str:
    assert "Traceback" not in err
    lines = err.splitlines()
    assert len(lines) == 1, err
    assert lines[0].startswith("error: "), lines[0]
    return lines[0]


def printed_k(text: str) -> float:
    matches = [K_LINE.fullmatch(line) for line in text.splitlines()]
    (k,) = [float(m[1]) for m in matches if m]
    return k


@pytest.fixture(scope="module")
def book():
    """Chapter 3's estimate, from the library."""
    pendulum = identify_pendulum(load_recording(PENDULUM, "pendulum"))
    servo = identify_servo([load_recording(f, "servo") for f in SERVO])
    plants = [load_recording(f, "plant") for f in PLANT]
    args = (plants, servo.gain, servo.pole, pendulum.natural_frequency, pendulum.damping_ratio)
    return {
        "refit": identify_plant(
            *args,
            fit_pendulum_damping=True,
            pendulum_source="damped-sinusoid fit, damping refitted on the steps",
        ),
        "free-response": identify_plant(*args, pendulum_source="damped-sinusoid fit"),
    }


@pytest.fixture(scope="module")
def rig():
    return identify_rig(DATA)


# --------------------------------------------------------------------------- identify plant
def test_identify_plant_uses_the_books_estimator_by_default(capsys, book):
    """Failed before the fix: the CLI printed K = -0.7930 (damping not refitted), the book
    -0.867."""
    code, out, err = run(capsys, PLANT_COMMAND)
    assert code == 0 and err == ""
    k = printed_k(out)
    assert k == pytest.approx(book["refit"].plant_gain, abs=5e-5)
    assert abs(k - book["free-response"].plant_gain) > 0.05
    # The refit is the closer of the two to the truth the data were synthesized with.
    truth = REFERENCE_TRUTH.plant_gain
    assert abs(k - truth) < abs(book["free-response"].plant_gain - truth)
    assert "damping refitted on the steps" in out


def test_identify_plant_json_is_the_results_to_dict(capsys, book):
    code, out, err = run(capsys, PLANT_COMMAND + ["--json"])
    assert code == 0 and err == ""
    expected = json.loads(json.dumps(book["refit"].to_dict()))
    summary = json.loads(out)
    assert summary == expected
    assert summary["pendulum"]["source"] == "damped-sinusoid fit, damping refitted on the steps"


@pytest.mark.parametrize("model", ["free-response", "refit"])
def test_pendulum_model_flag(capsys, book, model):
    """Failed before the fix: --pendulum-model did not exist (usage error, exit 2)."""
    code, out, err = run(capsys, PLANT_COMMAND + ["--pendulum-model", model])
    assert code == 0 and err == ""
    assert printed_k(out) == pytest.approx(book[model].plant_gain, abs=5e-5)


def test_ar_and_pendulum_model_are_exclusive(capsys):
    with pytest.raises(SystemExit) as exit_:
        main(PLANT_COMMAND + ["--ar", "--pendulum-model", "refit"])
    assert exit_.value.code == 2
    assert "not allowed" in capsys.readouterr().err


# --------------------------------------------------------------------------- identify rig
def test_identify_rig_text(capsys, rig):
    """Failed before the fix: 'identify rig' was an invalid choice (exit 2)."""
    code, out, err = run(capsys, ["identify", "rig", str(DATA)])
    assert code == 0 and err == ""
    assert printed_k(out) == pytest.approx(rig.plant.plant_gain, abs=5e-5)
    for path in [PENDULUM, *PLANT]:
        assert path in out
    assert f"p = {rig.servo.pole:.4f} rad/s" in out


def test_identify_rig_json_matches_identify_rig(capsys, rig):
    code, out, err = run(capsys, ["identify", "rig", str(DATA), "--json"])
    assert code == 0 and err == ""
    summary = json.loads(out)
    expected = json.loads(json.dumps(rig.to_dict()))
    assert summary == expected


def test_identify_rig_and_plant_agree(capsys):
    _, rig_out, _ = run(capsys, ["identify", "rig", str(DATA)])
    _, plant_out, _ = run(capsys, PLANT_COMMAND)
    assert printed_k(rig_out) == printed_k(plant_out)


def test_identify_rig_with_the_ar_pendulum(capsys, rig):
    code, out, err = run(capsys, ["identify", "rig", str(DATA), "--ar", "--json"])
    assert code == 0 and err == ""
    summary = json.loads(out)
    assert summary["plant"]["pendulum"]["source"] == "AR(2)"
    assert summary["plant"]["plant_gain"] != pytest.approx(rig.plant.plant_gain, rel=1e-3)


def test_identify_rig_missing_folder_and_files(capsys, tmp_path):
    code, out, err = run(capsys, ["identify", "rig", str(tmp_path / "nowhere")])
    assert code == 2 and out == ""
    assert "not a folder" in one_error_line(err)
    code, out, err = run(capsys, ["identify", "rig", str(tmp_path)])
    assert code == 2 and out == ""
    assert "pendulum_free_response.csv" in one_error_line(err)


def test_identify_rig_refuses_a_misfiled_loop_recording(capsys, tmp_path):
    # A closed-loop recording saved under a plant step's name is refused, not fitted.
    for name in ["pendulum_free_response.csv", *(Path(p).name for p in SERVO)]:
        (tmp_path / name).write_bytes((DATA / name).read_bytes())
    misfiled = tmp_path / "plant_step_plus_pi_6.csv"
    misfiled.write_bytes((DATA / "loop_p_tap.csv").read_bytes())
    code, out, err = run(capsys, ["identify", "rig", str(tmp_path)])
    assert code == 2 and out == ""
    line = one_error_line(err)
    assert str(misfiled) in line and "closed-loop recording" in line


# --------------------------------------------------------------------------- parser
def _subparsers(parser: argparse.ArgumentParser):
    yield parser
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for sub in action.choices.values():
                yield from _subparsers(sub)


def test_version(capsys):
    """Failed before the fix: --version was an unrecognized argument (exit 2)."""
    with pytest.raises(SystemExit) as exit_:
        main(["--version"])
    assert exit_.value.code == 0
    assert capsys.readouterr().out.strip() == f"pendulab {pendulab.__version__}"


def test_help_has_no_restructuredtext_markup():
    """Failed before the fix: the description was the module docstring's first paragraph,
    with ``python -m pendulab ...`` in double backquotes."""
    parsers = list(_subparsers(build_parser()))
    assert len(parsers) >= 8
    for parser in parsers:
        text = parser.format_help()
        for markup in ("``", ":func:", ":mod:", ":class:", ":data:", ":meth:"):
            assert markup not in text, (parser.prog, markup)


def test_every_positional_argument_has_help():
    """Failed before the fix: FILE, FILE..., FOLDER had no help."""
    for parser in _subparsers(build_parser()):
        for action in parser._actions:
            if not action.option_strings:
                assert action.help, (parser.prog, action.dest)


def test_usage_errors_exit_2(capsys):
    for argv in ([], ["identify"], ["identify", "nothing"], ["check-data"], ["--bogus"]):
        with pytest.raises(SystemExit) as exit_:
            main(argv)
        assert exit_.value.code == 2
        assert "usage:" in capsys.readouterr().err


# --------------------------------------------------------------------------- check-data --json
def test_check_data_json_shipped(capsys):
    """Failed before the fix: --json was an unrecognized argument of check-data (exit 2)."""
    code, out, err = run(capsys, ["check-data", str(DATA), "--json"])
    assert code == 0 and err == ""
    summary = json.loads(out)
    assert summary["ok"] is True
    names = sorted(p.name for p in DATA.glob("*.csv"))
    rows = summary["files"]
    assert [Path(r["path"]).name for r in rows] == names
    for row in rows:
        assert set(row) == {"path", "ok", "kind", "samples", "sample_time", "error"}
        assert row["ok"] is True and row["error"] is None
        assert row["kind"] == Path(row["path"]).name.split("_")[0]
        assert row["sample_time"] == pytest.approx(0.01)
        assert row["samples"] == len(load_recording(row["path"]))


def test_check_data_json_with_failures(capsys, tmp_path):
    bad = tmp_path / "b_bad.csv"
    bad.write_text("t,theta\n0,1\n0.01,x\n0.02,3\n")
    good = tmp_path / "a_good.csv"
    good.write_bytes((DATA / "servo_step_plus_pi_6.csv").read_bytes())
    code, out, err = run(capsys, ["check-data", str(tmp_path), "--json"])
    assert code == 2 and err == ""
    summary = json.loads(out)
    assert summary["ok"] is False
    first, second = summary["files"]
    assert first["ok"] and first["kind"] == "servo" and first["samples"] == 300
    assert not second["ok"] and second["kind"] is None and second["samples"] is None
    assert str(bad) in second["error"] and "'x'" in second["error"]


# --------------------------------------------------------------------------- synthesize
def _run(*args, pythonpath=REPOSITORY):
    env = dict(os.environ, PYTHONPATH=str(pythonpath), MPLBACKEND="Agg")
    return subprocess.run(
        [sys.executable, "-m", "pendulab", *args],
        cwd=REPOSITORY,
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
    )


def test_synthesize_into_a_file_is_bad_input(tmp_path):
    """Failed before the fix: a traceback (FileExistsError from mkdir) and exit 1."""
    target = tmp_path / "a_file"
    target.write_text("not a folder")
    result = _run("synthesize", str(target))
    assert result.returncode == 2
    assert result.stdout == ""
    line = one_error_line(result.stderr)
    assert str(target) in line and "not a folder" in line
    assert target.read_text() == "not a folder"


def test_synthesize_below_a_file_is_bad_input(capsys, tmp_path):
    target = tmp_path / "a_file"
    target.write_text("")
    code, out, err = run(capsys, ["synthesize", str(target / "sub")])
    assert code == 2 and out == ""
    assert str(target / "sub") in one_error_line(err)


# --------------------------------------------------------------------------- internal errors
def test_internal_error_is_one_line_asking_for_a_bug_report(capsys, monkeypatch):
    """Failed before the fix: an unexpected exception escaped main() as a traceback."""

    def broken(recording):
        raise ZeroDivisionError("something\nwent wrong")

    monkeypatch.setattr(identification, "identify_pendulum", broken)
    code, out, err = run(capsys, ["identify", "pendulum", PENDULUM])
    assert code == 1 and out == ""
    line = one_error_line(err)
    assert "internal error" in line and "bug" in line and "ZeroDivisionError" in line
    assert PENDULUM in line


# --------------------------------------------------------------------------- numerics
def test_the_cli_runs_the_library_under_the_callers_floating_point_settings(capsys, monkeypatch):
    """Failed before the fix: main() wrapped every command in np.errstate(raise), so the CLI's
    numerics could differ from the library's (an overflow the library survives aborted the
    command)."""
    seen = {}
    real = identification.identify_pendulum

    def spy(recording):
        seen.update(np.geterr())
        return real(recording)

    monkeypatch.setattr(identification, "identify_pendulum", spy)
    before = np.geterr()
    code, _, _ = run(capsys, ["identify", "pendulum", PENDULUM])
    assert code == 0
    assert seen == before


def test_the_cli_prints_the_librarys_numbers(capsys):
    code, out, err = run(capsys, ["identify", "pendulum", PENDULUM, "--json"])
    assert code == 0 and err == ""
    from pendulab.servo_pendulum.free_response import identify_free_response

    expected = json.loads(json.dumps(identify_free_response(load_recording(PENDULUM)).to_dict()))
    assert json.loads(out) == expected
    # issue 2's keys are those of the linear identification, unchanged in the report's range
    linear = identify_pendulum(load_recording(PENDULUM)).to_dict()
    assert {k: v for k, v in expected.items() if k in linear} == json.loads(json.dumps(linear))


def test_a_result_that_is_not_finite_is_refused(capsys, tmp_path):
    # Absurd units: the fit's covariance overflows, so the uncertainties come out NaN.
    t = np.arange(2000) * 0.01
    theta = 1e300 * 0.2 * np.exp(-0.1 * t) * np.cos(8 * t)
    path = tmp_path / "absurd.csv"
    path.write_text(
        "t,theta\n" + "".join(f"{a:.8g},{b:.8g}\n" for a, b in zip(t, theta, strict=True))
    )
    for extra in ([], ["--json"]):
        code, out, err = run(capsys, ["identify", "pendulum", str(path), *extra])
        assert code == 2 and out == ""
        line = one_error_line(err)
        assert str(path) in line and "not finite" in line


def test_subprocess_bad_numbers_print_one_line(tmp_path):
    t = np.arange(2000) * 0.01
    theta = 1e160 * 0.2 * np.exp(-0.1 * t) * np.cos(8 * t)
    path = tmp_path / "wrong_units.csv"
    path.write_text(
        "t,theta\n" + "".join(f"{a:.8g},{b:.8g}\n" for a, b in zip(t, theta, strict=True))
    )
    result = _run("identify", "pendulum", str(path))
    assert result.returncode == 2 and result.stdout == ""
    assert str(path) in one_error_line(result.stderr)
