"""``python -m pendulab cartpole``: the thesis' disturbance-rejection run from the command line.

Independent routes: the printed poles against ``control.feedback(P_pend,
C).poles()``; the metrics with the time step halved; the nonlinear run
against the linear one.
"""

from __future__ import annotations

import dataclasses
import json
import subprocess
import sys

import control as ct
import numpy as np
import pytest
from helpers import one_line

from pendulab.cartpole.model import THESIS_PARAMETERS, pendulum_tf
from pendulab.cli import main
from pendulab.controllers import PID

THESIS_RL = ["--kp", "150.8", "--ki", "260", "--kd", "21.45"]
METRICS = ("peak", "t_peak", "undershoot", "settling_time", "peak_force", "cart_velocity")


def run_json(capsys, *args):
    code = main(["cartpole", *args, "--json"])
    captured = capsys.readouterr()
    assert code == 0, captured.err
    return json.loads(captured.out)


def _feedback_poles(kp, ki, kd, filter_frequency=None, gravity=9.81):
    """Poles of ct.feedback(P_pend, C), without the integrator's pole at the origin."""
    P = pendulum_tf(dataclasses.replace(THESIS_PARAMETERS, gravity=gravity))
    Tf = 1.0 / filter_frequency if filter_frequency else 0.0
    poles = ct.feedback(P, PID(kp, ki, kd, derivative_filter=Tf).transfer_function()).poles()
    if ki:
        poles = np.delete(poles, np.argmin(np.abs(poles)))  # cancels the plant's zero at 0
    return np.sort_complex(poles)


@pytest.mark.parametrize(
    "gains, extra",
    [
        ((150.8, 260.0, 21.45), []),
        ((100.0, 1.0, 20.0), []),
        ((150.8, 260.0, 21.45), ["--filter", "100"]),
        ((10.0, 0.0, 0.0), []),
        ((150.8, 260.0, 21.45), ["--gravity", "9.8"]),
    ],
)
def test_poles_agree_with_control_feedback(capsys, gains, extra):
    kp, ki, kd = gains
    args = ["--kp", str(kp), "--ki", str(ki), "--kd", str(kd), *extra]
    summary = run_json(capsys, *args)
    printed = np.sort_complex([complex(re, im) for re, im in summary["closed_loop_poles"]])
    filter_frequency = float(extra[1]) if extra[:1] == ["--filter"] else None
    gravity = float(extra[1]) if extra[:1] == ["--gravity"] else 9.81
    expected = _feedback_poles(kp, ki, kd, filter_frequency, gravity)
    # Measured: 1e-13 relative.
    assert printed == pytest.approx(expected, rel=1e-9, abs=1e-12)
    assert summary["stable"] == bool(np.all(expected.real < 0))
    assert summary["gravity"] == gravity


@pytest.mark.parametrize("extra", [[], ["--nonlinear"], ["--filter", "100"]])
def test_metrics_are_stable_to_1_percent_when_the_time_step_is_halved(capsys, extra):
    coarse = run_json(capsys, *THESIS_RL, *extra, "--time-step", "0.001")
    fine = run_json(capsys, *THESIS_RL, *extra, "--time-step", "0.0005")
    assert fine["time_step"] == 0.0005
    for key in METRICS:
        scale = abs(fine[key])
        if key == "cart_velocity":  # ends near 0 (5e-9 m/s linear): compare with a speed scale
            scale = max(scale, 1e-3)
        # Measured: 3e-4 at most (t_peak).
        assert abs(coarse[key] - fine[key]) <= 0.01 * scale, key


def test_nonlinear_run_is_close_to_the_linear_one(capsys):
    linear = run_json(capsys, *THESIS_RL)
    nonlinear = run_json(capsys, *THESIS_RL, "--nonlinear")
    assert nonlinear["nonlinear"] and not linear["nonlinear"]
    assert nonlinear["closed_loop_poles"] == linear["closed_loop_poles"]  # the linearization's
    # Measured: peak 3e-4, settling 3e-5 relative.
    assert nonlinear["peak"] == pytest.approx(linear["peak"], rel=1e-3)
    assert nonlinear["settling_time"] == pytest.approx(linear["settling_time"], rel=1e-3)


def test_the_json_has_the_issues_fields(capsys):
    summary = run_json(capsys, *THESIS_RL)
    for key in ("closed_loop_poles", "stable", "gravity", *METRICS):
        assert key in summary
    assert summary["gains"] == {"kp": 150.8, "ki": 260.0, "kd": 21.45}
    assert summary["filter"] is None and summary["t_final"] == 5.0
    assert summary["peak"] == pytest.approx(0.0403, abs=1e-4)
    assert summary["settling_time"] == pytest.approx(1.575, abs=1e-3)


def test_the_angle_pid_lets_the_cart_drift(capsys):
    summary = run_json(capsys, "--kp", "100", "--ki", "1", "--kd", "20", "--t-final", "10")
    assert summary["stable"]
    assert summary["cart_velocity"] == pytest.approx(-0.105, abs=1e-3)  # Fig. 31's drift


def test_an_unstable_controller_exits_0_with_its_poles(capsys):
    summary = run_json(capsys, "--kp", "10", "--ki", "0", "--kd", "0")
    assert summary["stable"] is False
    assert max(re for re, _ in summary["closed_loop_poles"]) == pytest.approx(0.3098, abs=1e-4)
    assert summary["settling_time"] is None
    exploding = run_json(capsys, "--kp=-1e6", "--ki", "0", "--kd=-1e5")
    assert exploding["stable"] is False and exploding["diverged"] is True


def test_text_output(capsys):
    assert main(["cartpole", *THESIS_RL]) == 0
    out = capsys.readouterr().out
    assert "-90.6044, -3.5387 ± 0.6870j rad/s: stable" in out
    assert "peak angle         0.0403 rad" in out
    assert main(["cartpole", "--kp", "10", "--ki", "0", "--kd", "0"]) == 0
    assert "UNSTABLE" in capsys.readouterr().out


@pytest.mark.parametrize(
    "args, fragment",
    [
        (["--kp", "nan", "--ki", "1", "--kd", "1"], "--kp"),
        (["--kp", "1", "--ki", "inf", "--kd", "1"], "--ki"),
        (["--kp", "abc", "--ki", "1", "--kd", "1"], "not a number"),
        (["--kp", "1", "--ki", "1", "--kd", "1", "--filter", "-5"], "filter N must be positive"),
        (["--kp", "1", "--ki", "1", "--kd", "1", "--filter", "nan"], "--filter"),
        (["--kp", "1", "--ki", "1", "--kd", "1", "--t-final", "0"], "--t-final must be positive"),
        (["--kp", "1", "--ki", "1", "--kd", "1", "--t-final", "-2"], "--t-final"),
        (["--kp", "1", "--ki", "1", "--kd", "1", "--gravity", "0"], "gravity must be positive"),
        (["--kp", "1", "--ki", "1", "--kd", "1", "--time-step", "0.1"], "pulse width"),
    ],
)
def test_bad_input_exits_2_with_one_error_line(capsys, args, fragment):
    assert main(["cartpole", *args]) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    error = captured.err.strip()
    assert one_line(error) and error.startswith("error: cartpole") and fragment in error


def test_missing_gains_are_a_usage_error():
    with pytest.raises(SystemExit) as exit_:
        main(["cartpole", "--kp", "1", "--ki", "1"])
    assert exit_.value.code == 2


def test_subprocess_bad_input_has_no_traceback():
    result = subprocess.run(
        [sys.executable, "-m", "pendulab", "cartpole", "--kp", "1", "--ki", "1", "--kd", "nan"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert result.returncode == 2
    assert "Traceback" not in result.stderr and one_line(result.stderr.strip())


# ------------------------------------------------------------------ fractional orders
THESIS_FOPID = ["--kp", "150", "--ki", "260", "--kd", "21", "--lam", "0.35", "--mu", "1.1"]
FRACTIONAL_METRICS = ("peak", "undershoot", "rise_time", "iae", "ise", "itae", "cart_velocity")


def test_fractional_orders_report_matignon_and_no_poles(capsys):
    result = run_json(capsys, *THESIS_FOPID)
    assert result["closed_loop_poles"] is None
    assert result["stability_method"] == "matignon" and result["stable"] is False
    assert result["orders"] == {"lam": 0.35, "mu": 1.1}
    for key in (*METRICS, "rise_time", "iae", "ise", "itae"):
        assert key in result


def test_fractional_metrics_are_stable_when_the_step_is_halved(capsys):
    # Relative changes from 1 ms to 0.5 ms: peak 3.6e-5, undershoot 1.0e-5, rise time 2.5e-4,
    # IAE 4.5e-6, ISE 1.6e-5, ITAE 1.5e-5, cart velocity 3.5e-7 (peak force 0.9 %: it occurs
    # during the 1 ms pulse). The issue asks for 1 %.
    coarse = run_json(capsys, *THESIS_FOPID)
    fine = run_json(capsys, *THESIS_FOPID, "--time-step", "0.0005")
    for key in FRACTIONAL_METRICS:
        assert fine[key] == pytest.approx(coarse[key], rel=1e-3), key
    assert fine["peak_force"] == pytest.approx(coarse["peak_force"], rel=0.01)


def test_integer_orders_on_the_sampled_controller_agree_with_the_exact_route(capsys):
    # The Grünwald–Letnikov controller at λ = μ = 1 (rectangle rule and backward difference,
    # zero-order hold, 1 ms) against the exact continuous PID: peak 0.041545 vs 0.041002
    # (1.3 %), IAE 0.2 %; the poles are the integer loop's.
    exact = run_json(capsys, *THESIS_FOPID[:6])
    sampled = run_json(capsys, *THESIS_FOPID[:6], "--method", "discrete")
    assert sampled["peak"] == pytest.approx(exact["peak"], rel=0.04)
    assert sampled["iae"] == pytest.approx(exact["iae"], rel=0.006)
    ours = np.sort_complex([complex(*p) for p in sampled["closed_loop_poles"]])
    theirs = np.sort_complex([complex(*p) for p in exact["closed_loop_poles"]])
    assert ours == pytest.approx(theirs, rel=1e-12)


@pytest.mark.parametrize(
    "extra, message",
    [
        (["--lam", "0.5", "--filter", "100"], "--filter applies to the integer PID only"),
        (["--mu", "3"], "mu must be in [0, 2]"),
        (["--lam", "x"], "--lam: 'x' is not a number"),
    ],
)
def test_fractional_bad_input_is_one_line(capsys, extra, message):
    code = main(["cartpole", *THESIS_FOPID[:6], *extra])
    err = capsys.readouterr().err
    assert code == 2 and message in err
    assert one_line(err.strip())
