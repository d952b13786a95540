"""Figures of merit (:mod:`pendulab.metrics`), against hand values."""

from __future__ import annotations

import numpy as np
import pytest

from pendulab.metrics import best_scale, fit_percent, percent_error, rms


def test_rms_hand_values():
    assert rms([3.0, 4.0]) == pytest.approx(np.sqrt((9 + 16) / 2), rel=1e-15)
    assert rms([-2.0, -2.0, -2.0]) == pytest.approx(2.0, rel=1e-15)
    assert rms(np.zeros(5)) == 0.0
    # A sine over whole periods has rms 1/sqrt(2).
    t = np.arange(1000) / 1000
    assert rms(np.sin(2 * np.pi * 3 * t)) == pytest.approx(1 / np.sqrt(2), rel=1e-12)


def test_rms_accepts_lists_and_returns_float():
    value = rms([1, 1])
    assert isinstance(value, float) and value == 1.0


def test_percent_error_extremes_and_hand_value():
    y = np.array([3.0, 4.0])
    assert percent_error(y, y) == 0.0
    assert percent_error(y, np.zeros(2)) == pytest.approx(100.0, rel=1e-15)
    # error = [0, 4], ||y|| = 5 -> 80 %.
    assert percent_error(y, [3.0, 0.0]) == pytest.approx(80.0, rel=1e-15)
    # Twice the signal is as wrong as none of it.
    assert percent_error(y, 2 * y) == pytest.approx(100.0, rel=1e-15)


def test_percent_error_is_relative_to_the_measurement_not_the_model():
    y = np.array([1.0, 0.0])
    model = np.array([0.0, 0.0])
    assert percent_error(y, model) == pytest.approx(100.0)
    # Swapping the roles changes the normalisation: the model is identically zero.
    with pytest.raises(ValueError, match="zero"):
        percent_error(model, y)


def test_percent_error_rejects_a_zero_measurement():
    with pytest.raises(ValueError, match="identically zero"):
        percent_error(np.zeros(4), np.ones(4))


def test_fit_percent_hand_values():
    y = np.array([1.0, 2.0, 3.0])
    assert fit_percent(y, y) == pytest.approx(100.0, rel=1e-15)
    # The mean is the zero-fit baseline.
    assert fit_percent(y, np.full(3, y.mean())) == pytest.approx(0.0, abs=1e-12)
    # ||e|| = 1, ||y - mean|| = sqrt(2).
    assert fit_percent(y, [1.0, 2.0, 4.0]) == pytest.approx(100 * (1 - 1 / np.sqrt(2)), rel=1e-13)
    # Worse than the mean is negative: y - model = 2 (y - mean) gives -100 %.
    assert fit_percent(y, y - 2 * (y - y.mean())) == pytest.approx(-100.0, rel=1e-13)


def test_fit_percent_of_a_constant_measurement_is_an_error_not_a_number():
    # ||y - mean(y)|| = 0: the fit is undefined. It must not come back as a silent inf or nan.
    with pytest.raises(ValueError, match="constant"):
        fit_percent(np.full(4, 2.0), np.ones(4))


def test_best_scale_recovers_the_scale_exactly():
    rng = np.random.default_rng(1)
    y1 = rng.normal(size=200)
    for c in (-3.25, 0.0, 1e-3, 7.0):
        assert best_scale(c * y1, y1) == pytest.approx(c, rel=1e-12, abs=1e-15)


def test_best_scale_ignores_the_orthogonal_part():
    y1 = np.array([1.0, 1.0, 0.0])
    orthogonal = np.array([1.0, -1.0, 5.0])
    assert best_scale(2.5 * y1 + orthogonal, y1) == pytest.approx(2.5, rel=1e-15)
    # Hand value: <[1, 2, 3], [1, 1, 0]> / 2 = 1.5.
    assert best_scale([1.0, 2.0, 3.0], y1) == pytest.approx(1.5, rel=1e-15)


def test_best_scale_rejects_a_zero_unit_response():
    with pytest.raises(ValueError, match="identically zero"):
        best_scale(np.ones(3), np.zeros(3))


def test_rise_time_of_t_exp_minus_t_matches_lambert_w():
    # y = t e^{-t} peaks at t = 1; it reaches f/e where t = -W0(-f/e). Sampled every 1 ms,
    # linear interpolation: measured 2.2e-7 s.
    from scipy.special import lambertw

    from pendulab.metrics import rise_time

    t = np.linspace(0.0, 5.0, 5001)
    y = -t * np.exp(-t)  # the sign does not matter
    crossing = [float(-lambertw(-f / np.e, 0).real) for f in (0.1, 0.9)]
    assert rise_time(t, y) == pytest.approx(crossing[1] - crossing[0], abs=7e-7)


def test_rise_time_of_zero_is_none_and_bad_levels_raise():
    from pendulab.metrics import rise_time

    t = np.linspace(0.0, 1.0, 11)
    assert rise_time(t, np.zeros(11)) is None
    with pytest.raises(ValueError, match="low < high"):
        rise_time(t, t, low=0.9, high=0.1)


def test_integral_criteria_of_a_decaying_exponential():
    # e = e^{-t} on [0, 10]: IAE = 1 - e^-10, ISE = (1 - e^-20)/2, ITAE = 1 - 11 e^-10, by the
    # trapezoidal rule on 10001 samples: measured 8.3e-8 (IAE), 1.7e-7 (ISE), 8.3e-8 (ITAE).
    from pendulab.metrics import integral_criteria

    t = np.linspace(0.0, 10.0, 10001)
    got = integral_criteria(t, np.exp(-t))
    assert got["iae"] == pytest.approx(1 - np.exp(-10), abs=3e-7)
    assert got["ise"] == pytest.approx((1 - np.exp(-20)) / 2, abs=5e-7)
    assert got["itae"] == pytest.approx(1 - 11 * np.exp(-10), abs=3e-7)
    with pytest.raises(ValueError, match="finite"):
        integral_criteria(t, np.full_like(t, np.nan))
