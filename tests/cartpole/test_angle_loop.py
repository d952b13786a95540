"""The thesis' disturbance-rejection run (:mod:`pendulab.cartpole.angle_loop`).

Independent routes: the closed-loop poles against the characteristic
polynomial written by hand and the eigenvalues of the state-space loop; the
pulse response against ``control.impulse_response`` (short-pulse limit) and
against the same loop built with ``control.interconnect``; the nonlinear run
against the linear one for a small pulse; the cart's drift speed against the
residue of the slow closed-loop pole; the sample spacing halved.
"""

from __future__ import annotations

import json
import math
import time

import control as ct
import numpy as np
import pytest

from pendulab import cartpole
from pendulab.cartpole.angle_loop import (
    PULSE_WIDTH,
    angle_loop_summary,
    angle_pid,
    disturbance_rejection,
    run_parameters,
    simulate_pulse,
)
from pendulab.cartpole.feedback_law import (
    angle_feedback,
    closed_loop_poles,
    closed_loop_system,
    controller_transfer_function,
)
from pendulab.cartpole.model import THESIS_PARAMETERS, linear_state_space, pendulum_tf
from pendulab.published import get

PID_100 = (get("pid.kp").value, get("pid.ki").value, get("pid.kd").value)
PID_RL = (get("rootlocus.kp").value, get("rootlocus.ki").value, get("rootlocus.kd").value)
CONTROLLERS = {"PID 100/1/20": PID_100, "root-locus PID": PID_RL}


def _signal(response, name):
    return np.asarray(response.outputs[response.output_labels.index(name)], float)


def _characteristic_roots(kp, ki, kd, params=THESIS_PARAMETERS):
    """Roots of D(s) + N (kd s^2 + kp s + ki) for P_pend = N s / D(s): the poles once s cancels."""
    P = pendulum_tf(params)
    n = P.num[0][0][0]
    return np.sort_complex(np.roots(np.polyadd(P.den[0][0], n * np.array([kd, kp, ki]))))


# --------------------------------------------------------------------------- poles
@pytest.mark.parametrize("gains", [PID_100, PID_RL, (10.0, 0.0, 0.0), (50.0, 0.0, 0.0)])
def test_poles_are_the_roots_of_the_characteristic_polynomial(gains):
    poles = closed_loop_poles(angle_feedback(angle_pid(*gains)))
    # Measured: 3e-14 relative.
    assert poles == pytest.approx(_characteristic_roots(*gains), rel=1e-9, abs=1e-12)


def test_poles_are_the_state_space_eigenvalues_without_the_two_at_the_origin():
    law = angle_feedback(angle_pid(*PID_RL))
    eigenvalues = np.sort_complex(closed_loop_system(law).poles())
    at_origin = np.abs(eigenvalues) < 1e-9
    # The cart position and the cancelled integrator: two modes at 0 the angle never sees.
    assert at_origin.sum() == 2
    assert eigenvalues[~at_origin] == pytest.approx(closed_loop_poles(law), rel=1e-9)


def test_a_p_controller_cannot_stabilize_and_pid_100_needs_ki_above_b_g():
    """The closed loop's constant term is (m l/q)(ki - b g): never for P, for a PID if ki > b g."""
    b, g = THESIS_PARAMETERS.cart_friction, THESIS_PARAMETERS.gravity
    for kp in (10.0, 50.0, 500.0):
        assert not disturbance_rejection(angle_pid(kp, 0, 0), t_final=0.5).stable
    assert disturbance_rejection(angle_pid(100, 1.01 * b * g, 20), t_final=0.5).stable
    assert not disturbance_rejection(angle_pid(100, 0.99 * b * g, 20), t_final=0.5).stable


# --------------------------------------------------------------------------- the response
@pytest.mark.parametrize("gains", [PID_RL, PID_100])
def test_short_pulse_limit_is_the_impulse_response(gains):
    pid = angle_pid(*gains)
    T = ct.minreal(ct.feedback(pendulum_tf(), pid.transfer_function()), verbose=False)
    for width, tolerance in ((1e-3, 2.5e-3), (1e-4, 3e-5)):
        response = simulate_pulse(
            pid, t_final=1.0, time_step=width, pulse_force=1.0 / width, pulse_width=width
        )
        t = response.time
        impulse = np.asarray(ct.impulse_response(T, T=t).outputs)
        # A pulse of width w acts like an impulse at its middle, w/2.
        delayed = np.interp(t - width / 2, t, impulse, left=0.0)
        after = t >= 2 * width
        error = np.abs(_signal(response, "theta") - delayed)[after].max() / np.abs(impulse).max()
        # Measured: 8.0e-4 and 6.8e-4 (1 ms), 9.1e-6 and 7.7e-6 (0.1 ms): second order in
        # the width.
        assert error < tolerance


def test_linear_response_matches_a_loop_built_by_interconnect():
    pid = angle_pid(*PID_RL, filter_frequency=100.0)  # proper, so ct.ss can realize C
    C = ct.ss(pid.transfer_function())
    C = ct.ss(C.A, C.B, C.C, C.D, inputs="e", outputs="u", name="C")
    loop = ct.interconnect(
        [
            linear_state_space(),
            C,
            ct.summing_junction(inputs=["u", "d"], output="F"),
            ct.summing_junction(inputs=["-theta"], output="e"),
        ],
        inputs="d",
        outputs=["theta", "u", "x"],
    )
    response = simulate_pulse(pid)
    step = np.asarray(ct.forced_response(loop, T=response.time, U=1.0).outputs)
    reference = 1000.0 * (step - np.hstack([np.zeros((3, 1)), step[:, :-1]]))  # 1 sample = 1 ms
    # Measured: 2e-13 (theta), 1e-13 (force), 2e-12 (x), relative to the largest value.
    for name, row in (("theta", 0), ("F", 1), ("x", 2)):
        error = np.abs(_signal(response, name) - reference[row]).max()
        assert error < 1e-9 * np.abs(reference[row]).max()


@pytest.mark.parametrize("gains", [PID_100, PID_RL])
def test_nonlinear_equals_linear_for_a_small_pulse(gains):
    pid = angle_pid(*gains)
    small = {"pulse_force": 1.0}  # 1 mN s
    linear = simulate_pulse(pid, **small)
    nonlinear = simulate_pulse(pid, nonlinear=True, **small)
    theta = _signal(linear, "theta")
    # Measured: 1.3e-6 relative: the O(theta^3) terms and the integrator's 1e-8 tolerance.
    assert np.abs(_signal(nonlinear, "theta") - theta).max() < 5e-6 * np.abs(theta).max()
    # For the thesis' 1 N s the angles still agree to 5e-4 (measured 4.6e-4 and 5.3e-4).
    big_linear, big_nonlinear = simulate_pulse(pid), simulate_pulse(pid, nonlinear=True)
    theta = _signal(big_linear, "theta")
    assert np.abs(_signal(big_nonlinear, "theta") - theta).max() < 1.5e-3 * np.abs(theta).max()


@pytest.mark.parametrize("nonlinear", [False, True])
@pytest.mark.parametrize("name", list(CONTROLLERS))
def test_metrics_are_stable_when_the_time_step_is_halved(name, nonlinear):
    pid = angle_pid(*CONTROLLERS[name])
    coarse = disturbance_rejection(pid, nonlinear=nonlinear, time_step=1e-3)
    fine = disturbance_rejection(pid, nonlinear=nonlinear, time_step=5e-4)
    scale = {"cart_velocity": abs(fine.response.outputs[1]).max()}
    for field in ("peak", "t_peak", "undershoot", "settling_time", "peak_force", "cart_velocity"):
        a, b = getattr(coarse, field), getattr(fine, field)
        # Measured: 3.2e-4 at most (t_peak), everything else below 4e-6.
        assert abs(a - b) <= 1e-3 * max(abs(b), scale.get(field, 0.0)), field


def test_the_thesis_pids_meet_its_specification():
    settle = get("cartpole.spec_settling_time").value
    largest = get("cartpole.spec_impulse_angle").value
    for gains in (PID_100, PID_RL):
        result = disturbance_rejection(angle_pid(*gains))
        assert result.stable
        assert result.peak < largest  # 0.0444 and 0.0403 rad
        assert result.settling_time < settle  # 0.84 and 1.57 s
        # The peak comes at once: theta is positive first (a positive force tilts it to +theta).
        assert result.t_peak < 0.05


def test_settling_time_is_when_theta_last_leaves_the_band():
    result = disturbance_rejection(angle_pid(*PID_RL), time_step=1e-4)
    t, theta = result.response.time, _signal(result.response, "theta")
    band = 0.02 * np.abs(theta).max()
    assert np.all(np.abs(theta[t > result.settling_time + 1e-4]) <= band)
    assert np.abs(theta[(t > result.settling_time - 2e-3) & (t <= result.settling_time)]).max() > (
        band * 0.99
    )


def test_the_cart_drifts_at_the_speed_of_the_slow_pole_under_pid_100():
    """Fig. 31: the cart keeps moving at a constant velocity in the negative direction."""
    params = THESIS_PARAMETERS
    result = disturbance_rejection(angle_pid(*PID_100))
    # Velocity over force: s X/F = N_cart/(D + N (kd s^2 + kp s + ki)) for the 1 N s impulse:
    # after 5 s only the slow pole is left, with residue N_cart(p)/char'(p).
    m, l_, g = params.pole_mass, params.length, params.gravity
    jp = params.inertia + m * l_**2
    numerator = np.array([jp, 0.0, -m * g * l_]) / params.q
    P = pendulum_tf(params)
    char = np.polyadd(P.den[0][0], P.num[0][0][0] * np.array([PID_100[2], PID_100[0], PID_100[1]]))
    slow = _characteristic_roots(*PID_100)[-1].real
    residue = np.polyval(numerator, slow) / np.polyval(np.polyder(char), slow)
    # Measured: 1.0e-7 relative (the pulse's 1 ms width and the fast modes' last traces).
    assert result.cart_velocity == pytest.approx(residue * math.exp(slow * 5.0), rel=5e-7)
    assert result.cart_velocity < -0.1
    x_dot = _signal(result.response, "x_dot")
    assert x_dot[-1] == pytest.approx(x_dot[-1001], rel=1e-3)  # constant over the last second


def test_peak_force_is_at_the_end_of_the_pulse_for_an_ideal_derivative():
    result = disturbance_rejection(angle_pid(*PID_RL))
    force = _signal(result.response, "F")
    assert result.response.time[np.argmax(np.abs(force))] == pytest.approx(PULSE_WIDTH)
    # Right after the pulse F = -(kp theta + ki int theta + kd theta_dot), where theta_dot is
    # about (m l/q) times 1 N s and the other terms are small.
    params = THESIS_PARAMETERS
    estimate = PID_RL[2] * params.pole_mass * params.length / params.q
    assert result.peak_force == pytest.approx(estimate, rel=0.06)  # 93.2 N against 97.5 N


# --------------------------------------------------------------------------- controllers
def test_any_transfer_function_controller_plugs_in():
    pid = angle_pid(*PID_RL, filter_frequency=50.0)
    as_tf = ct.tf(pid.transfer_function().num[0][0], pid.transfer_function().den[0][0])
    for nonlinear in (False, True):
        a = disturbance_rejection(pid, nonlinear=nonlinear)
        b = disturbance_rejection(as_tf, nonlinear=nonlinear)
        assert b.peak == pytest.approx(a.peak, rel=1e-9)
        assert b.closed_loop_poles == pytest.approx(a.closed_loop_poles, rel=1e-9)


def test_improper_controllers_beyond_one_derivative_are_refused():
    with pytest.raises(ValueError, match="more than one degree"):
        controller_transfer_function(ct.tf([1.0, 0.0, 0.0], [1.0]))
    with pytest.raises(ValueError, match="transfer_function"):
        controller_transfer_function(object())


# --------------------------------------------------------------------------- results
def test_an_unstable_loop_is_a_result_with_poles():
    result = disturbance_rejection(angle_pid(10.0, 0.0, 0.0))
    assert not result.stable
    assert result.settling_time is None
    assert np.max(result.closed_loop_poles.real) == pytest.approx(0.3098, abs=1e-4)
    summary = result.to_dict()
    json.dumps(summary, allow_nan=False)
    assert summary["stable"] is False and len(summary["closed_loop_poles"]) == 3


def test_an_exploding_loop_is_cut_at_its_last_finite_sample():
    result = disturbance_rejection(angle_pid(-1e6, 0.0, -1e5))
    assert result.diverged and not result.stable
    assert np.all(np.isfinite(np.asarray(result.response.outputs)))
    json.dumps(result.to_dict(), allow_nan=False)


def test_summary_is_plain_json_with_the_issues_fields():
    summary = angle_loop_summary(angle_pid(*PID_RL), gravity=9.8)
    text = json.dumps(summary, allow_nan=False)
    for key in (
        "closed_loop_poles",
        "stable",
        "peak",
        "t_peak",
        "undershoot",
        "settling_time",
        "peak_force",
        "cart_velocity",
        "gravity",
    ):
        assert f'"{key}"' in text
    assert summary["gravity"] == 9.8


@pytest.mark.parametrize(
    "kwargs, match",
    [
        ({"t_final": 0.0}, "t_final must be positive"),
        ({"t_final": -1.0}, "t_final must be positive"),
        ({"t_final": float("nan")}, "t_final must be finite"),
        ({"time_step": 0.01}, "must not exceed the pulse"),
        ({"time_step": 0.0}, "time_step must be positive"),
        ({"gravity": -9.81}, "gravity must be positive"),
        ({"gravity": float("inf")}, "gravity must be finite"),
    ],
)
def test_bad_run_settings(kwargs, match):
    with pytest.raises(ValueError, match=match):
        run_parameters(**kwargs)


@pytest.mark.parametrize(
    "args, match",
    [
        ((float("nan"), 1.0, 1.0, None), "kp must be finite"),
        ((1.0, 1.0, float("inf"), None), "kd must be finite"),
        ((1.0, 1.0, 1.0, -5.0), "filter N must be positive"),
        ((1.0, 1.0, 1.0, 0.0), "filter N must be positive"),
        ((1.0, 1.0, 1.0, float("nan")), "filter N must be finite"),
    ],
)
def test_bad_gains(args, match):
    with pytest.raises(ValueError, match=match):
        angle_pid(*args)


def test_a_run_is_fast():
    pid = angle_pid(*PID_RL)
    for nonlinear in (False, True):
        disturbance_rejection(pid, nonlinear=nonlinear)
        start = time.perf_counter()
        disturbance_rejection(pid, nonlinear=nonlinear)
        # Measured: 0.04 s linear, 0.03 s nonlinear; the brief asks for < 0.5 s.
        assert time.perf_counter() - start < 0.5


def test_cart_drift_is_the_mean_velocity_not_the_oscillation():
    # Under the PID 100/1/20 the cart moves on its slow mode alone: the drift equals the final
    # velocity (measured 1.0e-4 relative). Under the nearly undamped PI 100/1 the final velocity
    # is mostly the 20.6 rad/s oscillation (−0.95 m/s), while the drift, like a least-squares
    # slope of x over the last 2 s (−0.104 m/s), is −0.099 m/s (measured 5 % apart).
    pid = cartpole.disturbance_rejection(cartpole.angle_pid(100.0, 1.0, 20.0))
    assert pid.cart_drift == pytest.approx(pid.cart_velocity, rel=3e-4)
    pi = cartpole.disturbance_rejection(cartpole.angle_pid(100.0, 1.0, 0.0))
    t, x = pi.response.time, pi.response.outputs[0]
    late = t > t[-1] - 2.0
    slope = np.polyfit(t[late], x[late], 1)[0]
    assert pi.cart_drift == pytest.approx(slope, rel=0.15)
    assert abs(pi.cart_velocity) > 5 * abs(pi.cart_drift)
    assert pi.to_dict()["cart_drift"] == pytest.approx(pi.cart_drift)
