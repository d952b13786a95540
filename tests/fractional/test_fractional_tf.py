"""FractionalTF: parsing, exact frequency response, algebra, display."""

from __future__ import annotations

import control as ct
import numpy as np
import pytest

from pendulab.fractional.transfer_function import FractionalTF

OMEGA = np.logspace(-3, 3, 61)  # rad/s


def test_parse_equals_constructed_and_round_trips():
    built = FractionalTF([(1.0, 0.0)], [(0.8, 2.2), (0.5, 0.9), (1.0, 0.0)])
    parsed = FractionalTF.parse("1/(0.8 s^2.2 + 0.5 s^0.9 + 1)")
    assert parsed == built
    assert FractionalTF.parse(str(built)) == built
    other = FractionalTF.parse("(2*s^0.3 - s + 1e-2)/(s^1.5 - 0.25 s^0.5)")
    assert other.num == ((-1.0, 1.0), (2.0, 0.3), (0.01, 0.0))
    assert FractionalTF.parse(str(other)) == other


def test_frequency_response_principal_branch():
    response = FractionalTF.parse("1/(s^0.5 + 1)").frequency_response(OMEGA)
    assert isinstance(response, ct.FrequencyResponseData)
    expected = 1 / ((1j * OMEGA) ** 0.5 + 1)  # numpy's principal branch
    # measured 2.2e-16
    np.testing.assert_allclose(response.frdata[0, 0], expected, rtol=0, atol=1e-14)


def test_call_matches_frequency_response_and_integer_tf():
    system = FractionalTF.parse("(s + 2)/(s^2 + 3 s + 1)")
    lti = ct.tf([1, 2], [1, 3, 1])
    # measured 0 (same arithmetic for integer orders); 1e-15 allows reordering
    np.testing.assert_allclose(system(1j * OMEGA), lti(1j * OMEGA), rtol=1e-15)
    s = np.array([0.3 + 2j, -1 + 0.5j, 4.0])
    np.testing.assert_allclose(system(s), lti(s), rtol=1e-15)


def test_feedback_is_g_over_one_plus_g():
    g = FractionalTF.parse("(0.3 s^0.4 + 1)/(0.8 s^2.2 + 0.5 s^0.9 + 1)")
    h = g(1j * OMEGA)
    # measured 4.3e-16 relative
    np.testing.assert_allclose(g.feedback()(1j * OMEGA), h / (1 + h), rtol=1.5e-15)
    k = FractionalTF.parse("2/(s^0.5 + 3)")
    kk = k(1j * OMEGA)
    # measured 1.3e-15 relative
    np.testing.assert_allclose(g.feedback(k, sign=1)(1j * OMEGA), h / (1 - h * kk), rtol=4e-15)


def test_algebra_pointwise():
    a = FractionalTF.parse("1/(s^0.5 + 1)")
    b = FractionalTF.parse("(s^0.7 + 2)/(s^1.3 + 0.4)")
    ha, hb = a(1j * OMEGA), b(1j * OMEGA)
    for combined, expected in [
        (a + b, ha + hb),
        (a * b, ha * hb),
        (a - b, ha - hb),
        (a / b, ha / hb),
        (3 * a, 3 * ha),
        (a + 2, ha + 2),
        (1 - a, 1 - ha),
    ]:
        # measured <= 4.3e-15 relative (1 - a)
        np.testing.assert_allclose(combined(1j * OMEGA), expected, rtol=1.5e-14)


def test_products_with_python_control():
    a = FractionalTF.parse("1/(s^0.5 + 1)")
    lti = ct.tf([1, 2], [1, 3])
    for product in (lti * a, a * lti, a * ct.ss(lti)):
        assert isinstance(product, FractionalTF)
        np.testing.assert_allclose(
            product(1j * OMEGA), lti(1j * OMEGA) * a(1j * OMEGA), rtol=2e-15
        )  # measured 5.9e-16
    frd = ct.frd(lti, OMEGA)
    product = a * frd
    assert isinstance(product, ct.FrequencyResponseData)
    # measured 5.0e-16
    np.testing.assert_allclose(product.frdata[0, 0], lti(1j * OMEGA) * a(1j * OMEGA), rtol=2e-15)
    with pytest.raises(ValueError, match="continuous"):
        a * ct.tf([1], [1, 0.5], 0.1)


def test_commensurate_order():
    assert FractionalTF.parse("1/(0.8 s^2.2 + 0.5 s^0.9 + 1)").commensurate_order() == 0.1
    assert FractionalTF.parse("1/(s^1.5 + s^0.75 + 1)").commensurate_order() == 0.75
    assert FractionalTF.parse("s/(s^2 + 1)").commensurate_order() == 1.0
    assert FractionalTF.parse("3").commensurate_order() == 1.0
    assert FractionalTF([(1, 0)], [(1, 1 / 3), (1, 0)]).commensurate_order() == pytest.approx(
        1 / 3, rel=1e-15
    )
    # 0.5 + 1e-7 is not rational within 1e-9 with denominators <= 1000
    assert FractionalTF([(1, 0)], [(1, 0.5 + 1e-7), (1, 0)]).commensurate_order() is None
    assert FractionalTF([(1, 0)], [(1, 0.5 + 1e-7), (1, 0)]).commensurate_order(1e-6) == 0.5


def test_display():
    system = FractionalTF.parse("1/(0.8 s^2.2 - 0.5 s^0.9 + 1)")
    assert repr(system) == "FractionalTF: 1/(0.8 s^2.2 - 0.5 s^0.9 + 1)"
    assert system._repr_latex_() == r"$\frac{1}{0.8 s^{2.2} - 0.5 s^{0.9} + 1}$"


@pytest.mark.parametrize(
    ("text", "token"),
    [
        ("1/(s^+1)", "'+'"),
        ("1/(s^0.5 + 1", "end of input"),
        ("1/(x + 1)", "'x'"),
        ("s + 1/s", "'s'"),
        ("1/(s^0.5 1)", "'1'"),
        ("1//s", "'/'"),
        ("1/(s^0.5 + 1))", "')'"),
        ("", "non-empty"),
    ],
)
def test_bad_parse_is_one_line_value_error(text, token):
    with pytest.raises(ValueError) as info:
        FractionalTF.parse(text)
    message = str(info.value)
    assert "\n" not in message and token in message


@pytest.mark.parametrize(
    ("num", "den"),
    [
        ([(1, 0)], []),
        ([(1, 0)], [(0.0, 1.0)]),
        ([(1, 0)], [(1, -0.5)]),
        ([(1, 0)], [(float("nan"), 1.0)]),
        ([(1, 0)], [1.0]),
    ],
)
def test_bad_terms(num, den):
    with pytest.raises(ValueError) as info:
        FractionalTF(num, den)
    assert "\n" not in str(info.value)


def test_to_oustaloup_state_space_is_the_same_approximation():
    g = FractionalTF.parse("(0.3 s^0.4 + 1)/(0.8 s^2.2 + 0.5 s^0.9 + 1)")
    for refined, measured in [(False, 2.3e-13), (True, 5.3e-12)]:
        ss = g.to_oustaloup(1e-3, 1e3, 5, refined, form="ss")
        tf = g.to_oustaloup(1e-3, 1e3, 5, refined)
        assert isinstance(ss, ct.StateSpace) and isinstance(tf, ct.TransferFunction)
        assert ss.nstates == len(tf.den[0][0]) - 1  # same degree, no polynomial expanded
        # the polynomials' frequency response is accurate on this band; measured as listed
        ratio = ss(1j * OMEGA) / tf(1j * OMEGA)
        assert np.max(np.abs(ratio - 1)) < 3 * measured
    with pytest.raises(ValueError, match="form"):
        g.to_oustaloup(1e-3, 1e3, 5, form="zpk")
