"""Choosing the pendulum's estimator for the recording (issue 12): the CLI's --model.

The truths differ from the report's rig: omega_n = 9.4 rad/s, zeta = 0.01, drag c = 0.02 /rad,
dry friction mu = 0.4 rad/s^2, 0.1 deg of noise. Measured: released at 100 deg and recorded
from 0.37 s after the release (mid-swing), the nonlinear fit's omega_n is within 8.3e-6 of
the truth (seeds 4 and 5: 1.0e-5, 4.4e-6; the issue asks 0.5 %; tolerance 3e-5), and its dry
friction within 2.2 % (seeds 4, 5: 4.5 %, 3.3 %; the issue asks 10 %; tolerance 7 %).
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from helpers import to_recording

import pendulab
from pendulab.cli import main
from pendulab.data import load_recording
from pendulab.servo_pendulum.free_response import LINEAR_RANGE, identify_free_response
from pendulab.servo_pendulum.truth import PendulumTruth, free_swing

TRUTH = PendulumTruth(
    natural_frequency=9.4, damping_ratio=0.01, quadratic_drag=0.02, coulomb_friction=0.4
)


def _large_release(angle_deg=100.0, start=0.37, seed=3):
    import pandas as pd

    times = start + np.arange(0.0, 5.0, 0.001)
    theta, _ = free_swing(TRUTH, math.radians(angle_deg), times)
    theta = theta + np.random.default_rng(seed).normal(0.0, math.radians(0.1), theta.size)
    frame = pd.DataFrame({"t": times - start, "theta": theta})
    return frame, to_recording(frame, "large_release.csv", "pendulum")


def test_the_shipped_release_is_in_the_linear_range_and_keeps_the_linear_estimate():
    recording = load_recording(pendulab.data_path("pendulum_free_response.csv"), "pendulum")
    chosen = identify_free_response(recording)
    assert chosen.model == "linear"
    assert chosen.amplitude < LINEAR_RANGE
    assert not any("linear range" in w or "mid-swing" in w for w in chosen.warnings)
    assert chosen.natural_frequency == chosen.linear.fit.natural_frequency


def test_a_large_release_recorded_mid_swing_takes_the_nonlinear_fit():
    _, recording = _large_release()
    chosen = identify_free_response(recording)
    assert chosen.model == "nonlinear"
    assert any("beyond the report's ±30 deg linear range" in w for w in chosen.warnings)
    assert any("mid-swing" in w for w in chosen.warnings)
    assert abs(chosen.natural_frequency / TRUTH.natural_frequency - 1) < 3e-5
    friction = chosen.to_dict()["friction"]
    assert abs(friction["coulomb_friction"] / TRUTH.coulomb_friction - 1) < 0.07


def test_linear_on_request_still_warns_and_estimates_no_dry_friction():
    _, recording = _large_release()
    chosen = identify_free_response(recording, "linear")
    assert chosen.model == "linear" and chosen.swing is None
    assert any("linear range" in w for w in chosen.warnings)
    assert chosen.to_dict()["friction"]["coulomb_friction"] is None


def test_an_unknown_model_is_refused():
    _, recording = _large_release()
    with pytest.raises(ValueError, match="model must be one of auto, linear, nonlinear"):
        identify_free_response(recording, "cubic")


def test_the_cli_reports_the_model_the_friction_and_the_out_of_range_warning(tmp_path, capsys):
    frame, _ = _large_release()
    path = tmp_path / "large_release.csv"
    frame.to_csv(path, index=False)
    assert main(["identify", "pendulum", str(path), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["model"] == "nonlinear" and out["amplitude"] > LINEAR_RANGE
    assert set(out["friction"]) == {
        "viscous_damping_ratio",
        "viscous_damping_ratio_std",
        "quadratic_drag",
        "quadratic_drag_std",
        "coulomb_friction",
        "coulomb_friction_std",
    }
    assert any("linear range" in w for w in out["warnings"])
    assert main(["identify", "pendulum", str(path)]) == 0
    text = capsys.readouterr().out.splitlines()
    assert text[0].startswith("warning: the swing reaches")  # warnings come first
