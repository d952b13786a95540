"""The cart-pole under a fractional PID, solved directly in the time domain."""

from __future__ import annotations

import numpy as np
import pytest

from pendulab import cartpole
from pendulab.cartpole.fopid_loop import simulate_fopid_pulse
from pendulab.controllers import PID
from pendulab.fractional.fopid import FOPID

GAINS = (150.0, 260.0, 21.0)  # the thesis' PID of §3.4, rounded as in §8


def _theta(response):
    return np.asarray(response.outputs[2])


def test_integer_orders_reproduce_the_continuous_pid_at_second_order():
    # Against python-control's exact continuous loop (chapter 7's route): max |Δθ| / max |θ|
    # is 3.07e-4 at h = 1 ms and 7.67e-5 at 0.5 ms (order 2.0).
    reference = cartpole.disturbance_rejection(PID(*GAINS)).response
    errors = []
    for h in (1e-3, 5e-4):
        run = simulate_fopid_pulse(FOPID(*GAINS), time_step=h)
        theta = np.interp(reference.time, run.time, _theta(run))
        errors.append(np.max(np.abs(theta - reference.outputs[2])) / np.max(reference.outputs[2]))
    assert errors[0] < 1e-3
    assert np.log2(errors[0] / errors[1]) == pytest.approx(2.0, abs=0.1)


@pytest.mark.parametrize("orders, measured", [((0.35, 1.1), 8.0e-4), ((0.5, 0.5), 2.2e-4)])
def test_halving_the_step_changes_the_response_little(orders, measured):
    # max |θ_h − θ_{h/2}| / max |θ| at h = 1 ms: 8.0e-4 for (0.35, 1.1), 2.2e-4 for (0.5, 0.5).
    coarse = simulate_fopid_pulse(FOPID(*GAINS, *orders))
    fine = simulate_fopid_pulse(FOPID(*GAINS, *orders), time_step=5e-4)
    theta = _theta(coarse)
    difference = np.abs(theta - np.interp(coarse.time, fine.time, _theta(fine)))
    assert np.max(difference) / np.max(np.abs(theta)) < 3 * measured


def test_direct_solver_agrees_with_the_sampled_grunwald_letnikov_controller():
    # The microcontroller's loop (first order, zero-order hold) at 1 ms: peak 0.029725 against
    # 0.029610 rad, 0.39 %.
    c = FOPID(*GAINS, 0.35, 1.1)
    direct = _theta(simulate_fopid_pulse(c)).max()
    sampled = _theta(simulate_fopid_pulse(c, method="discrete")).max()
    assert sampled == pytest.approx(direct, rel=0.012)


def test_nonlinear_plant_follows_the_linear_one_for_a_small_pulse():
    # 1 N·s moves the pole by 0.03 rad, where sin θ ≈ θ: peaks 0.0296145 and 0.0296102
    # (1.5e-4 relative).
    c = FOPID(*GAINS, 0.35, 1.1)
    linear = _theta(simulate_fopid_pulse(c, t_final=1.0)).max()
    nonlinear = _theta(simulate_fopid_pulse(c, t_final=1.0, nonlinear=True)).max()
    assert nonlinear == pytest.approx(linear, rel=5e-4)


def test_saturation_limits_the_force():
    run = simulate_fopid_pulse(FOPID(*GAINS, 0.35, 1.1), force_limit=5.0, t_final=1.0)
    assert np.max(np.abs(run.outputs[4])) <= 5.0


def test_noise_is_seeded():
    c = FOPID(*GAINS, 0.35, 1.1)
    a = simulate_fopid_pulse(c, method="discrete", noise=1e-4, seed=1, t_final=0.5)
    b = simulate_fopid_pulse(c, method="discrete", noise=1e-4, seed=1, t_final=0.5)
    assert np.array_equal(a.outputs, b.outputs)


@pytest.mark.parametrize(
    "kwargs, match",
    [
        ({"method": "euler"}, "method"),
        ({"noise": 1e-3}, "discrete"),
        ({"memory": 0}, "memory"),
        ({"time_step": -1.0}, "time_step"),
    ],
)
def test_bad_settings_raise_one_line(kwargs, match):
    with pytest.raises(ValueError, match=match) as info:
        simulate_fopid_pulse(FOPID(*GAINS), **kwargs)
    assert "\n" not in str(info.value)


def test_integer_orders_give_the_integer_loop_poles_and_metrics():
    # Poles of θ/d after the origin cancels, against chapter 7's route: measured 1.4e-14.
    from pendulab.cartpole.fopid_loop import fopid_rejection

    ours = fopid_rejection(FOPID(*GAINS))
    theirs = cartpole.disturbance_rejection(PID(*GAINS))
    assert np.sort_complex(ours.rejection.closed_loop_poles) == pytest.approx(
        np.sort_complex(theirs.closed_loop_poles), rel=5e-13
    )
    assert ours.rejection.stable and ours.stability_method == "matignon"
    # peak 0.0410062 against 0.0410016 (1.1e-4: the solver's second-order error)
    assert ours.rejection.peak == pytest.approx(theirs.peak, rel=3e-4)
    assert ours.to_dict()["closed_loop_poles"] is not None


def test_a_fractional_integral_leaves_a_slow_unstable_pole():
    # With λ < 1 the integral cannot beat the cart's friction at s → 0: θ/d keeps the plant's
    # negative constant term, and a real pole appears at 1.795e-4 rad/s for (0.35, 1.1).
    # Matignon (q = 0.05) says unstable; the exact impulse response, decaying for a minute,
    # grows from 5.7e-9 at 1000 s to 1.8e-6 at 20 000 s, as e^{1.8e-4 t} does.
    from pendulab.cartpole.fopid_loop import angle_loop_transfer_function, fopid_rejection
    from pendulab.fractional import inverse_laplace, principal_poles

    controller = FOPID(*GAINS, 0.35, 1.1)
    loop = angle_loop_transfer_function(controller)
    assert loop.stability_method() == "matignon" and not loop.is_stable()
    slow = principal_poles(loop.den)
    slow = slow[np.abs(slow.imag) < 1e-12 * np.abs(slow)]
    assert slow.real.max() == pytest.approx(1.795e-4, rel=1e-3)
    late = inverse_laplace(loop.num, loop.den, [1000.0, 10000.0, 20000.0])
    assert late[2] / late[1] == pytest.approx(np.exp(slow.real.max() * 10000.0), rel=0.05)
    result = fopid_rejection(controller).to_dict()
    assert result["stable"] is False and result["closed_loop_poles"] is None
    assert result["settling_time"] is None  # not claimed for an unstable loop


def test_exact_route_at_integer_orders_is_python_controls_continuous_loop():
    # Inverse Laplace transforms of the loop's outputs against chapter 7's ct.forced_response
    # route: max relative differences 8.4e-12 (x), 3.0e-13 (ẋ), 1.1e-11 (θ), 4.0e-13 (θ̇),
    # 6.1e-15 (F).
    reference = cartpole.disturbance_rejection(PID(*GAINS)).response
    exact = simulate_fopid_pulse(FOPID(*GAINS), method="exact")
    for i in range(5):
        scale = np.max(np.abs(reference.outputs[i]))
        assert np.max(np.abs(exact.outputs[i] - reference.outputs[i])) < 4e-11 * scale


def test_direct_solver_converges_to_the_exact_response():
    # (λ, μ) = (0.35, 1.1): max |θ_direct − θ_exact| / max |θ| = 1.09e-3, 2.96e-4, 8.18e-5 at
    # h = 1, 0.5, 0.25 ms (order 1.9).
    c = FOPID(*GAINS, 0.35, 1.1)
    exact = simulate_fopid_pulse(c, method="exact")
    scale = np.max(np.abs(_theta(exact)))
    errors = []
    for h in (1e-3, 5e-4, 2.5e-4):
        run = simulate_fopid_pulse(c, time_step=h)
        theta = np.interp(exact.time, run.time, _theta(run))
        errors.append(np.max(np.abs(theta - _theta(exact))) / scale)
    assert errors[0] < 3.3e-3
    assert np.log2(errors[1] / errors[2]) == pytest.approx(1.86, abs=0.15)


def test_exact_route_refuses_what_it_cannot_do():
    with pytest.raises(ValueError, match="linear loop from rest"):
        simulate_fopid_pulse(FOPID(*GAINS), method="exact", nonlinear=True)


def test_pulse_angle_is_exact_on_any_grid():
    # 51 samples 0.1 s apart (the 1 ms pulse inside the first step) against chapter 7's
    # continuous loop sampled at 1 ms: measured 1.1e-11 of the peak.
    from pendulab.cartpole.fopid_loop import pulse_angle

    reference = cartpole.disturbance_rejection(PID(*GAINS)).response
    t = np.linspace(0.0, 5.0, 51)
    theta = pulse_angle(FOPID(*GAINS), t)
    expected = reference.outputs[2][::100]
    assert np.max(np.abs(theta - expected)) < 4e-11 * np.max(reference.outputs[2])


def test_oustaloup_route_agrees_with_the_direct_solver_on_the_thesis_setup():
    # N = 5 on 1e-3..1e3 rad/s, simulated by chapter 7's exact linear route, against the
    # direct solver at 1 ms for (0.35, 1.1): peak −0.050 %, undershoot −0.41 % (against the
    # exact route: −0.055 % and −0.41 %). The issue asks for 1 %.
    from pendulab.cartpole.fopid_loop import fopid_rejection

    c = FOPID(*GAINS, 0.35, 1.1)
    oustaloup = fopid_rejection(c, method="oustaloup").rejection
    direct = fopid_rejection(c).rejection
    assert oustaloup.peak == pytest.approx(direct.peak, rel=0.01)
    assert oustaloup.undershoot == pytest.approx(direct.undershoot, rel=0.01)
    # The integer PID needs no filter: the route is then chapter 7's loop (measured 4e-14).
    assert fopid_rejection(FOPID(*GAINS), method="oustaloup").rejection.peak == pytest.approx(
        cartpole.disturbance_rejection(PID(*GAINS)).peak, rel=1e-12
    )


@pytest.mark.parametrize(
    "controller, measured",
    [
        (FOPID(150.0, 260.0, 21.0, 0.75, 1.0), 1.9e-5),
        (FOPID(1747.98, 28922.9, 14.359, 1.0, 1.05), 1.6e-5),
        (FOPID(150.0, 260.0, 21.0, 1.2, 1.0), 1.9e-5),
        (FOPID(1804.23, 1399.0, 14.3747, 1.0, 0.95), 4.2e-5),
    ],
)
def test_exact_route_with_a_pole_against_the_branch_cut(controller, measured):
    # A fast real pole just beyond the principal sheet made the integral along the cut a
    # narrow peak: wrong peaks (0.925 rad for the first), minutes of work or NaN. The rays
    # inside the sheet fix it: against the direct solver at 0.25 ms, max |Δθ| / max |θ| over
    # 0.3 s is 1.9e-5, 1.6e-5, 1.9e-5 and 4.2e-5.
    from pendulab.cartpole.fopid_loop import pulse_angle

    t = np.linspace(0.0, 0.3, 301)
    exact = pulse_angle(controller, t)
    direct = simulate_fopid_pulse(controller, t_final=0.3, time_step=2.5e-4)
    theta = np.interp(t, direct.time, _theta(direct))
    assert np.max(np.abs(exact - theta)) < 3 * measured * np.max(np.abs(theta))


def test_exact_route_follows_the_cart_when_the_slow_pole_is_at_1e_25():
    """λ = 0.9 puts the loop's slow unstable pole at 5.8e-25 rad/s. The exact route's cart
    excursion was 1e15 m before the inverse transform enclosed that pole in an arc; now it
    agrees with the direct solver (measured: 3e-8 relative at 1 ms; tolerance 1e-6)."""
    from pendulab.cartpole.fopid_loop import fopid_rejection
    from pendulab.fractional import FOPID

    controller = FOPID(150, 260, 21, 0.9, 1.1)
    exact = fopid_rejection(controller, method="exact").to_dict()
    direct = fopid_rejection(controller, method="direct").to_dict()
    for key in ("cart_excursion", "cart_velocity"):
        assert abs(exact[key] - direct[key]) <= 1e-6 * abs(direct[key]), key
