"""The root-locus PID design of the thesis' §3.4, through :mod:`pendulab.design.root_locus`.

Independent routes: the thesis' printed gains (``pendulab.published``); the
zeros of the gains by ``np.roots``; the closed-loop poles by
``control.feedback`` and by the characteristic polynomial written by hand;
the angle condition by summing the angles to the poles and zeros by hand; the
closest gain by a dense brute-force grid.
"""

from __future__ import annotations

import math

import control as ct
import numpy as np
import pytest

from pendulab.cartpole.model import pendulum_tf
from pendulab.design import (
    angle_deficit,
    closed_loop_poles,
    closest_gain,
    locus_open_loop,
    magnitude_gain,
    pid_gains,
    pid_transfer_function,
    pid_zeros,
    zeros_from_time_constants,
)
from pendulab.published import get

TARGET = complex(get("rootlocus.target").value)
ZEROS = (get("rootlocus.zero_1").value, get("rootlocus.zero_2").value)
THESIS_TIME_CONSTANTS = (get("rootlocus.time_constant_1").value, 0.25)


@pytest.fixture(scope="module")
def loop():
    return locus_open_loop(pendulum_tf(), ZEROS)


def _characteristic_roots(kp, ki, kd):
    """Roots of D(s) + N (kd s^2 + kp s + ki) for P_pend = N s / D(s), by hand."""
    P = pendulum_tf()
    n = P.num[0][0][0]
    return np.sort_complex(np.roots(np.polyadd(P.den[0][0], n * np.array([kd, kp, ki]))))


# --------------------------------------------------------------------------- gains
def test_the_thesis_gains_from_k_260_and_its_time_constants():
    """k = 260 is the time-constant gain: with the printed 0.33 s and 0.25 s, 150.8/260/21.45."""
    zeros = zeros_from_time_constants(THESIS_TIME_CONSTANTS)
    kp, ki, kd = pid_gains(zeros, get("rootlocus.k").value, form="time_constant")
    # Measured: equal to the printed gains to 2e-16 relative (float rounding only).
    assert kp == pytest.approx(get("rootlocus.kp").value, rel=1e-12)
    assert ki == pytest.approx(get("rootlocus.ki").value, rel=1e-12)
    assert kd == pytest.approx(get("rootlocus.kd").value, rel=1e-12)


def test_exact_zeros_at_minus_3_and_minus_4_give_other_gains():
    kp, ki, kd = pid_gains(ZEROS, 260.0, form="time_constant")
    # 260 (1 + s/3)(1 + s/4)/s = 260/s + 260 (7/12) + (260/12) s, expanded by hand.
    assert (kp, ki, kd) == pytest.approx((260 * 7 / 12, 260.0, 260 / 12), rel=1e-12)
    assert kp / get("rootlocus.kp").value - 1 == pytest.approx(0.00575, abs=5e-5)


def test_the_printed_gains_place_their_zeros_at_minus_4_and_minus_1_over_0_33():
    zeros = pid_zeros(150.8, 260.0, 21.45)
    assert zeros == pytest.approx([-4.0, -1 / 0.33], abs=1e-12)


def test_zpk_gain_is_kd_and_the_round_trip_recovers_the_zeros():
    kp, ki, kd = pid_gains((-2.0 + 1.5j, -2.0 - 1.5j), 7.0)
    assert (kp, ki, kd) == pytest.approx((7 * 4.0, 7 * (4 + 2.25), 7.0))
    assert np.sort_complex(np.roots([kd, kp, ki])) == pytest.approx([-2 - 1.5j, -2 + 1.5j])


def test_transfer_function_is_the_parallel_pid():
    C = pid_transfer_function(ZEROS, 21.45)
    kp, ki, kd = pid_gains(ZEROS, 21.45)
    for s in (0.3 + 2j, -1.0 + 0.1j, 5j):
        assert complex(C(s)) == pytest.approx(kp + ki / s + kd * s, rel=1e-12)


@pytest.mark.parametrize(
    "zeros, gain, form, match",
    [
        ((-3.0,), 1.0, "zpk", "exactly two"),
        ((-3.0, 0.0), 1.0, "zpk", "origin"),
        ((-3.0 + 1j, -4.0 - 1j), 1.0, "zpk", "conjugate"),
        ((-3.0, float("nan")), 1.0, "zpk", "finite"),
        ((-3.0, -4.0), float("nan"), "zpk", "gain must be finite"),
        ((-3.0, -4.0), 1.0, "parallel", "unknown form"),
    ],
)
def test_bad_zeros_and_gains_are_refused(zeros, gain, form, match):
    with pytest.raises(ValueError, match=match):
        pid_gains(zeros, gain, form)


def test_bad_inputs_of_the_other_helpers():
    with pytest.raises(ValueError, match="kd must be non-zero"):
        pid_zeros(1.0, 1.0, 0.0)
    with pytest.raises(ValueError, match="non-zero"):
        zeros_from_time_constants((0.0, 0.25))
    with pytest.raises(ValueError, match="finite"):
        angle_deficit(locus_open_loop(pendulum_tf(), ZEROS), complex(float("nan"), 0))
    with pytest.raises(ValueError, match="positive, finite and increasing"):
        closest_gain(locus_open_loop(pendulum_tf(), ZEROS), TARGET, gains=[3.0, 1.0])


# --------------------------------------------------------------------------- poles
@pytest.mark.parametrize("gain", [2.0, 21.45, 21.667, 400.0])
def test_closed_loop_poles_agree_with_feedback_and_the_characteristic_polynomial(loop, gain):
    poles = closed_loop_poles(loop, gain)
    by_feedback = np.sort_complex(ct.feedback(gain * loop, 1).poles())
    kp, ki, kd = pid_gains(ZEROS, gain)
    # Measured: 5e-13 rad/s at most (the largest gain), both routes.
    assert np.abs(poles - by_feedback).max() < 1e-9 * max(1.0, np.abs(poles).max())
    assert np.abs(poles - _characteristic_roots(kp, ki, kd)).max() < 1e-9 * np.abs(poles).max()


def test_the_thesis_gains_do_not_put_the_poles_at_its_target():
    poles = _characteristic_roots(150.8, 260.0, 21.45)
    dominant = poles[np.argmax(poles.imag)]
    assert dominant == pytest.approx(-3.5387 + 0.6870j, abs=1e-4)
    assert abs(dominant - TARGET) > 0.5  # 0.53 rad/s away, mostly in the imaginary part


# --------------------------------------------------------------------------- angle condition
def test_angle_deficit_at_the_target_by_hand(loop):
    P = pendulum_tf()
    by_hand = math.degrees(
        np.sum(np.angle(TARGET - np.array(ZEROS))) - np.sum(np.angle(TARGET - P.poles()))
    )
    expected = (180.0 - by_hand + 180.0) % 360.0 - 180.0
    assert angle_deficit(loop, TARGET) == pytest.approx(expected, abs=1e-9)
    # The target is 10.09 degrees off the locus: it is not on it.
    assert angle_deficit(loop, TARGET) == pytest.approx(10.093, abs=1e-3)


@pytest.mark.parametrize("gain", [3.0, 21.45, 80.0])
def test_a_closed_loop_pole_meets_both_conditions(loop, gain):
    poles = np.sort_complex(ct.feedback(gain * loop, 1).poles())
    pole = poles[np.argmax(np.abs(poles.imag))] if np.any(poles.imag) else poles[-1]
    # Measured: deficit 2e-13 degrees, gain to 1e-14 relative.
    assert angle_deficit(loop, pole) == pytest.approx(0.0, abs=1e-8)
    assert magnitude_gain(loop, pole) == pytest.approx(gain, rel=1e-9)


def test_closest_gain_matches_a_dense_grid_and_lies_on_the_locus(loop):
    best = closest_gain(loop, TARGET)
    gains = np.geomspace(9.0, 12.0, 4_001)
    distances = np.abs(ct.root_locus_map(loop, gains).loci - TARGET).min(axis=1)
    # Measured: 6e-6 relative to the grid's best gain (grid spacing 7.2e-5).
    assert best.gain == pytest.approx(gains[np.argmin(distances)], rel=1e-4)
    assert best.distance == pytest.approx(distances.min(), rel=1e-6)
    assert best.distance > 0.15  # not on the locus: 0.159 rad/s at best
    assert angle_deficit(loop, best.pole) == pytest.approx(0.0, abs=1e-6)
    # In the thesis' time-constant form the best gain is k = 12 K = 124, not 260.
    assert best.gain * ZEROS[0] * ZEROS[1] == pytest.approx(124.0, abs=0.1)


def test_closest_gain_finds_a_target_that_is_on_the_locus(loop):
    on_locus = closed_loop_poles(loop, 30.0)
    target = on_locus[np.argmax(on_locus.imag)]
    best = closest_gain(loop, target)
    assert best.gain == pytest.approx(30.0, rel=1e-6)
    assert best.distance < 1e-6
    assert best.to_dict()["pole"] == pytest.approx([target.real, target.imag], abs=1e-6)
