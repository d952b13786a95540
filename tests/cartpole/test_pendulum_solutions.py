"""The sympy solutions of the linearized pendulum, and the thesis' printed eq. 2.5.6.

Independent routes: the sympy solution against the hand-written closed form
(:func:`pendulab.cartpole.oscillator_response`) and against a numerical
integration (:func:`pendulab.cartpole.simulate_pendulum`); the thesis' printed
solution against the ODE it claims to solve and against its own frequency
measured from zero crossings.
"""

from __future__ import annotations

import math

import helpers
import numpy as np
import pytest
import sympy as sp

from pendulab.cartpole import pendulum_physics as pp
from pendulab.cartpole import pendulum_solutions as ps

S = ps.SOLUTION_SYMBOLS
OMEGA0 = pp.rod_natural_frequency(1.0)  # the thesis' 1 m rod, about 3.84 rad/s
TIME = np.linspace(0.0, 10.0, 2001)


def _damped(gamma: float, rate: float = 1.0):
    solution = ps.pendulum_solution(damped=True).rhs
    omega_d = math.sqrt(OMEGA0**2 - gamma**2 / 4)
    f = sp.lambdify(
        S["t"],
        solution.subs({S["gamma"]: gamma, S["omega_d"]: omega_d, S["theta_dot0"]: rate}),
        "numpy",
    )
    return np.asarray(f(TIME), dtype=float)


@pytest.mark.parametrize("gamma", [0.21, 2.0, 7.0])
def test_damped_solution_equals_the_closed_form(gamma):
    ours = _damped(gamma, rate=0.7)
    closed = pp.oscillator_response(TIME, OMEGA0, gamma, theta0=0.0, theta_dot0=0.7)
    # Measured: 3.0e-15 at most (rounding).
    np.testing.assert_allclose(ours, closed, rtol=0, atol=1e-14)


def test_undamped_solution_equals_a_linear_integration():
    solution = ps.pendulum_solution(damped=False).rhs
    f = sp.lambdify(S["t"], solution.subs({S["omega0"]: OMEGA0, S["theta_dot0"]: 1.0}))
    simulated = pp.simulate_pendulum(OMEGA0, 0.0, 1.0, t_final=10.0, n_points=2001, linear=True)
    # Measured: 7.8e-10 (DOP853 at rtol 1e-9).
    np.testing.assert_allclose(f(TIME), simulated.outputs, rtol=0, atol=3e-9)
    # A positive initial rate gives a positive first swing (the thesis' 2.4.14 has a minus).
    assert simulated.outputs[10] > 0 and f(TIME[10]) > 0


def test_solutions_satisfy_the_initial_conditions():
    for damped in (True, False):
        rhs = ps.pendulum_solution(damped).rhs
        assert sp.simplify(rhs.subs(S["t"], 0)) == 0
        assert sp.simplify(rhs.diff(S["t"]).subs(S["t"], 0) - S["theta_dot0"]) == 0


def test_damped_frequency():
    relation = ps.damped_frequency_symbolic()
    value = float(relation.rhs.subs({S["omega0"]: 3.0, S["gamma"]: 2.0}))
    assert value == pytest.approx(math.sqrt(9.0 - 1.0))  # omega0^2 - gamma^2/4


def test_thesis_frequency_is_sqrt_2_too_high_without_damping():
    assert ps.thesis_damped_frequency(OMEGA0, 0.0) == pytest.approx(math.sqrt(2) * OMEGA0)
    printed = ps.thesis_underdamped_solution(TIME, OMEGA0, 0.0)
    k = np.flatnonzero((printed[:-1] > 0) & (printed[1:] <= 0))  # downward zero crossings
    period = float(np.diff(TIME[k]).mean())
    # Zero crossings on a 5 ms grid: measured 0.032 % from 2 pi/(sqrt(2) omega0).
    assert period == pytest.approx(2 * math.pi / (math.sqrt(2) * OMEGA0), rel=1e-3)


def test_thesis_solution_does_not_solve_the_damped_pendulum():
    gamma = 0.21  # the thesis' Fig. 8 example on the 10 kg, 1 m rod
    printed = ps.thesis_underdamped_solution(TIME, OMEGA0, gamma)
    right = pp.oscillator_response(TIME, OMEGA0, gamma)
    # Opposite sign at first, and no decay: the late swings are as large as the first.
    assert printed[20] < 0 < right[20]
    late = TIME > 8.0
    assert np.max(np.abs(printed[late])) > 0.95 * np.max(np.abs(printed))
    assert np.max(np.abs(right[late])) < 0.5 * np.max(np.abs(right))
    # Its residual in the ODE is of the order of the terms themselves.
    dt = TIME[1] - TIME[0]
    rate, acceleration = np.gradient(printed, dt), np.gradient(np.gradient(printed, dt), dt)
    residual = acceleration + gamma * rate + OMEGA0**2 * printed
    assert np.max(np.abs(residual[5:-5])) > 0.3 * OMEGA0**2 * np.max(np.abs(printed))


@pytest.mark.parametrize(
    "call, word",
    [
        (lambda: ps.thesis_damped_frequency(0.0, 0.1), "omega0"),
        (lambda: ps.thesis_damped_frequency(1.0, -0.1), "damping"),
        (lambda: ps.thesis_damped_frequency(1.0, 2.0), "underdamped"),
        (lambda: ps.thesis_underdamped_solution([0.0, math.nan], 1.0, 0.1), "t"),
        (lambda: ps.thesis_underdamped_solution([0.0], 1.0, 0.1, math.inf), "theta_dot0"),
    ],
)
def test_bad_input_raises_one_line_errors(call, word):
    with pytest.raises(ValueError, match=word) as info:
        call()
    assert helpers.one_line(str(info.value))
