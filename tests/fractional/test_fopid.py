"""The fractional PID: its transfer function, its discrete implementation and its operators."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.special import gamma

from pendulab.controllers import PID
from pendulab.fractional.fopid import FOPID, L1Derivative, ProductTrapezoid

H = 1e-3
T = np.arange(2001) * H


def _apply(op, f):
    return np.array([op.history(f, k) + op.current_weight * f[k] for k in range(1, f.size)])


def test_integer_orders_are_the_pid():
    # λ = μ = 1 against python-control's PID transfer function: measured 2.2e-16 relative.
    w = np.logspace(-2, 2, 9)
    ours = FOPID(2.0, 3.0, 0.5).frequency_response(w).complex.ravel()
    pid = PID(2.0, 3.0, 0.5).frequency_response(w).complex.ravel()
    assert np.max(np.abs(ours - pid) / np.abs(pid)) < 1e-15
    assert FOPID(2.0, 3.0, 0.5).to_pid() == PID(2.0, 3.0, 0.5)
    assert FOPID(2.0, 3.0, 0.5).is_integer and not FOPID(1, 1, 1, 0.35, 1.1).is_integer


def test_transfer_function_has_the_three_fractional_terms():
    # C(jω) = kp + ki (jω)^-λ + kd (jω)^μ on the principal branch, written out in polar form.
    c = FOPID(150.0, 260.0, 21.0, 0.35, 1.1)
    w = np.array([0.1, 1.0, 10.0])
    expected = (
        150 + 260 * w**-0.35 * np.exp(-0.35j * np.pi / 2) + 21 * w**1.1 * np.exp(1.1j * np.pi / 2)
    )
    assert c.transfer_function()(1j * w) == pytest.approx(expected, rel=1e-14)


def test_discrete_implementation_with_integer_orders_is_rectangle_and_backward_difference():
    # Measured 2.8e-14 on 500 random errors.
    rng = np.random.default_rng(3)
    e = rng.normal(size=500)
    law = FOPID(2.0, 3.0, 0.5).implementation(0.01)
    u = np.array([law.update(x) for x in e])
    expected = 2 * e + 3 * 0.01 * np.cumsum(e) + 0.5 * np.diff(np.r_[0.0, e]) / 0.01
    assert np.max(np.abs(u - expected)) < 1e-13


def test_discrete_derivative_is_first_order():
    # D^0.5 t² at t = 1 (2/Γ(2.5)): errors 5.64e-3, 2.82e-3, 1.41e-3 for h = 10, 5, 2.5 ms.
    errors = []
    for h in (1e-2, 5e-3, 2.5e-3):
        t = np.arange(int(round(1 / h)) + 1) * h
        law = FOPID(0.0, 0.0, 1.0, 1.0, 0.5).implementation(h)
        errors.append(abs([law.update(x) for x in t**2][-1] - 2 / gamma(2.5)))
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert orders == pytest.approx([1.0, 1.0], abs=0.02)  # measured 0.9993, 0.9996


def test_short_memory_trades_accuracy_for_storage():
    # D^0.5 of a constant at t = 5 s (t^-0.5/Γ(0.5)): forgetting the past is worst for a
    # constant (Podlubny's bound is attained): errors 1.54, 0.78, 0.31 for L = 0.1, 0.3, 1 s
    # against 6.3e-6 with the whole history.
    exact = 5**-0.5 / gamma(0.5)
    errors = {}
    for memory in (0.1, 0.3, 1.0, None):
        law = FOPID(0.0, 0.0, 1.0, 1.0, 0.5).implementation(1e-3, memory=memory)
        errors[memory] = abs([law.update(1.0) for _ in range(5001)][-1] - exact)
    assert errors[0.1] > errors[0.3] > errors[1.0] > 1e4 * errors[None]
    assert errors[None] < 2e-5


@pytest.mark.parametrize("order", [0.35, 0.9, 1.5])
def test_product_trapezoid_is_exact_on_a_line(order):
    # I^γ t = t^{1+γ}/Γ(2+γ): measured <= 6.4e-15.
    exact = T[1:] ** (1 + order) / gamma(2 + order)
    assert np.max(np.abs(_apply(ProductTrapezoid(order, H, T.size), T.copy()) - exact)) < 2e-14


@pytest.mark.parametrize("order, measured", [(0.1, 1.84), (0.5, 1.497), (0.9, 1.100)])
def test_l1_derivative_exact_on_a_line_and_of_order_two_minus_beta(order, measured):
    # D^β t = t^{1-β}/Γ(2-β) to 2.5e-13; on t² the observed order at t = 1 is 2 - β
    # (1.84, 1.497, 1.100 measured for β = 0.1, 0.5, 0.9).
    exact = T[1:] ** (1 - order) / gamma(2 - order)
    assert np.max(np.abs(_apply(L1Derivative(order, H, T.size), T.copy()) - exact)) < 8e-13
    errors = []
    for h in (2e-3, 1e-3, 5e-4):
        t = np.arange(int(round(1 / h)) + 1) * h
        op = L1Derivative(order, h, t.size)
        f = t**2
        errors.append(
            abs(op.history(f, t.size - 1) + op.current_weight * f[-1] - 2 / gamma(3 - order))
        )
    assert np.log2(errors[1] / errors[2]) == pytest.approx(measured, abs=0.02)


@pytest.mark.parametrize(
    "kwargs, match",
    [
        ({"kp": float("nan"), "ki": 1, "kd": 1}, "finite"),
        ({"kp": 1, "ki": 1, "kd": 1, "lam": -0.1}, "lam"),
        ({"kp": 1, "ki": 1, "kd": 1, "mu": 2.5}, "mu"),
        ({"kp": "a", "ki": 1, "kd": 1}, "number"),
    ],
)
def test_bad_parameters_raise_one_line(kwargs, match):
    with pytest.raises(ValueError, match=match) as info:
        FOPID(**kwargs)
    assert "\n" not in str(info.value)


def test_to_pid_refuses_fractional_orders():
    with pytest.raises(ValueError, match="λ = μ = 1"):
        FOPID(1, 1, 1, 0.5, 1.0).to_pid()
