"""Features of sampled signals (:mod:`pendulab.signals`) against closed forms.

Extrema of ``e^{-sigma t} cos(wd t)`` are at ``wd t = k pi - atan(sigma / wd)`` with magnitude
``(wd / wn) e^{-sigma t}``; a first-order step enters a band of ``b`` at ``tau ln(1 / b)``; a
critically damped step at ``x / omega`` with ``(1 + x) e^{-x} = b``; linear interpolation is
exact on piecewise-linear data.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import brentq

from pendulab.signals import (
    alternation_amplitude,
    count_oscillations,
    crossing_indices,
    extrema,
    level_crossings,
    oscillation_centre,
    peak_envelope,
    rest_value,
    reversal_fraction,
    settling_time,
)


def damped_cosine(t, zeta, wn, amplitude=1.0):
    sigma, wd = zeta * wn, wn * np.sqrt(1 - zeta**2)
    return amplitude * np.exp(-sigma * t) * np.cos(wd * t)


def test_extrema_of_a_damped_cosine():
    zeta, wn, dt = 0.02, 5.0, 0.001
    sigma, wd = zeta * wn, wn * np.sqrt(1 - zeta**2)
    t = np.arange(0.0, 15.0, dt)
    times, values = extrema(t, damped_cosine(t, zeta, wn))
    # Every extremum of a complete lobe, in order: k = 1, 2, ... (the first lobe, cut by t = 0,
    # and the last, cut by the end of the record, are dropped).
    k = np.arange(1, len(times) + 1)
    expected_times = (k * np.pi - np.arctan(sigma / wd)) / wd
    np.testing.assert_allclose(times, expected_times, rtol=0, atol=dt)
    # The sampled extremum is within dt/2 of the true one: relative error <= (wd dt / 2)^2 / 2 =
    # 3e-6.
    exact_values = (-1.0) ** k * (wd / wn) * np.exp(-sigma * expected_times)
    np.testing.assert_allclose(values, exact_values, rtol=5e-6)
    # 15 s hold 15 wd / pi = 23.9 half periods; the extrema k = 1 .. 23 fall inside the record.
    assert len(times) == 23


def test_extrema_without_two_zero_crossings_is_empty():
    t = np.arange(0.0, 2.0, 0.01)
    for x in (np.exp(-t), np.cos(np.pi * t / 2.0 / 1.5)):  # no crossing, one crossing
        times, values = extrema(t, x)
        assert len(times) == len(values) == 0


@pytest.mark.parametrize("offset", [0.0, 0.05, -0.3])
def test_rest_value_of_an_offset_damped_sinusoid(offset):
    # Three consecutive extrema of c + e^{-sigma t}(...) are geometric about c: c is exact up to
    # the sampling of the extrema (dt = 1 ms: relative error ~ (wd dt)^2 / 2 ~ 1e-5 of the swing).
    zeta, wn, dt = 0.03, 6.0, 0.001
    t = np.arange(0.0, 8.0, dt)  # ends mid-swing: the median of the last tenth is not the rest
    x = offset + 0.2 * damped_cosine(t, zeta, wn)
    tail_median = np.median(x[-len(x) // 10 :])
    assert abs(tail_median - offset) > 1e-3
    assert rest_value(t, x) == pytest.approx(offset, abs=2e-6)


def test_rest_value_falls_back_to_the_tail_without_three_extrema():
    t = np.arange(0.0, 3.0, 0.01)
    x = 0.4 + np.exp(-t)
    assert rest_value(t, x) == pytest.approx(np.median(x[-30:]), rel=1e-15)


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
    # Extrema of e^-sigma t cos(wd t): |x| = cos(phi) e^(-sigma t), phi = atan(sigma / wd),
    # cos(phi) = wd / wn.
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


@pytest.mark.parametrize("band", [0.02, 0.05])
def test_settling_time_of_a_first_order_step(band):
    # y = A (1 - e^{-t/tau}) leaves the band |y - A| <= band A for the last time at tau ln(1/band);
    # the result is the first sample after that, measured from the step.
    tau, dt, start, amplitude = 0.3, 0.001, 0.5, -2.0
    t = np.arange(0.0, 12.0, dt)
    elapsed = np.clip(t - start, 0.0, None)
    y = amplitude * (1.0 - np.exp(-elapsed / tau))
    exact = tau * np.log(1.0 / band)
    assert exact <= settling_time(t, y, start, band, smoothing=1) <= exact + dt
    # The running median does not move a smooth monotone response.
    assert settling_time(t, y, start, band) == settling_time(t, y, start, band, smoothing=1)


@pytest.mark.parametrize("omega", [4.0, 15.0])
def test_settling_time_of_a_critically_damped_step_gives_the_settling_constant(omega):
    # The 2 % settling time of omega^2 / (s + omega)^2, measured, against the root of
    # (1 + x) e^{-x} = 0.02 found here by bisection, independently of the package's Lambert W.
    dt = 1e-4
    t = np.arange(0.0, 40.0 / omega, dt)
    y = 1.0 - (1.0 + omega * t) * np.exp(-omega * t)
    x = brentq(lambda x: (1 + x) * np.exp(-x) - 0.02, 1.0, 20.0, xtol=1e-14)
    assert x == pytest.approx(5.8339, abs=1e-4)
    measured = settling_time(t, y, 0.0, 0.02, smoothing=1)
    assert measured == pytest.approx(x / omega, abs=dt)


def test_settling_time_ignores_single_sample_spikes():
    t = np.arange(0.0, 5.0, 0.01)
    y = 1.0 - np.exp(-t / 0.1)
    spiked = y.copy()
    spiked[300] += 0.5  # one bad sample at 3 s
    assert settling_time(t, spiked, 0.0, smoothing=1) == pytest.approx(3.01)
    assert settling_time(t, spiked, 0.0) == settling_time(t, y, 0.0)


def test_settling_time_needs_samples_after_the_start():
    with pytest.raises(ValueError, match="no samples after"):
        settling_time(np.arange(10) * 0.1, np.ones(10), 5.0)


def test_level_crossings_are_exact_on_piecewise_linear_data():
    x = np.array([0.0, 1.0, 2.0, 3.0, 4.0])
    values = np.array([0.0, 2.0, -2.0, -1.0, 3.0])
    # Level 1: up through it at 0.5, down at 1.25, up at 3.5.
    np.testing.assert_allclose(
        level_crossings(x, values, 1.0, log_x=False), [0.5, 1.25, 3.5], rtol=1e-15
    )
    assert len(level_crossings(x, values, 10.0, log_x=False)) == 0


def test_level_crossings_interpolate_in_log_frequency():
    # values = log10(w) is linear in log(w): the crossing of level L is exactly 10^L.
    w = np.logspace(-2, 3, 11)
    np.testing.assert_allclose(level_crossings(w, np.log10(w), 0.3), [10**0.3], rtol=1e-12)
    # In linear x the same data give a different (interpolated) abscissa.
    linear = level_crossings(w, np.log10(w), 0.3, log_x=False)
    assert abs(linear[0] - 10**0.3) > 0.1


def test_crossing_indices_and_count_oscillations_with_hysteresis():
    t = np.arange(0.0, 10.0, 0.01)
    x = np.cos(2 * np.pi * t)  # crosses 0 at 0.25, 0.75, ...: 20 crossings in 10 s
    indices = crossing_indices(x)
    assert count_oscillations(x) == len(indices) == 20
    # The first sample past each crossing, outside the +/- 0.1 band: cos(2 pi t) = -/+0.1 past k/2
    # + 1/4.
    first = 0.25 + np.arcsin(0.1) / (2 * np.pi)
    np.testing.assert_allclose(t[indices[0]], np.ceil(first / 0.01 - 1e-9) * 0.01, atol=1e-12)
    # Noise of 5 % of the swing about zero does not add crossings: the band is 10 %.
    rng = np.random.default_rng(4)
    noisy = x + rng.uniform(-0.05, 0.05, x.size)
    assert count_oscillations(noisy) == 20
    assert count_oscillations(np.zeros(50)) == 0


def test_reversal_fraction():
    t = np.arange(2000) * 0.001
    # A 5 Hz sine over 2 s: ten periods, two turns each.
    assert reversal_fraction(np.sin(2 * np.pi * 5 * t)) == pytest.approx(20 / 1998, abs=1e-3)
    assert reversal_fraction((-1.0) ** np.arange(100)) == 1.0
    with pytest.raises(ValueError, match="three samples"):
        reversal_fraction([1.0, 2.0])


def test_alternation_amplitude_of_a_nyquist_oscillation():
    # c + a (-1)^k steps by 2a every sample: half the mean step is a in every window.
    t = np.arange(0.0, 2.0, 0.01)
    x = 0.3 + 0.05 * (-1.0) ** np.arange(len(t))
    amplitude = alternation_amplitude(t, x, 0.5, 0.25)
    assert amplitude == pytest.approx(np.full(5, 0.05), rel=1e-12)
    # A slow sine (1 Hz, amplitude 0.05) moves by at most 2 pi 0.05 0.01 / 2 per half step.
    smooth = alternation_amplitude(t, 0.05 * np.sin(2 * np.pi * t), 0.0, 0.5)
    assert np.all(smooth < 0.05 * np.pi * 0.01)


def test_alternation_amplitude_refuses_windows_that_do_not_fit():
    t = np.arange(0.0, 1.0, 0.01)
    with pytest.raises(ValueError, match="no window"):
        alternation_amplitude(t, t, 0.9, 0.5)


# --------------------------------------------------------------------------- oscillation centre
# A lightly damped swing (omega_n = 10.9 rad/s, zeta = 0.01, 1 kHz) about c = 0.3. The median of
# a sinusoid over a non-whole number of periods is off by a fraction of the amplitude that falls
# with the number of periods; the last tenth's median is wherever the record happens to stop.
def offset_swing(t, amplitude, centre=0.3, wn=10.9, zeta=0.01):
    sigma, wd = zeta * wn, wn * np.sqrt(1 - zeta**2)
    return centre + amplitude * np.exp(-sigma * t) * np.cos(wd * t)


@pytest.mark.parametrize(
    "periods, measured, tail_off",
    # Measured |centre - 0.3| / amplitude: 0.110 at 4.6 periods, 0.028 at 12.6; the last
    # tenth's median is off by 0.516 and 0.187 of the amplitude there.
    [(4.6, 0.110, 0.45), (12.6, 0.028, 0.15)],
)
def test_oscillation_centre_of_a_swing_cut_mid_swing(periods, measured, tail_off):
    amplitude = 0.2
    period = 2 * np.pi / (10.9 * np.sqrt(1 - 0.01**2))
    t = np.arange(0.0, periods * period, 1e-3)
    x = offset_swing(t, amplitude)
    tail = float(np.median(x[-len(x) // 10 :]))
    assert abs(tail - 0.3) > tail_off * amplitude  # why the final value will not do
    assert oscillation_centre(x) == pytest.approx(0.3, abs=3 * measured * amplitude)


def test_oscillation_centre_of_a_held_start():
    # Held 1.5 s at 0.3 + 0.5 rad, then released: measured centre 0.055 of the amplitude off
    # (tolerance 0.17); the overall median is 0.33 of it off, pulled by the held samples.
    amplitude = 0.5
    t = np.arange(0.0, 6.5, 1e-3)
    x = offset_swing(np.clip(t - 1.5, 0.0, None), amplitude)
    assert abs(float(np.median(x)) - 0.3) > 0.3 * amplitude
    assert oscillation_centre(x) == pytest.approx(0.3, abs=0.17 * amplitude)


def test_oscillation_centre_without_a_swing_is_the_final_value():
    t = np.arange(0.0, 5.0, 0.01)
    for x in (0.3 + np.exp(-t), 1.0 - np.exp(-t)):  # the median is crossed one way only
        final = float(np.median(x[-len(x) // 10 :]))
        assert oscillation_centre(x) == final
        assert abs(final - float(np.median(x))) > 0.07  # not the overall median
    assert oscillation_centre(np.full(50, 0.7)) == 0.7


def test_crossing_indices_about_an_explicit_rest():
    # 0.3 + cos(2 pi t) cut at 9.6 s crosses 0.3 at k/2 + 1/4 s (19 times); past each crossing
    # the first sample outside the +/- 0.1 band (10 % of the largest excursion, 1, about 0.3).
    dt = 0.01
    t = np.arange(0.0, 9.6, dt)
    x = 0.3 + np.cos(2 * np.pi * t)
    indices = crossing_indices(x, rest=0.3)
    crossings = 0.25 + 0.5 * np.arange(19) + np.arcsin(0.1) / (2 * np.pi)
    np.testing.assert_array_equal(indices, np.ceil(crossings / dt - 1e-9).astype(int))
    # The last tenth's median (the default rest) is 0.063 above 0.3 here: other samples.
    assert abs(np.median(x[-len(x) // 10 :]) - 0.3) > 0.05
    assert not np.array_equal(crossing_indices(x), indices)
    # A rest above every sample is never crossed.
    assert len(crossing_indices(x, rest=2.0)) == 0


def test_rest_value_of_a_noisy_fast_recording():
    # 0.1-degree noise at 1 kHz crosses zero many times near each zero crossing; counted without
    # a dead band, those crossings halved the half period and let noise peaks through: the rest
    # value was 0.10-0.12 rad off (truth 0) for 6 of these 40 seeds. Measured now: every seed
    # within 5.2e-4 rad (tolerance 1.5e-3).
    t = np.arange(0.0, 5.0, 1e-3)
    wn, zeta = 10.9, 0.01
    clean = np.deg2rad(10.0) * np.exp(-zeta * wn * t) * np.cos(wn * np.sqrt(1 - zeta**2) * t)
    errors = [
        abs(rest_value(t, clean + np.random.default_rng(seed).normal(0, np.deg2rad(0.1), t.size)))
        for seed in range(40)
    ]
    assert max(errors) < 1.5e-3
