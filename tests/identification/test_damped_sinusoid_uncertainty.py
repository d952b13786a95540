"""Honesty of the damped-sinusoid fit's stated uncertainty, at 20 degrees as well as at 0.05 rad.

Truths differ from the report's (omega_n 5..12 rad/s, zeta 0.005..0.05, with
and without quadratic drag); the sensor is either ideal (white noise, 0.1
degree) or the rig's complementary-filter IMU (coloured noise). Tolerances
are about three times the measured values, which are given in comments.
"""

from __future__ import annotations

import functools
import itertools
import json
import time
from pathlib import Path

import numpy as np
import pytest

from pendulab.data import load_recording
from pendulab.identification.damped_sinusoid import fit_damped_sinusoid
from pendulab.sensors import Imu
from pendulab.servo_pendulum.experiments import Experiment, simulate_experiment
from pendulab.servo_pendulum.truth import REFERENCE_IMU, PendulumTruth, TruthModel

RECORDING = Path(__file__).resolve().parents[2] / "data" / "pendulum_free_response.csv"
WHITE_IMU = Imu(complementary_filter=False, white_noise=float(np.deg2rad(0.1)))
IMUS = {"white": WHITE_IMU, "filter": REFERENCE_IMU}
RELEASE_20_DEG = 0.349
SMALL = 0.05

# omega_n (rad/s), zeta, quadratic drag (1/rad)
TRUTHS = [
    (5.0, 0.02, 0.0),
    (12.0, 0.005, 0.0),
    (6.0, 0.05, 0.0),
    (8.0, 0.012, 0.0),
    (9.0, 0.01, 0.1),
    (10.0, 0.03, 0.13),
    (11.0, 0.008, 0.05),
]
SEEDS = (0, 1, 2)


@functools.cache
def fit_case(wn, zeta, drag, imu_name, angle, seed, duration=30.0):
    truth = TruthModel(
        pendulum=PendulumTruth(wn, zeta, quadratic_drag=drag), imu=IMUS[imu_name], sample_time=0.01
    )
    frame = simulate_experiment(
        truth, Experiment("free", "pendulum", duration, initial_angle=angle), seed=seed
    )
    return fit_damped_sinusoid(frame["t"].to_numpy(), frame["theta"].to_numpy())


def all_cases():
    return itertools.product(TRUTHS, IMUS, (SMALL, RELEASE_20_DEG), SEEDS)


def test_natural_frequency_uncertainty_is_honest_at_20_degrees_and_small_swings():
    """|wn_hat - wn| / wn_std < 3 in >= 90 % of 84 cases; relative error small.

    Measured (7 truths x 2 sensors x 2 angles x 3 seeds, plus one more seed
    and truth in development): all |z| < 3, max |z| = 2.3; max relative
    error 7.7e-4 (a heavily damped 0.05 rad case, noise-driven), mean over
    seeds of each case below 4e-4 (drag cases, 20 degrees: the envelope is
    not exponential).
    """
    z, errors = [], {}
    for (wn, zeta, drag), imu, angle, seed in all_cases():
        fit = fit_case(wn, zeta, drag, imu, angle, seed)
        z.append((fit.natural_frequency - wn) / fit.natural_frequency_std)
        errors.setdefault((wn, zeta, drag, imu, angle), []).append(fit.natural_frequency / wn - 1)
    z = np.abs(z)
    assert np.mean(z < 3) >= 0.9
    assert z.max() < 7.0
    worst_mean = max(abs(np.mean(e)) for e in errors.values())
    assert worst_mean < 1e-3  # the brief's 0.1 %; measured 4e-4
    assert max(abs(x) for e in errors.values() for x in e) < 2.5e-3  # measured 7.7e-4


def test_damping_ratio_uncertainty_is_honest_without_drag():
    """Without drag the viscous zeta is the model's: measured all |z| < 3, max 2.9 (filter IMU)."""
    z = []
    for (wn, zeta, drag), imu, angle, seed in all_cases():
        if drag:
            continue
        fit = fit_case(wn, zeta, drag, imu, angle, seed)
        z.append((fit.damping_ratio - zeta) / fit.damping_ratio_std)
    z = np.abs(z)
    assert np.mean(z < 3) >= 0.9
    assert z.max() < 6.0


def test_damping_ratio_with_drag_is_an_amplitude_average():
    """With drag, zeta lies between the viscous part and the equivalent zeta at the release.

    The equivalent damping ratio at amplitude A is ``zeta + 4 c A / (3 pi)``;
    measured: zeta_hat / zeta_eq(release) = 0.60..0.96, and zeta_hat > zeta
    by at least 25 % (the drag is really there).
    """
    for (wn, zeta, drag), imu, angle, seed in all_cases():
        if not drag:
            continue
        fit = fit_case(wn, zeta, drag, imu, angle, seed)
        upper = PendulumTruth(wn, zeta, drag).equivalent_damping_ratio(angle)
        assert zeta < fit.damping_ratio < upper


def test_shipped_recording_is_within_its_stated_uncertainty():
    """The 20-degree recording in data/ (truth omega_n = 7.905 rad/s).

    The old linear fit (commit 2755745) gave 7.89551 +/- 0.00043 rad/s,
    z = -22.3; this fit gives 7.90659 +/- 0.0032 rad/s, z = +0.5.
    """
    recording = load_recording(RECORDING, "pendulum")
    fit = fit_damped_sinusoid(recording.t, recording["theta"])
    assert abs(fit.natural_frequency - 7.905) / fit.natural_frequency_std < 2.0
    # zeta ~ 0.0178: between the viscous 0.0105 and zeta_eq(20 deg) = 0.0298.
    assert 0.0105 < fit.damping_ratio < PendulumTruth().equivalent_damping_ratio(RELEASE_20_DEG)


def test_large_release_without_drag_is_unbiased():
    """12 rad/s, zeta 0.005, 20 degrees, white noise: the old linear fit gave z = -134.

    Measured here |z| <= 0.1 over seeds and a relative error below 2e-6.
    """
    for seed in SEEDS:
        fit = fit_case(12.0, 0.005, 0.0, "white", RELEASE_20_DEG, seed)
        assert abs(fit.natural_frequency - 12.0) / fit.natural_frequency_std < 1.0
        assert fit.natural_frequency == pytest.approx(12.0, rel=2e-5)


def test_stated_std_matches_the_spread_at_small_amplitude_with_white_noise():
    """Over 20 seeds the empirical spread of wn and zeta matches the stated std.

    Here the residuals are white, so the stated std is curve_fit's pcov (the
    HAC estimate comes out below it and is floored at it; the amplitude-law
    term is negligible at 0.05 rad). Measured spread / mean stated std over
    these 20 seeds: 1.33 (wn) and 1.10 (zeta); over 60 seeds 1.03 (wn). The
    band 0.5..2 holds for a 20-draw sample std with probability > 0.999.
    """
    wns, wn_stds, zetas, zeta_stds = [], [], [], []
    for seed in range(100, 120):
        fit = fit_case(6.0, 0.03, 0.0, "white", SMALL, seed, duration=20.0)
        wns.append(fit.natural_frequency)
        wn_stds.append(fit.natural_frequency_std)
        zetas.append(fit.damping_ratio)
        zeta_stds.append(fit.damping_ratio_std)
        assert fit.natural_frequency_std == pytest.approx(fit.white_natural_frequency_std, rel=0.3)
    assert 0.5 < np.std(wns, ddof=1) / np.mean(wn_stds) < 2.0
    assert 0.5 < np.std(zetas, ddof=1) / np.mean(zeta_stds) < 2.0


def test_evaluate_to_dict_and_speed():
    """evaluate() is the fitted curve; to_dict() is plain JSON; a 30 s fit takes < 0.5 s."""
    recording = load_recording(RECORDING, "pendulum")
    start = time.perf_counter()
    fit = fit_damped_sinusoid(recording.t, recording["theta"])
    assert time.perf_counter() - start < 0.5  # measured 25 ms
    residual = recording["theta"] - fit.evaluate(recording.t)
    assert np.sqrt(np.mean(residual**2)) == pytest.approx(fit.residual_std, rel=1e-3)
    out = json.loads(json.dumps(fit.to_dict()))
    assert out["model"] == fit.model
    assert out["natural_frequency"] == fit.natural_frequency
    assert len(fit.poles) == 2
