"""More of :mod:`pendulab.identification`: the helpers of chapter 1 (noise sensitivity, peak
envelope, local damping, the free response), the settling constant, the servo and plant result
objects, the damping refit of the full plant, and :func:`identify_rig`.

Expected values come from closed forms (damped sinusoids, the double-pole step response) or
from the truth model the recordings are synthesized from, never from the code under test.
"""

from __future__ import annotations

import json
import shutil

import control as ct
import numpy as np
import pandas as pd
import pytest
from conftest import NOISE_SD, servo_recording
from pendulab.plants import pendulum_tf
from pendulab.synthesis import (
    REFERENCE_TRUTH,
    Experiment,
    ImuTruth,
    PendulumTruth,
    PotentiometerTruth,
    ServoTruth,
    TruthModel,
    simulate_experiment,
)

import pendulab
from pendulab.data import MissingFileError, Recording
from pendulab.identification import (
    CRITICAL_SETTLING_CONSTANT,
    PlantIdentification,
    critical_settling_constant,
    identify_plant,
    identify_rig,
    identify_servo,
    local_damping,
    noise_sensitivity,
    peak_envelope,
    simulate_free_response,
)


def damped_cosine(t, zeta, wn, amplitude=1.0):
    sigma, wd = zeta * wn, wn * np.sqrt(1 - zeta**2)
    return amplitude * np.exp(-sigma * t) * np.cos(wd * t)


# =========================================================================== settling constant
def test_critical_settling_constant_solves_its_equation():
    for band in (0.001, 0.02, 0.05, 0.1, 0.5, 0.9):
        x = critical_settling_constant(band)
        assert (1 + x) * np.exp(-x) == pytest.approx(band, rel=1e-9)
        assert x > 0


def test_critical_settling_constant_known_values():
    # 2 %: x = 5.8339 (the root of (1 + x) e^-x = 0.02); the report's 4 is the envelope rule.
    assert critical_settling_constant(0.02) == pytest.approx(5.83392, abs=5e-5)
    assert CRITICAL_SETTLING_CONSTANT == pytest.approx(5.83392, abs=5e-5)
    assert critical_settling_constant() == CRITICAL_SETTLING_CONSTANT
    # Constructed so that the root is exactly 4 (and 1).
    assert critical_settling_constant(5 * np.exp(-4.0)) == pytest.approx(4.0, rel=1e-9)
    assert critical_settling_constant(2 * np.exp(-1.0)) == pytest.approx(1.0, rel=1e-9)


def test_critical_settling_constant_decreases_with_the_band():
    bands = [0.005, 0.01, 0.02, 0.05, 0.1, 0.3]
    values = [critical_settling_constant(b) for b in bands]
    assert np.all(np.diff(values) < 0)


@pytest.mark.parametrize("band", [0.0, 1.0, -0.02, 1.5])
def test_critical_settling_constant_rejects_bands_outside_0_1(band):
    with pytest.raises(ValueError, match="band"):
        critical_settling_constant(band)


@pytest.mark.parametrize("omega", [3.0, 14.6789])
def test_critical_settling_constant_against_control_step_response(omega):
    # The 2 % settling time of omega^2/(s + omega)^2, from a finely sampled python-control step response.
    x = critical_settling_constant(0.02)
    T = np.linspace(0.0, 3 * x / omega, 30001)
    response = ct.step_response(ct.tf([omega**2], [1, 2 * omega, omega**2]), T=T)
    y = np.asarray(response.outputs, float)
    outside = np.flatnonzero(np.abs(y - 1.0) > 0.02)
    settling = T[outside[-1] + 1]
    assert settling == pytest.approx(x / omega, abs=2 * (T[1] - T[0]))


# =========================================================================== peaks and local damping
def test_peak_envelope_of_a_damped_cosine():
    zeta, wn, dt = 0.01, 2 * np.pi, 0.001
    t = np.arange(0.0, 20.0, dt)
    sigma, wd = zeta * wn, wn * np.sqrt(1 - zeta**2)
    times, peaks = peak_envelope(t, damped_cosine(t, zeta, wn))
    assert len(times) == len(peaks)
    # One peak per half period (the first half-swing before the first crossing is not counted).
    assert 36 <= len(times) <= 40
    np.testing.assert_allclose(np.diff(times), np.pi / wd, atol=1.5 * dt)
    assert np.all(np.diff(peaks) < 0)
    # Extrema of e^-sigma t cos(wd t): |x| = cos(phi) e^(-sigma t), phi = atan(sigma / wd), cos(phi) = wd / wn.
    np.testing.assert_allclose(peaks, (wd / wn) * np.exp(-sigma * times), rtol=1e-3)


def test_peak_envelope_ignores_crossings_closer_than_three_samples():
    # A three-sample glitch through zero in the middle of a half-swing makes crossings one sample
    # apart; those tiny segments must not count as half-swings with a peak of 1e-4.
    t = np.arange(
        0.0, 10.0, 0.01
    )  # whole periods, so the rest value (median of the last tenth) is 0
    x = np.cos(2 * np.pi * t)
    x[100:103] = [-1e-4, 1e-4, -1e-4]
    times, peaks = peak_envelope(t, x)
    assert len(peaks) >= 6
    assert np.all(peaks > 0.5)


@pytest.mark.parametrize("zeta", [0.005, 0.01, 0.05])
def test_local_damping_of_a_linear_oscillator_is_constant(zeta):
    wn, dt = 2 * np.pi, 0.001
    # 20 s: the last tenth, whose median is the rest value, spans two whole periods.
    t = np.arange(0.0, 20.0, dt)
    frame = local_damping(t, damped_cosine(t, zeta, wn))
    assert list(frame.columns) == ["time", "amplitude", "damping_ratio"]
    assert len(frame) >= 30
    # Same-sign peaks one period apart: ln(A_k / A_k+2) / (2 pi) = sigma / omega_d = zeta / sqrt(1 - zeta^2).
    # (Swings under 1 % of the release are left out: there the small error of the median rest
    # value, relative to the swing, is no longer negligible.)
    large = frame["amplitude"] > 0.01
    assert large.sum() >= 25
    np.testing.assert_allclose(
        frame.loc[large, "damping_ratio"], zeta / np.sqrt(1 - zeta**2), rtol=2e-3
    )
    np.testing.assert_allclose(
        frame.loc[large, "damping_ratio"], zeta, rtol=0.01 if zeta < 0.02 else 0.002 + zeta**2
    )
    assert np.all(np.diff(frame["amplitude"]) < 0)
    assert np.all(np.diff(frame["time"]) > 0)
    # Geometric mean of two peaks = the envelope at their mean time.
    sigma, wd = zeta * wn, wn * np.sqrt(1 - zeta**2)
    np.testing.assert_allclose(
        frame.loc[large, "amplitude"],
        (wd / wn) * np.exp(-sigma * frame.loc[large, "time"]),
        rtol=1e-3,
    )


def test_local_damping_with_an_offset():
    # The offset is removed with the rest value (the median of the last tenth); were it not, the
    # same-sign ratios (P + c)/(P' + c) would be off by about c/P, beyond 1 % for the late swings.
    zeta, wn, dt = 0.01, 2 * np.pi, 0.001
    t = np.arange(0.0, 20.0, dt)
    offset = 0.05
    frame = local_damping(t, damped_cosine(t, zeta, wn) + offset)
    np.testing.assert_allclose(frame["damping_ratio"], zeta, rtol=0.01)
    # The amplitude is measured from the rest value, not from zero.
    sigma, wd = zeta * wn, wn * np.sqrt(1 - zeta**2)
    np.testing.assert_allclose(
        frame["amplitude"], (wd / wn) * np.exp(-sigma * frame["time"]), rtol=0.01
    )


def test_local_damping_of_a_linear_oscillator_that_ends_mid_swing():
    # 12 s of zeta = 0.01 at 1 Hz: the last tenth (1.2 s) still swings at half the release amplitude.
    zeta, wn, dt = 0.01, 2 * np.pi, 0.001
    t = np.arange(0.0, 12.0, dt)
    frame = local_damping(t, damped_cosine(t, zeta, wn))
    np.testing.assert_allclose(frame["damping_ratio"], zeta, rtol=0.05)


def test_local_damping_grows_with_amplitude_under_quadratic_drag():
    # The truth model with aerodynamic drag: equivalent zeta = zeta_v + 4 c A / (3 pi).
    truth = TruthModel(
        pendulum=PendulumTruth(2 * np.pi, 0.005, quadratic_drag=0.2),
        imu=ImuTruth(white_noise=0.0, complementary_filter=False),
        sample_time=0.002,
    )
    frame = simulate_experiment(truth, Experiment("free", "pendulum", 20.0, initial_angle=0.3))
    local = local_damping(frame["t"].to_numpy(), frame["theta"].to_numpy())
    assert local["damping_ratio"].iloc[0] > 2 * local["damping_ratio"].iloc[-1]
    pendulum = truth.pendulum
    for _, row in local.iloc[[0, len(local) // 2, -1]].iterrows():
        expected = pendulum.equivalent_damping_ratio(row["amplitude"])
        assert row["damping_ratio"] == pytest.approx(expected, rel=0.1)


# =========================================================================== noise sensitivity
@pytest.fixture(scope="module")
def clean_free_response():
    zeta, wn, dt = 0.02, 7.0, 0.01
    t = np.arange(0.0, 10.0, dt)
    return t, 0.2 * damped_cosine(t, zeta, wn), zeta, wn


def test_noise_sensitivity_without_noise_every_estimator_is_exact(clean_free_response):
    t, theta, zeta, wn = clean_free_response
    frame = noise_sensitivity(t, theta, [0.0], repetitions=2)
    assert list(frame.columns) == [
        "noise_std",
        "estimator",
        "repetition",
        "natural_frequency",
        "damping_ratio",
    ]
    assert len(frame) == 1 * 2 * 3
    assert set(frame["estimator"]) == {
        "AR(2) least squares",
        "AR(2) instrumental variables",
        "damped-sinusoid fit",
    }
    np.testing.assert_allclose(frame["natural_frequency"], wn, rtol=1e-6)
    np.testing.assert_allclose(frame["damping_ratio"], zeta, rtol=1e-5)


def test_noise_sensitivity_layout_and_determinism(clean_free_response):
    t, theta, zeta, wn = clean_free_response
    levels = [0.0, 1e-3]
    first = noise_sensitivity(t, theta, levels, repetitions=2, seed=3)
    assert len(first) == len(levels) * 2 * 3
    assert sorted(set(first["noise_std"])) == levels
    counts = first.groupby(["noise_std", "estimator"]).size()
    assert (counts == 2).all() and len(counts) == 6
    assert sorted(set(first["repetition"])) == [0, 1]
    pd.testing.assert_frame_equal(
        first, noise_sensitivity(t, theta, levels, repetitions=2, seed=3)
    )
    other = noise_sensitivity(t, theta, levels, repetitions=2, seed=4)
    noisy = first["noise_std"] > 0
    assert not np.allclose(first.loc[noisy, "damping_ratio"], other.loc[noisy, "damping_ratio"])
    # The noise-free rows do not depend on the seed.
    np.testing.assert_allclose(
        first.loc[~noisy, "natural_frequency"], other.loc[~noisy, "natural_frequency"]
    )


def test_noise_sensitivity_shows_the_least_squares_bias(clean_free_response):
    # White noise biases AR(2) least squares towards heavy damping; the damped-sinusoid fit is not.
    t, theta, zeta, wn = clean_free_response
    frame = noise_sensitivity(t, theta, [np.deg2rad(0.1)], repetitions=2, seed=0)
    by = frame.groupby("estimator")["damping_ratio"].median()
    assert by["damped-sinusoid fit"] == pytest.approx(zeta, rel=0.05)
    assert abs(by["AR(2) least squares"] - zeta) > 5 * abs(by["damped-sinusoid fit"] - zeta)


# =========================================================================== free response
@pytest.mark.parametrize("angle, rate", [(0.3, 0.0), (0.0, 1.0), (-0.2, 0.5)])
def test_simulate_free_response_matches_the_closed_form(angle, rate):
    wn, zeta = 7.9, 0.03
    sigma, wd = zeta * wn, wn * np.sqrt(1 - zeta**2)
    t = 5.0 + np.arange(0.0, 4.0, 0.01)  # the time origin is the first sample
    tau = t - t[0]
    expected = np.exp(-sigma * tau) * (
        angle * np.cos(wd * tau) + (rate + sigma * angle) / wd * np.sin(wd * tau)
    )
    got = simulate_free_response(pendulum_tf(wn, zeta), t, angle, rate)
    np.testing.assert_allclose(np.ravel(got), expected, atol=1e-8)


def test_simulate_free_response_uses_only_the_normalized_denominator():
    # 3 / (2 s^2 + 2 a1 s + 2 a0) has the same free response as 1 / (s^2 + a1 s + a0).
    a1, a0 = 0.4, 50.0
    t = np.arange(0.0, 3.0, 0.01)
    reference = simulate_free_response(ct.tf([1.0], [1.0, a1, a0]), t, 0.1, -0.3)
    scaled = simulate_free_response(ct.tf([3.0], [2.0, 2 * a1, 2 * a0]), t, 0.1, -0.3)
    np.testing.assert_allclose(scaled, reference, rtol=1e-10, atol=1e-14)


def test_simulate_free_response_overdamped():
    # Real poles r1, r2: theta = c1 e^(r1 t) + c2 e^(r2 t) with c1 + c2 = angle, r1 c1 + r2 c2 = rate.
    r1, r2 = -1.0, -4.0
    angle, rate = 0.5, 0.2
    c1 = (rate - r2 * angle) / (r1 - r2)
    c2 = angle - c1
    t = np.arange(0.0, 3.0, 0.005)
    got = simulate_free_response(ct.tf([1.0], np.poly([r1, r2])), t, angle, rate)
    np.testing.assert_allclose(np.ravel(got), c1 * np.exp(r1 * t) + c2 * np.exp(r2 * t), atol=1e-9)


# =========================================================================== servo result object
SERVO_POLE, SERVO_DC, SERVO_DELAY, SERVO_TS = -12.0, 1.05, 0.03, 0.01
SERVO_COMMANDS = (0.5, -0.35)


@pytest.fixture(scope="module")
def servo():
    recordings = [
        servo_recording(SERVO_POLE, SERVO_DC, SERVO_DELAY, SERVO_TS, u, seed=i)
        for i, u in enumerate(SERVO_COMMANDS)
    ]
    return identify_servo(recordings)


def test_servo_table(servo):
    table = servo.table()
    assert list(table.columns) == [
        "recording",
        "u (rad)",
        "free poles (rad/s)",
        "free overshoot (%)",
        "t_s (s)",
        "-4/t_s (rad/s)",
        "critical p (rad/s)",
        "gamma",
        "DC gain",
        "dead time (s)",
    ]
    assert len(table) == len(SERVO_COMMANDS)
    np.testing.assert_allclose(table["u (rad)"], SERVO_COMMANDS, atol=1e-4)
    np.testing.assert_allclose(table["critical p (rad/s)"], SERVO_POLE, rtol=0.02)
    np.testing.assert_allclose(table["DC gain"], SERVO_DC, rtol=0.01)
    np.testing.assert_allclose(table["gamma"], SERVO_DC * SERVO_POLE**2, rtol=0.05)
    np.testing.assert_allclose(table["dead time (s)"], SERVO_DELAY, atol=SERVO_TS)
    # t_s from the step: the dead time plus x / omega of a double pole.
    np.testing.assert_allclose(
        table["t_s (s)"], SERVO_DELAY + CRITICAL_SETTLING_CONSTANT / -SERVO_POLE, atol=3 * SERVO_TS
    )
    np.testing.assert_allclose(table["-4/t_s (rad/s)"], -4 / table["t_s (s)"], rtol=2e-3)
    # The free two-pole fit of a delayed critical response is underdamped: complex poles, overshoot.
    assert (table["free overshoot (%)"] > 0).all()
    assert all("j" in p and "+" in p for p in table["free poles (rad/s)"])


def test_servo_settling_time_is_the_mean_over_steps(servo):
    per_step = [s.settling.settling_time for s in servo.steps]
    assert servo.settling_time == pytest.approx(np.mean(per_step), rel=1e-12)
    assert servo.settling_time == pytest.approx(
        SERVO_DELAY + CRITICAL_SETTLING_CONSTANT / -SERVO_POLE, abs=3 * SERVO_TS
    )


def test_servo_to_dict(servo):
    d = servo.to_dict()
    assert set(d) == {"critical", "free", "delay", "settling_rule", "per_step"}
    assert d["critical"]["pole"] == pytest.approx(servo.pole)
    assert d["critical"]["gain"] == pytest.approx(servo.gain)
    assert d["critical"]["dc_gain"] == pytest.approx(servo.gain / servo.pole**2, rel=1e-12)
    assert d["delay"] == max(s.critical.delay for s in servo.steps)
    assert d["settling_rule"]["settling_time"] == pytest.approx(servo.settling_time)
    assert d["settling_rule"]["pole"] == pytest.approx(
        np.mean([-4 / s.settling.settling_time for s in servo.steps]), rel=1e-12
    )
    assert d["settling_rule"]["pole_exact"] == pytest.approx(
        np.mean([-CRITICAL_SETTLING_CONSTANT / s.settling.settling_time for s in servo.steps]),
        rel=1e-12,
    )
    assert len(d["free"]["poles"]) == len(SERVO_COMMANDS)
    for pair in d["free"]["poles"]:
        (re1, im1), (re2, im2) = pair
        assert re1 == pytest.approx(re2) and im1 == pytest.approx(-im2) and im1 > 0
    assert len(d["per_step"]) == len(SERVO_COMMANDS)
    for step, u in zip(d["per_step"], SERVO_COMMANDS, strict=False):
        assert step["step_amplitude"] == pytest.approx(u)
        assert step["critical"]["pole"] == pytest.approx(SERVO_POLE, rel=0.02)
    # Plain numbers only: it survives a JSON round trip.
    assert json.loads(json.dumps(d)) == d


# =========================================================================== full plant: damping refit
WN, ZETA, POLE, DC, K, TS = 6.5, 0.02, -12.0, 1.05, -0.7, 0.01
PLANT_STEPS = [(0.05, 0.023), (-0.05, 0.047), (0.08, 0.061), (-0.08, 0.034)]
A1_TRUE = 2 * ZETA * WN
GAMMA = DC * POLE**2


@pytest.fixture(scope="module")
def plant_recordings():
    truth = TruthModel(
        pendulum=PendulumTruth(WN, ZETA, quadratic_drag=0.0),
        servo=ServoTruth(pole_ccw=POLE, pole_cw=POLE, dc_gain_ccw=DC, dc_gain_cw=DC),
        imu=ImuTruth(white_noise=NOISE_SD, complementary_filter=False),
        potentiometer=PotentiometerTruth(noise=NOISE_SD, resolution=0.0),
        plant_gain=K,
        sample_time=TS,
    )
    recordings = []
    for i, (u, delay) in enumerate(PLANT_STEPS):
        frame = simulate_experiment(
            truth, Experiment(f"plant{i}", "plant", 8.0, command=u, delay=delay), seed=80 + i
        )
        recordings.append(
            Recording.from_arrays(
                f"folder/plant{i}.csv",
                kind="plant",
                t=frame["t"],
                u=frame["u"],
                theta=frame["theta"],
            )
        )
    return recordings


# The fits below are the slow part of this file; each is made once, inside one test, so that
# pytest-xdist does not repeat them on every worker that runs a test needing them.
def test_damping_refit_from_above_recovers_a1_K_and_the_per_step_table(plant_recordings):
    refit = identify_plant(
        plant_recordings, GAMMA, POLE, 2 * A1_TRUE, WN**2, fit_pendulum_damping=True
    )
    assert refit.pendulum_a1 == pytest.approx(A1_TRUE, rel=0.05)
    assert refit.plant_gain == pytest.approx(K, rel=0.03)
    assert refit.pendulum_a0 == WN**2
    assert refit.servo_gain == GAMMA and refit.servo_pole == POLE
    assert refit.numerator_gain == pytest.approx(refit.plant_gain * GAMMA, rel=1e-15)
    for fit, (_u, delay) in zip(refit.steps, PLANT_STEPS, strict=False):
        assert abs(fit.delay - delay) <= TS
    # delay: the worst step.
    assert refit.delay == max(s.delay for s in refit.steps)
    assert refit.delay == pytest.approx(max(d for _, d in PLANT_STEPS), abs=TS)
    # table(): one row per step.
    table = refit.table()
    assert list(table.columns) == [
        "recording",
        "u (rad)",
        "dead time (s)",
        "own K",
        "error over 5 s (%)",
    ]
    assert len(table) == len(PLANT_STEPS)
    assert list(table["recording"]) == [f"plant{i}" for i in range(len(PLANT_STEPS))]
    np.testing.assert_allclose(table["u (rad)"], [u for u, _ in PLANT_STEPS], atol=1e-4)
    np.testing.assert_allclose(table["dead time (s)"], [d for _, d in PLANT_STEPS], atol=TS)
    np.testing.assert_allclose(table["own K"], K, rtol=0.05)
    # The error column: 100 ||y - K y1|| / ||y|| over the window after the step, recomputed here.
    for window in (5.0, 2.0):
        column = refit.table(window)[f"error over {window:g} s (%)"]
        for value, s in zip(column, refit.steps, strict=False):
            inside = (s.t >= s.step.time) & (s.t < s.step.time + window)
            residual = s.measured[inside] - refit.plant_gain * s.unit_response[inside]
            expected = 100 * np.linalg.norm(residual) / np.linalg.norm(s.measured[inside])
            assert value == pytest.approx(expected, abs=0.006)
            assert 0 < value < 30


def test_damping_refit_from_below_and_the_bias_without_it(plant_recordings):
    result = identify_plant(
        plant_recordings, GAMMA, POLE, 0.5 * A1_TRUE, WN**2, fit_pendulum_damping=True
    )
    assert result.pendulum_a1 == pytest.approx(A1_TRUE, rel=0.05)
    assert result.plant_gain == pytest.approx(K, rel=0.03)
    wrong = identify_plant(
        plant_recordings, GAMMA, POLE, 2 * A1_TRUE, WN**2, fit_pendulum_damping=False
    )
    assert wrong.pendulum_a1 == 2 * A1_TRUE
    # The resonant part scales like K / a1: doubling a1 pushes |K| up far beyond the refit's 3 %.
    assert abs(wrong.plant_gain / K - 1) > 0.15
    assert abs(wrong.plant_gain) > abs(K)


def test_plant_models_agree():
    gain, gamma, p, a1, a0 = -0.9, 240.0, -14.7, 0.3, 62.0
    result = PlantIdentification(
        plant_gain=gain, servo_gain=gamma, servo_pole=p, pendulum_a1=a1, pendulum_a0=a0, steps=[]
    )
    tf, ss = result.transfer_function, result.state_space
    # Same characteristic polynomial; the double servo pole makes the eigenvalues themselves
    # sensitive at the sqrt(machine epsilon) level, hence the absolute tolerance on them.
    expected_den = np.polymul([1, -2 * p, p**2], [1, a1, a0])
    np.testing.assert_allclose(np.poly(np.asarray(ss.A)), expected_den, rtol=1e-10)
    np.testing.assert_allclose(tf.den[0][0] / tf.den[0][0][0], expected_den, rtol=1e-12)
    np.testing.assert_allclose(
        np.sort_complex(np.linalg.eigvals(np.asarray(ss.A))),
        np.sort_complex(tf.poles()),
        atol=1e-5,
    )
    for w in (0.5, 7.9, 14.7, 60.0):
        s = 1j * w
        by_hand = gain * gamma * s**2 / ((s - p) ** 2 * (s**2 + a1 * s + a0))
        assert complex(tf(s)) == pytest.approx(by_hand, rel=1e-10)
        assert complex(ss(s)) == pytest.approx(by_hand, rel=1e-8)
    assert result.numerator_gain == pytest.approx(gain * gamma, rel=1e-15)


# =========================================================================== identify_rig
def test_identify_rig_on_the_shipped_data():
    rig = identify_rig(pendulab.DATA_DIR)
    assert rig.plant.servo_pole == rig.servo.pole
    assert rig.plant.servo_gain == rig.servo.gain
    assert rig.plant.pendulum_a0 == rig.pendulum.denominator[1]
    assert len(rig.servo.steps) == 4 and len(rig.plant.steps) == 4
    assert all("servo_step_" in s.source for s in rig.servo.steps)
    assert all("plant_step_" in s.source for s in rig.plant.steps)
    assert rig.pendulum.source.endswith("pendulum_free_response.csv")
    # The damping is refitted on the steps by default: a1 moves away from the free response's.
    assert rig.plant.pendulum_a1 != rig.pendulum.denominator[0]
    assert 0 < rig.plant.pendulum_a1 < 5 * rig.pendulum.denominator[0]
    # Without the refit a1 is the free response's, and K lands further from the truth behind data/.
    plain = identify_rig(pendulab.DATA_DIR, fit_pendulum_damping=False)
    assert plain.plant.pendulum_a1 == rig.pendulum.denominator[0]
    truth = REFERENCE_TRUTH.plant_gain
    assert abs(rig.plant.plant_gain - truth) < abs(plain.plant.plant_gain - truth)
    assert rig.plant.plant_gain == pytest.approx(truth, rel=0.1)


def test_identify_rig_on_an_empty_folder(tmp_path):
    with pytest.raises(MissingFileError) as error:
        identify_rig(tmp_path)
    assert str(tmp_path) in str(error.value)
    assert "servo_step_*.csv" in str(error.value)
    assert "\n" not in str(error.value)


def test_identify_rig_without_plant_steps(tmp_path):
    for path in pendulab.DATA_DIR.glob("servo_step_*.csv"):
        shutil.copy(path, tmp_path)
    shutil.copy(pendulab.data_path("pendulum_free_response.csv"), tmp_path)
    with pytest.raises(MissingFileError) as error:
        identify_rig(tmp_path)
    assert str(tmp_path) in str(error.value) and "plant_step_*.csv" in str(error.value)


def test_identify_rig_without_the_free_response(tmp_path):
    for pattern in ("servo_step_*.csv", "plant_step_*.csv"):
        for path in pendulab.DATA_DIR.glob(pattern):
            shutil.copy(path, tmp_path)
    with pytest.raises(MissingFileError, match="pendulum_free_response.csv"):
        identify_rig(tmp_path)
