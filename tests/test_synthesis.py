"""The truth model behind ``data/``: reproducibility, seeds, and the physics it simulates."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import NOISE_SD, pendulum_truth, servo_truth
from pendulab.synthesis import (
    REFERENCE_EXPERIMENTS,
    REFERENCE_LOOP_EXPERIMENTS,
    REFERENCE_TRUTH,
    Experiment,
    ImuTruth,
    PendulumTruth,
    TruthModel,
    simulate_experiment,
    write_reference_data,
)

import pendulab
from pendulab.cli import main


def peaks(t, x):
    """Times and values of the local maxima, refined by a parabola through three samples."""
    i = np.flatnonzero((x[1:-1] > x[:-2]) & (x[1:-1] >= x[2:])) + 1
    a, b, c = x[i - 1], x[i], x[i + 1]
    shift = 0.5 * (a - c) / (a - 2 * b + c)
    dt = t[1] - t[0]
    return t[i] + shift * dt, b - 0.25 * (a - c) * shift


# --------------------------------------------------------------------------- reproducibility
def test_regenerated_reference_data_is_byte_identical(tmp_path, capsys):
    shipped = sorted(pendulab.DATA_DIR.glob("*.csv"))
    assert len(shipped) == len(REFERENCE_EXPERIMENTS) + len(REFERENCE_LOOP_EXPERIMENTS)
    first = write_reference_data(tmp_path / "first")
    assert sorted(p.name for p in first) == [p.name for p in shipped]
    for path in first:
        assert path.read_bytes() == (pendulab.DATA_DIR / path.name).read_bytes(), path.name
    # A second run, through the command line, writes the same bytes again.
    assert main(["synthesize", str(tmp_path / "second")]) == 0
    assert capsys.readouterr().out.count("wrote") == len(shipped)
    for path in first:
        assert (tmp_path / "second" / path.name).read_bytes() == path.read_bytes()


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


# --------------------------------------------------------------------------- physics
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
    truth = TruthModel(imu=ImuTruth(white_noise=0.0, complementary_filter=False))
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


def test_equivalent_damping_ratio_formula():
    p = PendulumTruth(natural_frequency=5.0, damping_ratio=0.01, quadratic_drag=0.3)
    assert p.equivalent_damping_ratio(0.0) == 0.01
    assert p.equivalent_damping_ratio(0.5) == pytest.approx(0.01 + 4 * 0.3 * 0.5 / (3 * np.pi))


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


def test_asymmetric_servo_uses_direction():
    truth = TruthModel(imu=ImuTruth(white_noise=0.0, complementary_filter=False))
    s = truth.servo
    assert s.parameters(+0.1) == (-s.pole_ccw, s.dc_gain_ccw)
    assert s.parameters(-0.1) == (-s.pole_cw, s.dc_gain_cw)


def test_plant_recording_is_at_rest_before_the_delayed_step():
    truth = TruthModel(imu=ImuTruth(white_noise=0.0, complementary_filter=False), plant_gain=-0.7)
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
