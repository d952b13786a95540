"""How sensor noise moves the free-response estimators
(:mod:`pendulab.identification.noise_study`)."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from pendulab.identification import noise_sensitivity


def damped_cosine(t, zeta, wn, amplitude=1.0):
    sigma, wd = zeta * wn, wn * np.sqrt(1 - zeta**2)
    return amplitude * np.exp(-sigma * t) * np.cos(wd * t)


@pytest.fixture(scope="module")
def clean_free_response():
    zeta, wn, dt = 0.02, 7.0, 0.01
    t = np.arange(0.0, 10.0, dt)
    return t, 0.2 * damped_cosine(t, zeta, wn), zeta, wn


def test_noise_sensitivity_without_noise_every_estimator_is_exact(clean_free_response):
    # A 1 mrad swing: linear to 1e-7, as AR(2) and the pendulum fit both assume then.
    t, theta, zeta, wn = clean_free_response
    theta = theta * 5e-3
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
