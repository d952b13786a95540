"""Oustaloup filter errors: the N → ∞ limit, the band-edge error, and the summaries.

The limit G_∞ is checked against filters of high order (built by the
package's zpk route), the closed-form limit error against complex
arithmetic on G_∞, and the summaries against the values measured
independently in tests/fractional/test_oustaloup.py.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from pendulab.fractional.oustaloup import oustaloup
from pendulab.fractional.oustaloup_error import (
    error_summary,
    error_table,
    frequency_error,
    limit_error,
    limit_response,
)

BAND = (1e-2, 1e2)


@pytest.mark.parametrize("gamma", [0.3, 0.5, -0.6])
def test_high_order_filters_tend_to_the_limit(gamma):
    w = np.logspace(-3, 3, 241)
    limit = limit_response(gamma, *BAND, w)
    deviations = []
    for order in (8, 16, 32):
        response = oustaloup(gamma, *BAND, order)(1j * w)
        deviations.append(np.max(np.abs(response / limit - 1)))
    # measured for γ = 0.5: 2.3e-3, 6.1e-4, 1.6e-4 (second order in the spacing 1/(2N + 1):
    # ratio 3.89 from N = 16 to 32)
    assert deviations[0] > deviations[1] > deviations[2]
    assert deviations[2] < 5e-4
    assert deviations[1] / deviations[2] == pytest.approx(4.0, rel=0.15)


def test_limit_error_is_the_limit_against_the_exact_operator():
    gamma = 0.7
    w = np.logspace(-4, 4, 81)
    magnitude, phase = limit_error(gamma, *BAND, w)
    ratio = limit_response(gamma, *BAND, w) / (1j * w) ** gamma
    np.testing.assert_allclose(magnitude, 20 * np.log10(np.abs(ratio)), atol=1e-12)
    np.testing.assert_allclose(phase, np.degrees(np.angle(ratio)), atol=1e-11)


def test_band_edge_error_does_not_shrink_with_order():
    gamma = 0.5
    edge = limit_error(gamma, *BAND, [BAND[0], BAND[1]])
    # ±10γ log10 2 dB and −γ(45° + atan(ω_b/ω_h)) at both edges
    expected_db = 10 * gamma * math.log10(2 / (1 + (BAND[0] / BAND[1]) ** 2))
    expected_deg = -gamma * (45 + math.degrees(math.atan(BAND[0] / BAND[1])))
    np.testing.assert_allclose(edge[0], [expected_db, -expected_db], rtol=1e-12)
    np.testing.assert_allclose(edge[1], [expected_deg, expected_deg], rtol=1e-12)
    summaries = [error_summary(gamma, *BAND, order) for order in (2, 4, 8, 16)]
    # measured at ω_b: 1.227, 1.429, 1.485, 1.500 dB and −22.77, −22.51, −22.50, −22.50°
    assert summaries[-1].edge_magnitude_db == pytest.approx(expected_db, abs=0.02)
    assert summaries[-1].edge_phase_deg == pytest.approx(expected_deg, abs=0.05)
    assert all(abs(s.edge_phase_deg) > 22 for s in summaries)
    # the ripple does shrink: measured 0.72, 0.090, 0.026, 0.0068°
    ripples = [s.ripple_phase_deg for s in summaries]
    assert ripples == sorted(ripples, reverse=True) and ripples[-1] < 0.02


def test_summary_agrees_with_the_oustaloup_tests():
    summary = error_summary(0.5, *BAND, 5)
    # tests/fractional/test_oustaloup.py measures 0.0200 dB and 2.823° on the same decade
    assert summary.inside_magnitude_db == pytest.approx(0.0200, abs=2e-4)
    assert summary.inside_phase_deg == pytest.approx(2.823, abs=2e-3)
    # gains: ω_b^γ at DC, K = ω_h^γ at high frequency
    assert summary.dc_gain == pytest.approx(BAND[0] ** 0.5, rel=1e-12)
    system = oustaloup(0.5, *BAND, 5)
    assert summary.high_frequency_gain == pytest.approx(abs(system(1e12j)), rel=1e-8)


def test_frequency_error_of_the_exact_operator_is_zero():
    w = np.logspace(-2, 2, 9)
    magnitude, phase = frequency_error(lambda s: s**0.4, 0.4, w)
    assert np.max(np.abs(magnitude)) < 1e-12 and np.max(np.abs(phase)) < 1e-12


def test_error_table_rows():
    table = error_table(0.5, [BAND, (1e-3, 1e3)], [1, 4, math.inf], working=(0.1, 10.0))
    assert len(table) == 6
    limits = table[np.isinf(table["order"])]
    assert len(limits) == 2
    # the limit's error on [0.1, 10] for the band [0.01, 100]: measured 0.0216 dB, 2.884°
    first = limits.iloc[0]
    assert first["inside_magnitude_db"] == pytest.approx(
        10 * 0.5 * math.log10(1.01 / (1 + 1e-6)), rel=1e-9
    )
    assert first["inside_phase_deg"] == pytest.approx(2.884, abs=2e-3)
    assert first["ripple_phase_deg"] == 0.0
    # the band a decade wider at each end shrinks that error tenfold (measured 0.2887°)
    assert limits.iloc[1]["inside_phase_deg"] == pytest.approx(
        first["inside_phase_deg"] / 10, rel=0.02
    )
    # and the N = 4 filter is within its ripple of its limit (measured 0.090° on 2.794°)
    filter_row = table.iloc[1]
    assert abs(filter_row["inside_phase_deg"] - first["inside_phase_deg"]) <= (
        filter_row["ripple_phase_deg"] + 1e-9
    )


def test_bad_input():
    with pytest.raises(ValueError, match="gamma"):
        limit_response(1.5, *BAND, [1.0])
    with pytest.raises(ValueError, match="omega_low < omega_high"):
        limit_error(0.5, 1.0, 0.1, [1.0])
    with pytest.raises(ValueError, match="explicit working range"):
        error_summary(0.5, 1.0, 10.0, 3)
    with pytest.raises(ValueError, match="working range"):
        error_summary(0.5, 1.0, 10.0, 3, working=(2.0, 1.0))
    with pytest.raises(ValueError, match="frequencies"):
        frequency_error(lambda s: s, 1.0, [0.0])
