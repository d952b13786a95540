"""Identification accuracy on recordings synthesized from known truths, and on the shipped data.

The truths deliberately differ from the report's rig, so that an estimator
tuned to the shipped numbers would not pass. Sensor noise is white with a
standard deviation of 0.1 degree (``NOISE_SD``) unless stated otherwise.
"""

from __future__ import annotations

import numpy as np
import pytest
from conftest import NOISE_SD, pendulum_recording, servo_recording
from pendulab.plants import second_order_poles
from pendulab.synthesis import (
    Experiment,
    ImuTruth,
    PendulumTruth,
    PotentiometerTruth,
    ServoTruth,
    TruthModel,
    simulate_experiment,
)
from scipy.optimize import brentq

import pendulab
from pendulab.data import Recording, load_recording
from pendulab.identification import (
    CRITICAL_SETTLING_CONSTANT,
    ar2_instrumental_variables,
    ar2_least_squares,
    ar_discrete_poles,
    discrete_to_continuous_poles,
    fit_critically_damped_servo,
    fit_damped_sinusoid,
    fit_free_servo,
    fit_settling_time_rule,
    identify_pendulum,
    identify_plant,
    identify_servo,
)
from pendulab.published import get


def natural_frequency_and_damping(poles):
    """omega_n = sqrt(p1 p2), zeta = -(p1 + p2) / (2 omega_n): valid for complex or real pairs."""
    p1, p2 = np.asarray(poles, complex)
    wn = float(np.sqrt(np.real(p1 * p2)))
    return wn, float(-np.real(p1 + p2) / (2 * wn))


def ar_estimate(theta, sample_time, estimator):
    return natural_frequency_and_damping(
        discrete_to_continuous_poles(ar_discrete_poles(estimator(theta)), sample_time)
    )


# =========================================================================== pendulum
PENDULUM_CASES = [
    # omega_n (rad/s), zeta, Ts (s), release angle (rad)
    (5.0, 0.05, 0.02, 0.3),
    (12.0, 0.01, 0.005, 0.2),
    (3.0, 0.005, 0.01, 0.2),
    (9.0, 0.02, 0.01, 0.1),
]


@pytest.mark.parametrize("wn, zeta, ts, angle", PENDULUM_CASES)
@pytest.mark.parametrize("seed", [11, 12])
def test_identify_pendulum_accuracy(wn, zeta, ts, angle, seed):
    recording = pendulum_recording(
        wn, zeta, ts, angle=angle, duration=20.0, noise=NOISE_SD, seed=seed
    )
    result = identify_pendulum(recording)
    assert result.natural_frequency == pytest.approx(wn, rel=0.005)
    assert result.damping_ratio == pytest.approx(zeta, rel=0.10)
    assert result.sample_time == pytest.approx(ts)
    # The model and denominators are built from the same estimate.
    a1, a0 = result.denominator
    assert a1 == pytest.approx(2 * zeta * wn, rel=0.11)
    assert a0 == pytest.approx(wn**2, rel=0.011)


def test_identify_pendulum_tolerates_an_offset():
    # A constant offset of the rest angle (sensor mounting) must not move omega_n or zeta.
    wn, zeta, ts = 6.0, 0.03, 0.01
    recording = pendulum_recording(wn, zeta, ts, angle=0.2, seed=5)
    shifted = Recording.from_arrays(
        "offset", kind="pendulum", t=recording.t, theta=recording["theta"] + 0.05
    )
    fit = identify_pendulum(shifted).fit
    assert fit.natural_frequency == pytest.approx(wn, rel=0.005)
    assert fit.damping_ratio == pytest.approx(zeta, rel=0.10)
    assert fit.offset == pytest.approx(0.05, abs=1e-3)


@pytest.mark.parametrize("wn, zeta, angle", [(7.9, 0.01, 0.1), (3.0, 0.005, 0.2)])
def test_ar_least_squares_is_badly_biased_by_white_noise(wn, zeta, angle):
    ts = 0.01
    recording = pendulum_recording(wn, zeta, ts, angle=angle, noise=NOISE_SD, seed=21)
    theta = recording["theta"]
    wn_ols, zeta_ols = ar_estimate(theta, ts, ar2_least_squares)
    assert abs(wn_ols / wn - 1) > 0.20
    assert zeta_ols > 2 * zeta
    # identify_pendulum keeps the report's AR(2) numbers beside the unbiased fit.
    result = identify_pendulum(recording)
    np.testing.assert_allclose(result.ar_coefficients, ar2_least_squares(theta), rtol=1e-12)
    wn_report, _ = natural_frequency_and_damping(result.ar_continuous_poles)
    assert wn_report == pytest.approx(wn_ols, rel=1e-9)
    assert abs(result.natural_frequency / wn - 1) < 0.005
    # Instrumental variables are much less biased than ordinary least squares.
    wn_iv, zeta_iv = ar_estimate(theta, ts, ar2_instrumental_variables)
    assert abs(wn_iv - wn) < abs(wn_ols - wn) / 2
    assert abs(zeta_iv - zeta) < abs(zeta_ols - zeta)


@pytest.mark.parametrize(
    "wn, zeta, ts", [(5.0, 0.05, 0.02), (12.0, 0.01, 0.005), (3.0, 0.005, 0.01)]
)
def test_ar_without_noise_recovers_exact_poles(wn, zeta, ts):
    # Tiny swing: sin(theta) = theta to ~1e-7; the integrator is accurate to ~1e-10.
    recording = pendulum_recording(wn, zeta, ts, angle=1e-3, noise=0.0, duration=10.0)
    poles = discrete_to_continuous_poles(
        ar_discrete_poles(ar2_least_squares(recording["theta"])), ts
    )
    truth = second_order_poles(wn, zeta)
    truth = truth[np.argsort(-truth.imag)]
    np.testing.assert_allclose(poles, truth, rtol=0, atol=1e-5 * wn)
    # The exact discrete poles are exp(p Ts) (zero-order hold of a free response).
    np.testing.assert_allclose(
        ar_discrete_poles(ar2_least_squares(recording["theta"])), np.exp(truth * ts), atol=1e-7
    )


@pytest.mark.parametrize(
    "sigma, wd, ts", [(0.18, 7.87, 0.01), (0.5, 20.0, 0.002), (0.02, 3.0, 0.05)]
)
def test_ar2_is_exact_on_a_sampled_damped_cosine(sigma, wd, ts):
    t = np.arange(3000) * ts
    x = np.exp(-sigma * t) * np.cos(wd * t)
    c1_true = 2 * np.exp(-sigma * ts) * np.cos(wd * ts)
    c2_true = -np.exp(-2 * sigma * ts)
    for estimator in (ar2_least_squares, ar2_instrumental_variables):
        c1, c2 = estimator(x)
        assert c1 == pytest.approx(c1_true, abs=1e-9)
        assert c2 == pytest.approx(c2_true, abs=1e-9)
    z = ar_discrete_poles([c1_true, c2_true])
    assert z[0].imag > 0 > z[1].imag
    np.testing.assert_allclose(z[0], np.exp(complex(-sigma, wd) * ts), rtol=1e-12)
    s = discrete_to_continuous_poles(z, ts)
    np.testing.assert_allclose(s, [complex(-sigma, wd), complex(-sigma, -wd)], rtol=1e-9)


def test_ar2_instrumental_variables_rejects_bad_lag():
    with pytest.raises(ValueError):
        ar2_instrumental_variables(np.cos(np.arange(100) * 0.1), lag=0)


def test_damped_sinusoid_fit_on_known_curve():
    t = 0.5 + np.arange(1500) * 0.01  # does not start at 0: the fit's time origin is t[0]
    sigma, wd, a, b, c = 0.25, 6.0, 0.12, -0.03, 0.004
    tau = t - t[0]
    x = np.exp(-sigma * tau) * (a * np.cos(wd * tau) + b * np.sin(wd * tau)) + c
    fit = fit_damped_sinusoid(t, x)
    assert fit.decay_rate == pytest.approx(sigma, rel=1e-6)
    assert fit.damped_frequency == pytest.approx(wd, rel=1e-8)
    assert fit.natural_frequency == pytest.approx(np.hypot(sigma, wd), rel=1e-8)
    assert fit.damping_ratio == pytest.approx(sigma / np.hypot(sigma, wd), rel=1e-6)
    assert (fit.amplitude_cos, fit.amplitude_sin, fit.offset) == pytest.approx((a, b, c), abs=1e-8)
    np.testing.assert_allclose(fit.evaluate(t), x, atol=1e-8)
    np.testing.assert_allclose(fit.poles, [complex(-sigma, wd), complex(-sigma, -wd)], rtol=1e-6)


def test_reported_uncertainty_is_honest():
    """Over 20 noise draws, the spread of the estimates matches the reported standard deviation.

    For 20 draws the sample standard deviation is within a factor 2 of the true one
    with probability > 0.999, so the check is safe and still fails if the
    reported value is off by a factor of 2 or more.
    """
    wn, zeta, ts = 5.0, 0.05, 0.02
    truth = TruthModel(
        pendulum=PendulumTruth(wn, zeta, quadratic_drag=0.0),
        imu=ImuTruth(white_noise=NOISE_SD, complementary_filter=False),
        sample_time=ts,
    )
    # A small swing keeps the model linear, so the residuals are the white sensor noise.
    experiment = Experiment("free", "pendulum", 20.0, initial_angle=0.05)
    wns, wn_stds, zetas, zeta_stds = [], [], [], []
    for seed in range(100, 120):
        frame = simulate_experiment(truth, experiment, seed=seed)
        fit = fit_damped_sinusoid(frame["t"].to_numpy(), frame["theta"].to_numpy())
        wns.append(fit.natural_frequency)
        wn_stds.append(fit.natural_frequency_std)
        zetas.append(fit.damping_ratio)
        zeta_stds.append(fit.damping_ratio_std)
        assert fit.residual_std == pytest.approx(NOISE_SD, rel=0.1)
    ratio_wn = np.std(wns, ddof=1) / np.mean(wn_stds)
    ratio_zeta = np.std(zetas, ddof=1) / np.mean(zeta_stds)
    assert 0.5 < ratio_wn < 2.0
    assert 0.5 < ratio_zeta < 2.0
    # And the estimates scatter around the truth, not around something else.
    assert abs(np.mean(wns) - wn) < 4 * np.mean(wn_stds)


# =========================================================================== servo
SERVO_CASES = [
    # pole (rad/s), DC gain, dead time (s), Ts (s)
    (-10.0, 0.95, 0.035, 0.005),
    (-20.0, 1.2, 0.012, 0.02),
    (-8.0, 1.0, 0.08, 0.01),
]
COMMANDS = [np.pi / 6, -np.pi / 9]


@pytest.mark.parametrize("pole, dc, delay, ts", SERVO_CASES)
@pytest.mark.parametrize("command", COMMANDS, ids=["plus_pi_6", "minus_pi_9"])
def test_critically_damped_servo_fit(pole, dc, delay, ts, command):
    recording = servo_recording(pole, dc, delay, ts, command, noise=NOISE_SD, seed=31)
    fit = fit_critically_damped_servo(recording)
    assert fit.pole == pytest.approx(pole, rel=0.03)
    assert fit.dc_gain == pytest.approx(dc, rel=0.02)
    assert abs(fit.delay - delay) <= ts
    assert fit.gain == pytest.approx(fit.dc_gain * fit.pole**2, rel=1e-12)
    assert fit.rms_error == pytest.approx(NOISE_SD, rel=0.2)


def test_servo_step_from_a_non_zero_level():
    # A linear servo holding u0 sits at phi = dc u0; a step of size c from there moves like a step from 0.
    pole, dc, delay, ts, u0, c = -14.0, 1.1, 0.04, 0.01, 0.3, -np.pi / 6
    base = servo_recording(pole, dc, delay, ts, c, seed=33)
    shifted = Recording.from_arrays(
        "shifted", kind="servo", t=base.t, u=base["u"] + u0, phi=base["phi"] + dc * u0
    )
    fit = fit_critically_damped_servo(shifted)
    assert fit.pole == pytest.approx(pole, rel=0.03)
    assert fit.dc_gain == pytest.approx(dc, rel=0.02)
    assert abs(fit.delay - delay) <= ts


def test_critically_damped_servo_fit_with_negative_gain():
    # A reversed potentiometer: the critically damped fit allows a negative DC gain.
    recording = servo_recording(-12.0, -0.9, 0.03, 0.01, 0.4, seed=32)
    fit = fit_critically_damped_servo(recording)
    assert fit.pole == pytest.approx(-12.0, rel=0.03)
    assert fit.dc_gain == pytest.approx(-0.9, rel=0.02)
    assert abs(fit.delay - 0.03) <= 0.01


def test_free_servo_fit_with_negative_gain():
    recording = servo_recording(-12.0, -0.9, 0.0, 0.01, 0.4, noise=0.0)
    fit = fit_free_servo(recording)
    assert fit.dc_gain == pytest.approx(-0.9, rel=0.02)


def test_critical_fit_without_delay_estimation():
    recording = servo_recording(-12.0, 1.0, 0.0, 0.01, 0.5, noise=0.0)
    fit = fit_critically_damped_servo(recording, estimate_delay=False)
    assert fit.delay == 0.0
    assert fit.pole == pytest.approx(-12.0, rel=1e-6)
    assert fit.dc_gain == pytest.approx(1.0, rel=1e-6)


def test_identify_servo_averages_per_step_fits():
    pole, dc, ts = -10.0, 0.95, 0.01
    steps = [(np.pi / 6, 0.021, 41), (-np.pi / 6, 0.058, 42), (np.pi / 9, 0.037, 43)]
    recordings = [servo_recording(pole, dc, d, ts, u, seed=s) for u, d, s in steps]
    result = identify_servo(recordings)
    singles = [fit_critically_damped_servo(r) for r in recordings]
    assert len(result.steps) == 3
    assert [s.source for s in result.steps] == [r.source for r in recordings]
    assert result.pole == pytest.approx(np.mean([f.pole for f in singles]), rel=1e-12)
    assert result.gain == pytest.approx(
        np.mean([f.dc_gain * f.pole**2 for f in singles]), rel=1e-12
    )
    assert result.delay == pytest.approx(max(f.delay for f in singles), rel=1e-12)
    assert result.dc_gain == pytest.approx(result.gain / result.pole**2, rel=1e-12)
    # ... and the averages are right.
    assert result.pole == pytest.approx(pole, rel=0.03)
    assert result.gain == pytest.approx(dc * pole**2, rel=0.07)
    assert abs(result.delay - 0.058) <= ts
    for step, (u, _, _) in zip(result.steps, steps, strict=False):
        assert step.step.amplitude == pytest.approx(u)
        assert step.step.time == pytest.approx(1.0)


def test_identify_servo_needs_recordings():
    with pytest.raises(ValueError):
        identify_servo([])


@pytest.mark.parametrize("pole, delay", [(-10.0, 0.035), (-8.0, 0.08), (-15.0, 0.05)])
def test_free_fit_of_delayed_critical_response_is_underdamped(pole, delay):
    # The report's observation (§2.3.1): without a dead time the two-pole fit comes out complex.
    recording = servo_recording(pole, 1.0, delay, 0.01, np.pi / 6, seed=51)
    free = fit_free_servo(recording)
    p1, p2 = free.poles
    assert p1.imag > 0.1 * abs(p1.real)
    assert p2 == pytest.approx(np.conj(p1))
    assert free.overshoot > 0
    assert free.damping_ratio < 1
    # The overshoot is the textbook exp(-pi zeta / sqrt(1 - zeta^2)) of the fitted pair.
    zeta = free.beta / (2 * np.sqrt(free.alpha))
    assert free.overshoot == pytest.approx(
        100 * np.exp(-np.pi * zeta / np.sqrt(1 - zeta**2)), rel=1e-9
    )
    assert free.dc_gain == pytest.approx(1.0, rel=0.02)


def test_free_fit_without_delay_recovers_the_double_pole():
    pole = -12.0
    recording = servo_recording(pole, 1.1, 0.0, 0.01, 0.5, noise=0.0)
    free = fit_free_servo(recording)
    for p in free.poles:
        assert abs(p.imag) <= 0.03 * abs(pole)
        assert p.real == pytest.approx(pole, rel=0.03)
    assert free.beta == pytest.approx(-2 * pole, rel=0.01)
    assert free.alpha == pytest.approx(pole**2, rel=0.01)
    assert free.dc_gain == pytest.approx(1.1, rel=1e-3)
    assert free.overshoot < 0.01


def test_critical_settling_constant():
    x = brentq(lambda x: (1 + x) * np.exp(-x) - 0.02, 1.0, 20.0)
    assert CRITICAL_SETTLING_CONSTANT == pytest.approx(x, rel=1e-4)


def test_settling_time_rule_on_a_double_pole():
    pole, ts = -12.0, 0.01
    recording = servo_recording(pole, 1.0, 0.0, ts, 0.5, noise=0.0)
    rule = fit_settling_time_rule(recording)
    x = brentq(lambda x: (1 + x) * np.exp(-x) - 0.02, 1.0, 20.0)
    # The first sample inside the 2 % band for good: between x/omega and one sample later.
    assert x / -pole <= rule.settling_time <= x / -pole + ts + 1e-12
    assert rule.pole == pytest.approx(-4.0 / rule.settling_time)
    # The report's -4/t_s underestimates |p| by the factor 4 / 5.834.
    assert rule.pole == pytest.approx(pole * 4 / x, rel=0.03)
    assert rule.pole_exact == pytest.approx(pole, rel=0.03)
    assert rule.dc_gain == pytest.approx(1.0, rel=1e-6)


# =========================================================================== full plant
def test_identify_plant_recovers_gain_and_delays():
    wn, zeta, pole, dc, K, ts = 6.5, 0.02, -12.0, 1.05, -0.7, 0.01
    truth = TruthModel(
        pendulum=PendulumTruth(wn, zeta, quadratic_drag=0.0),
        servo=ServoTruth(pole_ccw=pole, pole_cw=pole, dc_gain_ccw=dc, dc_gain_cw=dc),
        imu=ImuTruth(white_noise=NOISE_SD, complementary_filter=False),
        potentiometer=PotentiometerTruth(noise=NOISE_SD, resolution=0.0),
        plant_gain=K,
        sample_time=ts,
    )
    # Small commands keep the pendulum within a few degrees (linear); delays off the grid.
    steps = [(0.05, 0.023), (-0.05, 0.047), (0.08, 0.061), (-0.08, 0.034)]
    recordings = []
    for i, (u, delay) in enumerate(steps):
        frame = simulate_experiment(
            truth, Experiment(f"plant{i}", "plant", 8.0, command=u, delay=delay), seed=60 + i
        )
        recordings.append(
            Recording.from_arrays(
                f"plant{i}", kind="plant", t=frame["t"], u=frame["u"], theta=frame["theta"]
            )
        )
    gamma = dc * pole**2
    result = identify_plant(recordings, gamma, pole, 2 * zeta * wn, wn**2)
    assert result.plant_gain == pytest.approx(K, rel=0.03)
    assert result.numerator_gain == pytest.approx(result.plant_gain * gamma, rel=1e-12)
    for fit, (u, delay) in zip(result.steps, steps, strict=False):
        assert abs(fit.delay - delay) <= ts
        assert fit.gain == pytest.approx(K, rel=0.05)
        assert fit.step.amplitude == pytest.approx(u)
    assert result.delay == max(f.delay for f in result.steps)
    # K is the least-squares gain over all steps at once: sum <y, y1> / sum <y1, y1>.
    num = sum(f.measured @ f.unit_response for f in result.steps)
    den = sum(f.unit_response @ f.unit_response for f in result.steps)
    assert result.plant_gain == pytest.approx(num / den, rel=1e-12)


def test_identify_plant_needs_recordings():
    with pytest.raises(ValueError):
        identify_plant([], 100.0, -10.0, 0.3, 60.0)


# =========================================================================== shipped data
SERVO_FILES = [
    "servo_step_plus_pi_6.csv",
    "servo_step_minus_pi_6.csv",
    "servo_step_plus_pi_9.csv",
    "servo_step_minus_pi_9.csv",
]
PLANT_FILES = [name.replace("servo", "plant") for name in SERVO_FILES]


def published(key):
    return get(key).value


@pytest.fixture(scope="module")
def shipped_pendulum():
    return identify_pendulum(
        load_recording(pendulab.data_path("pendulum_free_response.csv"), "pendulum")
    )


@pytest.fixture(scope="module")
def shipped_servo():
    return identify_servo([load_recording(pendulab.data_path(n), "servo") for n in SERVO_FILES])


@pytest.fixture(scope="module")
def shipped_plant(shipped_pendulum, shipped_servo):
    # As the report does: the averaged critically damped servo and the AR(2) pendulum denominator.
    a1, a0 = shipped_pendulum.ar_denominator
    recordings = [load_recording(pendulab.data_path(n), "plant") for n in PLANT_FILES]
    return identify_plant(recordings, shipped_servo.gain, shipped_servo.pole, a1, a0)


class TestShippedData:
    """The shipped recordings, analysed the report's way, give the report's numbers."""

    @pytest.fixture
    def pendulum(self, shipped_pendulum):
        return shipped_pendulum

    @pytest.fixture
    def servo(self, shipped_servo):
        return shipped_servo

    @pytest.fixture
    def plant(self, shipped_plant):
        return shipped_plant

    def test_ar_coefficients(self, pendulum):
        c1, c2 = pendulum.ar_coefficients
        assert c1 == pytest.approx(published("pendulum.ar_c1"), rel=0.005)
        assert c2 == pytest.approx(published("pendulum.ar_c2"), rel=0.005)

    def test_ar_continuous_pole(self, pendulum):
        p = pendulum.ar_continuous_poles[0]
        assert p.imag == pytest.approx(published("pendulum.pole_imag"), rel=0.01)
        assert p.real == pytest.approx(published("pendulum.pole_real"), rel=0.15)

    def test_ar_denominator_from_ar_poles(self, pendulum):
        p = pendulum.ar_continuous_poles[0]
        a1, a0 = pendulum.ar_denominator
        assert a1 == pytest.approx(-2 * p.real, rel=1e-12)
        assert a0 == pytest.approx(p.real**2 + p.imag**2, rel=1e-12)
        assert a0 == pytest.approx(published("pendulum.a0"), rel=0.02)

    def test_critically_damped_servo(self, servo):
        assert servo.pole == pytest.approx(published("servo.pole"), rel=0.05)
        assert servo.gain == pytest.approx(published("servo.gain"), rel=0.05)

    def test_free_fit_poles_complex_for_every_step(self, servo):
        assert len(servo.steps) == 4
        for step in servo.steps:
            p1, p2 = step.free.poles
            assert p1.imag > 0 and p2.imag < 0, step.source
            assert step.free.overshoot > 0

    def test_worst_dead_time(self, servo):
        # The report's worst observed dead time is 0.06 s (§2.4.3).
        assert servo.delay == pytest.approx(published("delay.worst"), abs=0.01)

    def test_plant_gain(self, plant):
        expected = published("plant.numerator") / published("servo.gain")
        assert plant.plant_gain == pytest.approx(expected, rel=0.05)
        assert len(plant.steps) == 4
        assert all(0.0 <= s.delay <= 0.15 for s in plant.steps)
