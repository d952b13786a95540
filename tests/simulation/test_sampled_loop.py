"""A continuous plant under a sampled controller (:mod:`pendulab.simulation.sampled_loop`).

The simulator is compared with :func:`control.forced_response` of the discrete loop where the
two must coincide, with the exact (ZOH) step response where the loop is open, and with values
worked out by hand: the first sample after a tap, and the complementary filter's offset from a
gyro bias.
"""

from __future__ import annotations

import control as ct
import numpy as np
import pytest

from pendulab.controllers import METHODS, PID
from pendulab.delay import delayed_step_response
from pendulab.published import get, lab_report_state_space, lab_report_transfer_function
from pendulab.sensors import Imu
from pendulab.servo_pendulum.models import COMMAND_LIMIT, full_plant_ss
from pendulab.simulation import discrete_loop, simulate_sampled_loop, simulate_tap

TS = 0.01
KP, KI, KD = -0.4, -5.0, -0.01
LIMIT = COMMAND_LIMIT
G = lab_report_transfer_function()
PLANT = ct.ss(G)


def step(n, at, amplitude):
    return np.where(np.arange(n) >= at, amplitude, 0.0)


def outputs(result):
    theta, measured = np.asarray(result.outputs, float)
    return theta, measured


def applied_command(result):
    return np.asarray(result.inputs, float)[0]


LINEAR = [
    PID(kp=KP, output_limit=None),
    PID(kp=KP, ki=KI, output_limit=None),
    PID(kp=KP, kd=KD, derivative_filter=0.01, output_limit=None),
]


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("pid", LINEAR, ids=lambda p: p.name)
@pytest.mark.parametrize("dead_time", [0, 6])
def test_simulation_equals_forced_response_of_the_discrete_loop(pid, method, dead_time):
    n = 301
    reference = step(n, 50, 0.1)
    result = simulate_sampled_loop(
        PLANT,
        pid.implementation(TS, method),
        (n - 1) * TS,
        reference=reference,
        dead_time_samples=dead_time,
    )
    theta, measured = outputs(result)
    np.testing.assert_allclose(result.time, np.arange(n) * TS, rtol=0, atol=1e-12)
    loop = discrete_loop(PLANT, pid.discretize(TS, method), dead_time)
    expected = np.asarray(
        ct.forced_response(loop, T=result.time, U=reference).outputs, float
    ).ravel()
    peak = np.max(np.abs(expected))
    assert peak > 0.01  # the step does move the pendulum
    np.testing.assert_allclose(theta, expected, rtol=0, atol=1e-9 * peak)
    np.testing.assert_array_equal(measured, theta)  # no noise, no IMU
    np.testing.assert_array_equal(np.asarray(result.inputs)[1], reference)


def test_output_limit_bounds_the_applied_command():
    n = 401
    result = simulate_sampled_loop(
        PLANT,
        PID(kp=KP, ki=KI, output_limit=LIMIT).implementation(TS, "tustin"),
        (n - 1) * TS,
        reference=step(n, 20, 0.5),
    )
    u = applied_command(result)
    assert np.max(np.abs(u)) <= LIMIT
    assert np.sum(np.abs(u) == LIMIT) > 100  # the integrator drives it into saturation


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("n_delay", [1, 3, 6])
def test_open_loop_dead_time_shifts_by_whole_samples(method, n_delay):
    n = 301
    reference = step(n, 50, 0.2)
    controller = PID(kp=KP, ki=KI, kd=KD, derivative_filter=0.01).implementation(TS, method)
    base = simulate_sampled_loop(
        PLANT, controller, (n - 1) * TS, reference=reference, feedback=False
    )
    late = simulate_sampled_loop(
        PLANT,
        controller,
        (n - 1) * TS,
        reference=reference,
        feedback=False,
        dead_time_samples=n_delay,
    )
    theta0, theta = outputs(base)[0], outputs(late)[0]
    assert np.max(np.abs(theta0)) > 0.05
    np.testing.assert_allclose(theta[n_delay:], theta0[:-n_delay], rtol=0, atol=1e-15)
    np.testing.assert_array_equal(
        theta[: 51 + n_delay], 0.0
    )  # command at sample 50, applied n later
    assert theta[52 + n_delay] != 0.0
    np.testing.assert_array_equal(
        applied_command(late)[n_delay:], applied_command(base)[:-n_delay]
    )
    np.testing.assert_array_equal(applied_command(late)[: 50 + n_delay], 0.0)


@pytest.mark.parametrize("n_delay", [0, 4])
def test_open_loop_p_is_the_exact_delayed_step_response(n_delay):
    # u = kp r, a step of kp * 0.2 at 0.5 s reaching the plant n samples later; a ZOH step is
    # exact.
    n = 301
    result = simulate_sampled_loop(
        PLANT,
        PID(kp=KP).implementation(TS, "backward_diff"),
        (n - 1) * TS,
        reference=step(n, 50, 0.2),
        feedback=False,
        dead_time_samples=n_delay,
    )
    expected = delayed_step_response(
        G, result.time, step_time=0.5, amplitude=KP * 0.2, delay=n_delay * TS
    )
    np.testing.assert_allclose(
        outputs(result)[0], expected, rtol=0, atol=1e-9 * np.max(np.abs(expected))
    )


def test_dead_time_must_be_non_negative():
    with pytest.raises(ValueError, match="dead_time_samples"):
        simulate_sampled_loop(PLANT, PID(kp=KP).implementation(TS), 1.0, dead_time_samples=-1)
    with pytest.raises(ValueError, match="continuous"):
        simulate_sampled_loop(ct.sample_system(PLANT, TS), PID(kp=KP).implementation(TS), 1.0)


STATE_SPACE = lab_report_state_space()  # states theta, theta_dot, phi, phi_dot


@pytest.mark.parametrize(
    "pid, method",
    [
        (PID(kp=KP), "backward_diff"),
        (PID(kp=KP, kd=KD), "backward_diff"),
        (PID(kp=KP, ki=KI), "tustin"),
    ],
    ids=["P", "PD", "PI"],
)
def test_kick_starts_the_response_at_the_kick_time(pid, method):
    kick = np.array([0.0, 1.0, 0.0, 0.0])  # 1 rad/s of pendulum angular velocity
    result = simulate_sampled_loop(
        STATE_SPACE, pid.implementation(TS, method), 3.0, kick_time=0.5, kick_state=kick
    )
    theta = outputs(result)[0]
    np.testing.assert_array_equal(theta[:51], 0.0)  # the angle is continuous: still 0 at the tap
    np.testing.assert_array_equal(np.asarray(result.states)[:, :50], 0.0)
    np.testing.assert_array_equal(np.asarray(result.states)[:, 50], kick)
    np.testing.assert_array_equal(applied_command(result)[:51], 0.0)
    # One sample later the pendulum has swung freely (the command at the tap is kp * 0 = 0):
    # theta'' = A21 theta + A22 theta', so theta(Ts) = exp(-sigma Ts) sin(wd Ts)/wd per rad/s.
    A = np.asarray(STATE_SPACE.A)
    sigma = -A[1, 1] / 2
    wd = np.sqrt(-A[1, 0] - sigma**2)
    assert theta[51] == pytest.approx(np.exp(-sigma * TS) * np.sin(wd * TS) / wd, rel=1e-10)
    assert np.max(np.abs(theta)) > 0.05
    # And a tap at 0.5 s is the response from that initial state, 50 samples late.
    from_rest = simulate_sampled_loop(
        STATE_SPACE, pid.implementation(TS, method), 2.5, initial_state=kick
    )
    np.testing.assert_allclose(theta[50:], outputs(from_rest)[0], rtol=0, atol=1e-15)


def test_kick_state_must_match_the_plant():
    with pytest.raises(ValueError, match="kick_state"):
        simulate_sampled_loop(
            STATE_SPACE, PID(kp=KP).implementation(TS), 1.0, kick_time=0.5, kick_state=[1.0]
        )


def test_noise_is_seeded():
    controller = PID(kp=KP, ki=KI).implementation(TS, "tustin")

    def run(seed):
        return simulate_sampled_loop(
            STATE_SPACE,
            controller,
            10.0,
            measurement_noise=0.001,
            seed=seed,
            kick_time=1.0,
            kick_state=[0.0, 0.5, 0.0, 0.0],
        )

    a, b, c = run(1), run(1), run(2)
    np.testing.assert_array_equal(np.asarray(a.outputs), np.asarray(b.outputs))
    np.testing.assert_array_equal(np.asarray(a.inputs), np.asarray(b.inputs))
    theta_a, measured_a = outputs(a)
    theta_c, measured_c = outputs(c)
    assert np.all(measured_a != measured_c)
    assert np.any(theta_a != theta_c)  # the noise is fed back
    # White noise of s.d. 0.001 rad on the measurement (1001 samples: 10 % is ~4.5 standard
    # errors).
    assert np.std(measured_a - theta_a) == pytest.approx(0.001, rel=0.10)
    assert abs(np.mean(measured_a - theta_a)) < 4 * 0.001 / np.sqrt(len(theta_a))


def test_imu_noise_is_seeded():
    imu = Imu(gyro_noise=0.001, accelerometer_noise=0.004)
    controller = PID(kp=KP).implementation(TS, "backward_diff")

    def run(seed):
        return np.asarray(
            simulate_sampled_loop(PLANT, controller, 2.0, imu=imu, seed=seed).outputs
        )

    np.testing.assert_array_equal(run(5), run(5))
    assert np.all(run(5)[1] != run(6)[1])


def imu_bias_offset(a, bias, ts):
    """Steady offset of ``est[k] = a (est[k-1] + (rate + b) Ts) + (1 - a) theta``.

    At rest (rate 0, theta constant) ``est = a est + a b Ts + (1 - a) theta``, so
    ``est - theta = a b Ts / (1 - a)``. The plant's two zeros at ``s = 0`` make
    the pendulum angle settle at 0 whatever constant command the offset causes.
    """
    return a * bias * ts / (1 - a)


@pytest.mark.parametrize("bias", [0.01, -0.05])
def test_gyro_bias_gives_a_constant_offset(bias):
    imu = Imu(filter_coefficient=0.98, gyro_bias=bias)
    result = simulate_sampled_loop(
        PLANT, PID(kp=KP).implementation(TS, "backward_diff"), 10.0, imu=imu
    )
    theta, measured = outputs(result)
    expected = imu_bias_offset(
        0.98, bias, TS
    )  # 0.98 * 0.01 * 0.01 / 0.02 = 0.0049 rad for b = 0.01
    assert abs(expected) > 0.004
    np.testing.assert_allclose(measured[-100:], expected, rtol=1e-4)
    # The true angle returns to 0; what is left of the transient after 9 s is ~|z|^900 ~ 1e-4 of
    # its peak (slowest closed-loop pole |z| = 0.990, peak ~5 % of the offset): ~5e-6 of the
    # offset.
    np.testing.assert_allclose(theta[-100:], 0.0, atol=1e-4 * abs(expected))
    # The controller answers the offset with a constant command kp * (0 - offset).
    np.testing.assert_allclose(applied_command(result)[-100:], -KP * expected, rtol=1e-4)


def test_filter_coefficient_sets_the_offset():
    imu = Imu(filter_coefficient=0.9, gyro_bias=0.05)
    result = simulate_sampled_loop(
        PLANT, PID(kp=KP).implementation(TS, "backward_diff"), 10.0, imu=imu
    )
    np.testing.assert_allclose(
        outputs(result)[1][-100:], 0.9 * 0.05 * TS / 0.1, rtol=1e-4
    )  # 0.0045 rad


def test_calibration_removes_the_bias():
    imu = Imu(gyro_bias=0.05, calibration_samples=100)
    result = simulate_sampled_loop(
        PLANT, PID(kp=KP).implementation(TS, "backward_diff"), 10.0, imu=imu, reference=0.02
    )
    theta, measured = outputs(result)
    # The report's start-up routine: the controller waits while the IMU calibrates (documented).
    np.testing.assert_array_equal(applied_command(result)[:100], 0.0)
    assert applied_command(result)[100] == pytest.approx(KP * 0.02, rel=1e-12)
    # Without noise the bias estimate is exact: at the end the measured angle is the true one, up
    # to the filter's small lag behind a slowly moving angle, instead of 0.0245 rad off.
    offset = imu_bias_offset(0.98, 0.05, TS)
    np.testing.assert_allclose(measured[-100:], theta[-100:], rtol=0, atol=1e-4 * offset)
    # During calibration the angle is the accelerometer's (here exactly the true angle, 0 at rest).
    np.testing.assert_array_equal(measured[:100], theta[:100])


def test_calibration_removes_the_bias_within_noise():
    noisy = dict(gyro_bias=0.05, gyro_noise=0.001, accelerometer_noise=0.004)
    controller = PID(kp=KP).implementation(TS, "backward_diff")
    offset = imu_bias_offset(0.98, 0.05, TS)  # 0.0245 rad
    for seed in (1, 2):
        raw = simulate_sampled_loop(PLANT, controller, 10.0, imu=Imu(**noisy), seed=seed)
        calibrated = simulate_sampled_loop(
            PLANT, controller, 10.0, imu=Imu(**noisy, calibration_samples=100), seed=seed
        )
        # The filtered accelerometer noise has s.d. 0.004 sqrt((1 - a)/(1 + a)) = 4e-4 rad,
        # correlated over ~50 samples, so a 5 s mean is known to ~2e-4 rad; 1e-3 is five times
        # that.
        raw_error = outputs(raw)[1][-500:] - outputs(raw)[0][-500:]
        calibrated_error = outputs(calibrated)[1][-500:] - outputs(calibrated)[0][-500:]
        assert np.mean(raw_error) == pytest.approx(offset, abs=1e-3)
        assert abs(np.mean(calibrated_error)) < 1e-3
        assert np.std(calibrated_error) == pytest.approx(0.004 * np.sqrt(0.02 / 1.98), rel=0.3)


def test_simulate_tap_recovers_a_known_strength():
    K = get("plant.numerator").value / get("servo.gain").value
    p = get("servo.pole").value
    plant = full_plant_ss(
        K,
        get("servo.gain").value,
        p,
        np.sqrt(get("pendulum.a0").value),
        get("pendulum.a1").value / (2 * np.sqrt(get("pendulum.a0").value)),
    )
    controller = PID(kp=-0.4).implementation(0.01, "backward_diff")
    _, unit = simulate_tap(plant, controller, 4.0, 1.0, dead_time_samples=6)
    assert np.all(unit.outputs[0][:100] == 0.0)  # nothing before the tap
    assert unit.states[1, 100] == pytest.approx(
        1.0
    )  # the tap is a unit jump of the angular velocity
    strength, _ = simulate_tap(
        plant, controller, 4.0, 1.0, measured=0.37 * unit.outputs[0], dead_time_samples=6
    )
    assert strength == pytest.approx(0.37, rel=1e-12)
