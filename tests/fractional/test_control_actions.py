"""The control actions of the thesis' §6.1 in closed form, against the sampled operators.

The closed forms (power rule) are compared with the package's
Grünwald–Letnikov and product-trapezoid operators applied to the samples of
the error, with the integer limits (α = 0, 1) done by numpy, and with the
transforms the thesis prints.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import cumulative_trapezoid

from pendulab.fractional import caputo, fractional_integral, grunwald_letnikov
from pendulab.fractional.control_actions import (
    derivative_action,
    integral_action,
    square_wave_error,
    trapezoid_error,
)

T = 1.0
N_PER_T = 1000
H = T / N_PER_T


def grid(periods):
    return np.arange(periods * N_PER_T + 1) * H


def test_square_wave_and_trapezoid_shapes():
    e = square_wave_error(T, 5)
    np.testing.assert_array_equal(e([0.0, 0.5, 1.0, 1.5, 2.0, 5.0, 7.0]), [1, 1, 0, 0, 1, 0, 0])
    ramp = trapezoid_error(T)
    np.testing.assert_allclose(
        ramp([0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 4.0]), [0.5, 1, 1, 1, 0.5, 0, 0]
    )


def test_transforms_are_those_the_thesis_prints():
    s = np.array([0.5, 1.0 + 2.0j, 3.0])
    k = np.arange(6)
    printed_square = sum((-1) ** j * np.exp(-j * T * s) / s for j in k)
    np.testing.assert_allclose(square_wave_error(T, 5).laplace(s), printed_square, rtol=1e-14)
    printed_trapezoid = (1 - np.exp(-T * s) - np.exp(-2 * T * s) + np.exp(-3 * T * s)) / s**2
    np.testing.assert_allclose(trapezoid_error(T).laplace(s), printed_trapezoid, rtol=1e-14)


@pytest.mark.parametrize("alpha", [0.3, 0.7])
def test_integral_action_on_the_square_wave_against_the_sampled_integral(alpha):
    e = square_wave_error(T, 5)
    t = grid(6)
    ours = integral_action(e, alpha, gain=2.0)(t)
    trapezoid = 2.0 * fractional_integral(e(t), alpha, H)
    gl = 2.0 * grunwald_letnikov(e(t), -alpha, H)
    middle = int(5.5 * N_PER_T)  # half a period after the last switch
    # measured at t = 5.5 s, h = 1 ms: 4.4e-4 (α = 0.3) and 8.1e-4 (α = 0.7) for the
    # product trapezoid, 4.5e-4 and 6.0e-4 for GL (first order away from the jumps)
    assert abs(trapezoid[middle] - ours[middle]) < 2.5e-3
    assert abs(gl[middle] - ours[middle]) < 2e-3
    # next to a jump the product trapezoid is off by O(h^α): measured 0.216 (α = 0.3) and
    # 0.0103 (α = 0.7), 0.86 and 0.65 times 2 h^α
    assert np.max(np.abs(trapezoid - ours)) < 3 * 2.0 * H**alpha


def test_integer_limits_of_the_integral_action():
    e = square_wave_error(T, 5)
    t = grid(6)
    np.testing.assert_array_equal(integral_action(e, 0.0)(t), e(t))
    # α = 1: the running integral, a triangle wave; cumulative trapezoid is off by h/2
    # after each jump (measured 5.0e-4)
    triangle = cumulative_trapezoid(e(t), t, initial=0.0)
    np.testing.assert_allclose(integral_action(e, 1.0)(t), triangle, atol=1.5e-3)


@pytest.mark.parametrize("alpha", [0.3, 0.5, 0.9])
def test_derivative_action_on_the_trapezoid_is_the_l1_derivative(alpha):
    ramp = trapezoid_error(T)
    t = grid(4)
    ours = derivative_action(ramp, alpha, gain=3.0)(t)
    # L1 is exact on piecewise-linear samples with the corners on the grid (measured 7e-15
    # at α = 0.3 to 5.1e-13 at α = 0.9, rounding)
    np.testing.assert_allclose(3.0 * caputo(ramp(t), alpha, H), ours, atol=1.5e-12)
    gl = 3.0 * grunwald_letnikov(ramp(t), alpha, H)
    # GL is first order: measured 9.4e-5 (α = 0.3), 2.1e-4 (0.5), 1.5e-4 (0.9) at t = 3.5 s
    assert abs(gl[int(3.5 * N_PER_T)] - ours[int(3.5 * N_PER_T)]) < 7e-4


def test_integer_limits_of_the_derivative_action():
    ramp = trapezoid_error(T)
    t = np.array([0.5, 1.5, 2.5, 3.5])
    np.testing.assert_allclose(derivative_action(ramp, 0.0)(t), ramp(t))
    np.testing.assert_allclose(derivative_action(ramp, 1.0)(t), [1, 0, -1, 0], atol=1e-15)
    # on the square wave, α = 1 is a train of impulses, not a function
    with pytest.raises(ValueError, match="impulse"):
        derivative_action(square_wave_error(T, 3), 1.0)


def test_bad_input():
    with pytest.raises(ValueError, match="half_period"):
        square_wave_error(0.0, 3)
    with pytest.raises(ValueError, match="switches"):
        square_wave_error(1.0, 2.5)
    with pytest.raises(ValueError, match="ramp_time"):
        trapezoid_error(-1.0)
    with pytest.raises(ValueError, match=r"alpha must be in \[0, 1\]"):
        integral_action(trapezoid_error(1.0), 1.5)
