"""The pendulum physics of thesis §2.1–2.5 and the cart-pole's nonlinear-vs-linear fall (§2.7).

Independent routes: invariants (energy), closed forms (the small-angle period
of eq. 2.4.15, the elliptic-integral period), ``ct.initial_response`` against
the closed-form oscillator, the eigenvalues against the regime, a dense grid
against ``brentq``, and the cart-pole's breakdown angles against a second
integration of the Lagrange equations with ``scipy.linalg.expm`` for the
linear model.
"""

from __future__ import annotations

import math

import control as ct
import helpers
import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp
from scipy.linalg import expm
from scipy.optimize import brentq

from pendulab.cartpole import derivation as d
from pendulab.cartpole import pendulum_physics as pp
from pendulab.cartpole.model import THESIS_PARAMETERS, linear_state_space
from pendulab.published import get

LENGTH = 0.3  # m
OMEGA0 = pp.rod_natural_frequency(LENGTH)  # sqrt(3 g / (2 l)), about 7.0 rad/s


def _period(time, theta):
    """Mean time between upward zero crossings, interpolated linearly."""
    k = np.flatnonzero((theta[:-1] < 0) & (theta[1:] >= 0))
    crossings = time[k] - theta[k] * (time[k + 1] - time[k]) / (theta[k + 1] - theta[k])
    return float(np.diff(crossings).mean())


# --------------------------------------------------------------------------- frequencies
def test_natural_frequency():
    assert OMEGA0 == pytest.approx(math.sqrt(1.5 * 9.81 / 0.3))
    assert pp.rod_natural_frequency(1.0, rod=False) == pytest.approx(math.sqrt(9.81))


def test_undamped_pendulum_conserves_energy():
    amplitudes = np.array([0.1, 1.0, 2.0, 3.0])
    response = pp.simulate_pendulum(OMEGA0, amplitudes, t_final=10.0)
    theta, theta_dot = response.states
    assert theta.shape == (4, 501)
    energy = pp.pendulum_energy(theta, theta_dot, OMEGA0)
    drift = np.max(np.abs(energy - energy[:, :1]) / energy[:, :1])
    assert drift < 2e-8  # measured 7.5e-9 (DOP853, rtol 1e-9)


def test_small_angle_period_is_the_thesis_eq_2_4_15():
    response = pp.simulate_pendulum(OMEGA0, 0.01, t_final=30.0, n_points=30001)
    period = _period(response.time, response.outputs)
    thesis = 2 * math.pi * math.sqrt(2 * LENGTH / (3 * 9.81))  # eq. 2.4.15
    # Measured 6.3e-6, the amplitude correction theta0^2/16 = 6.25e-6.
    assert period == pytest.approx(thesis, rel=2e-5)
    assert float(pp.pendulum_period(OMEGA0, 0.0)) == pytest.approx(thesis, rel=1e-14)


@pytest.mark.parametrize("amplitude", [1.0, 2.5, 3.0])
def test_large_amplitude_period_is_the_elliptic_integral(amplitude):
    response = pp.simulate_pendulum(OMEGA0, amplitude, t_final=30.0, n_points=30001)
    period = _period(response.time, response.outputs)
    # Measured: 9e-11, 4e-9, 2e-7 (3 rad: the slow turn near the top limits the interpolation).
    assert period == pytest.approx(float(pp.pendulum_period(OMEGA0, amplitude)), rel=1e-6)


# --------------------------------------------------------------------------- damping
@pytest.mark.parametrize("ratio", [0.0, 0.5, 1.0, 3.0])
def test_closed_form_oscillator_equals_initial_response(ratio):
    gamma = ratio * pp.critical_damping(OMEGA0)
    time = np.linspace(0.0, 5.0, 501)
    response = ct.initial_response(pp.linear_pendulum(OMEGA0, gamma), time, [0.2, 1.0])
    closed = pp.oscillator_response(time, OMEGA0, gamma, theta0=0.2, theta_dot0=1.0)
    np.testing.assert_allclose(closed, response.outputs, atol=2e-14)  # measured 6e-15


def test_thesis_initial_conditions_give_a_positive_sine():
    # theta(0) = 0, theta_dot(0) > 0: the pendulum first swings to positive angles (the thesis'
    # 2.4.14 and 2.5.6 print a minus sign), and the damped one decays (2.5.6 drops e^(-gamma t/2)).
    time = np.linspace(0.0, 0.1, 11)
    undamped = pp.oscillator_response(time, OMEGA0, 0.0, 0.0, 1.0)
    np.testing.assert_allclose(undamped, np.sin(OMEGA0 * time) / OMEGA0, atol=1e-15)
    simulated = pp.simulate_pendulum(OMEGA0, 0.0, 1.0, t_final=0.1, n_points=11, linear=True)
    np.testing.assert_allclose(simulated.outputs, undamped, atol=1e-10)


def test_linear_simulation_equals_closed_form():
    response = pp.simulate_pendulum(OMEGA0, 0.2, 1.0, damping=1.0, t_final=5.0, linear=True)
    closed = pp.oscillator_response(response.time, OMEGA0, 1.0, 0.2, 1.0)
    np.testing.assert_allclose(response.outputs, closed, atol=1e-9)  # measured 3.5e-10


def test_regime_boundary():
    critical = pp.critical_damping(OMEGA0)
    assert critical == pytest.approx(2 * OMEGA0)
    assert pp.damping_regime(critical * (1 - 1e-6), OMEGA0) == "underdamped"
    assert pp.damping_regime(critical, OMEGA0) == "critically damped"
    assert pp.damping_regime(critical * (1 + 1e-6), OMEGA0) == "overdamped"
    for ratio in (0.5, 0.99, 1.01, 2.0):
        poles = pp.linear_pendulum(OMEGA0, ratio * critical).poles()
        oscillates = bool(np.any(np.abs(poles.imag) > 0))
        assert oscillates == (pp.damping_regime(ratio * critical, OMEGA0) == "underdamped")
    # An over- or critically damped pendulum released from rest never crosses zero.
    time = np.linspace(0.0, 5.0, 2001)
    for ratio, crosses in ((0.9, True), (1.0, False), (2.0, False)):
        theta = pp.oscillator_response(time, OMEGA0, ratio * critical, 0.3, 0.0)
        assert bool(np.any(theta < 0)) == crosses


def test_thesis_damping_examples():
    # Fig. 6: rod of 10 kg and 1 m, b = 100: overdamped (gamma = b / I with I = m l^2 / 3).
    omega0 = pp.rod_natural_frequency(get("physics.fig6_length").value)
    gamma = get("physics.fig6_damping").value / (10.0 * 1.0**2 / 3)
    assert pp.damping_regime(gamma, omega0) == "overdamped"
    gamma = get("physics.fig8_damping").value / (10.0 / 3)
    assert pp.damping_regime(gamma, omega0) == "underdamped"


# --------------------------------------------------------------------------- phase portrait
def test_phase_portrait_field_is_tangent_to_energy_levels():
    portrait = pp.phase_portrait(OMEGA0, n_theta=21, n_rate=15)
    assert portrait.theta.shape == (15, 21)
    # dE/dt = theta_dot * theta_dd + omega0^2 sin(theta) theta_dot = 0 without damping.
    d_energy = (
        portrait.theta_dot * portrait.d_theta_dot
        + OMEGA0**2 * np.sin(portrait.theta) * portrait.d_theta
    )
    np.testing.assert_allclose(d_energy, 0.0, atol=1e-10)
    damped = pp.phase_portrait(OMEGA0, damping=1.0, n_theta=21, n_rate=15)
    d_energy = damped.theta_dot * damped.d_theta_dot + OMEGA0**2 * np.sin(damped.theta) * (
        damped.d_theta
    )
    np.testing.assert_allclose(d_energy, -1.0 * damped.theta_dot**2, atol=1e-10)
    # The separatrix energy 2 omega0^2 is reached at the top.
    assert pp.pendulum_energy(math.pi, 0.0, OMEGA0) == pytest.approx(2 * OMEGA0**2)


# --------------------------------------------------------------------------- Maclaurin
def test_maclaurin_converges_and_stays_inside_its_band():
    theta = np.linspace(-math.pi, math.pi, 2001)
    np.testing.assert_allclose(pp.maclaurin_sin(theta, 15), np.sin(theta), atol=1e-6)
    for order in (1, 3, 5, 7):
        error = np.abs(pp.maclaurin_sin(theta, order) - np.sin(theta))
        assert np.all(error <= pp.maclaurin_remainder_bound(theta, order) + 1e-15)
    np.testing.assert_allclose(pp.maclaurin_sin(theta, 3), theta - theta**3 / 6)


@pytest.mark.parametrize("threshold", [0.01, 0.1])
def test_linearization_error_angle_against_a_dense_grid(threshold):
    angle = pp.linearization_error_angle(threshold)
    grid = np.linspace(1e-4, 1.5, 1_500_001)  # step 1e-6 rad
    first = grid[np.flatnonzero(grid / np.sin(grid) - 1 >= threshold)[0]]
    assert angle == pytest.approx(first, abs=2e-6)  # measured 4e-8 and 4e-7
    assert float(pp.maclaurin_relative_error(angle)) == pytest.approx(threshold, rel=1e-9)


def test_thesis_1_percent_angle_is_14_degrees():
    ours = math.degrees(pp.linearization_error_angle(0.01))  # 13.99°
    printed = get("physics.sin_linear_1pct")
    assert abs(ours - printed.value) < 0.5  # within the rounding of "14"
    assert abs(ours - printed.value) / printed.value <= printed.tolerance
    assert math.degrees(pp.linearization_error_angle(0.1)) == pytest.approx(42.91, abs=0.01)
    # Keeping the cubic term moves the 1 % angle to 57.7°.
    assert math.degrees(pp.linearization_error_angle(0.01, order=3)) == pytest.approx(
        57.74, abs=0.01
    )


# --------------------------------------------------------------------------- cart-pole fall
def test_cartpole_falls_like_its_linearization_at_first():
    nonlinear = pp.simulate_cartpole(0.01, t_final=0.5, n_points=51)
    linear = pp.simulate_cartpole(0.01, t_final=0.5, n_points=51, linear=True)
    assert nonlinear.outputs.shape == (2, 51)
    # Up to 0.5 s the angle stays below 0.1 rad and the two agree to 0.06 % (measured 6.1e-4).
    assert np.max(np.abs(nonlinear.outputs[1])) < 0.1
    np.testing.assert_allclose(nonlinear.outputs[1], linear.outputs[1], rtol=2e-3)
    # The linear response is the matrix exponential of eq. 2.8.8's A.
    expected = expm(linear_state_space().A * 0.5) @ np.array([0.0, 0.0, 0.01, 0.0])
    np.testing.assert_allclose(linear.states[:, -1], expected, rtol=1e-9)


def test_linearization_breakdown_against_an_independent_integration():
    breakdown = pp.linearization_breakdown(0.01, (0.01, 0.1))
    assert [b.threshold for b in breakdown] == [0.01, 0.1]
    # Second route: the Lagrange equations integrated by solve_ivp, the linear model by expm.
    lagrange = d.lagrange_equations()
    symbols = list(d.PARAMETER_SYMBOLS.values())
    f = sp.lambdify([*d.STATE_SYMBOLS, d.FORCE, *symbols], [lagrange.x_ddot, lagrange.theta_ddot])
    values = [getattr(THESIS_PARAMETERS, name) for name in d.PARAMETER_SYMBOLS]

    def rhs(_t, y):
        x_dd, th_dd = f(*y, 0.0, *values)
        return [y[1], x_dd, y[3], th_dd]

    x0 = np.array([0.0, 0.0, 0.01, 0.0])
    solution = solve_ivp(
        rhs, (0.0, 2.0), x0, method="DOP853", rtol=1e-11, atol=1e-13, dense_output=True
    )
    A = linear_state_space().A

    def excess(t, level):
        theta = solution.sol(t)[2]
        return abs((expm(A * t) @ x0)[2] - theta) / abs(theta) - level

    for b in breakdown:
        t_cross = brentq(excess, 0.1, 1.5, args=(b.threshold,))
        # Measured: 3.2e-7 s and 1.4e-7 s; angles 2.9e-7 and 3.2e-7 rad.
        assert b.time == pytest.approx(t_cross, abs=1e-6)
        assert b.angle == pytest.approx(solution.sol(t_cross)[2], abs=1e-6)
    assert breakdown[0].angle == pytest.approx(0.3378, abs=1e-4)  # 19.4°
    assert breakdown[1].angle == pytest.approx(1.1228, abs=1e-4)  # 64.3°


# --------------------------------------------------------------------------- bad input
@pytest.mark.parametrize(
    ("call", "word"),
    [
        (lambda: pp.rod_natural_frequency(-1.0), "length"),
        (lambda: pp.critical_damping(0.0), "omega0"),
        (lambda: pp.damping_regime(-1.0, 1.0), "damping"),
        (lambda: pp.oscillator_response([0.0, math.nan], 1.0), "t"),
        (lambda: pp.simulate_pendulum(1.0, [0.1, math.nan]), "theta0"),
        (lambda: pp.simulate_pendulum(1.0, 0.1, t_final=0.0), "t_final"),
        (lambda: pp.simulate_pendulum(1.0, 0.1, n_points=1), "n_points"),
        (lambda: pp.pendulum_period(1.0, math.pi), "amplitude"),
        (lambda: pp.maclaurin_sin(0.1, 2), "order"),
        (lambda: pp.linearization_error_angle(0.0), "threshold"),
        (lambda: pp.linearization_breakdown(0.0), "initial_angle"),
        (lambda: pp.linearization_breakdown(0.01, (0.5,), t_final=0.1), "t_final"),
        (lambda: pp.phase_portrait(1.0, theta_limits=(1.0, -1.0)), "theta_limits"),
        (lambda: pp.simulate_cartpole(math.nan), "initial_angle"),
    ],
)
def test_bad_input_raises_one_line_errors(call, word):
    with pytest.raises(ValueError, match=word) as info:
        call()
    assert helpers.one_line(str(info.value))
