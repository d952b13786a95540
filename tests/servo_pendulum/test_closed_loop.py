"""The report's closed-loop studies (``servo_pendulum.closed_loop``), checked by other routes."""

from __future__ import annotations

import control as ct
import numpy as np
import pytest

import pendulab
from pendulab import controllers, data, sensors, simulation
from pendulab.published import lab_report_transfer_function
from pendulab.servo_pendulum import COMMAND_LIMIT, closed_loop

TS = 0.01
KP, KI, KD = -0.4, -5.0, -0.01


@pytest.fixture(scope="module")
def plant():
    return closed_loop.report_plant()


def test_report_plant_is_the_printed_transfer_function(plant):
    # Built from the printed a0, a1, gamma, p and numerator through full_plant_ss; the
    # printed G is built from the same numbers as a polynomial ratio. Their frequency responses
    # agree to 1.8e-12 relative (measured, at 0.1 rad/s, where |G| is only 1.7e-4).
    w = np.logspace(-1, 2, 13)
    ours = plant(1j * w)
    printed = lab_report_transfer_function()(1j * w)
    assert np.max(np.abs(ours - printed) / np.abs(printed)) < 6e-12


@pytest.mark.parametrize(
    ("dead_time", "samples"), [(0.0, 0), (0.05, 5), (0.055, 6), (0.0549, 5), (0.06, 6)]
)
def test_nearest_samples_rounds_halves_up(dead_time, samples):
    assert closed_loop.nearest_samples(dead_time, TS) == samples


@pytest.mark.parametrize(("dead_time", "ts"), [(-0.01, TS), (np.nan, TS), (0.05, 0.0)])
def test_nearest_samples_refuses_bad_times(dead_time, ts):
    with pytest.raises(ValueError, match="must be"):
        closed_loop.nearest_samples(dead_time, ts)


def test_recorded_dead_times_name_the_shipped_loop_recordings():
    stems = {p.stem for p in pendulab.DATA_DIR.glob("loop_*.csv")}
    delays = closed_loop.recorded_dead_times()
    assert set(delays) == stems
    assert all(0.0 < d < 0.1 for d in delays.values())


def test_compare_tap_recovers_a_known_strength(plant):
    # A recording made by the same sampled loop with a tap of 0.7 rad/s: the least-squares
    # strength is 0.7 to 1e-12 (measured 2e-16) and the error of the same plant is zero.
    pid = controllers.PID(kp=KP, output_limit=COMMAND_LIMIT)
    _, unit = simulation.simulate_tap(
        plant, pid.implementation(TS, "backward_diff"), 5.0, 1.0, dead_time_samples=6
    )
    theta = 0.7 * unit.outputs[0]
    recording = data.Recording.from_arrays(
        "synthetic tap", "loop", t=unit.time, r=0 * theta, theta=theta, u=0.7 * unit.inputs[0]
    )
    other = ct.ss(plant.A, 1.1 * plant.B, plant.C, plant.D)
    tap = closed_loop.compare_tap(
        recording, {"same": plant, "10 % more gain": other}, pid, "backward_diff", TS, 6
    )
    assert tap.strength == pytest.approx(0.7, rel=1e-12)
    assert tap.errors["same"] < 1e-10
    assert tap.errors["10 % more gain"] > 1.0
    assert tap.dead_time_samples == 6


def test_continuous_tap_approaches_a_fast_sampled_loop(plant):
    # P control, no delay: the continuous loop and the sampled one at Ts = 1 ms differ by the
    # sampling (the ZOH's half-sample lag); measured 0.17 % of the peak, so the bound is 0.5 %.
    pid = controllers.PID(kp=KP)
    fast = 0.001
    _, sampled = simulation.simulate_tap(
        plant, pid.implementation(fast, "backward_diff"), 3.0, 1.0
    )
    continuous = closed_loop.continuous_tap(plant, pid, sampled.time, 1.0, 1.0, 0.0)
    assert np.all(continuous[sampled.time < 1.0 - 1e-9] == 0.0)
    peak = np.max(np.abs(sampled.outputs[0]))
    assert np.max(np.abs(continuous - sampled.outputs[0])) < 0.005 * peak


def test_reference_step_ramps_the_command_at_ki_r(plant):
    # S_u = C/(1 + CG) has a pole at the origin with residue ki (the plant's zeros at the
    # origin make CG vanish there), so u ramps at ki r. Measured: 8.2e-5 relative.
    reference = np.deg2rad(5.0)
    pid = controllers.PID(kp=KP, ki=KI, output_limit=COMMAND_LIMIT)
    step = closed_loop.reference_step(plant, pid, TS, 6, reference)
    assert step.command_slope == pytest.approx(KI * reference, rel=2.5e-4)
    assert np.max(np.abs(step.limited.inputs[0])) == pytest.approx(COMMAND_LIMIT, abs=1e-12)
    assert np.max(np.abs(step.unlimited.inputs[0])) > 2 * COMMAND_LIMIT
    # It saturates when the ramp reaches the limit: t = limit / |ki r| (the early transient
    # adds a little; measured 2.46 s against 2.40 s, 2.5 %).
    assert step.saturation_time == pytest.approx(COMMAND_LIMIT / abs(KI * reference), rel=0.075)


def test_reference_step_needs_a_limited_controller(plant):
    with pytest.raises(ValueError, match="limited"):
        closed_loop.reference_step(plant, controllers.PID(kp=KP, ki=KI), TS, 6, 0.1)


def test_gyro_bias_offset_is_the_filters_steady_error(plant):
    # The IMU's complementary filter on a pendulum at rest with a biased gyro, no noise,
    # settles at a b Ts / (1 - a): measured equal to 4e-15 relative after 20 s.
    bias = 0.02
    imu = sensors.Imu(gyro_bias=bias, gyro_noise=0.0, accelerometer_noise=0.0)
    n = 2000
    estimate = imu.measure(np.zeros(n), np.zeros(n), TS, rng=np.random.default_rng(0))
    drift = closed_loop.gyro_bias_drift(
        plant, controllers.PID(kp=KP, ki=KI, output_limit=COMMAND_LIMIT), TS, 6, bias, 100, 5.0
    )
    assert drift.angle_offset == pytest.approx(estimate[-1], rel=1.5e-14)
    assert set(drift.responses) == {0, 100}


def test_recording_pole_table_agrees_at_whole_samples(plant):
    # At a whole number of samples the fractional-delay model and the integer shift are the
    # same loop: measured identical |z| (difference 0.0).
    C = controllers.PID(kp=KP, kd=KD).discretize(TS, "tustin")
    table = closed_loop.recording_pole_table(plant, {"five": (C, 0.05), "between": (C, 0.054)})
    five = table.loc["five"]
    assert five["simulated with (samples)"] == 5
    assert five["largest |z|, exact dead time"] == pytest.approx(
        five["largest |z|, rounded"], abs=1e-9
    )
    between = table.loc["between"]
    assert between["largest |z|, exact dead time"] != pytest.approx(
        between["largest |z|, rounded"], abs=1e-4
    )


def test_command_noise_matches_the_h2_norm(plant):
    # White noise n on the measurement: u = -C/(1 + C G z^-n) n, so std(u) = sigma ||T_nu||_2.
    # The H2 norm comes from the impulse response of the discrete loop built by python-control
    # (its discrete impulse has area 1, height 1/Ts); the simulation's sample std over 20 s
    # (2000 samples) differs from it by 0.64 % (measured); bound 2 %.
    pid = controllers.PID(kp=KP, kd=KD)
    sigma = np.deg2rad(0.1)
    C = pid.discretize(TS, "backward_diff")
    delay = ct.tf([1.0], [1.0] + [0.0] * 6, TS)
    Gd = ct.sample_system(ct.ss(plant), TS, method="zoh")
    T_nu = ct.feedback(C, Gd * delay)
    h = ct.impulse_response(T_nu, np.arange(0, 30.0, TS)).outputs
    expected = sigma * np.sqrt(np.sum((TS * np.asarray(h)) ** 2))
    measured = closed_loop.command_noise(plant, pid, TS, 6, sigma)
    assert measured == pytest.approx(expected, rel=0.02)


def test_derivative_filter_trades_noise_for_phase(plant):
    pid = controllers.PID(kp=KP, kd=KD, output_limit=COMMAND_LIMIT)
    table = closed_loop.derivative_filter_study(
        plant, lab_report_transfer_function(), pid, [0.0, 0.005, 0.02], TS, 6, 0.065, 0.001
    )
    noise = table["u noise std (°)"].to_numpy()
    # A slower filter passes less measurement noise, and costs phase at the upper crossover.
    assert np.all(np.diff(noise) < 0)
    assert np.all(np.diff(table["upper phase margin (°)"].to_numpy()) < 0)
    unfiltered = np.rad2deg(closed_loop.command_noise(plant, pid, TS, 6, 0.001))
    assert noise[0] == pytest.approx(unfiltered, rel=1e-12)


def test_difference_equation_table_lists_each_design_once_per_method(plant):
    designs = {
        "P": controllers.PID(kp=KP),
        "PI": controllers.PID(kp=KP, ki=KI),
        "PD": controllers.PID(kp=KP, kd=KD),
    }
    table = closed_loop.difference_equation_table(designs, plant, TS, 6)
    counts = table["controller"].value_counts()
    # P is the same by every method; the unfiltered PD has no ZOH form.
    assert counts.to_dict() == {"PI": 3, "PD": 2, "P": 1}
    tustin_pi = table[(table.controller == "PI") & (table.discretization == "Tustin")]
    # Tustin PI at 0.01 s: (-0.425 z + 0.375)/(z - 1), from kp + ki Ts/2 (z + 1)/(z - 1).
    equation = tustin_pi["difference equation"].iloc[0]
    assert "0.425" in equation and "0.375" in equation
