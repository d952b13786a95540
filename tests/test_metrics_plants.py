"""Figures of merit (:mod:`pendulab.metrics`), the nonlinear pendulum helpers of
:mod:`pendulab.plants`, and the published claims and state space of :mod:`pendulab.published`.

Every expected number is computed by hand, from a closed form, or by an
independent numerical method (``solve_ivp``, sympy).
"""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from pendulab.plants import pendulum_linearization, pendulum_period_ratio, pendulum_tf
from scipy.integrate import solve_ivp

from pendulab.metrics import best_scale, fit_percent, percent_error, rms
from pendulab.published import CLAIMS, claims_table, get, lab_report_state_space


# =========================================================================== metrics
def test_rms_hand_values():
    assert rms([3.0, 4.0]) == pytest.approx(np.sqrt((9 + 16) / 2), rel=1e-15)
    assert rms([-2.0, -2.0, -2.0]) == pytest.approx(2.0, rel=1e-15)
    assert rms(np.zeros(5)) == 0.0
    # A sine over whole periods has rms 1/sqrt(2).
    t = np.arange(1000) / 1000
    assert rms(np.sin(2 * np.pi * 3 * t)) == pytest.approx(1 / np.sqrt(2), rel=1e-12)


def test_rms_accepts_lists_and_returns_float():
    value = rms([1, 1])
    assert isinstance(value, float) and value == 1.0


def test_percent_error_extremes_and_hand_value():
    y = np.array([3.0, 4.0])
    assert percent_error(y, y) == 0.0
    assert percent_error(y, np.zeros(2)) == pytest.approx(100.0, rel=1e-15)
    # error = [0, 4], ||y|| = 5 -> 80 %.
    assert percent_error(y, [3.0, 0.0]) == pytest.approx(80.0, rel=1e-15)
    # Twice the signal is as wrong as none of it.
    assert percent_error(y, 2 * y) == pytest.approx(100.0, rel=1e-15)


def test_percent_error_is_relative_to_the_measurement_not_the_model():
    y = np.array([1.0, 0.0])
    model = np.array([0.0, 0.0])
    assert percent_error(y, model) == pytest.approx(100.0)
    # Swapping the roles changes the normalisation: the model is identically zero.
    with pytest.raises(ValueError, match="zero"):
        percent_error(model, y)


def test_percent_error_rejects_a_zero_measurement():
    with pytest.raises(ValueError, match="identically zero"):
        percent_error(np.zeros(4), np.ones(4))


def test_fit_percent_hand_values():
    y = np.array([1.0, 2.0, 3.0])
    assert fit_percent(y, y) == pytest.approx(100.0, rel=1e-15)
    # The mean is the zero-fit baseline.
    assert fit_percent(y, np.full(3, y.mean())) == pytest.approx(0.0, abs=1e-12)
    # ||e|| = 1, ||y - mean|| = sqrt(2).
    assert fit_percent(y, [1.0, 2.0, 4.0]) == pytest.approx(100 * (1 - 1 / np.sqrt(2)), rel=1e-13)
    # Worse than the mean is negative: y - model = 2 (y - mean) gives -100 %.
    assert fit_percent(y, y - 2 * (y - y.mean())) == pytest.approx(-100.0, rel=1e-13)


def test_fit_percent_of_a_constant_measurement_is_an_error_not_a_number():
    # ||y - mean(y)|| = 0: the fit is undefined. It must not come back as a silent inf or nan.
    # (percent_error raises ValueError here; fit_percent lets a ZeroDivisionError out.)
    with pytest.raises((ValueError, ZeroDivisionError)):
        fit_percent(np.full(4, 2.0), np.ones(4))


def test_best_scale_recovers_the_scale_exactly():
    rng = np.random.default_rng(1)
    y1 = rng.normal(size=200)
    for c in (-3.25, 0.0, 1e-3, 7.0):
        assert best_scale(c * y1, y1) == pytest.approx(c, rel=1e-12, abs=1e-15)


def test_best_scale_ignores_the_orthogonal_part():
    y1 = np.array([1.0, 1.0, 0.0])
    orthogonal = np.array([1.0, -1.0, 5.0])
    assert best_scale(2.5 * y1 + orthogonal, y1) == pytest.approx(2.5, rel=1e-15)
    # Hand value: <[1, 2, 3], [1, 1, 0]> / 2 = 1.5.
    assert best_scale([1.0, 2.0, 3.0], y1) == pytest.approx(1.5, rel=1e-15)


def test_best_scale_rejects_a_zero_unit_response():
    with pytest.raises(ValueError, match="identically zero"):
        best_scale(np.ones(3), np.zeros(3))


# =========================================================================== pendulum period
def test_period_ratio_is_one_at_zero_amplitude():
    assert pendulum_period_ratio(0.0) == pytest.approx(1.0, abs=1e-15)


@pytest.mark.parametrize("amplitude", [0.01, 0.05, 0.1, 0.2])
def test_period_ratio_small_amplitude_series(amplitude):
    # T/T0 = 1 + a^2/16 + 11 a^4/3072 + O(a^6); the a^6 coefficient is 173/737280.
    series = 1 + amplitude**2 / 16 + 11 * amplitude**4 / 3072
    assert pendulum_period_ratio(amplitude) == pytest.approx(
        series, abs=amplitude**6 * 173 / 737280 * 1.5 + 1e-15
    )
    # The error is really O(a^6): the a^4 term matters at this accuracy.
    assert (
        abs(pendulum_period_ratio(amplitude) - (1 + amplitude**2 / 16))
        > 0.5 * 11 * amplitude**4 / 3072
    )


def _integrated_period_ratio(amplitude: float) -> float:
    """Period of theta'' = -sin(theta) from (amplitude, 0), by integration, over 2 pi."""

    def turn(_t, x):
        return x[1]

    turn.direction = 1.0  # theta_dot goes back up through zero at the far extreme: half a period
    turn.terminal = True
    solution = solve_ivp(
        lambda _t, x: [x[1], -np.sin(x[0])],
        (0.0, 100.0),
        [amplitude, 0.0],
        events=turn,
        rtol=1e-12,
        atol=1e-13,
        method="DOP853",
    )
    half = solution.t_events[0][0]
    return 2 * half / (2 * np.pi)


@pytest.mark.parametrize("amplitude", [0.3, 1.0, np.pi / 2, 2.5, 3.0])
def test_period_ratio_matches_integrated_pendulum(amplitude):
    assert pendulum_period_ratio(amplitude) == pytest.approx(
        _integrated_period_ratio(amplitude), rel=1e-8
    )


def test_period_ratio_known_value_and_symmetry():
    # 90 degrees: 2 K(1/2) / pi with K(1/2) = 1.8540746773013719.
    assert pendulum_period_ratio(np.pi / 2) == pytest.approx(
        2 * 1.8540746773013719 / np.pi, rel=1e-14
    )
    assert pendulum_period_ratio(-0.7) == pytest.approx(pendulum_period_ratio(0.7), rel=1e-15)
    amplitudes = np.linspace(0.0, 3.0, 31)
    ratios = [pendulum_period_ratio(a) for a in amplitudes]
    assert np.all(np.diff(ratios) > 0)


# =========================================================================== sympy linearization
@pytest.fixture(scope="module")
def linearization():
    return pendulum_linearization()


def _symbols():
    t, s = sp.symbols("t s")
    m, l, g, b = sp.symbols("m l g b", positive=True)
    theta = sp.Function("theta")(t)
    tau = sp.Function("tau")(t)
    return t, s, m, l, g, b, theta, tau


def test_linearization_keys(linearization):
    assert set(linearization) == {
        "nonlinear",
        "linear",
        "A",
        "B",
        "state_equation",
        "transfer_function",
    }


def test_nonlinear_equation_is_newtons_law(linearization):
    t, s, m, l, g, b, theta, tau = _symbols()
    eq = linearization["nonlinear"]
    expected = m * l**2 * theta.diff(t, 2) + b * theta.diff(t) + m * g * l * sp.sin(theta) - tau
    assert sp.simplify(eq.lhs - eq.rhs - expected) == 0


def test_linear_equation_replaces_sine_by_its_argument(linearization):
    t, s, m, l, g, b, theta, tau = _symbols()
    nonlinear, linear = linearization["nonlinear"], linearization["linear"]
    assert (
        sp.simplify(
            (linear.lhs - linear.rhs) - (nonlinear.lhs - nonlinear.rhs).subs(sp.sin(theta), theta)
        )
        == 0
    )
    assert not linear.has(sp.sin)


def test_state_matrices(linearization):
    t, s, m, l, g, b, theta, tau = _symbols()
    A, B = linearization["A"], linearization["B"]
    assert sp.simplify(A - sp.Matrix([[0, 1], [-g / l, -b / (m * l**2)]])) == sp.zeros(2, 2)
    assert sp.simplify(B - sp.Matrix([[0], [1 / (m * l**2)]])) == sp.zeros(2, 1)


def test_state_equation_is_x_dot_equals_A_x_plus_B_tau(linearization):
    t, s, m, l, g, b, theta, tau = _symbols()
    eq = linearization["state_equation"]
    x = sp.Matrix([theta, theta.diff(t)])
    assert sp.simplify(eq.lhs.doit() - x.diff(t)) == sp.zeros(2, 1)
    rhs = sp.Matrix(eq.rhs.doit())
    expected = sp.Matrix(
        [theta.diff(t), (tau - b * theta.diff(t) - m * g * l * theta) / (m * l**2)]
    )
    assert sp.simplify(rhs - expected) == sp.zeros(2, 1)


def test_transfer_function(linearization):
    t, s, m, l, g, b, theta, tau = _symbols()
    transfer = linearization["transfer_function"].rhs.doit()
    assert sp.simplify(transfer - 1 / (m * l**2 * s**2 + b * s + m * g * l)) == 0
    # The same as C (sI - A)^-1 B of the state matrices.
    A, B = linearization["A"], linearization["B"]
    from_ss = (sp.Matrix([[1, 0]]) * (s * sp.eye(2) - A).inv() * B)[0, 0]
    assert sp.simplify(transfer - from_ss) == 0


def test_transfer_function_with_numbers_matches_pendulum_tf(linearization):
    t, s, m, l, g, b, theta, tau = _symbols()
    values = {m: 0.2, l: 0.15, g: 9.81, b: 0.003}
    wn = np.sqrt(9.81 / 0.15)
    zeta = 0.003 / (2 * 0.2 * 0.15**2 * wn)
    model = pendulum_tf(wn, zeta, gain=1 / (0.2 * 0.15**2))
    transfer = sp.lambdify(s, linearization["transfer_function"].rhs.doit().subs(values))
    for w in (0.5, wn, 30.0):
        assert complex(transfer(1j * w)) == pytest.approx(complex(model(1j * w)), rel=1e-12)


# =========================================================================== published
def test_claims_table_statuses():
    rows = [
        ("p.stable", "poles", True),
        ("pd.formula", "algebra", False),
        ("pi.u_ramps", "sim", None),
    ]
    table = claims_table(rows)
    assert list(table.columns) == ["claim", "section", "our evidence", "status"]
    assert list(table["status"]) == ["reproduced", "does not hold", "partly"]
    assert list(table["our evidence"]) == ["poles", "algebra", "sim"]
    assert list(table["claim"]) == [CLAIMS[k].text for k, _, _ in rows]
    assert list(table["section"]) == ["§3.3", "§3.5", "§3.4.1"]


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


def test_comparison_table_method_column_is_blank_where_a_row_gives_none():
    from pendulab.published import comparison_table

    table = comparison_table(
        [("servo.pole", -14.6789, None, "critically damped fit"), ("servo.gain", 240.9646)]
    )
    assert list(table["method"]) == ["critically damped fit", ""]
    assert list(table["status"]) == ["reproduced", "reproduced"]
    # Without any method the column is absent.
    assert "method" not in comparison_table([("servo.gain", 240.9646)]).columns
