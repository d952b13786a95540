"""The thesis' §2 numbers: registered once, transcribed as printed, and checked against themselves.

Expected values are recomputed here by hand formulas from the printed
numbers (numpy roots of hand-written polynomials), never by the module's own
helpers; the transcription is checked against the thesis' text when the seed
file is available.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from pendulab.cartpole.model import CartPoleParameters, cart_tf, pendulum_tf
from pendulab.published import CLAIMS, THESIS, VALUES, get, lab_report, thesis_model

SEED = Path(__file__).resolve().parents[2].parent / "shared/seeds/002_0aee58598065200d.txt"


def checks(key):
    return [c for c in thesis_model.consistency_checks() if c.key == key]


def test_registered_once_without_collisions():
    assert len(thesis_model.VALUES) == len(thesis_model._ENTRIES)
    assert not set(thesis_model.VALUES) & set(lab_report.VALUES)
    assert not set(thesis_model.CLAIMS) & set(lab_report.CLAIMS)
    for key, entry in thesis_model.VALUES.items():
        assert VALUES[key] is entry
        assert entry.document == THESIS and entry.section.startswith("§")
        assert key.startswith(("cartpole.", "physics."))
        assert 0 < entry.tolerance < 1 and entry.description
    for key, claim in thesis_model.CLAIMS.items():
        assert CLAIMS[key] is claim and claim.document == THESIS


@pytest.mark.skipif(not SEED.exists(), reason="the thesis' seed text is not checked out")
def test_printed_forms_occur_in_the_thesis():
    text = SEED.read_text(encoding="utf-8")
    for printed in [
        "1.045e-05 s",
        "2.3e-06 s^3 + 4.182e-07 s^2 - 7.179e-05 s - 1.026e-05",
        "4.182e-06 s^2 - 0.0001026",
        "poles = 5.5680; -5.6069; -0.1428",
        "zeros = 4.9523; -4.9523",
        "1100\\ddot{x} - 10791\\phi}{484}",
        "350(F - \\mu\\dot{x}) - 21\\ddot{\\phi}}{245}",
        "1 \\text{ N}\\cdot\\text{s}^{-1}",
        "0.2 \\text{ m}",
        "$m_1 = 0.5 \\text{ Kg}$",
        "$m_2 = 0.2 \\text{ Kg}$",
        "$\\mu = 0.1$",
        "$I = 0.006 \\text{ Kg}\\cdot\\text{m}^2$",
        "$\\ell = 0.3 \\text{ m}$",
        "Entre  $0^\\circ$  y  $14^\\circ$",
        "$\\theta(0) = 0.01$  rad",
        "0 \\leq \\theta \\leq 0.05 \\text{ rad}",
        "0 \\leq \\theta \\leq 0.35 \\text{ rad}",
        "b=100",
        "c=0.7",
        "$q = (m_1 + m_2)(I + m_2 \\ell^2) - (m_2 \\ell)$",
    ]:
        assert printed in text, printed


def test_the_gravity_is_9_81():
    assert -get("cartpole.eq312_phi_coeff").value / get("cartpole.eq312_x_coeff").value == (
        pytest.approx(9.81, rel=1e-12)
    )
    assert thesis_model.GRAVITY == 9.81


def test_poles_recomputed_by_hand():
    M, m, b, inertia, l_, g = 0.5, 0.2, 0.1, 0.006, 0.3, 9.81
    q = (M + m) * (inertia + m * l_**2) - (m * l_) ** 2
    roots = np.sort(
        np.roots([q, b * (inertia + m * l_**2), -(M + m) * m * g * l_, -b * m * g * l_])
    )
    printed = [get(f"cartpole.pole_{n}").value for n in ("fast", "slow", "unstable")]
    np.testing.assert_allclose(np.round(roots, 4), printed, atol=1e-12)
    for name in ("unstable", "fast", "slow"):
        first = checks(f"cartpole.pole_{name}")[0]
        assert first.consistent and first.how.startswith("roots of eq. 2.8.6")


def test_g_9_8_and_the_printed_q_are_inconsistent():
    statuses = {(c.key, c.how): c.consistent for c in thesis_model.consistency_checks()}
    assert not statuses[("cartpole.pole_unstable", "the same with $g = 9.8$")]
    assert not statuses[("cartpole.pole_fast", "the same with $g = 9.8$")]
    assert not statuses[("cartpole.cart_zero", "the same with $g = 9.8$")]
    assert not statuses[
        ("cartpole.den1", "coefficient of $s$ of eq. 2.8.6 times $q^3$, $g = 9.8$")
    ]
    wrong_q = [c for c in checks("cartpole.pole_unstable") if "as printed" in c.how][0]
    assert not wrong_q.consistent
    # By hand: q = 0.7 * 0.024 - 0.06 = -0.0432 gives a complex pair 0.099 ± 3.09j.
    q = -0.0432
    roots = np.roots(
        [1, 0.1 * 0.024 / q, -0.7 * 0.2 * 0.3 * 9.81 / q, -0.1 * 0.2 * 9.81 * 0.3 / q]
    )
    pair = roots[np.abs(roots.imag) > 0]
    np.testing.assert_allclose(sorted(np.abs(pair.imag)), [3.0913, 3.0913], atol=1e-4)
    assert complex(wrong_q.recomputed).real == pytest.approx(pair[0].real)


def test_matlab_coefficients_are_eq_2_8_6_times_q_cubed():
    q = 0.0132
    monic = pendulum_tf().den[0][0]
    for power, key in zip((3, 2, 1, 0), ("den3", "den2", "den1", "den0"), strict=True):
        entry = get(f"cartpole.{key}")
        ours = monic[3 - power] * q**3
        assert abs(ours - entry.value) / abs(entry.value) <= entry.tolerance, key
    numerator = pendulum_tf().num[0][0][0] * q**3
    assert numerator == pytest.approx(get("cartpole.pend_num1").value, rel=7e-4)
    cart = cart_tf().num[0][0] * q**3
    assert cart[0] == pytest.approx(get("cartpole.cart_num2").value, rel=2e-4)
    assert cart[2] == pytest.approx(get("cartpole.cart_num0").value, rel=7e-4)
    # With g = 9.8 the s coefficient leaves its tolerance.
    wrong = pendulum_tf(CartPoleParameters(gravity=9.8)).den[0][0][2] * q**3
    assert abs(wrong - get("cartpole.den1").value) / 7.179e-05 > get("cartpole.den1").tolerance


def test_printed_transfer_functions():
    p_pend, p_cart = thesis_model.transfer_functions()
    poles = np.sort(p_pend.poles().real)
    printed = [get(f"cartpole.pole_{n}").value for n in ("fast", "slow", "unstable")]
    # Rounding of the printed coefficients: measured 1.4e-5, 6.4e-4 (slow pole), 5e-6.
    np.testing.assert_allclose(poles, printed, rtol=1e-3)
    zeros = np.sort(p_cart.zeros().real)
    np.testing.assert_allclose(zeros, [-4.9523, 4.9523], rtol=3e-4)  # measured 1.8e-4
    assert np.min(np.abs(p_cart.poles())) < 1e-12  # the pole at the origin
    # The same system as ours: frequency responses agree within the printed rounding.
    s = 1j * np.array([0.5, 2.0, 8.0])
    np.testing.assert_allclose(p_pend(s), pendulum_tf()(s), rtol=2e-3)
    np.testing.assert_allclose(p_cart(s), cart_tf()(s), rtol=2e-3)


def test_numeric_equations_3_1_2_and_3_1_3():
    # Correct: phi_dd = (m l x_dd + m l g phi)/(I + m l^2) = 2.5 x_dd + 24.525 phi,
    # x_dd = (F - b x_d + m l phi_dd)/(M + m) = (10/7)(F - b x_d) + (3/35) phi_dd.
    x_coeff = get("cartpole.eq312_x_coeff").value / get("cartpole.eq312_denominator").value
    phi_coeff = get("cartpole.eq312_phi_coeff").value / get("cartpole.eq312_denominator").value
    assert x_coeff == pytest.approx(25 / 11) and x_coeff != pytest.approx(2.5)
    assert phi_coeff == pytest.approx(-22.2955, abs=1e-4) and phi_coeff < 0 < 24.525
    force = get("cartpole.eq313_force_coeff").value / get("cartpole.eq313_denominator").value
    phi_dd = get("cartpole.eq313_phi_coeff").value / get("cartpole.eq313_denominator").value
    assert force == pytest.approx(1 / 0.7)
    assert phi_dd == pytest.approx(-0.06 / 0.7)  # the sign is wrong, the size right
    status = {(c.key, c.how[:8]): c.consistent for c in thesis_model.consistency_checks()}
    assert status[("cartpole.eq313_force_coeff", "$245/(m_")]
    assert not status[("cartpole.eq313_phi_coeff", "$+245\\, ")]
    assert not status[("cartpole.eq312_x_coeff", "$484\\, m")]
    assert not status[("cartpole.eq312_phi_coeff", "$+484\\, ")]
    assert status[("cartpole.eq312_phi_coeff", "$-1100\\,")]


def test_every_check_is_explained_and_the_section_filter_works():
    all_checks = thesis_model.consistency_checks()
    assert len(all_checks) >= 20
    for check in all_checks:
        assert check.finding and check.how and not math.isnan(abs(complex(check.recomputed)))
    matlab = thesis_model.consistency_checks("§3.1.1")
    assert matlab and all(c.published.section.startswith("§3.1.1") for c in matlab)
    assert thesis_model.consistency_checks("§9") == []
