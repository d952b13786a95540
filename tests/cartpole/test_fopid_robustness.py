"""Iso-damping, loop-gain and pole-mass changes, and sensor noise, for the FOPID loop."""

from __future__ import annotations

import dataclasses

import control as ct
import numpy as np
import pytest

from pendulab import cartpole
from pendulab.cartpole import fopid_robustness as robustness
from pendulab.controllers import PID
from pendulab.fractional import FOPID

GAINS = (150.0, 260.0, 21.0)


@pytest.fixture(scope="module")
def pid_loop():
    return ct.minreal(PID(*GAINS).transfer_function() * cartpole.pendulum_tf(), verbose=False)


def test_crossover_and_margin_are_python_controls(pid_loop):
    # ω_c 95.26478 against stability_margins' 95.26480 rad/s (2.0e-7); phase margins equal to
    # 1e-8 degrees.
    _, pm, _, _, wgc, _ = ct.stability_margins(pid_loop)
    iso = robustness.iso_damping(FOPID(*GAINS))
    assert iso.crossover == pytest.approx(wgc, rel=1e-6)
    assert iso.phase_margin == pytest.approx(pm, abs=1e-6)
    assert -360 < iso.phase <= 0


def test_phase_slope_is_the_finite_difference_of_python_controls_phase(pid_loop):
    # 9.6257 against 9.6264 °/decade from control.frequency_response over ±0.01 decade.
    iso = robustness.iso_damping(FOPID(*GAINS))
    w = iso.crossover * np.array([10**-0.01, 10**0.01])
    phase = np.unwrap(ct.frequency_response(pid_loop, w).phase)
    assert iso.slope == pytest.approx(np.rad2deg(phase[1] - phase[0]) / 0.02, rel=2e-4)
    assert iso.spread > 0


def test_loop_response_is_c_times_p():
    w = np.logspace(-1, 3, 5)
    expected = PID(*GAINS).transfer_function()(1j * w) * cartpole.pendulum_tf()(1j * w)
    assert np.allclose(robustness.loop_response(FOPID(*GAINS), w), expected, rtol=1e-12)


def test_gain_and_mass_variations_at_factor_one_are_nominal():
    c = FOPID(*GAINS, 1.0, 1.1)
    nominal = robustness.gain_variation(c, (1.0,))[0]
    assert robustness.mass_variation(c, (1.0,))[0].peak == nominal.peak
    assert robustness.scaled(c, 2.0).kd == 42.0 and robustness.scaled(c, 2.0).mu == 1.1


def test_heavier_pole_is_chapter_7s_loop_with_the_heavier_pole():
    # +20 % mass and inertia: the peak is that of python-control's loop to 3.9e-14.
    t = np.arange(5001) * 1e-3
    ours = robustness.mass_variation(FOPID(*GAINS), (1.2,), route="exact", t=t)[0]
    nominal = cartpole.THESIS_PARAMETERS
    heavier = dataclasses.replace(nominal, pole_mass=0.24, inertia=0.0072)
    assert ours.peak == pytest.approx(cartpole.disturbance_rejection(PID(*GAINS), heavier).peak)


def test_noise_response_is_linear_in_the_noise():
    # The loop is linear and the noise seeded: doubling σ doubles both RMS values (to 2e-14).
    c = FOPID(*GAINS, 0.35, 1.1)
    one, two = (robustness.noise_sensitivity(c, s) for s in (1e-3, 2e-3))
    assert two.rms_force == pytest.approx(2 * one.rms_force, rel=1e-9)
    assert two.rms_angle == pytest.approx(2 * one.rms_angle, rel=1e-9)
    with pytest.raises(ValueError, match="noise"):
        robustness.noise_sensitivity(c, 0.0)


def test_bad_input_is_refused():
    with pytest.raises(ValueError, match="factor"):
        robustness.scaled(FOPID(*GAINS), -1.0)
    with pytest.raises(ValueError, match="span"):
        robustness.iso_damping(FOPID(*GAINS), span=1.0)
    with pytest.raises(ValueError, match="positive frequencies"):
        robustness.loop_response(FOPID(*GAINS), [0.0, 1.0])


def test_memory_tradeoff_converges_to_the_full_memory_controller():
    # The thesis' FOPID (λ = 0.35, μ = 1.1) at 1 ms: relative deviation of θ from the
    # full-memory controller 0.251, 0.101, 0.041 for M = 50, 200, 1000 samples; with 10 samples
    # the loop grows (1.5e9 at 5 s); a memory as long as the run changes nothing.
    from pendulab.cartpole.fopid_robustness import memory_tradeoff

    rows = memory_tradeoff(FOPID(150.0, 260.0, 21.0, 0.35, 1.1), [10, 50, 200, 1000, 5001])
    deviations = [row.deviation for row in rows]
    assert deviations[0] > 1e6
    assert deviations[1] > deviations[2] > deviations[3] > 0.01
    assert deviations[1] == pytest.approx(0.251, rel=0.01)
    assert deviations[4] == 0.0
    assert [row.operations for row in rows] == [20, 100, 400, 2000, 10002]
