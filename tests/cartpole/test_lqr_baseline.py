"""The full-state LQR baseline and the largest initial angle each controller survives.

Independent routes: the LQR gain against the one the thesis' source (the
Michigan CTMS pages, g = 9.8) prints, and against the Riccati equation solved
by scipy; the survival boundary against ``control.input_output_response`` of
the same loop built with ``control.interconnect``; the cart's final state
against the physics (a full-state loop brings it back to rest at 0).
"""

from __future__ import annotations

import dataclasses
import math
import time

import control as ct
import numpy as np
import pytest
import scipy.linalg

from pendulab.cartpole.angle_loop import angle_pid
from pendulab.cartpole.lqr_baseline import (
    FALL_ANGLE,
    LQR_STATE_WEIGHTS,
    compare_controllers,
    largest_initial_angle,
    lqr_law,
    survives,
)
from pendulab.cartpole.model import THESIS_PARAMETERS, cartpole_system, linear_state_space
from pendulab.published import get

#: CTMS "Inverted Pendulum: State-Space Methods for Controller Design", Q = diag(5000, 0, 100,
#: 0), R = 1, with g = 9.8: K = [-70.7107 -37.8345 105.5298 20.9238].
CTMS_GAIN = np.array([-70.7107, -37.8345, 105.5298, 20.9238])

PID_RL = (get("rootlocus.kp").value, get("rootlocus.ki").value, get("rootlocus.kd").value)
PID_100 = (get("pid.kp").value, get("pid.ki").value, get("pid.kd").value)


@pytest.fixture(scope="module")
def lqr():
    return lqr_law()


def test_the_gain_is_the_ctms_one_at_g_9_8():
    law = lqr_law(dataclasses.replace(THESIS_PARAMETERS, gravity=9.8))
    # Measured: 5e-6 relative (CTMS prints 4 decimals).
    assert -law.D[0] == pytest.approx(CTMS_GAIN, rel=2e-5)


def test_the_gain_solves_the_riccati_equation(lqr):
    sys = linear_state_space()
    A, B = np.asarray(sys.A), np.asarray(sys.B)
    P = scipy.linalg.solve_continuous_are(A, B, np.diag(LQR_STATE_WEIGHTS), np.eye(1))
    # Measured: 1e-13 relative.
    assert -lqr.D[0] == pytest.approx((B.T @ P)[0], rel=1e-9)


def test_the_impulse_keeps_the_cart_bounded_where_the_angle_pid_lets_it_drift(lqr):
    results = compare_controllers({"LQR": lqr, "PID 100/1/20": angle_pid(*PID_100)}, t_final=10.0)
    full, angle_only = results["LQR"], results["PID 100/1/20"]
    assert full.stable and full.closed_loop_poles.real.max() < -4.0  # -4.76 +/- 0.83j slowest
    x = np.asarray(full.response.outputs[0])
    assert abs(x[-1]) < 1e-6 and abs(full.cart_velocity) < 1e-6  # back at rest, at 0
    assert full.cart_excursion < 0.06  # 0.051 m at most
    assert angle_only.cart_velocity < -0.1  # still drifting at 10 s
    # The price: with these weights the angle swings further than the thesis' 0.05 rad.
    assert full.peak == pytest.approx(0.1106, abs=1e-4)


def test_the_nonlinear_lqr_run_follows_the_linear_one(lqr):
    linear = compare_controllers({"LQR": lqr})["LQR"]
    nonlinear = compare_controllers({"LQR": lqr}, nonlinear=True)["LQR"]
    # Measured: peak 1.1e-5 relative, settling time 0.8 %.
    assert nonlinear.peak == pytest.approx(linear.peak, rel=5e-5)
    assert nonlinear.settling_time == pytest.approx(linear.settling_time, rel=0.03)


def test_bad_weights_are_refused():
    with pytest.raises(ValueError, match="state_weights"):
        lqr_law(state_weights=(1.0, -1.0, 1.0, 0.0))
    with pytest.raises(ValueError, match="input_weight"):
        lqr_law(input_weight=0.0)


# --------------------------------------------------------------------------- survival
def _interconnected(law):
    """The nonlinear loop F = -K x by control.interconnect, observing the full state."""
    plant = cartpole_system()
    names = ["x", "x_dot", "theta", "theta_dot"]
    full = ct.nlsys(
        plant.updfcn, lambda t, x, u, p: x, inputs=["F"], outputs=names, states=4, name="plant"
    )
    gain = ct.ss(
        np.zeros((0, 0)), np.zeros((0, 4)), np.zeros((1, 0)), law.D, inputs=names, outputs=["F"]
    )
    return ct.interconnect([full, gain], inputs=[], outputs=["theta"])


def _recovers_by_interconnect(loop, angle):
    def fell(t, x, *args):
        return abs(x[2]) - FALL_ANGLE

    fell.terminal = True
    response = ct.input_output_response(
        loop,
        T=np.linspace(0.0, 5.0, 501),
        X0=[0.0, 0.0, angle, 0.0],
        solve_ivp_method="LSODA",
        solve_ivp_kwargs={"rtol": 1e-8, "atol": 1e-10, "events": fell},
    )
    theta = np.asarray(response.outputs).reshape(-1)
    return response.time[-1] == 5.0 and abs(theta[-1]) <= 0.05 * angle


def test_the_lqr_boundary_agrees_with_an_interconnected_simulation(lqr):
    boundary = largest_initial_angle(lqr)
    assert boundary == pytest.approx(0.595, abs=0.003)  # 34 degrees
    loop = _interconnected(lqr)
    assert _recovers_by_interconnect(loop, boundary - 0.02)
    assert not _recovers_by_interconnect(loop, boundary + 0.02)


def test_the_search_is_deterministic_and_respects_the_force_limit(lqr):
    first = largest_initial_angle(lqr, force_limit=20.0)
    assert largest_initial_angle(lqr, force_limit=20.0) == first
    assert first < largest_initial_angle(lqr)  # 0.517 rad with 20 N, 0.595 unlimited
    assert survives(lqr, first - 0.01, force_limit=20.0)
    assert not survives(lqr, first + 0.01, force_limit=20.0)


def test_angle_pids_recover_from_larger_angles_and_an_unstable_one_from_none():
    # With an unlimited force the angle loop catches the pole almost down to horizontal
    # (the cart runs off instead); a P controller is unstable and recovers from nothing.
    assert largest_initial_angle(angle_pid(*PID_RL)) > 1.5
    assert largest_initial_angle(angle_pid(50.0, 0.0, 0.0)) < 0.01
    assert not survives(angle_pid(*PID_RL), FALL_ANGLE)
    assert survives(angle_pid(*PID_RL), 0.0)


def test_the_search_is_fast(lqr):
    start = time.perf_counter()
    largest_initial_angle(lqr)
    # Measured: 0.13 s (LQR) to 0.5 s (the root-locus PID).
    assert time.perf_counter() - start < 2.0
    assert math.isfinite(largest_initial_angle(lqr, tolerance=0.05))
