"""Published numbers, the comparison table and the report's internal consistency.

Expected values are recomputed here by hand formulas from the printed
numbers, never by calling the function under test a second way.
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

from pendulab import published
from pendulab.published import (
    CLAIMS,
    LAB_REPORT,
    THESIS,
    VALUES,
    PublishedValue,
    Row,
    claims_table,
    comparison_table,
    consistency_checks,
    consistency_table,
    format_value,
    get,
    lab_report_state_space,
    lab_report_transfer_function,
    relative_difference,
)


def value(key):
    return get(key).value


def check(key, index=0):
    matches = [c for c in consistency_checks() if c.key == key]
    assert matches, key
    return matches[index]


# --------------------------------------------------------------------------- registry
def test_keys_are_unique_and_entries_well_formed():
    # No key defined twice, within a document or across them (the merged dict would hide it).
    import importlib
    import pkgutil

    entries = []
    for info in pkgutil.iter_modules(published.__path__):
        module = importlib.import_module(f"pendulab.published.{info.name}")
        entries += list(getattr(module, "_ENTRIES", []))
    assert len(VALUES) == len(entries) == len({e.key for e in entries})
    for key, entry in VALUES.items():
        assert entry.key == key
        assert entry.document in (LAB_REPORT, THESIS)
        assert entry.section.startswith("§")
        assert 0 < entry.tolerance < 1
        assert entry.description


def test_get_unknown_key_names_it():
    with pytest.raises(KeyError, match="servo.nonexistent"):
        get("servo.nonexistent")


def test_a_few_values_as_printed():
    assert value("servo.pole") == -14.6789
    assert value("servo.gain") == 240.9646
    assert value("pendulum.discrete_pole") == 0.9951 + 0.0785j


# --------------------------------------------------------------------------- relative difference
def test_relative_difference_basics():
    assert relative_difference(1.1, 1.0) == pytest.approx(0.1)
    assert relative_difference(0.9, 1.0) == pytest.approx(0.1)
    assert relative_difference(-1.1, -1.0) == pytest.approx(0.1)
    assert relative_difference(2.0, 2.0) == 0.0
    assert relative_difference(1 + 1j, 1.0) == pytest.approx(1.0)
    assert relative_difference(3 + 4j, 5j) == pytest.approx(abs(3 - 1j) / 5)
    assert relative_difference(0.0, 0.0) == 0.0
    assert relative_difference(1e-9, 0.0) == math.inf


# --------------------------------------------------------------------------- comparison table
def test_comparison_table_statuses():
    c1 = get("pendulum.ar_c1")  # calibrated: a match is by construction
    pole = get("servo.free_pole_real")  # not calibrated
    rows = [
        ("pendulum.ar_c1", c1.value * (1 + 0.5 * c1.tolerance)),  # within tolerance
        ("pendulum.ar_c1", c1.value * (1 + 2.0 * c1.tolerance), "noise biases least squares"),
        ("servo.free_pole_real", pole.value * (1 + 3.0 * pole.tolerance)),  # no reason given
        ("servo.free_pole_real", pole.value, "a note a reader must see"),
        Row("servo.free_pole_real", pole.value, "the document disagrees", status="inconsistent"),
    ]
    table = comparison_table(rows, label="tbl-test", caption="A test.")
    frame = table.frame
    assert list(frame["status"]) == [
        "by construction ¹",
        "differs ²",
        "differs ³",
        "reproduced ⁴",
        "inconsistent ⁵",
    ]
    assert table.notes[1:] == [
        "noise biases least squares",
        "unexplained: no reason given",
        "a note a reader must see",
        "the document disagrees",
    ]
    assert "calibrated" in table.notes[0]
    assert list(frame["§"]) == ["§2.2.1"] * 2 + ["§2.3.1"] * 3
    assert list(frame.columns) == [
        "quantity",
        "§",
        "published",
        "ours",
        "unit",
        "tolerance",
        "status",
    ]
    assert list(frame["tolerance"])[:2] == ["±0.5 %", "±0.5 %"]
    # Ours is rounded to one digit more than the report prints (4 decimals for -8.9646), that
    # digit dropped when it is a trailing zero: -8.96460 is written -8.9646.
    assert list(frame["ours"])[3] == "−8.9646"
    assert list(frame["ours"])[2] == format_value(pole.value * (1 + 3.0 * pole.tolerance), 5)
    markdown = table.to_markdown()
    assert markdown.startswith(":::{table} A test.\n:name: tbl-test")
    assert "| **−8.9646** |" in markdown and "⁵ the document disagrees" in markdown


def test_ours_has_one_digit_more_than_printed_without_a_trailing_zero():
    def ours(key, value):
        return comparison_table([(key, value)]).frame["ours"][0]

    # 1.3025 is printed with 4 decimals: ours gets 5, unless the fifth is a zero ...
    assert ours("servo.settling_time", 0.44512) == "0.44512"
    assert ours("servo.settling_time", 0.445) == "0.4450"  # not 0.44500
    # ... and never fewer than the printed 4: a digit that matters is not hidden.
    assert ours("servo.settling_time", 0.44999) == "0.44999"
    assert ours("pendulum.a0", 62.0) == "62.00"  # printed 62.04
    # A printed integer ("5", "100", "8"): one decimal, dropped if ours has none ...
    assert ours("control.calibration_samples", 100.0) == "100"
    assert ours("control.pi_reference", 5.0) == "5"
    # ... but not if it merely rounds to zero: 4.97 is 5.0 to the rule's precision.
    assert ours("control.pi_reference", 4.97) == "5.0"
    assert ours("servo.settling_time", 0.445004) == "0.44500"
    assert ours("limits.crossover_30deg", 8.055) == "8.1"
    # A symbolic printed value has no decimals of its own: two, enough for a 5 % tolerance.
    assert ours("ranges.command_limit", math.pi / 3) == "1.05"
    assert ours("steps.small", math.pi / 9) == "0.35"
    # Complex: the extra digit goes only where both parts end in zero.
    assert ours("pendulum.discrete_pole", 0.9951 + 0.0785j) == "0.9951 + 0.0785j"
    assert ours("pendulum.discrete_pole", 0.9951 + 0.07853j) == "0.99510 + 0.07853j"
    # A table printed with its trailing zero (1.20 %) keeps it.
    assert comparison_table([("table1.minus_pi_6", 1.2)]).frame["published"][0] == "1.20"


def test_recomputed_values_follow_the_same_precision():
    frame = consistency_table().frame
    a1 = frame[frame["quantity"].str.startswith("denominator coefficient")]
    assert list(a1["recomputed"]) == ["0.3584"]  # 2 x 0.1792 = 0.35840
    pole = frame[frame["quantity"].str.startswith("continuous pole, real")]
    assert list(pole["recomputed"]) == ["−0.18032"]


def test_comparison_and_claims_notes_are_written_with_unicode():
    table = comparison_table(
        [
            ("servo.settling_time", 0.445, "the report's t_s is inconsistent", "from t = 0"),
            ("limits.total_delay", 0.065, None, "worst dead time + Ts/2"),
        ]
    )
    assert table.notes == ["the report's tₛ is inconsistent"]
    assert [q.rsplit(" (", 1)[1] for q in table.frame["quantity"]] == [
        "from t = 0)",
        "worst dead time + Tₛ/2)",
    ]
    claims = claims_table(
        [
            ("p.stable", "critical |kp| = 0.523", True),
            ("pi.u_ramps", "S_u has a pole at the origin (k_i r = -0.0436)", True),
            ("pd.formula", "the derivative term is kd s; 'ki s' is a typo", False),
        ]
    )
    assert claims.notes == [
        "critical |kₚ| = 0.523",
        "Sᵤ has a pole at the origin (kᵢ r = −0.0436)",
        "the derivative term is $k_d$ s; 'kᵢ s' is a typo",
    ]


def test_a_note_is_written_once():
    rows = [("servo.free_beta", 1.0, "same reason"), ("servo.free_alpha", 1.0, "same reason")]
    table = comparison_table(rows)
    assert table.notes == ["same reason"]
    assert list(table.frame["status"]) == ["differs ¹", "differs ¹"]


def test_unknown_status_is_refused():
    with pytest.raises(ValueError, match="unknown status"):
        Row("servo.pole", 1.0, status="close enough")


def test_no_negative_zero_and_unicode_minus():
    assert format_value(-0.00004, 4) == "0.0000"
    assert format_value(-1.5, 1) == "−1.5"
    assert format_value(0.5 - 0.25j, 2) == "0.50 − 0.25j"


def test_comparison_table_complex_value():
    table = comparison_table(
        [("pendulum.discrete_pole", 0.9951 + 0.0786j), ("pendulum.discrete_pole", 0.95 + 0.0785j)]
    )
    # |0.0001j| / |0.9951 + 0.0785j| = 1e-4 / 0.99819 is within 1 %; 0.0451 / 0.99819 is not.
    assert [s.split()[0] for s in table.frame["status"]] == ["by", "differs"]
    assert table.frame["published"][0] == "0.9951 + 0.0785j"


def test_comparison_table_unknown_key():
    with pytest.raises(KeyError):
        comparison_table([("no.such.key", 1.0)])


# --------------------------------------------------------------------------- consistency
def test_servo_pole_does_not_follow_from_settling_time():
    ts = value("servo.settling_time")
    c = check("servo.pole")
    assert c.recomputed == pytest.approx(-4.0 / ts, rel=1e-12)
    assert round(c.recomputed, 3) == -3.071
    assert not c.consistent
    assert "-3.071" in c.finding
    # The printed pole would need t_s = 4 / 14.6789 = 0.2725 s.
    assert f"{4 / 14.6789:.4f}" in c.finding
    assert ts == 1.3025


def test_state_space_servo_poles_are_real_and_distinct():
    A = np.asarray(lab_report_state_space().A, float)
    eigenvalues = np.linalg.eigvals(A)
    # A is block upper triangular: the servo block is rows/columns 3-4,
    # s^2 - A44 s - A43 = 0 with the printed A43 = -272.0799, A44 = -38.9897.
    a43, a44 = value("ss.A43"), value("ss.A44")
    disc = a44**2 + 4 * a43
    assert disc > 0  # real and distinct
    servo = np.array([(a44 + np.sqrt(disc)) / 2, (a44 - np.sqrt(disc)) / 2])
    assert servo[0] == pytest.approx(-9.10, abs=0.01)
    assert servo[1] == pytest.approx(-29.89, abs=0.01)
    real = np.sort(eigenvalues[np.abs(eigenvalues.imag) < 1e-9].real)
    np.testing.assert_allclose(real, np.sort(servo), rtol=1e-9)
    # None of them is the double pole p = -14.6789 of §2.3.1.
    assert np.min(np.abs(eigenvalues - value("servo.pole"))) > 5.0
    # The pendulum pair comes from row 2 (s^2 - A22 s - A21).
    pair = eigenvalues[np.abs(eigenvalues.imag) > 1e-9]
    assert abs(pair[0]) ** 2 == pytest.approx(-value("ss.A21"), rel=1e-9)
    assert check("ss.A43").consistent is False
    assert check("ss.A44").consistent is False
    assert check("ss.A43").recomputed == pytest.approx(-(14.6789**2), rel=1e-12)
    assert check("ss.A44").recomputed == pytest.approx(2 * -14.6789, rel=1e-12)


def test_ar_coefficients_give_the_printed_discrete_pole():
    c1, c2 = value("pendulum.ar_c1"), value("pendulum.ar_c2")
    assert (c1, c2) == (1.9902, -0.9964)
    # Roots of z^2 - c1 z - c2 = 0: z = c1/2 +/- j sqrt(-c2 - c1^2/4).
    z = complex(c1 / 2, math.sqrt(-c2 - c1**2 / 4))
    printed = value("pendulum.discrete_pole")
    assert round(z.real, 4) == printed.real
    # c1 and c2 are printed with 4 decimals; over that rounding box the imaginary part
    # ranges over [lo, hi], and the printed 0.0785 (itself +/- 5e-5) must overlap it.
    corners = [
        math.sqrt(-(c2 + d2) - (c1 + d1) ** 2 / 4) for d1 in (-5e-5, 5e-5) for d2 in (-5e-5, 5e-5)
    ]
    assert min(corners) - 5e-5 <= printed.imag <= max(corners) + 5e-5
    c = check("pendulum.discrete_pole")
    assert complex(c.recomputed) == pytest.approx(z, abs=1e-12)
    assert c.consistent


def test_pendulum_pole_checks():
    c1, c2, ts = 1.9902, -0.9964, 0.01
    z = complex(c1 / 2, math.sqrt(-c2 - c1**2 / 4))
    assert check("pendulum.pole_imag").recomputed == pytest.approx(
        math.atan2(z.imag, z.real) / ts, rel=1e-12
    )
    assert check("pendulum.pole_real").recomputed == pytest.approx(
        math.log(-c2) / (2 * ts), rel=1e-12
    )
    # -0.18032 vs printed -0.1792 is 0.6 %, inside what the 4-decimal rounding of b allows (1.4 %).
    assert check("pendulum.pole_real").consistent
    assert check("pendulum.a1").recomputed == pytest.approx(2 * 0.1792)
    assert check("pendulum.a0").recomputed == pytest.approx(0.1792**2 + 7.8748**2)


def test_numerator_and_b_agree():
    K = -222.15 / 240.9646
    c = check("ss.B2")
    assert c.recomputed == pytest.approx(K * 240.9646)
    assert c.consistent
    assert check("ss.A23").recomputed == pytest.approx(-K * 272.0799)
    assert not check("ss.A23").consistent


def test_consistency_checks_section_filter():
    servo = consistency_checks("§2.3")
    assert servo and all(c.key.startswith("servo.") for c in servo)
    ss = consistency_checks("§2.4.2")
    assert ss and all(c.key.startswith("ss.") for c in ss)
    assert len(consistency_checks()) == len(consistency_checks("§"))


def test_consistency_table_status():
    from pendulab.published.tables import pretty

    table = consistency_table()
    checks = consistency_checks()
    assert len(table) == len(checks)
    for status, c in zip(table.frame["status"], checks, strict=True):
        word, marker = status.rsplit(" ", 1)
        assert word == ("consistent" if c.consistent else "inconsistent")
        index = int(marker.translate(str.maketrans("⁰¹²³⁴⁵⁶⁷⁸⁹", "0123456789"))) - 1
        assert table.notes[index] == pretty(c.finding)


def test_settling_time_hypothesis_explains_the_published_pole():
    """4 / (1.3025 - 1.03) = 14.6789: t_s from the recording's start, less the step and delay."""
    c = check("servo.pole", 1)
    assert c.recomputed == pytest.approx(-4 / 0.2725, rel=1e-12)
    assert c.consistent and abs(c.recomputed / value("servo.pole") - 1) < 2e-5


def test_ghat_sign_is_inconsistent_and_section_3_1_rows_only_invert_tau():
    assert not check("control.ghat_numerator").consistent
    assert check("limits.pade_validity").recomputed == pytest.approx(1 / 0.065, rel=1e-12)
    assert check("limits.pade_validity").consistent
    assert check("limits.crossover_30deg").recomputed == pytest.approx(
        math.radians(30) / 0.065, rel=1e-12
    )
    assert not check("table1.header_window").consistent


def test_lab_report_transfer_function():
    G = lab_report_transfer_function()
    poles = G.poles()
    p = value("servo.pole")
    assert np.sum(np.abs(poles - p) < 1e-4) == 2
    sigma = value("pendulum.a1") / 2
    wd = math.sqrt(value("pendulum.a0") - sigma**2)
    assert np.min(np.abs(poles - complex(-sigma, wd))) < 1e-9
    np.testing.assert_allclose(G.zeros(), [0, 0], atol=1e-12)
    s = 2j
    expected = -222.15 * s**2 / ((s - p) ** 2 * (s**2 + 0.3585 * s + 62.04))
    assert complex(G(s)) == pytest.approx(expected, rel=1e-12)


# --------------------------------------------------------------------------- claims and the state
# space
def test_claims_table_statuses():
    rows = [
        ("p.stable", "poles", True),
        ("pd.formula", "algebra", False),
        ("pi.u_ramps", "sim", None),
    ]
    table = claims_table(rows)
    assert list(table.columns) == ["claim", "§", "status"]
    assert list(table.frame["status"]) == ["reproduced ¹", "does not hold ²", "partly ³"]
    assert table.notes == ["poles", "algebra", "sim"]
    assert list(table.frame["claim"]) == [CLAIMS[k].text for k, _, _ in rows]
    assert list(table.frame["§"]) == ["§3.3", "§3.5", "§3.4.1"]


def test_claims_table_empty_and_unknown_key():
    assert len(claims_table([])) == 0
    with pytest.raises(KeyError):
        claims_table([("no.such.claim", "x", True)])


def test_claims_table_rejects_a_status_other_than_true_false_none():
    with pytest.raises(ValueError, match="True, False or None"):
        claims_table([("p.stable", "x", "yes")])


def test_lab_report_state_space_entries():
    sys = lab_report_state_space()

    def v(key):
        return get(key).value

    A = np.asarray(sys.A)
    expected = np.array(
        [
            [0, 1, 0, 0],
            [-61.8768, -0.3136, 222.1301, 26.9333],
            [0, 0, 0, 1],
            [0, 0, -272.0799, -38.9897],
        ]
    )
    np.testing.assert_array_equal(A, expected)
    np.testing.assert_array_equal(np.asarray(sys.B).ravel(), [0, -222.1488, 0, 240.9646])
    np.testing.assert_array_equal(np.asarray(sys.C), [[1, 0, 0, 0]])
    np.testing.assert_array_equal(np.asarray(sys.D), [[0]])
    assert A[1, 0] == v("ss.A21")
    assert sys.state_labels == ["theta", "theta_dot", "phi", "phi_dot"]


def test_lab_report_state_space_poles_and_transfer_function():
    sys = lab_report_state_space()
    # Block triangular: the pendulum's and the servo's second-order factors.
    expected = np.concatenate([np.roots([1, 0.3136, 61.8768]), np.roots([1, 38.9897, 272.0799])])
    np.testing.assert_allclose(
        np.sort_complex(np.linalg.eigvals(np.asarray(sys.A))),
        np.sort_complex(expected),
        rtol=1e-10,
    )
    # The servo poles are real and distinct (about -9.1 and -29.9 rad/s), not a double pole.
    servo = np.sort(np.roots([1, 38.9897, 272.0799]).real)
    assert servo[0] == pytest.approx(-29.9, abs=0.1) and servo[1] == pytest.approx(-9.1, abs=0.1)
    # C (sI - A)^-1 B by hand: [B2 (s^2 + beta s + alpha) + B4 (A24 s + A23)] / (pendulum * servo).
    B2, B4, A23, A24, alpha, beta = -222.1488, 240.9646, 222.1301, 26.9333, 272.0799, 38.9897
    num = [B2, B2 * beta + B4 * A24, B2 * alpha + B4 * A23]
    den = np.polymul([1, 0.3136, 61.8768], [1, beta, alpha])
    for w in (0.3, 7.9, 40.0):
        s = 1j * w
        by_hand = np.polyval(num, s) / np.polyval(den, s)
        assert complex(sys(s)) == pytest.approx(by_hand, rel=1e-9)


def test_comparison_table_writes_the_method_in_the_quantity_cell():
    table = comparison_table(
        [("servo.pole", -14.6789, None, "critically damped fit"), ("servo.gain", 240.9646)]
    )
    quantities = list(table.frame["quantity"])
    assert quantities[0].endswith("(critically damped fit)")
    assert "(" not in quantities[1]
    assert "method" not in table.columns  # seven columns: the table fits the page


def test_pretty_formulas_use_unicode():
    from pendulab.published.tables import pretty

    assert pretty("sqrt(alpha - beta^2/4)") == "√(α − β²/4)"
    assert pretty("p = -4 / t_s") == "p = −4 / tₛ"
    assert pretty("tfest poles") == "tfest poles"  # words are left alone
    # Subscripts Unicode has; MyST math for those it lacks; gains and Ts as they are typed.
    assert pretty("S_u, k_i r, |kp|, ki, Ts/2, omega_n^2") == "Sᵤ, kᵢ r, |kₚ|, kᵢ, Tₛ/2, ωₙ²"
    assert pretty("kd = -0.01 and -p_c") == "$k_d$ = −0.01 and −$p_c$"
    assert pretty("theta and phi, pi/6") == "θ and φ, π/6"
    # Identifiers and inline math are left alone.
    assert pretty("plant_step_plus_pi_6") == "plant_step_plus_pi_6"
    assert pretty("$-\\alpha/2$ and -alpha/2") == "$-\\alpha/2$ and −α/2"


def test_published_texts_are_not_ascii_maths():
    """Descriptions, claims, formulas and findings use Unicode or MyST math, not ASCII maths."""
    from pendulab.published.tables import pretty

    ascii_maths = re.compile(
        r"\[\d,\]|\^\d|\b(alpha|beta|gamma|theta|tau|kp|ki|kd|sqrt|Ts)\b|\bc[12]\b"
    )
    texts = [v.description for v in VALUES.values()] + [c.text for c in CLAIMS.values()]
    texts += [t for c in consistency_checks() for t in (c.how, c.finding)]
    for text in texts:
        outside_math = re.sub(r"\$[^$]*\$", "", text)
        assert not ascii_maths.search(outside_math), text
        assert text.count("$") % 2 == 0, text
    # No quantity repeats its symbol: the state-space entries are named once, as formulas.
    quantity = consistency_table().frame["quantity"]
    assert "pendulum stiffness $A_{21} = -g/l$" in set(quantity)
    assert pretty("roots of $z^2 + a z + b$") == "roots of $z^2 + a z + b$"


def test_units_of_the_numerators_are_those_of_gamma():
    # K is dimensionless, so K gamma has the unit of gamma (1/s^2), as have B2 and B4.
    for key in ("plant.numerator", "ss.B2", "ss.B4", "control.ghat_numerator"):
        assert get(key).unit == get("servo.gain").unit == "1/s²", key
    for key, unit in {
        "ss.A21": "1/s²",
        "ss.A22": "1/s",
        "ss.A23": "1/s²",
        "ss.A24": "1/s",
    }.items():
        assert get(key).unit == unit
    assert get("control.kd").unit == "s" and get("control.ki").unit == "1/s"


def test_value_is_the_number_of_the_entry():
    from pendulab import published

    assert published.value("control.kp") == published.get("control.kp").value == -0.4
    with pytest.raises(KeyError, match="no published value 'nope'"):
        published.value("nope")


def test_e_notation_counts_its_exponent_and_prints_in_powers_of_ten():
    # MATLAB prints 2.3e-06: one decimal of the mantissa, seven of the number.
    from pendulab.published.tables import _published, _reproduced

    entry = PublishedValue("x", 2.3e-06, "", THESIS, "§2.8", "coefficient", printed="2.3e-06")
    assert entry.decimals == 7
    assert _published(entry) == "2.3×10⁻⁶"
    # Ours gets one more digit of the mantissa, in the same notation.
    assert _reproduced(2.29997e-06, entry) == "2.30×10⁻⁶"


def test_consistency_table_of_the_thesis():
    table = published.consistency_table(document=THESIS)
    modules = (
        published.thesis_model,
        published.thesis_pid,
        published.thesis_calculus,
        published.thesis_systems,
        published.thesis_fopid,
    )
    assert len(table.frame) == sum(len(m.consistency_checks()) for m in modules)
    with pytest.raises(ValueError, match="unknown document"):
        published.consistency_table(document="novel")


def test_a_printed_negative_number_gets_a_unicode_minus():
    from pendulab.published.tables import _published

    entry = PublishedValue("x", -1.026e-4, "", THESIS, "§2.8", "coefficient", printed="-0.0001026")
    assert _published(entry) == "−0.0001026"
