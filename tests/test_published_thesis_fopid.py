"""The thesis' §6.1.3–§10 (:mod:`pendulab.published.thesis_fopid`): values, claims and checks.

Each check is recomputed here another way: eq. 8.1 and the factored ``C(s)``
expanded by sympy, ``G(s)`` rebuilt by numpy polynomial products in
``s^0.05`` and set against the package's :class:`FractionalTF` of the
cart-pole model (from the physical parameters, not the printed MATLAB
coefficients) times its :class:`FOPID`, the slopes of the effect table from
python-control's frequency response, and the signs of the effect tables
from the printed trial results.
"""

from __future__ import annotations

import math
import re

import control as ct
import numpy as np
import pytest
import sympy as sp

from pendulab import published
from pendulab.cartpole.model import pendulum_tf
from pendulab.fractional import FOPID, FractionalTF
from pendulab.published import (
    CLAIMS,
    THESIS,
    VALUES,
    get,
    lab_report,
    thesis_calculus,
    thesis_fopid,
    thesis_model,
    thesis_pid,
    thesis_systems,
)

PREFIXES = ("effects", "fopid", "stability")
SECTIONS = ("§6.1.3", "§7", "§8", "§9", "§10")


def value(key):
    return get(key).value


def checks(key):
    return [c for c in thesis_fopid.consistency_checks() if c.key == key]


def test_entries_are_well_formed_and_do_not_collide():
    keys = [entry.key for entry in thesis_fopid._ENTRIES]
    others = [lab_report, thesis_model, thesis_pid, thesis_calculus, thesis_systems]
    assert len(keys) == len(set(keys)) == len(thesis_fopid.VALUES)
    assert not set(keys) & set().union(*(m.VALUES for m in others))
    assert not set(thesis_fopid.CLAIMS) & set().union(*(m.CLAIMS for m in others))
    for key, entry in thesis_fopid.VALUES.items():
        assert VALUES[key] is entry and entry.document == THESIS
        assert entry.section.startswith(SECTIONS) and entry.description
        assert 0 < entry.tolerance < 1 and isinstance(entry.value, float)
        assert key.split(".")[0] in PREFIXES
    for key, claim in thesis_fopid.CLAIMS.items():
        assert CLAIMS[key] is claim and claim.document == THESIS
        assert key.split(".")[0] in PREFIXES and claim.section.startswith(SECTIONS)
    # The pulse of §8 is thesis_pid's, stored once.
    assert not [k for k in keys if "pulse" in k]
    assert all(get(f"pulse.{k}").section == "§8" for k in ("amplitude", "period", "width_percent"))


def test_texts_are_unicode_or_myst_maths():
    # The rule of tests/test_published.py::test_published_texts_are_not_ascii_maths.
    ascii_maths = re.compile(
        r"\[\d,\]|\^\d|\b(alpha|beta|gamma|theta|tau|kp|ki|kd|sqrt|Ts)\b|\bc[12]\b"
    )
    texts = [v.description for v in thesis_fopid.VALUES.values()]
    texts += [c.text for c in thesis_fopid.CLAIMS.values()]
    texts += [t for c in thesis_fopid.consistency_checks() for t in (c.how, c.finding)]
    for text in texts:
        assert not ascii_maths.search(re.sub(r"\$[^$]*\$", "", text)), text
        assert text.count("$") % 2 == 0, text


def test_values_as_printed():
    # Seed lines 1864-1877, typed again from the thesis.
    printed = {
        "fopid.eq81_ki": 260,
        "fopid.eq81_kd": 21,
        "fopid.eq81_kd_power": 1.1,
        "fopid.eq81_kp": 150,
        "fopid.eq81_kp_power": 0.35,
        "fopid.eq81_lambda": 0.35,
        "fopid.g_num_kd": 0.00021945,
        "fopid.g_num_kd_power": 2.1,
        "fopid.g_num_ki": 0.002717,
        "fopid.g_num_ki_power": 0.65,
        "fopid.g_num_kp": 0.0015675,
        "fopid.g_num_kp_power": 1,
        "fopid.g_den3": 2.3e-6,
        "fopid.g_den2": 4.182e-7,
        "fopid.g_den1": -7.179e-5,
        "fopid.g_den0": -1.026e-5,
        "fopid.iopid_overshoot": 5.959e-3,
        "fopid.fopid_overshoot": 4.497e-3,
        "fopid.iopid_settling_time": 2.056,
        "fopid.fopid_settling_time": 1.761,
        "fopid.iopid_rise_time": 203.26e-3,
        "fopid.fopid_rise_time": 202.820e-3,
        "stability.isodamping_high": 1e3,
        "stability.isodamping_low": 50,
        "stability.oustaloup_order": 5,
        "stability.oustaloup_low": 1e-4,
        "stability.oustaloup_high": 1e4,
    }
    for key, number in printed.items():
        assert value(key) == pytest.approx(number, rel=1e-12), key
    trials = [(value(f"fopid.trial{t}_lambda"), value(f"fopid.trial{t}_mu")) for t in (1, 2, 3)]
    assert trials == [(1, 1), (0.5, 0.5), (0.35, 1.5)] and value("fopid.trial4_mu") == 1.1
    assert get("fopid.fopid_rise_time").printed == "0.202820"
    assert get("fopid.fopid_rise_time").decimals == 6  # 202.820 ms
    # The effect tables, as signs: λ grows -> T_r falls, overshoot and T_s grow; μ: all fall.
    quantities = ("rise_time", "overshoot", "settling_time")
    signs = {o: [value(f"effects.{o}_{q}") for q in quantities] for o in ("lambda", "mu")}
    assert signs == {"lambda": [-1, 1, 1], "mu": [-1, -1, -1]}
    assert value("effects.integral_rise_time") == 1 and value("effects.derivative_overshoot") == -1


def test_eq81_expanded_has_derivative_order_075():
    s, r = sp.symbols("s", positive=True), sp.Rational
    printed = (260 + 21 * s ** r(11, 10) + 150 * s ** r(7, 20)) / s ** r(7, 20)
    expanded = 150 + 260 * s ** r(-7, 20) + 21 * s ** r(3, 4)
    assert sp.simplify(sp.expand(printed) - expanded) == 0
    # Kp + Ki s^-0.35 + Kd s^1.1 needs 21 s^1.45 in the numerator over s^0.35.
    fopid = 150 + 260 * s ** r(-7, 20) + 21 * s ** r(11, 10)
    numerator = sp.expand(fopid * s ** r(7, 20))
    assert numerator.coeff(s ** r(29, 20)) == 21 and numerator.coeff(s ** r(11, 10)) == 0
    (order,) = checks("fopid.trial4_mu")
    assert not order.consistent and order.recomputed == pytest.approx(0.75, abs=1e-12)
    (power,) = checks("fopid.eq81_kd_power")
    assert not power.consistent and power.recomputed == pytest.approx(29 / 20, abs=1e-12)
    (kp_power,) = checks("fopid.eq81_kp_power")
    assert kp_power.consistent


def test_factored_form_lacks_the_proportional_term():
    s, k, w, d = sp.symbols("s k omega_f delta_f", positive=True)
    lam, mu = sp.Rational(7, 20), sp.Rational(11, 10)
    as_printed = sp.expand(k * ((s / w) ** (lam + mu) + s * d * s**lam / w + 1) / s**lam)
    # The terms are k s^μ/ω^(λ+μ), kδ s/ω (a derivative of order 1) and k s^-λ: no constant.
    assert sp.expand(as_printed - (k * s**mu / w ** (lam + mu) + k * d * s / w + k / s**lam)) == 0
    assert as_printed.as_independent(s)[0] == 0
    # With 2δ_f for sδ_f it is eq. 7.2: Kp = 2kδ/ω, Ki = k, Kd = k/ω^(λ+μ).
    corrected = sp.expand(k * ((s / w) ** (lam + mu) + 2 * d * s**lam / w + 1) / s**lam)
    eq72 = 2 * k * d / w + k / s**lam + k / w ** (lam + mu) * s**mu
    assert sp.simplify(corrected - eq72) == 0
    (check,) = checks("fopid.factored_middle_order")
    assert not check.consistent and check.recomputed == 0


STEP = sp.Rational(1, 20)  # λ = s^0.05, the commensurate order of G(s)


def _in_lambda(terms, unit=STEP):
    """Ascending coefficients in λ = s^0.05 of a list of (coefficient, power of s)."""
    out = np.zeros(64)
    for coefficient, power in terms:
        index = sp.Rational(str(power)) / unit
        assert index.is_integer
        out[int(index)] += coefficient
    return out


def test_printed_g_is_p_pend_times_eq72_not_times_eq81():
    P = np.polynomial.polynomial
    n_pend = value("cartpole.pend_num1")
    num, den = thesis_fopid.printed_loop()
    printed = _in_lambda(num)
    # P_pend's numerator n s times the numerator of C over s^0.35 (7 steps of s^0.05).
    eq72 = _in_lambda([(260, 0), (150, 0.35), (21, 1.45)])  # Kp + Ki s^-λ + Kd s^μ, λ=0.35 μ=1.1
    eq81 = _in_lambda(thesis_fopid.printed_controller()[0])
    for c_num, matches in ((eq72, True), (eq81, False)):
        product = P.polymul(_in_lambda([(n_pend, 1)]), c_num)[7 : 7 + 64]
        product = np.pad(product, (0, 64 - len(product)))
        assert np.allclose(product, printed, rtol=1e-12, atol=1e-15) is matches
        if not matches:  # eq. 8.1 as printed: 21 n s^1.75 where G has 21 n s^2.1
            assert product[35] == pytest.approx(21 * n_pend) and product[42] == 0
    assert printed[42] == pytest.approx(21 * n_pend, rel=1e-12)  # s^2.1
    # Its denominator is P_pend's alone: the open loop.
    assert [c for c, _ in den] == [value(f"cartpole.den{k}") for k in (3, 2, 1, 0)]
    assert [c.consistent for c in checks("fopid.g_num_kd_power")] == [False, True]
    assert [c.consistent for c in checks("fopid.g_den1")] == [True, False]


def test_printed_g_against_the_model_times_the_fopid():
    omega = np.logspace(-1, 4, 51)  # rad/s
    printed = FractionalTF(*thesis_fopid.printed_loop()).frequency_response(omega)
    plant = FractionalTF.from_lti(pendulum_tf())  # from m, M, l, I, b and g, not MATLAB's numbers
    intended = plant * FOPID(150, 260, 21, lam=0.35, mu=1.1).transfer_function()
    as_eq81 = plant * FractionalTF(*thesis_fopid.printed_controller())
    ratio = printed.complex.ravel() / intended.frequency_response(omega).complex.ravel()
    # measured: |ratio - 1| <= 7.2e-4 (at 0.1 rad/s: the rounding of the printed -1.026e-05)
    assert np.abs(ratio - 1).max() < 2.2e-3
    off = printed.complex.ravel() / as_eq81.frequency_response(omega).complex.ravel()
    # eq. 8.1 as printed (s^0.75, not s^1.1) is off by a factor: measured |off - 1| >= 4.2
    assert np.abs(off[omega > 100] - 1).min() > 1.0
    # The closed loop P/(1 + PC) has D + N_G as denominator: 0.0014957 s where G has -7.179e-05.
    closed = plant.feedback(FOPID(150, 260, 21, lam=0.35, mu=1.1).transfer_function())
    s = 2.0 + 1.0j
    d = sum(c * s**p for c, p in thesis_fopid.printed_loop()[1])
    n_g = sum(c * s**p for c, p in thesis_fopid.printed_loop()[0])
    g = n_g / d
    # measured 4.5e-4 relative (rounding of the printed coefficients)
    assert closed(s) * (1 + g) == pytest.approx(plant(s), rel=1.5e-3)
    (_, closed_check) = checks("fopid.g_den1")
    assert closed_check.recomputed == pytest.approx(-7.179e-5 + 150 * 1.045e-5, rel=1e-12)
    assert closed_check.recomputed == pytest.approx(value("pid.g1_den2"), rel=5e-4)


def test_g_numerator_coefficients_are_p_pend_times_the_gains():
    # 1.045e-05 × 21, × 260, × 150, done in decimal arithmetic.
    from decimal import Decimal

    n = Decimal("1.045e-05")
    for name, gain in (("kd", 21), ("ki", 260), ("kp", 150)):
        assert Decimal(get(f"fopid.g_num_{name}").printed) == n * gain
        (check,) = checks(f"fopid.g_num_{name}")
        assert check.consistent


def test_gains_are_the_root_locus_ones_truncated():
    kp, ki, kd = (checks(f"fopid.eq81_{n}")[0] for n in ("kp", "ki", "kd"))
    assert ki.consistent and not kp.consistent and not kd.consistent
    # by hand: 0.8/150.8 = 0.53 %, 0.45/21.45 = 2.10 %
    assert abs(kp.recomputed - 150) / 150 == pytest.approx(0.8 / 150, rel=1e-9)
    assert abs(kd.recomputed - 21) / 21 == pytest.approx(0.45 / 21, rel=1e-9)
    assert math.floor(value("rootlocus.kp")) == value("fopid.eq81_kp")
    assert math.floor(value("rootlocus.kd")) == value("fopid.eq81_kd")


def test_tuned_orders_leave_the_table_range():
    (check,) = checks("fopid.table_fopid_mu_max")
    assert not check.consistent
    assert value("fopid.trial4_mu") > value("fopid.table_fopid_mu_max")
    assert value("fopid.trial3_mu") > value("fopid.table_fopid_mu_max")
    assert all(c.consistent for k in ("lambda", "mu") for c in checks(f"fopid.trial1_{k}"))


def test_implied_improvements_by_hand():
    implied = thesis_fopid.implied_improvements()
    assert implied["overshoot"] == pytest.approx(-1.462 / 5.959, rel=1e-12)
    assert implied["settling_time"] == pytest.approx(-0.295 / 2.056, rel=1e-12)
    assert implied["rise_time"] == pytest.approx(-0.44 / 203.26, rel=1e-9)
    assert "24.5 %" in CLAIMS["fopid.implied_overshoot"].text
    assert "14.3 %" in CLAIMS["fopid.implied_settling_time"].text
    assert "0.22 %" in CLAIMS["fopid.implied_rise_time"].text


def test_rise_times_differ_by_less_than_the_pulse_width():
    t = np.linspace(0.0, 0.01, 100_001)  # s
    width = value("pulse.period") * value("pulse.width_percent") / 100
    force = np.where(t < width, value("pulse.amplitude"), 0.0)  # N
    # measured 0.99995 N·s (1 ms at 1000 N, less half a 1e-7 s grid step)
    assert np.trapezoid(force, t) == pytest.approx(value("cartpole.impulse"), rel=2e-4)
    gap = value("fopid.iopid_rise_time") - value("fopid.fopid_rise_time")
    assert gap == pytest.approx(0.44e-3, rel=1e-6) and gap < width
    (check,) = checks("fopid.fopid_rise_time")
    assert check.consistent and check.tolerance == pytest.approx(1e-3 / 0.20326)


def test_slopes_and_phases_of_the_effect_table():
    omega = np.array([1.0, 10.0])  # rad/s
    for action, system in (("integral", ct.tf([1], [1, 0])), ("derivative", ct.tf([1, 0], [1]))):
        response = system.frequency_response(omega)
        slope = 20 * np.diff(np.log10(response.magnitude.ravel()))[0]
        assert slope == pytest.approx(value(f"effects.{action}_magnitude_slope"), abs=1e-9)
        phase = response.phase.ravel()[0]
        assert phase == pytest.approx(value(f"effects.{action}_phase"), abs=1e-9)
        pair = checks(f"effects.{action}_magnitude_slope") + checks(f"effects.{action}_phase")
        assert len(pair) == 2 and all(c.consistent for c in pair)
    # At order 0.5 the slope is -10 dB/dec: the table's ±20 dB is the integer action.
    half = FractionalTF([(1.0, 0.0)], [(1.0, 0.5)]).frequency_response(omega)
    assert 20 * np.diff(np.log10(half.magnitude.ravel()))[0] == pytest.approx(-10.0)


def test_effect_tables_against_each_other_and_the_trials():
    # §6.1.3's table: integral raises T_r; §6.1.1 and §8's λ row: it lowers it.
    (integral,) = checks("effects.integral_rise_time")
    (lam_rise,) = checks("effects.lambda_rise_time")
    assert not integral.consistent and not lam_rise.consistent
    assert integral.recomputed == value("effects.lambda_rise_time")
    # Trials 3 -> 4: μ fell (1.5 -> 1.1) and T_s fell (≈ 2.056 s -> 1.761 s): ∂T_s/∂μ > 0.
    slope = (value("fopid.fopid_settling_time") - value("fopid.iopid_settling_time")) / (
        value("fopid.trial4_mu") - value("fopid.trial3_mu")
    )
    agree, trial = checks("effects.mu_settling_time")
    assert agree.consistent and not trial.consistent
    assert trial.recomputed == np.sign(slope) == 1
    # Trials 2 -> 3: μ rose (the table: T_s falls) and λ fell, yet T_s rose back.
    (lam_ts,) = checks("effects.lambda_settling_time")
    assert not lam_ts.consistent and lam_ts.recomputed == -1
    assert value("fopid.trial3_lambda") < value("fopid.trial2_lambda")
    assert value("fopid.trial3_mu") > value("fopid.trial2_mu")
    (overshoot,) = checks("effects.mu_overshoot")
    assert overshoot.consistent


def test_oustaloup_band_of_section_9_holds_the_isodamping_band():
    low, high = value("stability.oustaloup_low"), value("stability.oustaloup_high")
    assert low < value("stability.isodamping_low") < value("stability.isodamping_high") < high
    from pendulab.fractional import oustaloup_zpk

    zeros, poles, _ = oustaloup_zpk(0.35, low, high, int(value("stability.oustaloup_order")))
    assert len(zeros) == len(poles) == 11  # 2N + 1 pairs, eq. 4.4.1
    # the printed G's gain crosses 0 dB inside the band (measured 156 rad/s on this grid)
    omega = np.logspace(np.log10(50), 3, 401)
    magnitude = np.abs(FractionalTF(*thesis_fopid.printed_loop())(1j * omega))
    crossing = omega[np.argmin(np.abs(magnitude - 1))]
    assert 150 < crossing < 170


def test_consistency_checks_filter_by_section():
    every = thesis_fopid.consistency_checks()
    assert len(every) == sum(len(thesis_fopid.consistency_checks(s)) for s in SECTIONS)
    assert {c.published.section for c in thesis_fopid.consistency_checks("§6")} == {
        "§6.1.3, table after Fig. 44"
    }
    assert (
        thesis_fopid.consistency_checks("§9") == []
        and thesis_fopid.consistency_checks("§10") == []
    )
    assert all(c.key in thesis_fopid.VALUES for c in every)
    inconsistent = {c.key for c in every if not c.consistent}
    assert inconsistent == {
        "effects.integral_rise_time",
        "fopid.factored_middle_order",
        "fopid.table_fopid_mu_max",
        "fopid.eq81_kp",
        "fopid.eq81_kd",
        "fopid.eq81_kd_power",
        "fopid.trial4_mu",
        "fopid.g_num_kd_power",
        "fopid.g_den1",
        "effects.lambda_rise_time",
        "effects.mu_settling_time",
        "effects.lambda_settling_time",
    }


def test_tables_render_the_rows():
    table = published.comparison_table(
        [("fopid.iopid_settling_time", 2.1, "x"), ("fopid.fopid_rise_time", 0.20282)]
    )
    assert list(table.frame["published"]) == ["2.056", "0.202820"]
    assert table.frame["status"].iloc[1] == "reproduced"
    claims = published.claims_table(
        [(key, "evidence", None) for key in thesis_fopid.CLAIMS], label="tbl-x", caption="c"
    )
    assert len(claims) == len(thesis_fopid.CLAIMS)
    consistency = published.consistency_table("§8", document=THESIS)
    assert len(consistency) == len(thesis_fopid.consistency_checks("§8"))
    assert "inconsistent" in " ".join(consistency.frame["status"])
