"""Exact pulse responses of the FOPID loop on any grid, and their figures of merit."""

from __future__ import annotations

import control as ct
import numpy as np
import pytest

from pendulab import cartpole
from pendulab.cartpole import fopid_pulse
from pendulab.cartpole.fopid_loop import angle_loop_transfer_function, simulate_fopid_pulse
from pendulab.controllers import PID
from pendulab.fractional import FOPID, fractional_tf_ss
from pendulab.metrics import rise_time

GAINS = (150.0, 260.0, 21.0)  # the thesis' PID, rounded as in its §8
THESIS_FOPID = FOPID(*GAINS, 0.35, 1.1)


@pytest.fixture(scope="module")
def chapter7():
    # python-control's continuous PID loop (chapter 7's route), 1 ms samples
    return cartpole.disturbance_rejection(PID(*GAINS))


def _relative(a, b):
    return np.max(np.abs(np.asarray(a) - np.asarray(b))) / np.max(np.abs(b))


def test_integer_orders_reproduce_the_python_control_loop(chapter7):
    # θ: 9.3e-12 of its peak; F: 2.8e-14 of its peak.
    t = chapter7.response.time
    theta = fopid_pulse.angle_after_pulse(FOPID(*GAINS), t)
    force = fopid_pulse.force_after_pulse(FOPID(*GAINS), t)
    assert _relative(theta, chapter7.response.outputs[2]) < 3e-11
    assert _relative(force, chapter7.response.outputs[4]) < 1e-12


def test_fractional_orders_agree_with_the_direct_time_solver():
    # (0.35, 1.1), direct solver at 0.25 ms over 2 s: θ within 8.2e-5 of its peak, F within
    # 8.9e-5 of its peak after the first 5 ms (1.0e-3 over the pulse, the solver's hold).
    run = simulate_fopid_pulse(THESIS_FOPID, time_step=2.5e-4, t_final=2.0)
    t = run.time
    theta = fopid_pulse.angle_after_pulse(THESIS_FOPID, t)
    force = fopid_pulse.force_after_pulse(THESIS_FOPID, t)
    assert _relative(run.outputs[2], theta) < 2.5e-4
    late = t > 0.005
    assert np.max(np.abs(force - run.outputs[4])[late]) / np.max(np.abs(force)) < 3e-4


def test_the_thesis_oustaloup_filter_is_close_to_the_exact_response():
    # N = 5 on 1e-4…1e4 rad/s: θ within 8.0e-4 of its peak, F within 7.7e-3.
    t = fopid_pulse.pulse_grid()
    theta, force = fopid_pulse.oustaloup_after_pulse(THESIS_FOPID, t)
    assert _relative(theta, fopid_pulse.angle_after_pulse(THESIS_FOPID, t)) < 2.5e-3
    assert _relative(force, fopid_pulse.force_after_pulse(THESIS_FOPID, t)) < 2.5e-2


def test_modal_pulse_matches_python_control_forced_response():
    # The Oustaloup state space of θ/d (25 states): 2.5e-13 of the peak against
    # control.forced_response on an even 1 ms grid (the pulse as a step minus its delay).
    loop = angle_loop_transfer_function(THESIS_FOPID)
    system = fractional_tf_ss(list(loop.num), list(loop.den), 1e-4, 1e4, 5)
    t = np.arange(2001) * 1e-3
    step = ct.forced_response(system, T=t, U=np.ones(t.size)).outputs
    pulse = 1000.0 * (step - np.concatenate([[0.0], step[:-1]]))
    assert _relative(fopid_pulse._modal_pulse(system, t, 1000.0, 1e-3), pulse) < 1e-11


def test_metrics_of_the_pid_are_chapter_7s(chapter7):
    # On the default uneven grid: peak 3.7e-7, undershoot 4.1e-6, settling 1.2e-5 relative;
    # rise time 6.1e-7; peak force 2.8e-14 (the force peaks at the end of the pulse, a sample).
    m = fopid_pulse.pulse_metrics(FOPID(*GAINS))
    assert m.stable
    assert m.peak == pytest.approx(chapter7.peak, rel=1.5e-6)
    assert m.undershoot == pytest.approx(chapter7.undershoot, rel=1.5e-5)
    assert m.settling_time == pytest.approx(chapter7.settling_time, rel=4e-5)
    reference_rise = rise_time(chapter7.response.time, chapter7.response.outputs[2])
    assert m.rise_time == pytest.approx(reference_rise, rel=2e-6)
    assert m.peak_force == pytest.approx(chapter7.peak_force, rel=1e-12)
    assert m.largest_angle == m.peak


def test_metrics_routes_agree_for_the_thesis_fopid():
    # exact vs direct (0.5 ms): peak 1.5e-5, ITAE 4.6e-6 apart; the loop is unstable (λ < 1).
    exact = fopid_pulse.pulse_metrics(THESIS_FOPID, force=False)
    direct = fopid_pulse.pulse_metrics(THESIS_FOPID, force=False, route="direct")
    assert not exact.stable
    assert direct.peak == pytest.approx(exact.peak, rel=5e-5)
    assert direct.itae == pytest.approx(exact.itae, rel=1.5e-5)
    assert exact.peak_force is None


def test_window_settling_time_of_an_exponential():
    # |θ| = e^{-t} leaves 2 % of its peak at ln 50 (interpolated linearly: 1.1e-8 s off).
    t = np.linspace(0.0, 10.0, 10001)
    assert fopid_pulse.window_settling_time(t, np.exp(-t)) == pytest.approx(np.log(50), abs=4e-8)
    assert fopid_pulse.window_settling_time(t, np.exp(t / 10)) is None
    assert fopid_pulse.window_settling_time(t, np.zeros_like(t)) == 0.0


def test_pulse_grid_puts_the_end_of_the_pulse_on_a_sample():
    t = fopid_pulse.pulse_grid()
    assert t[0] == 0 and t[-1] == pytest.approx(5.0)
    assert np.all(np.diff(t) > 0)
    assert np.min(np.abs(t - 1e-3)) < 1e-12


def test_bad_input_is_refused():
    with pytest.raises(ValueError, match="FOPID"):
        fopid_pulse.pulse_metrics(PID(*GAINS))
    with pytest.raises(ValueError, match="increasing"):
        fopid_pulse.angle_after_pulse(THESIS_FOPID, [0.0, 0.2, 0.1])
    with pytest.raises(ValueError, match="from 0 s"):
        fopid_pulse.pulse_metrics(THESIS_FOPID, t=[0.1, 0.2, 0.3])
    with pytest.raises(ValueError, match="route"):
        fopid_pulse.pulse_metrics(THESIS_FOPID, route="simulink")
    with pytest.raises(ValueError, match="fast_step < fast < t_final"):
        fopid_pulse.pulse_grid(fast=6.0)
