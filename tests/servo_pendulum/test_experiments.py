"""Experiments on the truth model (:mod:`pendulab.servo_pendulum.experiments`): reproducibility,
seeds, the physics of open-loop recordings, and the closed-loop recordings.
"""

from __future__ import annotations

import numpy as np
import pytest
from helpers import NOISE_SD, pendulum_truth, servo_truth, to_recording, white_noise_imu

import pendulab
from pendulab.cli import main
from pendulab.controllers import PID
from pendulab.sensors import Imu
from pendulab.servo_pendulum.exercise_data import exercise_files
from pendulab.servo_pendulum.experiments import (
    REFERENCE_EXPERIMENTS,
    REFERENCE_LOOP_EXPERIMENTS,
    Experiment,
    LoopExperiment,
    simulate_experiment,
    simulate_loop_experiment,
    write_reference_data,
)
from pendulab.servo_pendulum.models import COMMAND_LIMIT
from pendulab.servo_pendulum.truth import REFERENCE_TRUTH, TruthModel, noiseless

TS = 0.01
KP, KI, KD = -0.4, -5.0, -0.01
LIMIT = COMMAND_LIMIT


def peaks(t, x):
    """Times and values of the local maxima, refined by a parabola through three samples."""
    i = np.flatnonzero((x[1:-1] > x[:-2]) & (x[1:-1] >= x[2:])) + 1
    a, b, c = x[i - 1], x[i], x[i + 1]
    shift = 0.5 * (a - c) / (a - 2 * b + c)
    dt = t[1] - t[0]
    return t[i] + shift * dt, b - 0.25 * (a - c) * shift


def test_regenerated_reference_data_is_byte_identical(tmp_path, capsys):
    shipped = sorted(pendulab.DATA_DIR.glob("*.csv"))
    assert len(shipped) == len(REFERENCE_EXPERIMENTS) + len(REFERENCE_LOOP_EXPERIMENTS)
    first = write_reference_data(tmp_path / "first")
    assert sorted(p.name for p in first) == [p.name for p in shipped]
    for path in first:
        assert path.read_bytes() == (pendulab.DATA_DIR / path.name).read_bytes(), path.name
    # A second run, through the command line, writes the same bytes again, and the exercise
    # recordings (data/exercises) beside them.
    assert main(["synthesize", str(tmp_path / "second")]) == 0
    exercises = sorted((pendulab.DATA_DIR / "exercises").glob("*.csv"))
    assert len(exercises) == len(exercise_files())
    assert capsys.readouterr().out.count("wrote") == len(shipped) + len(exercises)
    for path in first:
        assert (tmp_path / "second" / path.name).read_bytes() == path.read_bytes()
    for path in exercises:
        assert (tmp_path / "second" / "exercises" / path.name).read_bytes() == path.read_bytes()


def test_same_seed_same_recording_different_seed_different_noise():
    truth = pendulum_truth(7.0, 0.02, 0.01, noise=NOISE_SD)
    experiment = Experiment("free", "pendulum", 10.0, initial_angle=0.1)
    a = simulate_experiment(truth, experiment, seed=1)
    b = simulate_experiment(truth, experiment, seed=1)
    c = simulate_experiment(truth, experiment, seed=2)
    assert a.equals(b)
    np.testing.assert_array_equal(a["t"], c["t"])
    difference = a["theta"].to_numpy() - c["theta"].to_numpy()
    assert np.all(difference != 0)
    # Two independent white noises of s.d. sigma differ by s.d. sqrt(2) sigma
    # (1000 samples: the sample s.d. is within ~2.2 % of it, so 10 % is safe).
    assert np.std(difference) == pytest.approx(np.sqrt(2) * NOISE_SD, rel=0.10)
    # The seed defaults to the truth's.
    assert simulate_experiment(truth, experiment).equals(
        simulate_experiment(truth, experiment, seed=truth.seed)
    )


def test_reference_recordings_have_their_own_seeds():
    truth = REFERENCE_TRUTH
    servo = [e for e in REFERENCE_EXPERIMENTS if e.kind == "servo"][:1]
    # The same experiment synthesized with two seeds gives different sensor noise.
    a = simulate_experiment(truth, servo[0], seed=1)
    b = simulate_experiment(truth, servo[0], seed=2)
    assert not a["phi"].equals(b["phi"])
    np.testing.assert_array_equal(a["u"], b["u"])


def test_noiseless_linear_free_response_frequency_and_decay():
    # Tiny angle: the sin(theta) frequency shift theta0^2/16 ~ 6e-8 is negligible even over 12 s.
    wn, zeta, angle = 6.0, 0.02, 1e-3
    truth = pendulum_truth(wn, zeta, 0.01, noise=0.0)
    frame = simulate_experiment(truth, Experiment("free", "pendulum", 12.0, initial_angle=angle))
    t, theta = frame["t"].to_numpy(), frame["theta"].to_numpy()
    assert theta[0] == pytest.approx(angle, rel=1e-9)
    times, values = peaks(t, theta)
    assert len(times) >= 8
    wd = wn * np.sqrt(1 - zeta**2)
    periods = np.diff(times[:8])
    np.testing.assert_allclose(periods, 2 * np.pi / wd, rtol=2e-4)
    # Peaks one period apart shrink by exp(-2 pi zeta / sqrt(1 - zeta^2)).
    np.testing.assert_allclose(
        values[1:8] / values[:7], np.exp(-2 * np.pi * zeta / np.sqrt(1 - zeta**2)), rtol=1e-3
    )
    # Analytic linear free response from theta(0) = angle, theta_dot(0) = 0.
    sigma = zeta * wn
    expected = angle * np.exp(-sigma * t) * (np.cos(wd * t) + sigma / wd * np.sin(wd * t))
    np.testing.assert_allclose(theta, expected, atol=1e-5 * angle)


def test_reference_pendulum_decays_with_amplitude_dependent_damping():
    truth = TruthModel(imu=white_noise_imu(0.0))
    frame = simulate_experiment(
        truth, Experiment("free", "pendulum", 30.0, initial_angle=np.deg2rad(20.0))
    )
    times, values = peaks(frame["t"].to_numpy(), frame["theta"].to_numpy())
    assert np.all(np.diff(values) < 0)  # it decays
    assert values[-1] < 0.1 * values[0]
    # Early period near 2 pi / omega_n; larger swings are slower (sin nonlinearity).
    period = np.diff(times)
    assert period[0] == pytest.approx(2 * np.pi / truth.pendulum.natural_frequency, rel=0.01)
    assert period[0] > period[-1]
    # Damping per cycle follows the documented equivalent ratio zeta + 4 c A / (3 pi).
    measured = np.log(values[:-1] / values[1:]) / (2 * np.pi)
    amplitude = np.sqrt(values[:-1] * values[1:])
    expected = truth.pendulum.damping_ratio + 4 * truth.pendulum.quadratic_drag * amplitude / (
        3 * np.pi
    )
    np.testing.assert_allclose(measured, expected, rtol=0.05)
    assert measured[0] > 1.5 * measured[-1]


@pytest.mark.parametrize("command", [0.4, -0.25])
def test_noiseless_servo_step_is_critically_damped_with_delay(command):
    pole, dc, delay, ts = -11.0, 1.07, 0.0234, 0.01
    truth = servo_truth(pole, dc, ts, noise=0.0)
    frame = simulate_experiment(truth, Experiment("s", "servo", 3.0, command=command, delay=delay))
    t = frame["t"].to_numpy()
    np.testing.assert_array_equal(frame["u"], np.where(np.arange(len(t)) >= 100, command, 0.0))
    elapsed = np.clip(t - 1.0 - delay, 0.0, None)
    w = -pole
    expected = command * dc * (1 - (1 + w * elapsed) * np.exp(-w * elapsed))
    np.testing.assert_allclose(frame["phi"], expected, atol=1e-8)


def test_plant_recording_is_at_rest_before_the_delayed_step():
    truth = TruthModel(imu=white_noise_imu(0.0), plant_gain=-0.7)
    frame = simulate_experiment(truth, Experiment("p", "plant", 3.0, command=0.1, delay=0.05))
    assert list(frame.columns) == ["t", "u", "theta"]
    theta = frame["theta"].to_numpy()
    onset = int(np.ceil((1.0 + 0.05) / truth.sample_time))
    np.testing.assert_array_equal(theta[:onset], 0.0)
    # The arm accelerates towards +phi first, so theta first moves with the sign of K u (< 0).
    moved = np.flatnonzero(np.abs(theta) > 1e-6)[0]
    assert theta[moved] < 0


def test_unknown_experiment_kind():
    with pytest.raises(ValueError, match="kind"):
        simulate_experiment(REFERENCE_TRUTH, Experiment("x", "cart", 1.0))


# --------------------------------------------------------------------------- closed-loop
# recordings
QUIET = TruthModel(imu=Imu())  # the complementary filter without noise


SHORT = dict(duration=1.5, kick_time=0.5, kick_rate=1.0)


def test_loop_experiment_is_a_valid_loop_recording():
    experiment = LoopExperiment("short", PID(kp=KP), "backward_diff", **SHORT)
    frame = simulate_loop_experiment(REFERENCE_TRUTH, experiment, seed=3)
    assert list(frame.columns) == ["t", "r", "u", "theta"]
    recording = to_recording(frame, "loop", "loop")
    assert recording.kind == "loop"
    assert len(recording) == 150
    assert recording.sample_time == pytest.approx(TS, rel=1e-9)
    np.testing.assert_array_equal(recording["r"], 0.0)
    # Seeded: the same seed gives the same recording, another seed other noise.
    assert frame.equals(simulate_loop_experiment(REFERENCE_TRUTH, experiment, seed=3))
    assert not frame["theta"].equals(
        simulate_loop_experiment(REFERENCE_TRUTH, experiment, seed=4)["theta"]
    )


def test_loop_experiment_command_stays_within_the_servo_range():
    # A reference the pendulum cannot hold (its angle has no DC gain): the PI winds into
    # saturation.
    experiment = LoopExperiment(
        "windup", PID(kp=KP, ki=KI, output_limit=LIMIT), "tustin", reference=0.3, **SHORT
    )
    frame = simulate_loop_experiment(REFERENCE_TRUTH, experiment, seed=1)
    u = frame["u"].to_numpy()
    assert np.max(np.abs(u)) <= LIMIT
    assert np.sum(np.abs(u) == LIMIT) > 20
    np.testing.assert_array_equal(frame["r"], 0.3)


def test_nothing_happens_before_the_kick_without_noise():
    experiment = LoopExperiment("quiet", PID(kp=KP), "backward_diff", delay=0.06, **SHORT)
    frame = simulate_loop_experiment(QUIET, experiment)
    theta, u = frame["theta"].to_numpy(), frame["u"].to_numpy()
    np.testing.assert_array_equal(theta[:50], 0.0)
    np.testing.assert_array_equal(u[:50], 0.0)
    # At the tap the accelerometer still reads 0 and the gyro 1 rad/s: the filter gives a Ts * 1 =
    # 0.0098 rad,
    # and the controller logs kp (0 - 0.0098) = 0.00392 rad at once (before the dead time).
    assert theta[50] == pytest.approx(0.98 * 1.0 * TS, rel=1e-12)
    assert u[50] == pytest.approx(-KP * 0.98 * TS, rel=1e-12)


def test_before_the_kick_only_noise():
    experiment = LoopExperiment("noisy", PID(kp=KP), "backward_diff", **SHORT)
    frame = simulate_loop_experiment(REFERENCE_TRUTH, experiment, seed=2)
    theta, u = frame["theta"].to_numpy(), frame["u"].to_numpy()
    # Filtered accelerometer noise: s.d. 0.004 sqrt((1 - a)/(1 + a)) = 4.0e-4 rad; 5 s.d. = 2e-3.
    assert np.max(np.abs(theta[:50])) < 2e-3
    assert np.max(np.abs(u[:50])) < abs(KP) * 2e-3 + 1e-12
    assert np.std(theta[:50]) > 0  # but it is noisy
    assert np.max(np.abs(theta[50:])) > 0.05  # the tap is 25 times larger


@pytest.mark.parametrize("delay, last_equal", [(0.06, 56), (0.055, 55), (0.0, 50)])
def test_loop_experiment_dead_time_is_exact(delay, last_equal):
    # The command logged at the tap (sample 50) reaches the servo `delay` later. Until the sample
    # after that, the pendulum swings exactly as with no controller at all (kp = 0: every command
    # is 0).
    controlled = LoopExperiment("controlled", PID(kp=KP), "backward_diff", delay=delay, **SHORT)
    free = LoopExperiment("free", PID(kp=0.0), "backward_diff", delay=delay, **SHORT)
    theta = simulate_loop_experiment(QUIET, controlled)["theta"].to_numpy()
    theta_free = simulate_loop_experiment(QUIET, free)["theta"].to_numpy()
    np.testing.assert_array_equal(theta[: last_equal + 1], theta_free[: last_equal + 1])
    assert theta[last_equal + 1] != theta_free[last_equal + 1]


def test_loop_experiment_fractional_dead_time_is_not_rounded():
    # With 0.055 s the tap's command acts for the last half of the interval before sample 56, with
    # 0.05 s for all of it. The servo's acceleration jumps with the command, so the pendulum's rate
    # deviates like t (1 - x/2 + ...) with x = omega t (omega = 15.4 rad/s for a positive move),
    # and the
    # IMU angle, a Ts rate + (1 - a) theta, by the same ratio to O(x^2, 1 - a):
    # (1/2 - x/4)/(1 - x) = 0.546 at x = omega Ts.
    free = simulate_loop_experiment(
        QUIET, LoopExperiment("free", PID(kp=0.0), "backward_diff", **SHORT)
    )
    deviation = {}
    for delay in (0.05, 0.055):
        experiment = LoopExperiment("tap", PID(kp=KP), "backward_diff", delay=delay, **SHORT)
        deviation[delay] = (
            simulate_loop_experiment(QUIET, experiment)["theta"] - free["theta"]
        ).to_numpy()
    x = 15.4 * TS
    assert deviation[0.055][56] / deviation[0.05][56] == pytest.approx(
        (0.5 - x / 4) / (1 - x), abs=0.02
    )


@pytest.mark.parametrize(
    "pid, method, delay",
    [
        (PID(kp=KP, output_limit=LIMIT), "backward_diff", 0.055),
        (PID(kp=KP, kd=KD, output_limit=LIMIT), "backward_diff", 0.06),
    ],
    ids=["P", "PD"],
)
def test_noiseless_loop_experiment_is_controlled(pid, method, delay):
    """With ideal sensors the controller still sees the angle: the loop is closed.

    Regression test for the closed-loop synthesis fix: the controller used to be fed the
    complementary filter's state, which an unfiltered (ideal) IMU never updates, so with
    ``noiseless(REFERENCE_TRUTH)`` every command was 0 and the tap swung freely. Run against the
    pre-restructure package (``pendulab.synthesis`` at commit 2755745) the same check fails:
    max |u| = 0 and theta equals the uncontrolled run exactly.
    """
    truth = noiseless(REFERENCE_TRUTH)
    controlled = simulate_loop_experiment(
        truth, LoopExperiment("on", pid, method, delay=delay, duration=6.0)
    )
    free = simulate_loop_experiment(
        truth, LoopExperiment("off", PID(kp=0.0), method, delay=delay, duration=6.0)
    )
    t = controlled["t"].to_numpy()
    theta, theta_free = controlled["theta"].to_numpy(), free["theta"].to_numpy()
    u = controlled["u"].to_numpy()
    np.testing.assert_array_equal(theta[:100], 0.0)  # ideal sensor, at rest before the tap at 1 s
    assert np.max(np.abs(u)) > 0.01  # measured 0.045 rad (old code: 0)
    assert np.max(np.abs(theta - theta_free)) > 0.05  # measured 0.093 rad (old code: 0)
    # The tap decays: the peak over 4-6 s is 1.2 % (P) / 1.9 % (PD) of the peak over 1-2 s, against
    # 69 % for the free pendulum.
    early, late = (t >= 1.0) & (t < 2.0), t >= 4.0
    decay = np.max(np.abs(theta[late])) / np.max(np.abs(theta[early]))
    free_decay = np.max(np.abs(theta_free[late])) / np.max(np.abs(theta_free[early]))
    assert free_decay > 0.5
    assert decay < 0.1 * free_decay


def test_reference_loop_experiments_respect_the_servo_range():
    for experiment in REFERENCE_LOOP_EXPERIMENTS:
        assert experiment.controller.output_limit == LIMIT
