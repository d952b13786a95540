"""Windup and clamping with a held pole, and the derivative filter against noise.

Independent routes: the clamped integral against the discrete clamping of
:class:`pendulab.controllers.DiscretePID` run on the same held error; the
release without saturation against
:func:`pendulab.cartpole.angle_loop.simulate_pulse` (another integrator and
another realization of the PID); the RMS force under white noise against the
closed-form variance of the discrete derivative.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from pendulab.cartpole.angle_loop import angle_pid, simulate_pulse
from pendulab.cartpole.windup import held_pendulum_release, measurement_noise_force
from pendulab.controllers import PID
from pendulab.published import get

GAINS = (get("rootlocus.kp").value, get("rootlocus.ki").value, get("rootlocus.kd").value)
LIMIT = 20.0  # N
HOLD = {"hold_angle": 0.2, "hold_time": 4.0, "t_final": 8.0}


@pytest.fixture(scope="module")
def runs():
    pid = PID(*GAINS, output_limit=LIMIT)
    return {aw: held_pendulum_release(pid, anti_windup=aw, **HOLD) for aw in (True, False)}


def test_clamping_keeps_the_integrator_bounded_and_without_it_it_winds_up(runs):
    clamped, wound = runs[True], runs[False]
    kp = GAINS[0]
    error = HOLD["hold_angle"]
    # With clamping the integral never exceeds what keeps the command at the limit ...
    assert clamped.largest_integral <= LIMIT + kp * error
    # ... here kp e = 30.2 N is beyond the 20 N limit already: it never integrates at all.
    assert clamped.integral_at_release == 0.0
    # Without it, it grows as ki e t for the whole hold: 260 x 0.2 x 4 = 208 N.
    assert wound.integral_at_release == pytest.approx(-GAINS[1] * error * HOLD["hold_time"])
    assert wound.largest_integral > 10 * clamped.largest_integral


def test_windup_makes_the_pole_fall_where_clamping_recovers(runs):
    clamped, wound = runs[True], runs[False]
    assert clamped.recovered and not clamped.fallen
    assert clamped.opposite_angle < 0.05  # 0.029 rad past upright
    assert wound.fallen  # the wound-up integral throws it over to the other side
    assert wound.opposite_angle > 1.5  # fallen to the side opposite the hold (pi/2 at the event)


def test_the_wound_up_overshoot_grows_with_the_hold_time():
    pid = PID(*GAINS, output_limit=LIMIT)
    swings = [
        held_pendulum_release(
            pid, hold_angle=0.2, hold_time=hold, t_final=hold + 4.0, anti_windup=False
        ).opposite_angle
        for hold in (1.0, 2.0, 3.0)
    ]
    assert swings[0] < swings[1] < swings[2]  # 0.28, 0.56, 0.84 rad
    clamped = [
        held_pendulum_release(
            pid, hold_angle=0.2, hold_time=hold, t_final=hold + 4.0
        ).opposite_angle
        for hold in (1.0, 3.0)
    ]
    assert clamped[0] == pytest.approx(clamped[1], rel=1e-6)  # the hold no longer matters


@pytest.mark.parametrize("limit", [20.0, 30.0])
def test_the_clamped_hold_agrees_with_the_discrete_pid(limit):
    """Where kp e is inside the limit, the integral stops when the command reaches it."""
    hold_angle, hold_time, Ts = 0.1, 2.0, 1e-3
    discrete = PID(*GAINS, output_limit=limit).implementation(Ts, "backward_diff")
    for _ in range(int(round(hold_time / Ts)) + 1):
        discrete.update(-hold_angle)
    run = held_pendulum_release(
        PID(*GAINS, output_limit=limit),
        hold_angle=hold_angle,
        hold_time=hold_time,
        t_final=hold_time + 1.0,
    )
    # Measured: 0.006 N and 0.022 N apart; one sample's increment is ki Ts e = 0.026 N.
    assert run.integral_at_release == pytest.approx(discrete.integral, abs=0.03)
    assert run.integral_at_release == pytest.approx(-(limit - GAINS[0] * hold_angle), abs=1e-12)


@pytest.mark.parametrize("anti_windup", [True, False])
def test_without_saturation_the_release_is_the_free_response(anti_windup):
    run = held_pendulum_release(
        PID(*GAINS, output_limit=1e9),
        hold_angle=0.2,
        hold_time=0.0,
        t_final=3.0,
        anti_windup=anti_windup,
    )
    free = simulate_pulse(
        angle_pid(*GAINS), nonlinear=True, t_final=3.0, pulse_force=0.0, initial_angle=0.2
    )
    theta, reference = np.asarray(run.response.outputs[2]), np.asarray(free.outputs[2])
    # Measured: 6.6e-10 rad (RK45 against LSODA, both at rtol 1e-8).
    assert np.abs(theta - reference).max() < 5e-9
    force = np.asarray(run.response.outputs[4])
    assert np.abs(force - np.asarray(free.outputs[4])).max() < 5e-8 * np.abs(force).max()


def test_bad_windup_settings():
    with pytest.raises(ValueError, match="output_limit"):
        held_pendulum_release(PID(*GAINS))
    with pytest.raises(ValueError, match="hold_angle"):
        held_pendulum_release(PID(*GAINS, output_limit=20.0), hold_angle=2.0)
    with pytest.raises(ValueError, match="t_final"):
        held_pendulum_release(PID(*GAINS, output_limit=20.0), hold_time=3.0, t_final=2.0)


# --------------------------------------------------------------------------- noise
def _derivative_rms(kd, filter_frequency, noise, Ts):
    """RMS of kd (1 - z^-1)/((Tf + Ts)(1 - alpha z^-1)) applied to white noise, in closed form."""
    Tf = 1.0 / filter_frequency if filter_frequency else 0.0
    alpha, beta = Tf / (Tf + Ts), kd / (Tf + Ts)
    return beta * noise * math.sqrt(2.0 / (1.0 + alpha))


@pytest.mark.parametrize("filter_frequency, tolerance", [(None, 0.05), (100.0, 0.15)])
def test_rms_force_under_noise_matches_the_closed_form(filter_frequency, tolerance):
    kp, ki, kd = GAINS
    noise, Ts = 1e-3, 1e-3
    result = measurement_noise_force(angle_pid(kp, ki, kd, filter_frequency), noise=noise)
    expected = math.hypot(_derivative_rms(kd, filter_frequency, noise, Ts), kp * noise)
    # Measured: 31.12 N against 30.34 N (2.6 %), 2.19 N against 2.00 N (9.6 %): the loop
    # itself adds a little.
    assert result.rms_force == pytest.approx(expected, rel=tolerance)


def test_the_filter_cuts_the_noise_force_and_keeps_the_angle():
    kp, ki, kd = GAINS
    ideal = measurement_noise_force(angle_pid(kp, ki, kd), seed=3)
    filtered = measurement_noise_force(angle_pid(kp, ki, kd, 100.0), seed=3)
    same_noise = np.asarray(ideal.response.outputs[1]) - np.asarray(ideal.response.outputs[0])
    other = np.asarray(filtered.response.outputs[1]) - np.asarray(filtered.response.outputs[0])
    assert same_noise == pytest.approx(other)  # one seed, one noise sequence
    assert ideal.rms_force > 10 * filtered.rms_force  # 31 N against 2.2 N
    assert filtered.rms_angle == pytest.approx(ideal.rms_angle, rel=0.1)
    assert filtered.to_dict()["filter_frequency"] == 100.0
    with pytest.raises(ValueError, match="noise"):
        measurement_noise_force(angle_pid(kp, ki, kd), noise=-1.0)
