"""Linear FODEs with Caputo initial conditions, against closed forms."""

from __future__ import annotations

import numpy as np
import pytest

from pendulab.fractional import mittag_leffler
from pendulab.fractional.fode import solve_fode
from pendulab.fractional.laplace_inversion import inverse_laplace

T = np.linspace(0.0, 8.0, 8001)


@pytest.mark.parametrize("alpha", [0.3, 0.5, 0.8, 1.0, 1.5])
def test_relaxation_with_initial_value(alpha):
    # D^α y = -y, y(0) = 1 (and y'(0) = 0 for α > 1): y = E_α(-t^α). Measured <= 7.2e-16.
    y = solve_fode([(1, alpha), (1, 0)], T, [1.0]).outputs
    assert np.max(np.abs(y - mittag_leffler(-(T**alpha), alpha))) < 3e-15


def test_initial_slope_of_an_order_above_one():
    # D^1.5 y = -y, y(0) = 0, y'(0) = 1: y = t E_{1.5,2}(-t^1.5). Measured 5.6e-16.
    y = solve_fode([(1, 1.5), (1, 0)], T, [0.0, 1.0]).outputs
    assert np.max(np.abs(y - T * mittag_leffler(-(T**1.5), 1.5, 2))) < 2e-15


def test_integer_orders_give_the_ode_solution():
    # y'' + y = 0, y(0) = 1, y'(0) = 0: cos t. Measured 6e-17. With a unit step: 1
    # (measured 2.2e-15).
    assert np.max(np.abs(solve_fode([(1, 2), (1, 0)], T, [1, 0]).outputs - np.cos(T))) < 1e-15
    y = solve_fode([(1, 2), (1, 0)], T, [1, 0], u=1.0).outputs
    assert np.max(np.abs(y - 1)) < 7e-15


def test_bagley_torvik_equation():
    # y'' + D^1.5 y + y = 1 + t with y(0) = y'(0) = 1 has y = 1 + t (Podlubny 1999, §8.3.2).
    # The step part through solve_fode, the ramp part (1/s² on the right) by inverse_laplace.
    # Measured 5.3e-15.
    lhs = [(1, 2), (1, 1.5), (1, 0)]
    y = solve_fode(lhs, T, [1.0, 1.0], u=1.0).outputs
    y += inverse_laplace([(1, 0)], [(1, 4), (1, 3.5), (1, 2)], T)
    assert np.max(np.abs(y - (1 + T))) < 2e-14


def test_sampled_input_is_the_zero_order_hold_response():
    # A held input equal to 1 everywhere is the step. Measured 0.
    t = T[:801]
    held = solve_fode([(1, 0.5), (1, 0)], t, u=np.ones_like(t)).outputs
    step = solve_fode([(1, 0.5), (1, 0)], t, u=1.0).outputs
    assert np.max(np.abs(held - step)) < 1e-12


@pytest.mark.parametrize(
    "kwargs, match",
    [
        ({"initial": [1, 0]}, "takes 1"),
        ({"initial": [float("nan")]}, "finite"),
        ({"u": np.ones(3)}, "one per time"),
        ({"u": float("inf")}, "finite"),
    ],
)
def test_bad_input_raises_one_line(kwargs, match):
    with pytest.raises(ValueError, match=match) as info:
        solve_fode([(1, 0.5), (1, 0)], T[:11], **kwargs)
    assert "\n" not in str(info.value)


def test_grid_must_start_at_zero_and_be_uniform():
    with pytest.raises(ValueError, match="starting at 0"):
        solve_fode([(1, 0.5), (1, 0)], T[1:10], [1.0])
    with pytest.raises(ValueError, match="uniform"):
        solve_fode([(1, 0.5), (1, 0)], np.array([0.0, 0.1, 0.3]), [1.0])
