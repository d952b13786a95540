"""The (λ, μ) sweep, the effect counts, and the slow unstable pole every λ < 1 leaves."""

from __future__ import annotations

import numpy as np
import pytest

from pendulab import cartpole
from pendulab.cartpole import fopid_orders, fopid_pulse
from pendulab.cartpole.fopid_loop import angle_loop_transfer_function
from pendulab.controllers import PID
from pendulab.fractional import FOPID, principal_poles

GAINS = (150.0, 260.0, 21.0)
BG = cartpole.THESIS_PARAMETERS.cart_friction * cartpole.THESIS_PARAMETERS.gravity


@pytest.mark.parametrize("lam, measured", [(0.35, 0.042), (0.5, 0.0041)])
def test_slow_pole_is_the_principal_sheet_pole(lam, measured):
    # brentq on the real axis and the argument-principle search agree to 3e-16 and 2e-14;
    # the leading-order (b g / ki)^{1/(1-λ)} is 4.2 % and 0.41 % off.
    c = FOPID(*GAINS, lam, 1.1)
    poles = principal_poles(angle_loop_transfer_function(c).den)
    unstable = poles[np.argmax(poles.real)]
    pole = fopid_orders.slow_unstable_pole(c)
    assert abs(unstable.imag) < 1e-12 and pole == pytest.approx(unstable.real, rel=1e-12)
    assert fopid_orders.slow_pole_estimate(c) == pytest.approx(pole, rel=3 * measured)


def test_slow_pole_of_orders_near_one_is_found_below_any_fixed_grid():
    # λ = 0.95: the pole is near 3.4e-49 rad/s (a time constant of 1e41 years)
    c = FOPID(*GAINS, 0.95, 1.1)
    pole = fopid_orders.slow_unstable_pole(c)
    assert pole == pytest.approx(fopid_orders.slow_pole_estimate(c), rel=1e-3)
    assert fopid_orders.slow_unstable_pole(FOPID(*GAINS, 1.2, 1.1)) is None


def test_no_gains_stabilize_a_fractional_integral_below_one():
    # Matignon on 20 random controllers with 0 < λ < 1 (seeded): all unstable.
    rng = np.random.default_rng(3)
    for _ in range(20):
        gains = 10 ** rng.uniform(0, 4, 3)
        c = FOPID(*gains, round(rng.uniform(0.05, 0.95), 2), round(rng.uniform(0.1, 1.9), 2))
        assert not angle_loop_transfer_function(c).is_stable()
        assert fopid_orders.slow_unstable_pole(c) > 0


@pytest.mark.parametrize("ratio, stable", [(0.5, False), (0.9, False), (1.1, True), (2.0, True)])
def test_the_integer_integral_must_beat_b_g(ratio, stable):
    assert angle_loop_transfer_function(FOPID(150.0, ratio * BG, 21.0)).is_stable() is stable


@pytest.fixture(scope="module")
def small_sweep():
    return fopid_orders.order_sweep(*GAINS, [0.5, 1.0], [0.5, 1.0])


def test_sweep_at_integer_orders_is_the_pid(small_sweep):
    # The Oustaloup route needs no filter at λ = μ = 1: peak 3.7e-7 from chapter 7's route.
    reference = cartpole.disturbance_rejection(PID(*GAINS))
    point = small_sweep.at(1.0, 1.0)
    assert point["stable"]
    assert point["peak"] == pytest.approx(reference.peak, rel=1.5e-6)


def test_sweep_agrees_with_the_direct_solver_at_a_fractional_point(small_sweep):
    # (0.5, 0.5) against the direct solver at 0.25 ms: peak 7.4e-4, undershoot 2.3e-4,
    # ITAE 1.3e-2 (the unstable loop's ITAE weighs the late growth, where the filter's
    # low-frequency end matters).
    grid = fopid_pulse.pulse_grid(slow_step=5e-3)
    direct = fopid_pulse.pulse_metrics(
        FOPID(*GAINS, 0.5, 0.5), t=grid, force=False, route="direct", direct_step=2.5e-4
    )
    point = small_sweep.at(0.5, 0.5)
    assert not point["stable"]
    assert point["peak"] == pytest.approx(direct.peak, rel=2.5e-3)
    assert point["undershoot"] == pytest.approx(direct.undershoot, rel=1e-3)
    assert point["itae"] == pytest.approx(direct.itae, rel=4e-2)


def _synthetic(values):
    lam, mu = np.array([0.5, 1.0, 1.5]), np.array([0.5, 1.0])
    shape = (3, 2)
    table = {name: np.zeros(shape) for name in fopid_orders.SWEEP_METRICS}
    table["peak"] = values
    return fopid_orders.OrderSweep(GAINS, lam, mu, table, np.ones(shape, bool))


def test_effect_agreement_counts_neighbour_pairs():
    values = np.array([[1.0, 2.0], [3.0, 1.0], [np.nan, 0.0]])
    sweep = _synthetic(values)
    # along λ: column 0 pairs (1→3 up, 3→nan skipped), column 1 (2→1 down, 1→0 down)
    assert fopid_orders.effect_agreement(sweep, "peak", "lam", +1) == (1, 3)
    assert fopid_orders.effect_agreement(sweep, "peak", "lam", -1) == (2, 3)
    # along μ: rows (1→2 up), (3→1 down), (nan→0 skipped)
    assert fopid_orders.effect_agreement(sweep, "peak", "mu", +1) == (1, 2)
    mask = np.array([[True, True], [True, True], [False, False]])
    assert fopid_orders.effect_agreement(sweep, "peak", "lam", -1, where=mask) == (1, 2)


def test_bad_sweep_input_is_refused():
    with pytest.raises(ValueError, match="increasing"):
        fopid_orders.order_sweep(*GAINS, [1.0, 0.5], [0.5, 1.0])
    with pytest.raises(ValueError, match=r"\(0, 2\)"):
        fopid_orders.order_sweep(*GAINS, [0.5, 2.5], [0.5, 1.0])
    with pytest.raises(ValueError, match="metric"):
        fopid_orders.effect_agreement(_synthetic(np.zeros((3, 2))), "cost", "lam", 1)
    with pytest.raises(ValueError, match="not on the grid"):
        _synthetic(np.zeros((3, 2))).at(0.7, 0.5)
