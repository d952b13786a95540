"""Oustaloup filters against the exact s^γ, their structure and closed loops."""

from __future__ import annotations

import warnings

import control as ct
import mpmath
import numpy as np
import pytest

from pendulab.fractional.oustaloup import oustaloup, oustaloup_ss, oustaloup_zpk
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


def _factored(gamma, band, order, refined, s):
    zeros, poles, gain = oustaloup_zpk(gamma, *band, order, refined)
    return np.array([gain * np.prod((x - zeros) / (x - poles)) for x in s]), gain


@pytest.mark.parametrize("refined", [False, True])
@pytest.mark.parametrize(("band", "order"), [((1e-4, 1e4), 5), ((1e-4, 1e6), 10)])
@pytest.mark.parametrize("gamma", [-0.9, -0.5, 0.5, 0.9])
def test_state_space_matches_factors_to_rounding(gamma, band, order, refined):
    """Modal realization against the zpk product on the band (161 frequencies)."""
    w = np.logspace(np.log10(band[0]), np.log10(band[1]), 161)
    exact, gain = _factored(gamma, band, order, refined, 1j * w)
    system = oustaloup_ss(gamma, *band, order, refined)
    assert system.nstates == len(oustaloup_zpk(gamma, *band, order, refined)[1])
    assert np.count_nonzero(system.A - np.diag(np.diag(system.A))) == 0  # diagonal A
    error = np.abs(system(1j * w) / exact - 1)
    # rounding of D u + C x with D = ω_h^γ (gain at infinity) against |H(jω)|: γ < 0 measured
    # <= 2.0e-15 (9.2 eps); γ > 0 measured <= 4.1 eps (ω_h^γ / |H|), 1.2e-12 for γ = 0.5 on
    # 1e-4…1e4, 2.9e-6 at the low edge for γ = 0.9 refined on 1e-4…1e6
    eps = np.finfo(float).eps
    assert np.all(error <= 30 * eps * np.maximum(1.0, abs(gain) / np.abs(exact)))


def test_state_space_frequency_response_1e12_on_chapter_band():
    w = np.logspace(-4, 4, 161)
    for gamma in (0.5, -0.5):
        exact, _ = _factored(gamma, (1e-4, 1e4), 5, False, 1j * w)
        error = np.max(np.abs(oustaloup_ss(gamma, 1e-4, 1e4, 5)(1j * w) / exact - 1))
        # measured 1.2e-12 (γ = 0.5) and 1.4e-15 (γ = -0.5)
        assert error < (4e-12 if gamma > 0 else 5e-15)


def _mp_step(gamma, band, order, refined, t):
    """Step response of the rational filter by partial fractions, 50 digits."""
    zeros, poles, gain = oustaloup_zpk(gamma, *band, order, refined)
    with mpmath.workdps(50):
        z = [mpmath.mpf(float(x)) for x in zeros]
        p = [mpmath.mpf(float(x)) for x in poles]
        residues = []
        for j, pj in enumerate(p):
            r = mpmath.mpf(gain)
            for zi in z:
                r *= pj - zi
            for i, pi in enumerate(p):
                if i != j:
                    r /= pj - pi
            residues.append(r)
        out = []
        for ti in t:
            ti = mpmath.mpf(float(ti))
            y = mpmath.mpf(gain)
            for r, pj in zip(residues, p, strict=True):
                y += r * ti if pj == 0 else r * (mpmath.exp(pj * ti) - 1) / pj
            out.append(float(y))
    return np.array(out)


@pytest.mark.parametrize("refined", [False, True])
@pytest.mark.parametrize("gamma", [-0.5, 0.5, 0.9])
def test_state_space_step_exact_where_transfer_function_fails(gamma, refined):
    """1e-4…1e6 rad/s, N = 10: 5 s at 1 ms and 2000 s at 1 s."""
    band = (1e-4, 1e6)
    for dt, n in [(1e-3, 5001), (1.0, 2001)]:
        t = np.arange(n) * dt
        exact = _mp_step(gamma, band, 10, refined, t[::50])
        y = ct.step_response(oustaloup_ss(gamma, *band, 10, refined), t).outputs[::50]
        # measured <= 4.0e-14 of the largest value (γ = -0.5), <= 8.6e-16 for γ > 0
        assert np.max(np.abs(y - exact)) < 2e-13 * np.max(np.abs(exact))
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            y_tf = ct.step_response(oustaloup(gamma, *band, 10, refined), t).outputs
        assert not np.all(np.isfinite(y_tf))  # the companion form overflows: NaN


def test_form_keyword():
    ss = oustaloup(0.3, 1e-2, 1e2, 3, form="ss")
    assert isinstance(ss, ct.StateSpace)
    assert isinstance(oustaloup(0.3, 1e-2, 1e2, 3), ct.TransferFunction)
    np.testing.assert_array_equal(ss.A, oustaloup_ss(0.3, 1e-2, 1e2, 3).A)
    assert oustaloup_ss(0.0, 1e-2, 1e2, 3).nstates == 0  # s^0 = 1
    with pytest.raises(ValueError, match="form"):
        oustaloup(0.3, 1e-2, 1e2, 3, form="zpk")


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
    for build in (oustaloup, oustaloup_ss):
        with pytest.raises(ValueError) as info:
            build(*args)
        assert "\n" not in str(info.value) and "oustaloup" in str(info.value)
