"""A free response recorded from before the release: ``identify_free_response`` and the CLI
leave the held start out of both fits and say so.

Truth: a viscous pendulum (omega_n = 10.9 rad/s, zeta = 0.005) released at 15 degrees, read at
1 kHz by an idealized IMU with 0.1 degree of white noise, recorded for 5 s from the release or
from 1 s before it. Measured (seeds 0 and 1): ``held`` 1.017 and 1.013 s; the linear
(damped-sinusoid) fit's omega_n within 7.6e-6 of the truth on the held records and 2.1e-6 on
the records from the release (its standard deviation is 1.3e-4); the same fit on the untrimmed
held record (``identify_pendulum``) is 4.6e-3 low, 35 standard deviations; zeta within 0.16 %
held or not. Whole file: ~3.5 s.
"""

from __future__ import annotations

import json

import numpy as np
import pytest
from helpers import NOISE_SD, pendulum_truth, to_recording

from pendulab.cli import main
from pendulab.servo_pendulum.experiments import Experiment, simulate_experiment
from pendulab.servo_pendulum.free_response import identify_free_response
from pendulab.servo_pendulum.identification import identify_pendulum

WN = 10.9
RELEASE = np.deg2rad(15.0)
# t_b of pendulab.identification.release for five noise levels at 15 degrees: 24 ms.
DEPARTURE = float(np.sqrt(2 * 5 * NOISE_SD / (WN**2 * np.sin(RELEASE))))


def frame(hold, seed):
    truth = pendulum_truth(WN, 0.005, 1e-3, seed=seed)
    experiment = Experiment(
        "held", "pendulum", 5.0 + hold, initial_angle=RELEASE, recording_start=-hold
    )
    return simulate_experiment(truth, experiment)


@pytest.fixture(scope="module")
def identified():
    """(hold, seed) -> (recording, identify_free_response's result)."""
    out = {}
    for hold in (0.0, 1.0):
        for seed in (0, 1):
            recording = to_recording(frame(hold, seed), f"held{hold}-{seed}.csv", "pendulum")
            out[hold, seed] = recording, identify_free_response(recording)
    return out


@pytest.mark.parametrize("seed", [0, 1])
def test_a_held_start_is_found_and_left_out(identified, seed):
    _, chosen = identified[1.0, seed]
    assert 1.0 <= chosen.held <= 1.0 + DEPARTURE
    assert chosen.to_dict()["held"] == chosen.held
    # Trimmed, it is a release recorded from the release: in the report's range, not mid-swing.
    assert chosen.model == "linear"
    assert not any("mid-swing" in w for w in chosen.warnings)
    _, unheld = identified[0.0, seed]
    assert unheld.held == 0.0 and unheld.to_dict()["held"] == 0.0


@pytest.mark.parametrize("seed", [0, 1])
def test_the_linear_fit_of_a_held_release_is_as_good_as_without_the_hold(identified, seed):
    # Tolerance 2.3e-5: 3x the worst measured (7.6e-6), held or not.
    for hold in (0.0, 1.0):
        fit = identified[hold, seed][1].linear.fit
        assert fit.natural_frequency == pytest.approx(WN, rel=2.3e-5)
        assert fit.damping_ratio == pytest.approx(0.005, rel=5e-3)  # measured 0.16 %
    # Not trimmed, the held samples bias the same fit (measured 4.6e-3 low).
    recording, _ = identified[1.0, seed]
    assert identify_pendulum(recording).fit.natural_frequency < WN * (1 - 1e-3)


def test_the_cli_says_the_start_was_held(tmp_path, capsys, identified):
    held = identified[1.0, 0][1].held
    path = tmp_path / "held.csv"
    frame(1.0, 0).to_csv(path, index=False)
    assert main(["identify", "pendulum", str(path)]) == 0
    lines = [
        line for line in capsys.readouterr().out.splitlines() if "held before release" in line
    ]
    assert len(lines) == 1 and f"{held:.2f} s" in lines[0]
    assert main(["identify", "pendulum", str(path), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["held"] == pytest.approx(held, abs=1e-12)


def test_the_cli_says_nothing_of_a_hold_when_there_was_none(tmp_path, capsys):
    path = tmp_path / "released.csv"
    frame(0.0, 0).to_csv(path, index=False)
    assert main(["identify", "pendulum", str(path)]) == 0
    assert "held before release" not in capsys.readouterr().out
    assert main(["identify", "pendulum", str(path), "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["held"] == 0.0
