"""The cart-pole model: parameters, the nonlinear nlsys, its linearization and transfer functions.

Independent routes: ``ct.linearize`` of the nonlinear system against the
hand-written eq. 2.8.8; the transfer functions against ``C (sI - A)^-1 B``
evaluated with numpy; the nonlinear equations against two invariants of the
frictionless cart-pole (energy and horizontal momentum); the poles and zeros
against the thesis' MATLAB output.
"""

from __future__ import annotations

import math

import control as ct
import helpers
import numpy as np
import pytest

from pendulab.cartpole.model import (
    THESIS_PARAMETERS,
    CartPoleParameters,
    cart_tf,
    cartpole_system,
    linear_state_space,
    pendulum_tf,
)
from pendulab.published import get

OTHER = CartPoleParameters(
    cart_mass=1.3,
    pole_mass=0.4,
    cart_friction=0.7,
    inertia=0.02,
    length=0.5,
    gravity=9.8,
    pivot_friction=0.05,
)


# --------------------------------------------------------------------------- parameters
def test_thesis_parameters():
    p = THESIS_PARAMETERS
    assert (p.cart_mass, p.pole_mass, p.cart_friction, p.inertia, p.length) == (
        0.5,
        0.2,
        0.1,
        0.006,
        0.3,
    )
    assert p.gravity == 9.81 and p.pivot_friction == 0.0
    # q by hand: 0.7 * 0.024 - 0.06^2
    assert p.q == pytest.approx(0.0132, rel=1e-12)


@pytest.mark.parametrize(
    ("field", "value"),
    [
        ("cart_mass", 0.0),
        ("pole_mass", -0.2),
        ("length", math.nan),
        ("gravity", math.inf),
        ("cart_friction", -0.1),
        ("inertia", -1e-3),
        ("pivot_friction", math.nan),
        ("cart_mass", "0.5"),
        ("pole_mass", True),
    ],
)
def test_bad_parameters_raise_one_line_errors_naming_the_field(field, value):
    with pytest.raises(ValueError, match=field) as info:
        CartPoleParameters(**{field: value})
    assert helpers.one_line(str(info.value))


def test_point_mass_and_frictionless_are_allowed():
    p = CartPoleParameters(inertia=0.0, cart_friction=0.0, pivot_friction=0.0)
    assert p.q == pytest.approx(0.5 * 0.2 * 0.3**2)


@pytest.mark.parametrize("limit", [0.0, -1.0, math.nan, math.inf])
def test_bad_force_limit(limit):
    with pytest.raises(ValueError, match="force_limit") as info:
        cartpole_system(force_limit=limit)
    assert helpers.one_line(str(info.value))


def test_bad_params_type():
    for factory in (cartpole_system, linear_state_space, pendulum_tf, cart_tf):
        with pytest.raises(ValueError, match="CartPoleParameters"):
            factory({"cart_mass": 0.5})


# --------------------------------------------------------------------------- linearization
@pytest.mark.parametrize("params", [THESIS_PARAMETERS, OTHER], ids=["thesis", "other"])
def test_linear_state_space_is_the_linearization_of_the_nlsys(params):
    numeric = ct.linearize(cartpole_system(params), np.zeros(4), [0.0])
    ours = linear_state_space(params)
    # Measured: 1.4e-11 (thesis), 8.3e-12 (other) in A, ~1e-16 in B (finite differences).
    np.testing.assert_allclose(numeric.A, ours.A, rtol=0, atol=1e-9)
    np.testing.assert_allclose(numeric.B, ours.B, rtol=0, atol=1e-9)
    np.testing.assert_array_equal(numeric.C, ours.C)
    np.testing.assert_array_equal(numeric.D, ours.D)


def test_upright_and_hanging_equilibria():
    sys = cartpole_system(OTHER)
    for theta in (0.0, math.pi):
        # sin(pi) = 1.2e-16 leaves 2.5e-15 rad/s² at the bottom.
        np.testing.assert_allclose(sys.updfcn(0, [0.3, 0, theta, 0], [0.0], {}), 0, atol=1e-14)
    # Hanging down is stable: its linearization has no pole in the right half-plane.
    hanging = ct.linearize(sys, [0.0, 0.0, math.pi, 0.0], [0.0])
    poles = hanging.poles()
    assert np.all(poles.real <= 1e-9)
    assert np.any(linear_state_space(OTHER).poles().real > 0)


# --------------------------------------------------------------------------- nonlinear physics
def test_frictionless_cartpole_conserves_energy_and_momentum():
    p = CartPoleParameters(cart_friction=0.0)
    time = np.linspace(0.0, 5.0, 1001)
    response = ct.input_output_response(
        cartpole_system(p),
        time,
        0.0,
        [0.0, 0.0, 0.5, 0.0],
        solve_ivp_method="DOP853",
        solve_ivp_kwargs={"rtol": 1e-10, "atol": 1e-12},
    )
    _, x_dot, theta, theta_dot = response.states
    M, m, inertia, l_, g = p.cart_mass, p.pole_mass, p.inertia, p.length, p.gravity
    energy = (
        0.5 * (M + m) * x_dot**2
        - m * l_ * np.cos(theta) * x_dot * theta_dot
        + 0.5 * (inertia + m * l_**2) * theta_dot**2
        + m * g * l_ * np.cos(theta)
    )
    momentum = (M + m) * x_dot - m * l_ * np.cos(theta) * theta_dot
    assert theta.max() > 5.0  # the pole falls over and swings through the bottom
    # Measured: relative energy drift 1.9e-10, momentum 1.0e-10 kg·m/s.
    assert np.max(np.abs(energy - energy[0])) / abs(energy[0]) < 6e-10
    assert np.max(np.abs(momentum)) < 3e-10


def test_mirror_symmetry():
    sys = cartpole_system(OTHER)
    time = np.linspace(0.0, 2.0, 201)
    kw = {"solve_ivp_kwargs": {"rtol": 1e-10, "atol": 1e-12}}
    plus = ct.input_output_response(sys, time, 0.5, [0.1, 0.0, 0.2, 0.0], **kw)
    minus = ct.input_output_response(sys, time, -0.5, [-0.1, 0.0, -0.2, 0.0], **kw)
    np.testing.assert_allclose(plus.states, -minus.states, atol=1e-8)


def test_a_push_to_the_right_tilts_the_pole_top_to_the_left():
    # The sign convention: theta counter-clockwise from upright, so a positive theta puts the
    # pole's top at x - 2 l sin(theta), behind the cart that was pushed to +x.
    time = np.linspace(0.0, 0.1, 11)
    response = ct.input_output_response(cartpole_system(), time, 1.0, np.zeros(4))
    x, theta = response.outputs
    top = x - 2 * THESIS_PARAMETERS.length * np.sin(theta)
    assert x[-1] > 0 and theta[-1] > 0 and top[-1] - x[-1] < 0


def test_force_saturation():
    time = np.linspace(0.0, 0.5, 51)
    limited = ct.input_output_response(cartpole_system(force_limit=1.0), time, 10.0, np.zeros(4))
    unit = ct.input_output_response(cartpole_system(), time, 1.0, np.zeros(4))
    np.testing.assert_allclose(limited.states, unit.states, atol=1e-12)
    below = ct.input_output_response(cartpole_system(force_limit=1.0), time, -0.5, np.zeros(4))
    half = ct.input_output_response(cartpole_system(), time, -0.5, np.zeros(4))
    np.testing.assert_allclose(below.states, half.states, atol=1e-12)


# --------------------------------------------------------------------------- transfer functions
@pytest.mark.parametrize("params", [THESIS_PARAMETERS, OTHER], ids=["thesis", "other"])
def test_transfer_functions_equal_the_state_space_frequency_response(params):
    ss = linear_state_space(params)
    s = 1j * np.array([0.3, 1.0, 3.0, 10.0, 30.0])
    response = np.array([(ss.C @ np.linalg.solve(z * np.eye(4) - ss.A, ss.B)).ravel() for z in s])
    for tf, column in ((pendulum_tf(params), 1), (cart_tf(params), 0)):
        ours = tf(s)
        # Measured: 2e-15 relative.
        np.testing.assert_allclose(ours, response[:, column], rtol=1e-12)


def test_pendulum_tf_has_the_thesis_form():
    p = pendulum_tf()
    num, den = p.num[0][0], p.den[0][0]
    assert len(num) == 2 and num[1] == 0 and num[0] > 0  # (m l / q) s, positive
    assert len(den) == 4 and den[0] == 1
    # The same cubic, times s, is P_cart's denominator.
    np.testing.assert_allclose(cart_tf().den[0][0], np.append(den, 0.0), rtol=1e-15)


def test_poles_match_the_thesis_matlab_output_with_g_9_81():
    poles = sorted(pendulum_tf().poles().real, reverse=True)  # 5.5680, -0.1428, -5.6069
    keys = ["cartpole.pole_unstable", "cartpole.pole_slow", "cartpole.pole_fast"]
    for pole, key in zip(poles, keys, strict=True):
        printed = get(key).value
        # To the 4 decimals MATLAB prints (errors measured: 4.4e-5, 3.2e-5, 4.2e-5).
        assert round(pole, 4) == pytest.approx(printed, abs=1e-12), key
        assert float(f"{pole:.4g}") == float(f"{printed:.4g}")
    assert np.allclose(cart_tf().poles().real[np.argmin(np.abs(cart_tf().poles()))], 0.0)


def test_g_9_8_does_not_reproduce_the_thesis():
    poles = sorted(pendulum_tf(CartPoleParameters(gravity=9.8)).poles().real, reverse=True)
    assert round(poles[0], 4) == pytest.approx(5.5651)
    assert round(poles[2], 4) == pytest.approx(-5.6041)
    assert round(poles[0], 4) != get("cartpole.pole_unstable").value


def test_cart_zeros_match_the_thesis():
    zeros = np.sort(cart_tf().zeros().real)
    assert np.all(cart_tf().zeros().imag == 0)
    # Closed form sqrt(m g l / (I + m l^2)) = sqrt(24.525); printed ±4.9523.
    np.testing.assert_allclose(zeros, [-math.sqrt(24.525), math.sqrt(24.525)], rtol=1e-12)
    assert round(zeros[1], 4) == get("cartpole.cart_zero").value
