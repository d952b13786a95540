"""``python -m pendulab identify plant``: text and JSON on the shipped data, and bad input."""

from __future__ import annotations

import json
import re

import pytest

import pendulab
from pendulab.cli import main
from pendulab.data import load_recording
from pendulab.published import get
from pendulab.servo_pendulum.experiments import REFERENCE_EXPERIMENTS
from pendulab.servo_pendulum.identification import identify_pendulum

LABELS = ["plus_pi_6", "minus_pi_6", "plus_pi_9", "minus_pi_9"]
PENDULUM = str(pendulab.data_path("pendulum_free_response.csv"))
SERVO = [str(pendulab.data_path(f"servo_step_{label}.csv")) for label in LABELS]
PLANT = [str(pendulab.data_path(f"plant_step_{label}.csv")) for label in LABELS]
COMMAND = ["identify", "plant", "--pendulum", PENDULUM, "--servo", *SERVO, "--plant", *PLANT]
PUBLISHED_K = get("plant.numerator").value / get("servo.gain").value  # -222.15 / 240.9646


def one_line(message: str) -> bool:
    """True if ``message`` is a single non-empty line."""
    return bool(message) and "\n" not in message and "\r" not in message


def run(capsys, argv):
    code = main(argv)
    captured = capsys.readouterr()
    return code, captured.out, captured.err


@pytest.fixture(scope="module")
def pendulum():
    return identify_pendulum(load_recording(PENDULUM, "pendulum"))


@pytest.mark.parametrize("flag", [["--ar"], ["--pendulum-model", "ar"]])
def test_plant_json_with_ar_reproduces_the_report(capsys, pendulum, flag):
    code, out, err = run(capsys, COMMAND + flag + ["--json"])
    assert code == 0 and err == ""
    summary = json.loads(out)
    assert set(summary) == {
        "plant_gain",
        "numerator_gain",
        "servo",
        "pendulum",
        "delay",
        "per_step",
    }
    assert summary["plant_gain"] == pytest.approx(PUBLISHED_K, rel=0.05)
    assert summary["numerator_gain"] == pytest.approx(get("plant.numerator").value, rel=0.06)
    assert summary["numerator_gain"] == pytest.approx(
        summary["plant_gain"] * summary["servo"]["gain"], rel=1e-12
    )
    assert summary["pendulum"]["source"] == "AR(2)"
    # The denominator is built from the AR(2) poles: a1 = -2 Re p, a0 = |p|^2.
    p = pendulum.ar_continuous_poles[0]
    assert summary["pendulum"]["a1"] == pytest.approx(-2 * p.real, rel=1e-12)
    assert summary["pendulum"]["a0"] == pytest.approx(abs(p) ** 2, rel=1e-12)
    assert summary["servo"]["pole"] == pytest.approx(get("servo.pole").value, rel=0.05)
    assert summary["servo"]["gain"] == pytest.approx(get("servo.gain").value, rel=0.05)

    steps = summary["per_step"]
    assert len(steps) == 4
    assert [s["source"] for s in steps] == PLANT
    # The dead times the recordings were synthesized with; the averaged, direction-blind servo
    # model does not fit each step exactly, so they come back within 15 ms.
    truth = {e.name: e.delay for e in REFERENCE_EXPERIMENTS if e.kind == "plant"}
    for s, label in zip(steps, LABELS, strict=True):
        assert set(s) == {"source", "delay", "gain"}
        assert s["delay"] == pytest.approx(truth[f"plant_step_{label}"], abs=0.015)
        assert s["gain"] == pytest.approx(PUBLISHED_K, rel=0.15)


def test_plant_json_and_text_with_the_free_response_pendulum(capsys, pendulum):
    code, out, err = run(capsys, COMMAND + ["--pendulum-model", "free-response", "--json"])
    assert code == 0 and err == ""
    summary = json.loads(out)
    assert summary["pendulum"]["source"] == "damped-sinusoid fit"
    wn, zeta = pendulum.natural_frequency, pendulum.damping_ratio
    assert summary["pendulum"]["natural_frequency"] == pytest.approx(wn, rel=1e-12)
    assert summary["pendulum"]["damping_ratio"] == pytest.approx(zeta, rel=1e-12)
    # Its damping is smaller than the noise-biased AR(2) one, and K, which scales with it, too.
    assert zeta < pendulum.ar_natural_frequency_and_damping[1]
    assert abs(summary["plant_gain"]) < 0.95 * abs(PUBLISHED_K)
    assert len(summary["per_step"]) == 4

    code, text, err = run(capsys, COMMAND + ["--pendulum-model", "free-response"])
    assert code == 0 and err == ""
    lines = text.strip().splitlines()
    assert len(lines) == 2 + 4
    match = re.fullmatch(r"full plant: K = (\S+), K gamma = (\S+)", lines[0])
    assert match, lines[0]
    assert float(match[1]) == pytest.approx(summary["plant_gain"], abs=5e-5)
    assert float(match[2]) == pytest.approx(summary["numerator_gain"], abs=5e-4)
    assert lines[1].strip().startswith("pendulum model: damped-sinusoid fit (")
    for line, step in zip(lines[2:], summary["per_step"], strict=True):
        m = re.fullmatch(r"\s+(.+): best dead time (\S+) s, own K (\S+)", line)
        assert m, line
        assert m[1] == step["source"]
        assert float(m[2]) == pytest.approx(step["delay"], abs=5e-5)
        assert float(m[3]) == pytest.approx(step["gain"], abs=5e-5)


def test_plant_with_a_missing_servo_file(capsys, tmp_path):
    missing = tmp_path / "servo_step_nowhere.csv"
    argv = [
        "identify",
        "plant",
        "--pendulum",
        PENDULUM,
        "--servo",
        SERVO[0],
        str(missing),
        "--plant",
        *PLANT,
    ]
    code, out, err = run(capsys, argv)
    assert code == 2
    assert out == ""
    assert one_line(err.rstrip("\n")) and err.endswith("\n")
    assert err.startswith("error: ") and str(missing) in err
    assert "Traceback" not in err


def test_plant_with_a_missing_pendulum_file(capsys, tmp_path):
    missing = tmp_path / "free.csv"
    code, out, err = run(
        capsys,
        ["identify", "plant", "--pendulum", str(missing), "--servo", *SERVO, "--plant", *PLANT],
    )
    assert code == 2 and out == ""
    assert one_line(err.rstrip("\n")) and str(missing) in err


def test_plant_with_a_servo_file_given_as_plant(capsys):
    # A servo step has columns t, u, phi: no theta, so it is not a plant recording.
    code, out, err = run(
        capsys,
        ["identify", "plant", "--pendulum", PENDULUM, "--servo", *SERVO, "--plant", SERVO[0]],
    )
    assert code == 2 and out == ""
    assert one_line(err.rstrip("\n")) and SERVO[0] in err and "theta" in err


def test_plant_requires_its_options(capsys):
    with pytest.raises(SystemExit) as exit_:
        main(["identify", "plant", "--pendulum", PENDULUM, "--servo", *SERVO])
    assert exit_.value.code == 2
    assert "--plant" in capsys.readouterr().err
