"""The nonlinear free-swing fit (:mod:`pendulab.identification.free_swing`) and its integrator
(:mod:`pendulab.identification.swing_model`), on truths unlike the report's pendulum.

The truths are synthesized by :func:`pendulab.servo_pendulum.truth.free_swing`, an independent
integrator (``solve_ivp``, DOP853, exact stick-slip events), read by a 0.09-degree encoder or by an
ideal sensor with 0.1-degree white noise, 5 s at 1 kHz, starting mid-swing (0.1-0.6 s after the
release). Whole file: ~15 s on this (busy, 2-core) machine.
"""

from __future__ import annotations

import json

import numpy as np
import pytest
from helpers import NOISE_SD, one_line, white_noise_imu

from pendulab.identification.free_swing import fit_free_swing
from pendulab.identification.swing_model import swing_trajectory
from pendulab.sensors import Encoder
from pendulab.servo_pendulum.experiments import Experiment, simulate_experiment
from pendulab.servo_pendulum.truth import REFERENCE_IMU, PendulumTruth, TruthModel, free_swing

STEP = np.deg2rad(0.09)  # the encoder
VISCOUS = PendulumTruth(9.4, 0.01, 0.0, 0.0)
COULOMB = PendulumTruth(9.4, 0.0, 0.0, 0.4)
QUADRATIC = PendulumTruth(9.4, 0.0, 0.02, 0.0)
MIXED = PendulumTruth(10.9, 0.004, 0.0, 0.35)  # viscous + dry, as the rig


def swing(pendulum, degrees, sensor, *, seed=0, start=0.37, duration=5.0, dt=1e-3, zero=-0.05):
    """A free swing of ``pendulum`` released at ``degrees``, recorded from ``start`` s on."""
    encoder = Encoder(STEP, zero_angle=zero) if sensor == "encoder" else None
    imu = REFERENCE_IMU if sensor == "imu" else white_noise_imu(NOISE_SD)
    truth = TruthModel(pendulum=pendulum, imu=imu, sample_time=dt, seed=seed, encoder=encoder)
    experiment = Experiment(
        "swing", "pendulum", duration, initial_angle=np.deg2rad(degrees), recording_start=start
    )
    frame = simulate_experiment(truth, experiment)
    return frame["t"].to_numpy(), frame["theta"].to_numpy()


# ------------------------------------------------------------------ the integrator
@pytest.mark.parametrize(
    "pendulum, degrees",
    [(VISCOUS, 150.0), (COULOMB, 20.0), (PendulumTruth(9.4, 0.005, 0.02, 0.3), 150.0)],
)
def test_swing_model_agrees_with_solve_ivp(pendulum, degrees):
    # Released at rest at t = 0.3 s; before that the model integrates backwards (the truth is
    # held at the release angle there, so only t >= 0.3 s is compared).
    t = np.arange(0.0, 5.0, 0.0105)
    release = 0.3
    truth, _ = free_swing(pendulum, np.deg2rad(degrees), np.clip(t - release, 0.0, None))
    p = [*vars(pendulum).values(), 0.0, np.deg2rad(degrees), release]
    angle, _, _, _ = swing_trajectory(p, t, 2 * np.pi / 9.4 / 64, sensitivities=False)
    # measured 4.2e-6, 6.9e-6, 1.7e-5 rad (RK4 at 64 steps per period over 5 s)
    assert np.max(np.abs(angle - truth)[t >= release]) < 5e-5


@pytest.mark.parametrize("mu", [0.3, 1.5])
def test_swing_model_sensitivities_are_central_differences(mu):
    # mu = 1.5 rad/s^2 sticks at 20 degrees within 5 s: the frozen sensitivities too.
    p = np.array([9.4, 0.005, 0.02, mu, 0.01, np.deg2rad(20.0), 0.3])
    t = np.arange(0.0, 5.0, 0.0105)
    step = 2 * np.pi / 9.4 / 64
    _, rate, s_angle, s_rate = swing_trajectory(p, t, step)
    for i in range(7):
        d = 1e-6 * max(1.0, abs(p[i]))
        plus, minus = p.copy(), p.copy()
        plus[i] += d
        minus[i] -= d
        a1, r1, _, _ = swing_trajectory(plus, t, step, sensitivities=False)
        a2, r2, _, _ = swing_trajectory(minus, t, step, sensitivities=False)
        # measured at most 9e-6 of each column's largest value (differencing error)
        scale = np.abs(s_angle[:, i]).max()
        np.testing.assert_allclose((a1 - a2) / (2 * d), s_angle[:, i], atol=3e-5 * scale)
        scale = max(np.abs(s_rate[:, i]).max(), 1e-9)
        np.testing.assert_allclose((r1 - r2) / (2 * d), s_rate[:, i], atol=3e-5 * scale)
    if mu > 1.0:  # stuck for good, as omega_n^2 |sin theta| <= mu says
        assert np.all(rate[-100:] == 0.0)


# ------------------------------------------------------------------ acceptance
# Release, law and sensor; every fit starts mid-swing (0.37 s after the release). Measured over
# this grid: omega_n within 2.3e-5 (relative), the friction coefficient within 1.0e-3, the right
# law every time, |error| / sigma of omega_n at most 1.9. Tolerances: 3x the worst measured (the
# issue asks 0.5 % and 10 %).
GRID = [
    (degrees, pendulum, law, sensor)
    for degrees in (20.0, 60.0, 100.0, 150.0)
    for (pendulum, law), sensor in zip(
        [(VISCOUS, "viscous"), (COULOMB, "coulomb"), (QUADRATIC, "quadratic")],
        ("encoder", "noise", "encoder")
        if degrees in (20.0, 100.0)
        else ("noise", "encoder", "noise"),
        strict=True,
    )
]
COEFFICIENT = {
    "viscous": "damping_ratio",
    "coulomb": "coulomb_friction",
    "quadratic": "quadratic_drag",
}


@pytest.mark.parametrize("degrees, pendulum, law, sensor", GRID)
def test_fit_recovers_the_truth_from_any_release(degrees, pendulum, law, sensor):
    t, theta = swing(pendulum, degrees, sensor)
    fit = fit_free_swing(t, theta)
    assert fit.friction_law == law
    assert fit.friction_terms == (law,)
    assert abs(fit.natural_frequency / pendulum.natural_frequency - 1) < 7e-5
    name = COEFFICIENT[law]
    truth = getattr(pendulum, name)
    assert abs(getattr(fit, name) / truth - 1) < 3e-3
    # The other coefficients are exactly zero (left out), with the model-choice spread as sigma.
    for other in set(COEFFICIENT.values()) - {name}:
        assert getattr(fit, other) == 0.0
    # The stated sigma covers the error (each within 4 sigma; the coverage test is below).
    assert abs(fit.natural_frequency - pendulum.natural_frequency) < 4 * fit.natural_frequency_std
    # The largest swing recorded, against the truth's: measured within 4.2e-4 rad.
    angle, _ = free_swing(pendulum, np.deg2rad(degrees), 0.37 + t)
    assert fit.amplitude == pytest.approx(np.max(np.abs(angle)), abs=1.3e-3)


@pytest.mark.parametrize("sensor", ["noise", "encoder"])
def test_mixed_friction_at_large_amplitude(sensor):
    # Viscous plus dry friction, the rig, at 100 degrees: measured zeta within 0.9 %,
    # mu within 2.4 % and omega_n within 1.1e-5 (noise; the encoder's are smaller).
    t, theta = swing(MIXED, 100.0, sensor, seed=3)
    fit = fit_free_swing(t, theta)
    assert fit.friction_terms == ("viscous", "coulomb")
    assert fit.friction_law == "mixed"
    assert fit.natural_frequency == pytest.approx(10.9, rel=3.5e-5)
    assert fit.damping_ratio == pytest.approx(0.004, rel=0.03)
    assert fit.coulomb_friction == pytest.approx(0.35, rel=0.075)


def test_three_releases_of_one_pendulum_agree():
    # The issue: one pendulum, an encoder, first recorded extrema of ~64, 136 and 157 degrees.
    # Measured spread of omega_n 7e-6 (relative), each within 1 sigma.
    estimates = []
    for degrees, start, first in ((66.0, 0.23, 64.6), (142.0, 0.41, 136.2), (175.0, 0.5, 156.6)):
        t, theta = swing(MIXED, degrees, "encoder", start=start, zero=0.03)
        fit = fit_free_swing(t, theta)
        assert np.rad2deg(fit.amplitude) == pytest.approx(first, abs=0.1)
        estimates.append(fit.natural_frequency)
        assert fit.natural_frequency == pytest.approx(10.9, abs=3 * fit.natural_frequency_std)
    assert np.ptp(estimates) / np.mean(estimates) < 2e-5


def test_initial_state_offset_and_simulation_match_the_truth():
    start = 0.37
    t, theta = swing(MIXED, 100.0, "noise", seed=5, start=start)
    fit = fit_free_swing(t, theta)
    angle, rate = free_swing(MIXED, np.deg2rad(100.0), start + t)
    # The recording starts mid-swing: the state at its first sample is estimated.
    assert abs(fit.initial_angle - angle[0]) < 4 * fit.initial_angle_std
    assert abs(fit.initial_rate - rate[0]) < 4 * fit.initial_rate_std
    assert abs(rate[0]) > 1.0  # really mid-swing
    assert abs(fit.offset) < 4 * fit.offset_std  # an ideal sensor has no offset
    # The fitted swing is the noiseless truth: measured 9e-5 rad rms, against 1.7e-3 of noise.
    assert np.sqrt(np.mean((fit.simulate(t) - angle) ** 2)) < 3e-4


def test_encoder_offset_is_the_reading_at_rest():
    # floor((theta - zero) / step) * step reads -zero - step/2 on average at theta = 0.
    t, theta = swing(COULOMB, 60.0, "encoder", zero=0.07)
    fit = fit_free_swing(t, theta)
    # measured 1.1e-5 rad off -zero - step/2
    assert fit.offset == pytest.approx(-0.07 - STEP / 2, abs=5e-5)


def test_a_swing_that_sticks_is_fitted_to_its_stop():
    # 20 degrees with mu = 2 rad/s^2: 0.09 rad lost per cycle, stuck 2.68 s after the release.
    pendulum = PendulumTruth(9.4, 0.0, 0.0, 2.0)
    t, theta = swing(pendulum, 20.0, "encoder", start=0.2)
    fit = fit_free_swing(t, theta, friction="coulomb")
    assert np.ptp(theta[-1000:]) == 0.0  # the record's last second is still
    # measured: omega_n within 8.3e-5, mu within 2.8e-3
    assert fit.natural_frequency == pytest.approx(9.4, rel=2.5e-4)
    assert fit.coulomb_friction == pytest.approx(2.0, rel=8.5e-3)
    still = fit.simulate(t[-1000:])
    assert np.ptp(still) == 0.0


# ------------------------------------------------------------------ honest uncertainties
def _coverage(sensor, degrees, repetitions, **kwargs):
    """z = error / sigma of omega_n, zeta and mu over seeded releases (angle, start, offset)."""
    z = []
    for seed in range(repetitions):
        rng = np.random.default_rng(seed)
        t, theta = swing(
            PendulumTruth(9.4, 0.005, 0.0, 0.2),
            degrees + rng.uniform(-3, 3),
            sensor,
            seed=seed,
            start=rng.uniform(0.1, 0.6),
            zero=rng.uniform(-0.1, 0.1),
            **kwargs,
        )
        fit = fit_free_swing(t, theta, scale_uncertainty=0.01 if sensor == "imu" else 0.0)
        z.append(
            [
                (fit.natural_frequency - 9.4) / fit.natural_frequency_std,
                (fit.damping_ratio - 0.005) / fit.damping_ratio_std,
                (fit.coulomb_friction - 0.2) / fit.coulomb_friction_std,
            ]
        )
    return np.abs(np.array(z))


@pytest.mark.parametrize("sensor, degrees", [("noise", 60.0), ("encoder", 100.0)])
def test_stated_sigma_covers_the_error(sensor, degrees):
    # ~4 s each on this machine (20 fits of 5 s at 1 kHz, friction="auto"). Over 50-100
    # repetitions at 20-150 degrees the 2-sigma coverage measured 93-100 % and the rms of z
    # 0.6-1.1 (1-sigma coverage 60-90 %); for these 20, 95-100 %.
    z = _coverage(sensor, degrees, 20)
    assert np.mean(z <= 2.0, axis=0).min() >= 0.9
    assert np.all(np.sqrt(np.mean(z**2, axis=0)) > 0.3)  # and sigma is not absurdly wide


def test_sensor_gain_uncertainty_covers_a_filtering_imu():
    # The rig's complementary filter reads the swing 0.9 % small: at 60 degrees that moves
    # omega_n by 0.07 %, ~17 of its noise-only sigmas (measured). With scale_uncertainty=0.01
    # the sigma covers it (measured |z| <= 1 over 30 repetitions; 0.93-0.96 for these six).
    # 100 Hz, 10 s; ~1 s in all.
    z = _coverage("imu", 60.0, 6, dt=0.01, duration=10.0)
    assert np.all(z[:, 0] <= 2.0)
    t, theta = swing(PendulumTruth(9.4, 0.005, 0.0, 0.2), 60.0, "imu", dt=0.01, duration=10.0)
    narrow = fit_free_swing(t, theta)
    assert abs(narrow.natural_frequency - 9.4) > 5 * narrow.natural_frequency_std
    assert abs(narrow.natural_frequency / 9.4 - 1) < 1.5e-3  # still within the 0.5 %


def test_coloured_residuals_are_flagged_and_widen_sigma():
    # The rig's IMU: filtered noise (Ljung-Box p ~ 0) and the sandwich widens omega_n's sigma
    # (its variance x11.6, measured, for this recording).
    t, theta = swing(PendulumTruth(7.3, 0.008, 0.05, 0.0), 20.0, "imu", dt=0.01, duration=20.0)
    fit = fit_free_swing(t, theta)
    assert fit.whiteness_pvalue < 0.01
    assert fit.variance_inflation > 4.0
    assert any("coloured residuals" in w for w in fit.warnings)
    t, theta = swing(PendulumTruth(7.3, 0.008, 0.05, 0.0), 20.0, "noise", dt=0.01, duration=20.0)
    assert fit_free_swing(t, theta).whiteness_pvalue > 0.01


def test_undetectable_friction_is_flagged():
    # zeta = 3e-4 loses 2 % of the swing in 5 s: viscous and dry friction fit alike (measured:
    # dry friction chosen, 1.9 sigma), so the law is flagged as uncertain.
    t, theta = swing(PendulumTruth(9.4, 0.0003, 0.0, 0.0), 60.0, "noise")
    fit = fit_free_swing(t, theta)
    assert any("the friction law is uncertain" in w for w in fit.warnings)
    assert fit.natural_frequency == pytest.approx(9.4, rel=3e-5)


# ------------------------------------------------------------------ interface
def test_to_dict_is_json_and_names_the_choice():
    t, theta = swing(VISCOUS, 60.0, "noise")
    fit = fit_free_swing(t, theta, friction=("viscous", "coulomb"))
    out = json.loads(json.dumps(fit.to_dict()))
    for key in (
        "natural_frequency",
        "natural_frequency_std",
        "damping_ratio_std",
        "quadratic_drag",
        "coulomb_friction_std",
        "offset_std",
        "initial_angle",
        "initial_rate_std",
        "amplitude",
        "whiteness_statistic",
        "warnings",
    ):
        assert key in out
    assert out["friction_terms"] == ["viscous", "coulomb"]
    assert list(out["criterion"]) == ["viscous+coulomb"]
    assert fit.quadratic_drag == 0.0 and fit.quadratic_drag_std == 0.0
    assert fit.samples == 500 and fit.decimation == 10  # 64+ samples per period of 9.4 rad/s


@pytest.mark.parametrize(
    "t, theta, message",
    [
        (np.arange(10) * 0.01, np.zeros(10), "too short"),
        (np.arange(500) * 0.01, np.full(500, 0.1), "does not oscillate"),
        (np.arange(500) * 0.01, np.r_[np.nan, np.sin(np.arange(499) * 0.1)], "NaN"),
        (
            np.r_[0.0, np.cumsum(np.full(499, 0.01)) * np.linspace(1, 2, 499)],
            np.zeros(500),
            "uniformly",
        ),
    ],
)
def test_bad_records_raise_one_line_value_errors(t, theta, message):
    with pytest.raises(ValueError, match=message) as error:
        fit_free_swing(t, theta)
    assert one_line(str(error.value))


def test_bad_options_raise():
    t, theta = swing(VISCOUS, 20.0, "noise", duration=2.0)
    with pytest.raises(ValueError, match="unknown friction term 'dry'"):
        fit_free_swing(t, theta, friction=("viscous", "dry"))
    with pytest.raises(ValueError, match="scale_uncertainty"):
        fit_free_swing(t, theta, scale_uncertainty=-1.0)
