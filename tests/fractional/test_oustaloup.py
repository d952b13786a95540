"""Oustaloup filters against the exact s^γ, their structure and closed loops."""

from __future__ import annotations

import control as ct
import numpy as np
import pytest

from pendulab.fractional.oustaloup import oustaloup, oustaloup_zpk
from pendulab.fractional.transfer_function import FractionalTF

# one decade inside the band [1e-2, 1e2]
OMEGA = np.logspace(-1, 1, 401)


def _errors(system) -> tuple[float, float]:
    exact = (1j * OMEGA) ** 0.5  # numpy's principal branch, independent of the filter
    approx = system(1j * OMEGA)
    magnitude_db = 20 * np.log10(np.abs(approx) / np.abs(exact))
    phase_deg = np.degrees(np.angle(approx / exact))
    return float(np.max(np.abs(magnitude_db))), float(np.max(np.abs(phase_deg)))


def test_standard_filter_within_issue_bounds():
    magnitude, phase = _errors(oustaloup(0.5, 1e-2, 1e2, 5))
    # measured 0.0200 dB and 2.823 deg; 3x would exceed the issue's bounds, so the bounds rule
    assert magnitude < 0.05
    assert phase < 3.0


def test_refined_filter_phase_within_issue_bound():
    magnitude, phase = _errors(oustaloup(0.5, 1e-2, 1e2, 5, refined=True))
    # measured 0.231 deg (3x = 0.69 deg exceeds the issue's 0.5 deg bound, which rules)
    assert phase < 0.5
    # measured 0.457 dB: the refined filter trades magnitude for phase
    assert magnitude < 1.4


def test_band_edge_gains_are_the_exact_limits():
    # standard filter: K ∏ω'_k/ω_k = ω_b^γ at DC, K = ω_h^γ at infinity (geometric sums)
    system = oustaloup(0.3, 1e-3, 1e3, 4)
    assert system.dcgain() == pytest.approx(1e-3**0.3, rel=1e-12)  # measured 2e-16
    assert abs(system(1e12j)) == pytest.approx(1e3**0.3, rel=1e-8)


def test_zeros_poles_real_negative_interlaced():
    zeros, poles, gain = oustaloup_zpk(0.5, 1e-2, 1e2, 5)
    system = oustaloup(0.5, 1e-2, 1e2, 5)
    assert len(zeros) == len(poles) == 11
    assert np.all(np.isreal(system.poles())) and np.all(np.isreal(system.zeros()))
    assert np.all(zeros < 0) and np.all(poles < 0)
    # moving along -real axis from the origin: zero, pole, zero, pole, ...
    merged = sorted([(-z, "z") for z in zeros] + [(-p, "p") for p in poles])
    assert [kind for _, kind in merged] == ["z", "p"] * 11
    # the transfer function built by ct.zpk has the same roots (measured 3e-15 rel)
    np.testing.assert_allclose(np.sort(system.poles().real), np.sort(poles), rtol=1e-9)


def test_negative_order_is_the_reciprocal():
    w = np.logspace(-1, 1, 21)
    for refined in (False, True):
        product = oustaloup(0.4, 1e-2, 1e2, 3, refined)(1j * w) * oustaloup(
            -0.4, 1e-2, 1e2, 3, refined
        )(1j * w)
        # measured 4e-16
        np.testing.assert_allclose(product, 1.0, atol=1e-12)


def test_transfer_function_matches_factored_form_on_wide_band():
    w = np.logspace(-5, 5, 101)
    for refined in (False, True):
        zeros, poles, gain = oustaloup_zpk(0.7, 1e-4, 1e4, 6, refined)
        factored = np.array([gain * np.prod((1j * x - zeros) / (1j * x - poles)) for x in w])
        # measured 1.6e-15 relative over 1e-5...1e5 rad/s
        np.testing.assert_allclose(
            oustaloup(0.7, 1e-4, 1e4, 6, refined)(1j * w), factored, rtol=1e-13
        )


@pytest.mark.parametrize("refined", [False, True])
@pytest.mark.parametrize("order", [5, 10, 20])
def test_wide_band_loop_has_only_lhp_poles(order, refined):
    """Unity loop around approx(s^0.5) over 1e-4…1e4 (poles of 1/(approx + 1))."""
    tf = oustaloup(0.5, 1e-4, 1e4, order, refined)
    poles_tf = ct.feedback(tf, 1).poles()
    poles_ss = ct.feedback(ct.ss(tf), 1).poles()  # eigenvalues, a different route
    assert np.max(poles_tf.real) < 0 and np.max(poles_ss.real) < 0
    assert len(poles_tf) == 2 * order + 1 + (2 if refined else 0)
    # each pole solves 1 + G(p) = 0 with G evaluated from its factors (an independent route):
    # measured backward error <= 1.4e-9 (N = 20 refined)
    zeros, poles, gain = oustaloup_zpk(0.5, 1e-4, 1e4, order, refined)
    for p in poles_tf:
        g = gain * np.prod((p - zeros) / (p - poles))
        assert abs(1 + g) / (1 + abs(g)) < 5e-9
    # the eigenvalue route agrees (measured <= 5.2e-11 relative, N = 20 refined)
    np.testing.assert_allclose(np.sort_complex(poles_ss), np.sort_complex(poles_tf), rtol=2e-10)


def test_integer_parts_stay_exact():
    # s^1.5 -> s · approx(s^0.5): the exact integrator zeroes the DC term, DC gain 1
    approx = FractionalTF.parse("1/(s^1.5 + 1)").to_oustaloup(1e-2, 1e2, 5)
    assert approx.dcgain() == pytest.approx(1.0, abs=1e-12)  # measured 0
    # s^0.5 has no integer part: the standard filter's DC gain is ω_b^0.5, so 1/(1 + 0.1)
    approx = FractionalTF.parse("1/(s^0.5 + 1)").to_oustaloup(1e-2, 1e2, 5)
    assert approx.dcgain() == pytest.approx(1 / 1.1, abs=1e-12)  # measured 1e-16
    # the refined filter has a zero at s = 0: DC gain 1
    approx = FractionalTF.parse("1/(s^0.5 + 1)").to_oustaloup(1e-2, 1e2, 5, refined=True)
    assert approx.dcgain() == pytest.approx(1.0, abs=1e-12)
    # 1/(s^2.5 + s^2 + 1): s^2 and the s^2 of s^2.5 stay exact; only s^0.5 is approximated
    approx = FractionalTF.parse("1/(s^2.5 + s^2 + 1)").to_oustaloup(1e-3, 1e3, 5)
    exact = FractionalTF.parse("1/(s^2.5 + s^2 + 1)")
    w = np.logspace(-1, 1, 41)
    ratio = approx(1j * w) / exact(1j * w)
    assert np.max(np.abs(20 * np.log10(np.abs(ratio)))) < 0.04  # measured 0.0128 dB
    assert approx.dcgain() == pytest.approx(1.0, abs=1e-12)
    assert len(approx.poles()) == 2 + 11  # s^2 exact plus one 11-pole filter


@pytest.mark.parametrize(
    "args",
    [
        (1.0, 1e-2, 1e2, 5),
        (-1.2, 1e-2, 1e2, 5),
        (float("nan"), 1e-2, 1e2, 5),
        (0.5, 1e2, 1e-2, 5),
        (0.5, 0.0, 1e2, 5),
        (0.5, 1e-2, 1e2, 2.5),
        (0.5, 1e-2, 1e2, -1),
    ],
)
def test_bad_input_is_one_line_value_error(args):
    with pytest.raises(ValueError) as info:
        oustaloup(*args)
    assert "\n" not in str(info.value) and "oustaloup" in str(info.value)
