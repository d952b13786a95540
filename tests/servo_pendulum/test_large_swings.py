"""Large swings and dry friction on the bench (:mod:`pendulab.servo_pendulum.large_swings`).

The bench: omega_n = 10.9 rad/s, viscous zeta = 0.004, dry mu = 0.35 rad/s^2, a 0.09-degree
encoder 0.02 rad off the rest, 1 kHz, each recording starting 0.37 s after the release (mid-swing).
Measured:

* cut mid-swing, the damped-sinusoid fit (``identify_pendulum``) is within 9.4e-5 of omega_n at
  30 and 60 degrees over 5 s, 4.6e-5 over 2.5-3 s (before ``oscillation_centre``, the 3 s and
  2.5 s records raised NoOscillationError: their crossings of the last tenth's median are
  irregular, coefficient of variation 0.44 and 0.64, and the spectral first guess was
  0.19 rad/s);
* :func:`release_sweep` at 20 and 130 degrees: the nonlinear fit within 1.6e-6 (the issue asks
  0.5 %), the linear model 0.44 % and 21.3 % low, the damped sinusoid with its amplitude law
  8.1e-5 low at 20 degrees, dry friction within 0.48 %, the largest swing within 1.2e-5 rad of
  the truth's;
* :func:`friction_law_cases`: the right law every time; the coefficient within 7.7e-4 by the
  diagnostic and 4.5e-5 by the fit (the issue asks 10 %), omega_n within 2.4e-6;
* :func:`held_start_case`: held 1.004 s (1 s before the release), omega_n within 2.0e-7.

Tolerances are 3x those. Whole file: ~3 s (the sweep and the cases are computed once).
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.special import ellipk

from pendulab.data.checks import require_oscillation
from pendulab.identification.damped_sinusoid import _initial_frequency
from pendulab.servo_pendulum import large_swings
from pendulab.servo_pendulum.identification import identify_pendulum
from pendulab.servo_pendulum.large_swings import (
    BENCH_TRUTH,
    FRICTION_CASES,
    RECORDING_START,
    bench_recording,
)
from pendulab.servo_pendulum.models import pendulum_period_ratio
from pendulab.servo_pendulum.truth import free_swing
from pendulab.signals import crossing_indices

WN = BENCH_TRUTH.pendulum.natural_frequency
MU = BENCH_TRUTH.pendulum.coulomb_friction
SWEEP = np.deg2rad([20.0, 130.0])


@pytest.fixture(scope="module")
def sweep():
    return large_swings.release_sweep(SWEEP)


@pytest.fixture(scope="module")
def cases():
    return large_swings.friction_law_cases()


# ------------------------------------------------------------------ records cut mid-swing
def irregularity(x):
    """Coefficient of variation of the first ten intervals between crossings of the last
    tenth's median (the rest value of ``require_oscillation`` before ``oscillation_centre``)."""
    intervals = np.diff(crossing_indices(x)[:11])
    return float(np.std(intervals) / np.mean(intervals))


@pytest.mark.parametrize(
    "degrees, duration, old_rule_fails",
    [(30.0, 5.0, False), (60.0, 5.0, False), (30.0, 3.0, True), (60.0, 2.5, True)],
)
def test_a_bench_record_cut_mid_swing_is_identified(degrees, duration, old_rule_fails):
    recording = bench_recording(np.deg2rad(degrees), duration=duration)
    theta = recording["theta"]
    if old_rule_fails:  # measured 0.44 and 0.64; require_oscillation refuses above 0.3
        assert irregularity(theta) > 0.35
    require_oscillation(recording)
    fit = identify_pendulum(recording).fit
    assert fit.natural_frequency == pytest.approx(WN, rel=3e-4)


@pytest.mark.parametrize("degrees, duration", [(30.0, 3.0), (60.0, 2.5)])
def test_the_first_guess_of_a_record_cut_mid_swing_is_the_swing_frequency(degrees, duration):
    # Between the frequency of a swing of the release amplitude and omega_n, to one spectral
    # bin (2 pi / (32768 samples * 1 ms) = 0.19 rad/s): measured 10.74 and 10.35 rad/s.
    recording = bench_recording(np.deg2rad(degrees), duration=duration)
    _, omega_d = _initial_frequency(recording.t, recording["theta"])
    bin_width = 2 * np.pi / (32768 * 1e-3)
    lowest = WN / pendulum_period_ratio(np.deg2rad(degrees))
    assert lowest - bin_width <= omega_d <= WN + bin_width


# ------------------------------------------------------------------ release sweep
COLUMNS = [
    "release",
    "amplitude",
    "linear_model",
    "damped_sinusoid",
    "nonlinear",
    "nonlinear_std",
    "period_law",
    "model",
    "friction_law",
    "coulomb_friction",
    "coulomb_friction_std",
    "ar_real",
]


def test_release_sweep_has_the_documented_columns(sweep):
    assert list(sweep.columns) == COLUMNS
    np.testing.assert_array_equal(sweep["release"], SWEEP)
    assert sweep["ar_real"].map(type).eq(bool).all()


def test_release_sweep_nonlinear_fit_recovers_omega_n_from_any_release(sweep):
    error = sweep["nonlinear"] - WN
    assert np.all(np.abs(error) < 5e-6 * WN)
    assert np.all(np.abs(error) < 3 * sweep["nonlinear_std"])  # measured 0.06 and 0.5 sigma
    assert list(sweep["model"]) == ["nonlinear", "nonlinear"]  # dry friction
    assert list(sweep["friction_law"]) == ["mixed", "mixed"]
    np.testing.assert_allclose(sweep["coulomb_friction"], MU, rtol=0.015)


def test_release_sweep_linear_model_is_the_average_swing_frequency(sweep):
    small, large = sweep.iloc[0], sweep.iloc[1]
    # Biased low (measured 21.3 % at 130 degrees), above the frequency at the release...
    assert large["linear_model"] < 0.9 * WN
    assert large["period_law"] < large["linear_model"]
    # ...where the amplitude law is close at 20 degrees (measured 8.1e-5 low, linear 4.4e-3).
    assert small["damped_sinusoid"] == pytest.approx(WN, rel=2.5e-4)
    assert small["linear_model"] < WN * (1 - 2e-3)


def test_release_errors_are_indexed_by_the_release_in_degrees(sweep):
    errors = large_swings.release_errors(sweep, WN)
    assert list(errors.index) == [20.0, 130.0]  # np.deg2rad(20) is the row 20.0
    assert list(errors.columns) == list(large_swings.ESTIMATORS.values())
    nonlinear = errors[large_swings.ESTIMATORS["nonlinear"]]
    assert np.all(np.abs(nonlinear) < 5e-4)  # %, as the sweep test's 5e-6
    assert errors[large_swings.ESTIMATORS["linear_model"]].loc[130.0] < -10.0


def test_release_sweep_period_law_and_amplitude(sweep):
    # The exact period 4 K(sin^2(A/2)) / omega_n (scipy's ellipk takes the parameter m).
    exact = np.pi * WN / (2 * ellipk(np.sin(SWEEP / 2) ** 2))
    np.testing.assert_allclose(sweep["period_law"], exact, rtol=1e-12)
    t = np.arange(5000) * BENCH_TRUTH.sample_time
    for release, amplitude in zip(SWEEP, sweep["amplitude"], strict=True):
        angle, _ = free_swing(BENCH_TRUTH.pendulum, release, RECORDING_START + t)
        assert amplitude == pytest.approx(np.max(np.abs(angle)), abs=4e-5)


# ------------------------------------------------------------------ friction laws
COEFFICIENT = {
    "viscous": "damping_ratio",
    "quadratic": "quadratic_drag",
    "coulomb": "coulomb_friction",
}


@pytest.mark.parametrize("name", list(FRICTION_CASES))
def test_each_friction_law_is_named_right_by_the_diagnostic_and_the_fit(cases, name):
    case = cases[name]
    assert set(cases) == set(FRICTION_CASES)
    assert case.truth is FRICTION_CASES[name]
    assert case.release == pytest.approx(np.pi / 2)  # the default release, 90 degrees
    assert len(case.recording) == 8000  # 8 s at 1 kHz
    assert case.law.law == name
    assert case.fit.friction_law == name and case.fit.friction_terms == (name,)
    truth = getattr(case.truth, COEFFICIENT[name])
    assert getattr(case.law, COEFFICIENT[name]) == pytest.approx(truth, rel=2.5e-3)
    assert getattr(case.fit, COEFFICIENT[name]) == pytest.approx(truth, rel=1.5e-4)
    for other in set(COEFFICIENT.values()) - {COEFFICIENT[name]}:
        assert getattr(case.law, other) == 0.0 and getattr(case.fit, other) == 0.0
    assert case.fit.natural_frequency == pytest.approx(WN, rel=7e-6)


# ------------------------------------------------------------------ held start
def test_held_start_case():
    chosen = large_swings.held_start_case()
    # The trim falls within t_b = sqrt(2 * 1.5 steps / (omega_n^2 sin 60 deg)) = 6.8 ms after
    # the release (measured 4 ms).
    departure = np.sqrt(2 * 1.5 * BENCH_TRUTH.encoder.resolution / (WN**2 * np.sin(np.pi / 3)))
    assert 1.0 <= chosen.held <= 1.0 + departure
    assert chosen.to_dict()["held"] == chosen.held
    assert chosen.model == "nonlinear"  # 60 degrees, dry friction
    assert not any("mid-swing" in w for w in chosen.warnings)
    assert chosen.natural_frequency == pytest.approx(WN, rel=6e-7)


def test_release_table_shows_each_estimate_with_its_deviation(sweep):
    table = large_swings.release_table(sweep, large_swings.BENCH_TRUTH.pendulum)
    assert list(table.index) == ["20", "130"]
    row = table.loc["130"]
    # The standard deviation to two significant digits, the value to the same decimals.
    value, std = row["nonlinear fit, ωₙ (rad/s)"].split(" ± ")
    assert len(std.replace("0.", "").lstrip("0")) == 2
    assert len(value.split(".")[1]) == len(std.split(".")[1])
    assert float(value) == pytest.approx(sweep["nonlinear"].iloc[1], abs=float(std))
    # The linear model's error, with a Unicode minus: 21 % low at 130 deg (see above).
    assert row["linear model, ωₙ error (%)"].startswith("−21.")


def test_friction_case_table_names_the_truth_and_both_findings(cases):
    table = large_swings.friction_case_table(cases)
    assert list(table.index) == list(cases)
    assert table.loc["coulomb", "truth"] == "μ = 2.000 rad/s²"
    for name in cases:
        assert table.loc[name, "half-cycle diagnostic"].startswith(f"{name}: ")
        assert table.loc[name, "nonlinear fit"].startswith(f"{name}: ")
        assert " ± " in table.loc[name, "nonlinear fit"]


def test_friction_case_errors_are_the_worst_coefficient_of_each_test(cases):
    # Measured: the diagnostic 7.7e-4 (its first-order energy balance), the fit 4.5e-5.
    errors = large_swings.friction_case_errors(cases)
    assert set(errors) == {"law", "fit"}
    assert errors["law"] < 2.5e-3
    assert errors["fit"] < 1.5e-4
    assert errors["fit"] < errors["law"]  # the chapter's claim: the fit is the one that measures
