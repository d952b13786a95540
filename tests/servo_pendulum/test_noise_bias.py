"""Noise bias of the pendulum estimators (:mod:`pendulab.servo_pendulum.noise_bias`).

On a short release of the reference truth: without noise the damped-sinusoid fit recovers the
truth's natural frequency (known independently of any estimator); least squares is biased by
white noise, more with more noise and at the faster sample time (errors in variables); the
medians are checked against numpy on the raw rows.
"""

from __future__ import annotations

import numpy as np
import pytest

from pendulab.servo_pendulum.experiments import Experiment
from pendulab.servo_pendulum.noise_bias import (
    median_relative_error,
    noise_free_value,
    noise_sweep,
    relative_error_table,
)
from pendulab.servo_pendulum.truth import REFERENCE_TRUTH

SHORT = Experiment("short_release", "pendulum", duration=8.0, initial_angle=np.deg2rad(10.0))
LEVELS = np.deg2rad([0.0, 0.05, 0.2])
ESTIMATORS = ["AR(2) least squares", "AR(2) instrumental variables", "damped-sinusoid fit"]


@pytest.fixture(scope="module")
def sweeps():
    return noise_sweep(LEVELS, sample_times=(0.01, 0.005), repetitions=2, seed=4, experiment=SHORT)


def test_one_row_per_sample_time_level_repetition_and_estimator(sweeps):
    assert len(sweeps) == 2 * 3 * 2 * 3
    assert sorted(sweeps["sample_time"].unique()) == [0.005, 0.01]
    assert set(sweeps["estimator"]) == set(ESTIMATORS)
    np.testing.assert_array_equal(np.sort(sweeps["noise_std"].unique()), LEVELS)


def test_the_noise_free_fit_is_the_truths_natural_frequency(sweeps):
    # Measured: 1.0e-4 relative (a 10° release through the fit's amplitude law).
    expected = REFERENCE_TRUTH.pendulum.natural_frequency
    assert noise_free_value(sweeps) == pytest.approx(expected, rel=3e-4)


def test_medians_against_numpy_on_the_raw_rows(sweeps):
    reference = noise_free_value(sweeps)
    relative = median_relative_error(sweeps, reference)
    assert relative.index.names == ["sample_time", "estimator", "noise_std"]
    for (ts, estimator, level), value in relative.items():
        rows = sweeps[
            (sweeps.sample_time == ts)
            & (sweeps.estimator == estimator)
            & (sweeps.noise_std == level)
        ]
        expected = 100 * (np.median(rows.natural_frequency.to_numpy()) / reference - 1)
        assert value == pytest.approx(expected, rel=1e-12, abs=1e-12)


def test_least_squares_is_biased_by_noise_and_worse_when_sampling_faster(sweeps):
    relative = median_relative_error(sweeps, noise_free_value(sweeps))
    for ts in (0.01, 0.005):
        ls = relative.loc[(ts, "AR(2) least squares")].abs().to_numpy()
        assert ls[0] < ls[1] < ls[2]  # measured: 0.11, 2.7, 47 % at 10 ms
        fit = relative.loc[(ts, "damped-sinusoid fit")].abs().to_numpy()
        assert np.all(fit < 0.01)  # measured: below 0.004 %
    at = np.deg2rad(0.05)
    assert (
        relative.loc[(0.005, "AR(2) least squares", at)]
        > 3 * relative.loc[(0.01, "AR(2) least squares", at)]
    )  # measured: 17.0 % against 2.7 %


def test_the_table_for_reading(sweeps):
    relative = median_relative_error(sweeps, noise_free_value(sweeps))
    table = relative_error_table(relative)
    assert list(table.columns) == [
        "σₙ\u00a0=\u00a00°",
        "σₙ\u00a0=\u00a00.05°",
        "σₙ\u00a0=\u00a00.2°",
    ]
    assert table.index[0] == "Tₛ\u00a0=\u00a05\u00a0ms, AR(2) instrumental variables"
    value = relative.loc[(0.01, "AR(2) least squares", LEVELS[2])]
    row = "Tₛ\u00a0=\u00a010\u00a0ms, AR(2) least squares"
    assert table.loc[row, "σₙ\u00a0=\u00a00.2°"] == f"{value:.2f}".replace("-", "−")


def test_the_sweep_is_seeded():
    first, second = (
        noise_sweep(LEVELS[1:2], sample_times=(0.01,), repetitions=1, seed=9, experiment=SHORT)
        for _ in range(2)
    )
    assert first.equals(second)


def test_bad_references_are_refused(sweeps):
    with pytest.raises(ValueError, match="noise-free"):
        noise_free_value(sweeps[sweeps.noise_std > 0])
    with pytest.raises(ValueError, match="nonzero"):
        median_relative_error(sweeps, 0.0)
