"""Sampled closed loops (:mod:`pendulab.simulation`) and the closed-loop recordings (:mod:`pendulab.synthesis`).

The simulator is compared with :func:`control.forced_response` of the
discrete loop where the two must coincide, with the exact (ZOH) step
response where the loop is open, and with values worked out by hand: the
first sample after a tap, the complementary filter's offset from a gyro
bias, the closed-loop poles of a loop assembled here from scratch, and the
crossings of the report's loop gain from its printed transfer function.
"""

from __future__ import annotations

import control as ct
import numpy as np
import pytest
from pendulab.synthesis import (
    REFERENCE_TRUTH,
    ImuTruth,
    LoopExperiment,
    TruthModel,
    simulate_loop_experiment,
)
from scipy.linalg import expm
from scipy.optimize import brentq, linear_sum_assignment

import pendulab
from pendulab.controllers import METHODS, PID
from pendulab.data import Recording, load_recording
from pendulab.delay import delayed_step_response
from pendulab.published import get, lab_report_state_space, lab_report_transfer_function
from pendulab.simulation import (
    ImuModel,
    discrete_loop,
    discrete_loop_poles,
    loop_crossings,
    loop_is_stable,
    loop_stability,
    simulate_sampled_loop,
)

TS = 0.01
KP, KI, KD = -0.4, -5.0, -0.01
LIMIT = np.pi / 3
G = lab_report_transfer_function()
PLANT = ct.ss(G)

# The report's G(s) = N s^2 / ((s - p)^2 (s^2 + a1 s + a0)), from its printed numbers.
N, P_SERVO = get("plant.numerator").value, get("servo.pole").value
A1, A0 = get("pendulum.a1").value, get("pendulum.a0").value


def hand_plant(s):
    return N * s**2 / ((s - P_SERVO) ** 2 * (s**2 + A1 * s + A0))


def step(n, at, amplitude):
    return np.where(np.arange(n) >= at, amplitude, 0.0)


def outputs(result):
    theta, measured = np.asarray(result.outputs, float)
    return theta, measured


def applied_command(result):
    return np.asarray(result.inputs, float)[0]


# --------------------------------------------------------------------------- agreement with the linear loop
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


def test_discrete_loop_matches_the_hand_closed_loop():
    # T = L/(1 + L), L = G_zoh(z) z^-n C(z); G_zoh from the exponential of the augmented matrix.
    A, B, C = np.asarray(PLANT.A), np.asarray(PLANT.B), np.asarray(PLANT.C)
    Ad, Bd = zoh(A, B, TS)
    z = np.exp(1j * np.array([0.02, 0.08, 0.3, 1.0, 3.0]))
    for pid, method, n in [
        (PID(kp=KP), "tustin", 0),
        (PID(kp=KP, ki=KI), "backward_diff", 6),
        (PID(kp=KP, kd=KD, derivative_filter=0.01), "zoh", 3),
    ]:
        g = np.array([(C @ np.linalg.solve(zi * np.eye(4) - Ad, Bd))[0, 0] for zi in z])
        c = np.asarray(pid.discretize(TS, method)(z), complex).ravel()
        L = g * c * z ** (-n)
        ours = np.asarray(discrete_loop(PLANT, pid.discretize(TS, method), n)(z), complex).ravel()
        np.testing.assert_allclose(ours, L / (1 + L), rtol=1e-8)


def test_output_limit_bounds_the_applied_command():
    n = 401
    result = simulate_sampled_loop(
        PLANT,
        PID(kp=KP, ki=KI).implementation(TS, "tustin"),
        (n - 1) * TS,
        reference=step(n, 20, 0.5),
    )
    u = applied_command(result)
    assert np.max(np.abs(u)) <= LIMIT
    assert np.sum(np.abs(u) == LIMIT) > 100  # the integrator drives it into saturation


# --------------------------------------------------------------------------- open loop and dead time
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
    # u = kp r, a step of kp * 0.2 at 0.5 s reaching the plant n samples later; a ZOH step is exact.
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


# --------------------------------------------------------------------------- a tap on the pendulum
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


# --------------------------------------------------------------------------- noise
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
    # White noise of s.d. 0.001 rad on the measurement (1001 samples: 10 % is ~4.5 standard errors).
    assert np.std(measured_a - theta_a) == pytest.approx(0.001, rel=0.10)
    assert abs(np.mean(measured_a - theta_a)) < 4 * 0.001 / np.sqrt(len(theta_a))


def test_imu_noise_is_seeded():
    imu = ImuModel(gyro_noise=0.001, accelerometer_noise=0.004)
    controller = PID(kp=KP).implementation(TS, "backward_diff")
    def run(seed):
        return np.asarray(
            simulate_sampled_loop(PLANT, controller, 2.0, imu=imu, seed=seed).outputs
        )
    np.testing.assert_array_equal(run(5), run(5))
    assert np.all(run(5)[1] != run(6)[1])


# --------------------------------------------------------------------------- IMU: gyro bias and calibration
def imu_bias_offset(a, bias, ts):
    """Steady offset of ``est[k] = a (est[k-1] + (rate + b) Ts) + (1 - a) theta``.

    At rest (rate 0, theta constant) ``est = a est + a b Ts + (1 - a) theta``, so
    ``est - theta = a b Ts / (1 - a)``. The plant's two zeros at ``s = 0`` make
    the pendulum angle settle at 0 whatever constant command the offset causes.
    """
    return a * bias * ts / (1 - a)


@pytest.mark.parametrize("bias", [0.01, -0.05])
def test_gyro_bias_gives_a_constant_offset(bias):
    imu = ImuModel(filter_coefficient=0.98, gyro_bias=bias)
    result = simulate_sampled_loop(
        PLANT, PID(kp=KP).implementation(TS, "backward_diff"), 10.0, imu=imu
    )
    theta, measured = outputs(result)
    expected = imu_bias_offset(
        0.98, bias, TS
    )  # 0.98 * 0.01 * 0.01 / 0.02 = 0.0049 rad for b = 0.01
    assert abs(expected) > 0.004
    np.testing.assert_allclose(measured[-100:], expected, rtol=1e-4)
    # The true angle returns to 0; what is left of the transient after 9 s is ~|z|^900 ~ 1e-4 of its
    # peak (slowest closed-loop pole |z| = 0.990, peak ~5 % of the offset): ~5e-6 of the offset.
    np.testing.assert_allclose(theta[-100:], 0.0, atol=1e-4 * abs(expected))
    # The controller answers the offset with a constant command kp * (0 - offset).
    np.testing.assert_allclose(applied_command(result)[-100:], -KP * expected, rtol=1e-4)


def test_filter_coefficient_sets_the_offset():
    imu = ImuModel(filter_coefficient=0.9, gyro_bias=0.05)
    result = simulate_sampled_loop(
        PLANT, PID(kp=KP).implementation(TS, "backward_diff"), 10.0, imu=imu
    )
    np.testing.assert_allclose(
        outputs(result)[1][-100:], 0.9 * 0.05 * TS / 0.1, rtol=1e-4
    )  # 0.0045 rad


def test_calibration_removes_the_bias():
    imu = ImuModel(gyro_bias=0.05, calibration_samples=100)
    result = simulate_sampled_loop(
        PLANT, PID(kp=KP).implementation(TS, "backward_diff"), 10.0, imu=imu, reference=0.02
    )
    theta, measured = outputs(result)
    # The report's start-up routine: the controller waits while the IMU calibrates (documented).
    np.testing.assert_array_equal(applied_command(result)[:100], 0.0)
    assert applied_command(result)[100] == pytest.approx(KP * 0.02, rel=1e-12)
    # Without noise the bias estimate is exact: at the end the measured angle is the true one, up to
    # the filter's small lag behind a slowly moving angle, instead of 0.0245 rad off.
    offset = imu_bias_offset(0.98, 0.05, TS)
    np.testing.assert_allclose(measured[-100:], theta[-100:], rtol=0, atol=1e-4 * offset)
    # During calibration the angle is the accelerometer's (here exactly the true angle, 0 at rest).
    np.testing.assert_array_equal(measured[:100], theta[:100])


def test_calibration_removes_the_bias_within_noise():
    noisy = dict(gyro_bias=0.05, gyro_noise=0.001, accelerometer_noise=0.004)
    controller = PID(kp=KP).implementation(TS, "backward_diff")
    offset = imu_bias_offset(0.98, 0.05, TS)  # 0.0245 rad
    for seed in (1, 2):
        raw = simulate_sampled_loop(PLANT, controller, 10.0, imu=ImuModel(**noisy), seed=seed)
        calibrated = simulate_sampled_loop(
            PLANT, controller, 10.0, imu=ImuModel(**noisy, calibration_samples=100), seed=seed
        )
        # The filtered accelerometer noise has s.d. 0.004 sqrt((1 - a)/(1 + a)) = 4e-4 rad, correlated
        # over ~50 samples, so a 5 s mean is known to ~2e-4 rad; 1e-3 is five times that.
        raw_error = outputs(raw)[1][-500:] - outputs(raw)[0][-500:]
        calibrated_error = outputs(calibrated)[1][-500:] - outputs(calibrated)[0][-500:]
        assert np.mean(raw_error) == pytest.approx(offset, abs=1e-3)
        assert abs(np.mean(calibrated_error)) < 1e-3
        assert np.std(calibrated_error) == pytest.approx(0.004 * np.sqrt(0.02 / 1.98), rel=0.3)


# --------------------------------------------------------------------------- closed-loop poles
def zoh(A, B, ts):
    n = A.shape[0]
    augmented = np.zeros((n + B.shape[1], n + B.shape[1]))
    augmented[:n, :n], augmented[:n, n:] = A * ts, B * ts
    exponential = expm(augmented)
    return exponential[:n, :n], exponential[:n, n:]


def hand_loop_matrix(b, a, n_delay):
    """State matrix of the sampled loop ``e = -theta``, ``u[k] = sum b_i e[k-i] - sum a_i u[k-i]``,
    applied ``n_delay`` samples later through a ZOH; built column by column from one step of the loop."""
    A, B, C = np.asarray(PLANT.A), np.asarray(PLANT.B), np.asarray(PLANT.C)[0]
    Ad, Bd = zoh(A, B, TS)
    Bd = Bd[:, 0]
    m = len(a) - 1
    b = np.concatenate([b, np.zeros(m + 1 - len(b))])
    nx = len(A)

    def one_step(v):
        x, w, d = v[:nx], v[nx : nx + m], v[nx + m :]
        e = -(C @ x)
        u = b[0] * e + (w[0] if m else 0.0)  # transposed direct form II
        w_next = [b[i + 1] * e - a[i + 1] * u + (w[i + 1] if i + 1 < m else 0.0) for i in range(m)]
        applied, d_next = (d[0], np.append(d[1:], u)) if n_delay else (u, np.zeros(0))
        return np.concatenate([Ad @ x + Bd * applied, w_next, d_next])

    size = nx + m + n_delay
    return np.column_stack([one_step(column) for column in np.eye(size)])


def assert_same_poles(ours, expected, atol):
    assert len(ours) == len(expected)
    distance = np.abs(np.subtract.outer(ours, expected))
    rows, cols = linear_sum_assignment(distance)
    assert np.max(distance[rows, cols]) < atol


# (controller, method, hand b, hand a): the hand coefficients of test_controllers.
POLE_CASES = {
    "P": (PID(kp=KP), "backward_diff", [KP], [1.0]),
    "PI backward": (PID(kp=KP, ki=KI), "backward_diff", [-0.45, 0.4], [1.0, -1.0]),
    "PD backward": (PID(kp=KP, kd=KD), "backward_diff", [-1.4, 1.0], [1.0, 0.0]),
    "PD Tustin": (PID(kp=KP, kd=KD), "tustin", [-2.4, 1.6], [1.0, 1.0]),
}


@pytest.mark.parametrize("n_delay", [0, 6])
@pytest.mark.parametrize("case", POLE_CASES)
def test_discrete_loop_poles_equal_the_hand_loop(case, n_delay):
    pid, method, b, a = POLE_CASES[case]
    poles = discrete_loop_poles(PLANT, pid.discretize(TS, method), n_delay)
    expected = np.linalg.eigvals(hand_loop_matrix(np.array(b), np.array(a), n_delay))
    # Every mode, including the integrator the plant's zeros hide; near-double poles are only
    # determined to ~sqrt(eps) relative.
    assert_same_poles(poles, expected, atol=1e-6)
    assert np.all(np.diff(np.abs(poles)) <= 1e-12)  # largest magnitude first


@pytest.mark.parametrize("n_delay", [0, 6])
def test_p_loop_is_stable(n_delay):
    C = PID(kp=KP).discretize(TS, "backward_diff")
    assert loop_stability(PLANT, C, n_delay) == "stable"
    assert loop_is_stable(PLANT, C, n_delay)
    assert np.max(np.abs(discrete_loop_poles(PLANT, C, n_delay))) < 1 - 1e-4


@pytest.mark.parametrize("method", METHODS)
def test_pi_loop_is_marginally_stable(method):
    # The integrator's pole at z = 1 meets the plant's zeros at z = 1 (its two zeros at s = 0, and
    # G_zoh(1) = G(0) = 0): a mode of u that theta does not see and that never decays.
    C = PID(kp=KP, ki=KI).discretize(TS, method)
    poles = discrete_loop_poles(PLANT, C)
    assert np.min(np.abs(poles - 1.0)) < 1e-6
    assert loop_stability(PLANT, C) == "marginally stable"
    assert not loop_is_stable(PLANT, C)
    others = poles[np.argsort(np.abs(poles - 1.0))][1:]
    assert np.max(np.abs(others)) < 1 - 1e-3  # every other mode decays
    assert loop_stability(PLANT, C, 6) == "marginally stable"


def test_unfiltered_pd_tustin_is_unstable_near_minus_one():
    C = PID(kp=KP, kd=KD).discretize(TS, "tustin")
    poles = discrete_loop_poles(PLANT, C)
    assert loop_stability(PLANT, C) == "unstable"
    assert not loop_is_stable(PLANT, C)
    largest = poles[0]
    assert abs(largest) > 1 + 1e-6
    assert abs(largest - (-1.0)) < 0.01  # the controller's own pole at -1, pushed just outside


def test_unfiltered_pd_backward_is_stable():
    C = PID(kp=KP, kd=KD).discretize(TS, "backward_diff")
    assert loop_stability(PLANT, C) == "stable"
    assert loop_is_stable(PLANT, C)


# --------------------------------------------------------------------------- crossings of the loop gain
def hand_loop(w):
    return KP * hand_plant(1j * np.asarray(w, float))


def hand_phase(w, delay):
    """Continuous phase of ``-0.4 G(jw) e^{-jw delay}`` (rad).

    ``-0.4 N > 0`` and ``(jw)^2 = -w^2`` give ``pi``; each servo factor ``jw - p`` has argument
    ``atan(w/-p)``; the pendulum factor ``a0 - w^2 + j a1 w`` has ``atan2(a1 w, a0 - w^2)`` in (0, pi).
    """
    w = np.asarray(w, float)
    return np.pi - 2 * np.arctan(w / -P_SERVO) - np.arctan2(A1 * w, A0 - w**2) - w * delay


def wrap_degrees(angle):
    return (np.asarray(angle) + 180.0) % 360.0 - 180.0


@pytest.fixture(scope="module")
def crossings():
    L = KP * G
    return {0.0: loop_crossings(L, 0.0), 0.065: loop_crossings(L, 0.065)}


def test_hand_loop_is_the_report_loop():
    w = np.array([0.3, 3.0, 7.9, 20.0, 300.0])
    np.testing.assert_allclose(
        np.asarray((KP * G)(1j * w), complex).ravel(), hand_loop(w), rtol=1e-12
    )
    np.testing.assert_allclose(
        np.exp(1j * hand_phase(w, 0.0)), hand_loop(w) / np.abs(hand_loop(w)), atol=1e-12
    )


@pytest.mark.parametrize("delay", [0.0, 0.065])
def test_gain_crossovers_and_phase_margins(crossings, delay):
    found = crossings[delay]
    # |L| = 1 once below and once above the pendulum's resonance sqrt(a0) = 7.88 rad/s.
    resonance = np.sqrt(A0)
    def excess(w):
        return np.log(np.abs(hand_loop(w)))
    expected = [
        brentq(excess, 0.1, resonance, xtol=1e-13),
        brentq(excess, resonance, 1000.0, xtol=1e-13),
    ]
    np.testing.assert_allclose(found.gain_crossovers, expected, rtol=1e-6)
    # The delay does not move them (|e^{-jw tau}| = 1), it only takes phase.
    margins = wrap_degrees(180.0 + np.rad2deg(hand_phase(np.array(expected), delay)))
    np.testing.assert_allclose(found.phase_margins, margins, rtol=0, atol=1e-4)
    assert np.all((found.phase_margins > -180) & (found.phase_margins <= 180))


def test_phase_margins_agree_with_stability_margins_without_delay(crossings):
    found = crossings[0.0]
    _, pm, _, _, wgc, _ = ct.stability_margins(KP * G, returnall=True)
    order = np.argsort(wgc)
    np.testing.assert_allclose(found.gain_crossovers, np.asarray(wgc)[order], rtol=1e-6)
    np.testing.assert_allclose(found.phase_margins, np.asarray(pm)[order], rtol=0, atol=1e-4)
    # Without the delay the phase only approaches -180 degrees: no phase crossover, no gain margin.
    assert len(found.phase_crossovers) == 0 and len(found.gain_margins) == 0
    assert np.all(hand_phase(np.logspace(-2, 3, 1001), 0.0) > -np.pi)


def test_phase_crossovers_with_the_design_delay(crossings):
    found = crossings[0.065]
    w = found.phase_crossovers
    assert len(w) > 0
    # Every reported crossover has angle(L) - 0.065 w = -180 degrees, modulo 360 (here in rad, to 1e-6).
    phase = np.angle(np.asarray((KP * G)(1j * w), complex).ravel()) - 0.065 * w
    residual = (phase + np.pi + np.pi) % (2 * np.pi) - np.pi
    np.testing.assert_allclose(residual, 0.0, atol=1e-6)
    # And none is missing: the hand phase falls monotonically from ~pi, crossing -pi - 2 pi m once for
    # each m with -pi - 2 pi m above its value at 1000 rad/s (the end of the search band).
    levels = -np.pi - 2 * np.pi * np.arange(
        0, int(np.floor((hand_phase(1000.0, 0.065) + np.pi) / (-2 * np.pi))) + 1
    )
    expected = [
        brentq(lambda f: hand_phase(f, 0.065) - level, 0.01, 1000.0, xtol=1e-12)
        for level in levels
    ]
    assert len(w) == len(expected) == 11
    np.testing.assert_allclose(w, expected, rtol=1e-6)
    # The first is the one that matters: about 19.9 rad/s, with gain margin 1/|L| there.
    assert w[0] == pytest.approx(19.89, abs=0.01)
    np.testing.assert_allclose(found.gain_margins, 1.0 / np.abs(hand_loop(w)), rtol=1e-6)


# --------------------------------------------------------------------------- closed-loop recordings
QUIET = TruthModel(imu=ImuTruth(accelerometer_noise=0.0, gyro_noise=0.0))
SHORT = dict(duration=1.5, kick_time=0.5, kick_rate=1.0)


def loop_recording(frame, source="loop") -> Recording:
    return Recording.from_arrays(
        source, kind="loop", **{c: frame[c].to_numpy() for c in frame.columns}
    )


def test_loop_experiment_is_a_valid_loop_recording():
    experiment = LoopExperiment("short", PID(kp=KP), "backward_diff", **SHORT)
    frame = simulate_loop_experiment(REFERENCE_TRUTH, experiment, seed=3)
    assert list(frame.columns) == ["t", "r", "u", "theta"]
    recording = loop_recording(frame)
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
    # A reference the pendulum cannot hold (its angle has no DC gain): the PI winds into saturation.
    experiment = LoopExperiment("windup", PID(kp=KP, ki=KI), "tustin", reference=0.3, **SHORT)
    frame = simulate_loop_experiment(REFERENCE_TRUTH, experiment, seed=1)
    u = frame["u"].to_numpy()
    assert np.max(np.abs(u)) <= LIMIT
    assert np.sum(np.abs(u) == LIMIT) > 20
    np.testing.assert_array_equal(frame["r"], 0.3)


def test_shipped_loop_recordings_load_and_respect_the_servo_range():
    for name in ("loop_p_tap", "loop_pd_backward_tap", "loop_pd_tustin_tap"):
        recording = load_recording(pendulab.DATA_DIR / f"{name}.csv")
        assert recording.kind == "loop"
        # Written with 8 significant digits, so pi/3 itself may round up by < 5e-8.
        assert np.max(np.abs(recording["u"])) <= LIMIT * (1 + 5e-8)


def test_nothing_happens_before_the_kick_without_noise():
    experiment = LoopExperiment("quiet", PID(kp=KP), "backward_diff", delay=0.06, **SHORT)
    frame = simulate_loop_experiment(QUIET, experiment)
    theta, u = frame["theta"].to_numpy(), frame["u"].to_numpy()
    np.testing.assert_array_equal(theta[:50], 0.0)
    np.testing.assert_array_equal(u[:50], 0.0)
    # At the tap the accelerometer still reads 0 and the gyro 1 rad/s: the filter gives a Ts * 1 = 0.0098 rad,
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
    # The command logged at the tap (sample 50) reaches the servo `delay` later. Until the sample after
    # that, the pendulum swings exactly as with no controller at all (kp = 0: every command is 0).
    controlled = LoopExperiment("controlled", PID(kp=KP), "backward_diff", delay=delay, **SHORT)
    free = LoopExperiment("free", PID(kp=0.0), "backward_diff", delay=delay, **SHORT)
    theta = simulate_loop_experiment(QUIET, controlled)["theta"].to_numpy()
    theta_free = simulate_loop_experiment(QUIET, free)["theta"].to_numpy()
    np.testing.assert_array_equal(theta[: last_equal + 1], theta_free[: last_equal + 1])
    assert theta[last_equal + 1] != theta_free[last_equal + 1]


def test_loop_experiment_fractional_dead_time_is_not_rounded():
    # With 0.055 s the tap's command acts for the last half of the interval before sample 56, with
    # 0.05 s for all of it. The servo's acceleration jumps with the command, so the pendulum's rate
    # deviates like t (1 - x/2 + ...) with x = omega t (omega = 15.4 rad/s for a positive move), and the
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


def test_noiseless_truth_gives_noiseless_loop_recordings():
    from pendulab.synthesis import noiseless

    experiment = LoopExperiment("ideal", PID(kp=KP), "backward_diff", **SHORT)
    frame = simulate_loop_experiment(noiseless(REFERENCE_TRUTH), experiment)
    np.testing.assert_array_equal(frame["theta"].to_numpy()[:50], 0.0)


# --------------------------------------------------------------------------- chapter helpers
def test_crossings_table_lists_every_crossing_below_the_limit():
    from pendulab.published import lab_report_transfer_function
    from pendulab.simulation import crossings_table, loop_crossings

    loop = -0.4 * lab_report_transfer_function()
    table = crossings_table(loop, "P", 0.065, max_frequency=150.0)
    delayed = table[table.delay != "no delay"]
    direct = loop_crossings(loop, 0.065, frequencies=np.logspace(-2, np.log10(150.0), 200001))
    assert (delayed.crossing == "phase crossover").sum() == len(direct.phase_crossovers)
    assert (
        table.crossing == "gain crossover"
    ).sum() == 4  # two crossovers, with and without delay
    assert table["frequency (rad/s)"].max() <= 150.0


def test_stability_table_skips_zoh_for_an_unfiltered_derivative():
    from pendulab.controllers import PID
    from pendulab.published import lab_report_transfer_function
    from pendulab.simulation import stability_table

    plant = ct.ss(lab_report_transfer_function())
    table = stability_table(
        PID(kp=-0.4, kd=-0.01),
        {"report": plant},
        0.01,
        6,
        methods=("backward_diff", "tustin", "zoh"),
    )
    assert list(table.discretization) == ["backward_diff", "tustin"]
    assert list(table["6 samples of dead time"]) == ["stable", "unstable"]


def test_simulate_tap_recovers_a_known_strength():
    from pendulab.plants import full_plant_ss

    from pendulab.controllers import PID
    from pendulab.published import get
    from pendulab.simulation import simulate_tap

    K = get("plant.numerator").value / get("servo.gain").value
    p = get("servo.pole").value
    plant = full_plant_ss(
        K,
        get("servo.gain").value,
        -2 * p,
        p**2,
        get("pendulum.a1").value,
        get("pendulum.a0").value,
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
