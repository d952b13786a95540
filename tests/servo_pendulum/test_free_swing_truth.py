"""The truth's free swing (:func:`pendulab.servo_pendulum.truth.free_swing`) and the free-swing
options of the synthesis: dry friction with stick-slip, an encoder, a release before the recording
starts, releases near the inverted position. Whole file: ~1 s.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from pendulab.sensors import Encoder, Imu
from pendulab.servo_pendulum.experiments import Experiment, simulate_experiment
from pendulab.servo_pendulum.truth import PendulumTruth, TruthModel, dynamics, free_swing

WN = 9.4


def extrema(pendulum, degrees, duration=5.0, dt=1e-5):
    """Angles where the rate changes sign (rad), from a finely sampled swing."""
    t = np.arange(0.0, duration, dt)
    angle, rate = free_swing(pendulum, np.deg2rad(degrees), t)
    turns = np.flatnonzero(np.sign(rate[1:]) * np.sign(rate[:-1]) < 0)
    return np.r_[np.deg2rad(degrees), angle[turns]], angle, rate


@pytest.mark.parametrize("degrees", [20.0, 100.0, 160.0])
def test_dry_friction_loses_mu_times_the_path(degrees):
    # Energy balance of each half swing, exact for dry friction alone:
    # cos A_{k+1} - cos A_k = (mu / omega_n^2) (A_k + A_{k+1}). Measured 1e-9 (the extrema are
    # read off a 10-microsecond grid).
    mu = 0.4
    a = np.abs(extrema(PendulumTruth(WN, 0.0, 0.0, mu), degrees)[0])
    np.testing.assert_allclose(
        np.cos(a[1:]) - np.cos(a[:-1]), mu / WN**2 * (a[:-1] + a[1:]), rtol=0, atol=1e-8
    )


def test_the_swing_sticks_where_gravity_cannot_overcome_dry_friction():
    mu = 2.0
    a, angle, rate = extrema(PendulumTruth(WN, 0.0, 0.0, mu), 20.0)
    stop = np.flatnonzero(rate != 0.0)[-1] + 1
    assert stop < len(rate) - 100_000  # stuck for the last second at least
    assert np.all(angle[stop:] == angle[stop])
    assert WN**2 * abs(np.sin(angle[stop])) <= mu
    assert WN**2 * abs(np.sin(a[-1])) > mu  # the reversal before did not stick


def test_without_dry_friction_it_is_the_smooth_pendulum():
    # free_swing (events, two states) against solve_ivp on dynamics (four states, servo at
    # rest), both DOP853: measured 7e-9 rad over 5 s at 150 degrees (dense-output accuracy).
    pendulum = PendulumTruth(WN, 0.01, 0.02, 0.0)
    t = np.arange(0.0, 5.0, 0.01)
    angle, rate = free_swing(pendulum, np.deg2rad(150.0), t)
    rhs = dynamics(TruthModel(pendulum=pendulum), 15.4, 1.135, 0.0)
    y = solve_ivp(
        rhs,
        (0, t[-1]),
        [np.deg2rad(150.0), 0, 0, 0],
        t_eval=t,
        rtol=1e-11,
        atol=1e-12,
        method="DOP853",
    ).y
    np.testing.assert_allclose(angle, y[0], rtol=0, atol=2e-8)
    np.testing.assert_allclose(rate, y[1], rtol=0, atol=2e-7)


def test_a_late_start_is_the_same_swing_shifted():
    # A recording starting 0.25 s (25 samples) after the release is the release-at-0 recording
    # from its 26th sample, with an ideal sensor and with the rig's (noiseless) IMU filter.
    pendulum = PendulumTruth(WN, 0.01, 0.0, 0.3)
    for imu in (Imu(complementary_filter=False), Imu()):
        truth = TruthModel(pendulum=pendulum, imu=imu, sample_time=0.01)
        full = simulate_experiment(truth, Experiment("a", "pendulum", 6.0, initial_angle=1.0))
        late = simulate_experiment(
            truth, Experiment("b", "pendulum", 5.0, initial_angle=1.0, recording_start=0.25)
        )
        # measured 3e-12 rad
        np.testing.assert_allclose(late["theta"], full["theta"][25:525], atol=1e-10)
        np.testing.assert_allclose(late["t"], full["t"][:500])


def test_an_encoder_reads_the_swing_in_steps_from_its_zero():
    step = np.deg2rad(0.09)
    truth = TruthModel(
        pendulum=PendulumTruth(WN, 0.01, 0.0, 0.3),
        sample_time=1e-3,
        encoder=Encoder(step, zero_angle=-0.05),
    )
    frame = simulate_experiment(
        truth, Experiment("e", "pendulum", 5.0, initial_angle=np.deg2rad(160.0))
    )
    counts = frame["theta"].to_numpy() / step
    np.testing.assert_allclose(counts, np.round(counts), atol=1e-9)
    angle, _ = free_swing(truth.pendulum, np.deg2rad(160.0), frame["t"].to_numpy())
    error = frame["theta"].to_numpy() - (angle + 0.05)
    assert np.all((error <= 1e-12) & (error > -step - 1e-12))
    assert frame["theta"].iloc[0] == pytest.approx(np.deg2rad(160.0) + 0.05, abs=step)


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: free_swing(PendulumTruth(), np.pi, [0.0]), "release angle"),
        (lambda: free_swing(PendulumTruth(), 0.5, [0.1, 0.0]), "non-decreasing"),
        (lambda: free_swing(PendulumTruth(), 0.5, [-0.1]), "non-negative"),
    ],
)
def test_bad_free_swings_raise(call, message):
    with pytest.raises(ValueError, match=message):
        call()


def test_forced_experiments_smooth_the_dry_friction_sign():
    # dynamics() gives dry friction mu tanh(rate / 1e-3): mu (to 1e-12) at 1 rad/s, nothing at
    # rest (where a held servo step must not set the pendulum moving).
    base = TruthModel(pendulum=PendulumTruth(WN, 0.0, 0.0, 0.0))
    dry = TruthModel(pendulum=PendulumTruth(WN, 0.0, 0.0, 0.3))
    for rate, expected in ((1.0, -0.3), (-1.0, 0.3), (0.0, 0.0)):
        state = [0.2, rate, 0.1, 0.5]
        plain = dynamics(base, 15.4, 1.135, 0.3)(0.0, state)[1]
        friction = dynamics(dry, 15.4, 1.135, 0.3)(0.0, state)[1] - plain
        assert friction == pytest.approx(expected, abs=1e-12)


def test_a_negative_recording_start_holds_the_pendulum_before_the_release():
    pendulum = PendulumTruth(6.3, 0.002, 0.0, 0.3)
    truth = TruthModel(pendulum=pendulum, sample_time=1e-3, encoder=Encoder(1e-9))
    held = simulate_experiment(
        truth, Experiment("x", "pendulum", 2.0, initial_angle=0.5, recording_start=-0.5)
    )
    at_release = simulate_experiment(truth, Experiment("x", "pendulum", 1.5, initial_angle=0.5))
    theta = held["theta"].to_numpy()
    assert np.all(np.abs(theta[:501] - 0.5) < 1e-9)  # held until t = 0.5 s, the release
    np.testing.assert_allclose(theta[500:], at_release["theta"].to_numpy(), atol=1e-9)
