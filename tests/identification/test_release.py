"""A recording that starts with the pendulum held still (:mod:`pendulab.identification.release`)
and the free-swing fit that leaves those samples out.

The records are the encoder bench of :mod:`pendulab.servo_pendulum.large_swings` (omega_n =
10.9 rad/s, viscous zeta = 0.004, dry mu = 0.35 rad/s^2, 0.09-degree steps, 1 kHz) and an
idealized IMU (0.1 degree of white noise) on a viscous pendulum, recorded from ``hold`` s before
the release. The departure time of the module docstring, ``t_b = sqrt(2 b / (omega_n^2 sin A))``
(``b`` = 1.5 encoder steps or 5 noise levels), is computed from the truth. Measured: the trimmed
start falls 0.3-0.6 ``t_b`` after the release (4-14 ms); a start in motion or at an extremum is
never taken for a hold. Whole file: ~1.5 s.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from helpers import NOISE_SD, pendulum_truth

from pendulab.identification.free_swing import fit_free_swing
from pendulab.identification.friction_law import measure_half_cycles
from pendulab.identification.release import held_samples
from pendulab.servo_pendulum.experiments import Experiment, simulate_experiment
from pendulab.servo_pendulum.large_swings import BENCH_TRUTH, bench_recording
from pendulab.servo_pendulum.models import pendulum_period_ratio

WN = BENCH_TRUTH.pendulum.natural_frequency
STEP = BENCH_TRUTH.encoder.resolution


def held(t, theta):
    return held_samples(t, theta, measure_half_cycles(t, theta))


def departure_time(release, band):
    """``t_b`` of the module docstring, from the truth (s)."""
    return float(np.sqrt(2.0 * band / (WN**2 * abs(np.sin(release)))))


def bench(degrees, start, duration=5.0):
    recording = bench_recording(
        np.deg2rad(degrees), recording_start=start, duration=duration + max(0.0, -start)
    )
    return recording.t, recording["theta"]


# ------------------------------------------------------------------ records that were not held
@pytest.mark.parametrize("degrees", [15.0, 60.0, 130.0])
def test_a_record_starting_in_motion_or_at_an_extremum_is_not_held(degrees):
    half_period = np.pi / WN * pendulum_period_ratio(np.deg2rad(degrees))
    # Mid-swing (the bench's 0.37 s after the release), at the release, and half a period
    # after it (the first extremum, to within the dry friction's shift).
    for start in (0.37, 0.0, half_period):
        assert held(*bench(degrees, start)) == 0


def test_a_noisy_record_starting_in_motion_is_not_held():
    truth = pendulum_truth(10.9, 0.005, 1e-3, seed=3)
    experiment = Experiment(
        "m", "pendulum", 5.0, initial_angle=np.deg2rad(20.0), recording_start=0.2
    )
    frame = simulate_experiment(truth, experiment)
    assert held(frame["t"].to_numpy(), frame["theta"].to_numpy()) == 0


# ------------------------------------------------------------------ held records
@pytest.mark.parametrize("degrees", [15.0, 60.0, 130.0])
@pytest.mark.parametrize("hold", [0.5, 1.5])
def test_an_encoder_record_held_before_the_release(degrees, hold):
    # Measured: the trimmed start 7.0 ms (15 deg) and 4.0 ms (60, 130 deg) after the release,
    # where t_b = 12.4, 6.8 and 7.2 ms; the rule puts it within [release, release + t_b].
    t, theta = bench(degrees, -hold)
    n = held(t, theta)
    assert n > 0
    after = t[n] - hold
    assert 0.0 <= after <= departure_time(np.deg2rad(degrees), 1.5 * STEP)


@pytest.mark.parametrize("degrees", [15.0, 60.0])
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_a_noisy_record_held_before_the_release(degrees, seed):
    # 0.1 degree of white noise, held 1 s: measured 8-14 ms after the release at 15 deg
    # (t_b = 24 ms) and 4-9 ms at 60 deg (t_b = 13 ms), over seeds 0-2.
    truth = pendulum_truth(10.9, 0.005, 1e-3, seed=seed)
    experiment = Experiment(
        "h", "pendulum", 6.0, initial_angle=np.deg2rad(degrees), recording_start=-1.0
    )
    frame = simulate_experiment(truth, experiment)
    t = frame["t"].to_numpy()
    n = held(t, frame["theta"].to_numpy())
    assert n > 0
    assert 0.0 <= t[n] - 1.0 <= departure_time(np.deg2rad(degrees), 5.0 * NOISE_SD)


def test_input_without_a_pull_to_tell_a_hold_by_is_not_held():
    t, theta = bench(60.0, -1.0)
    cycles = measure_half_cycles(t, theta)
    assert held_samples(t, theta, cycles) > 0  # the real record is held...
    # ...but a constant record never leaves the band, and without a pull (omega_n unknown or
    # zero, or the start at the rest angle) a hold cannot be told from a slow start.
    assert held_samples(t, np.full(len(t), 0.3), cycles) == 0
    for bad in (
        replace(cycles, natural_frequency=float("nan")),
        replace(cycles, natural_frequency=0.0),
        replace(cycles, offset=float(np.median(theta[:5]))),
    ):
        assert held_samples(t, theta, bad) == 0


# ------------------------------------------------------------------ the free-swing fit
@pytest.fixture(scope="module")
def unheld_fits():
    return {degrees: fit_free_swing(*bench(degrees, 0.0)) for degrees in (15.0, 60.0)}


@pytest.mark.parametrize("degrees", [15.0, 60.0])
@pytest.mark.parametrize("hold", [0.5, 1.5])
def test_fit_free_swing_leaves_a_hold_out(degrees, hold, unheld_fits):
    # Measured omega_n within 1.1e-6 (15 deg) and 2.0e-7 (60 deg) of the truth on the held
    # records (4.1e-6 and 1.7e-6 recorded from the release); ``held`` 7.0 ms and 4.0 ms more
    # than the hold (the trim falls just after the release). Tolerances 3x.
    fit = fit_free_swing(*bench(degrees, -hold))
    assert fit.natural_frequency == pytest.approx(WN, rel=3.5e-6)
    assert 0.0 <= fit.held - hold <= 0.021
    assert fit.friction_law == unheld_fits[degrees].friction_law == "mixed"
    assert unheld_fits[degrees].held == 0.0


def test_fit_free_swing_of_a_record_starting_mid_swing_holds_nothing():
    fit = fit_free_swing(*bench(60.0, 0.37))
    assert fit.held == 0.0
