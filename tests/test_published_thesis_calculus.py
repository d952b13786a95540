"""The thesis' §4 and §6.1 (:mod:`pendulab.published.thesis_calculus`): values, checks, formulas.

Expected values are recomputed here by hand, with scipy, or with the
package's fractional operators; the thesis' printed formulas are set against
the correct ones, which they must differ from where the thesis is wrong.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import integrate
from scipy.special import gamma

from pendulab.fractional import grunwald_letnikov, oustaloup_zpk
from pendulab.fractional.control_actions import (
    derivative_action,
    integral_action,
    square_wave_error,
    trapezoid_error,
)
from pendulab.fractional.laplace_rules import caputo_transform, riemann_liouville_transform
from pendulab.fractional.power_functions import PowerSum
from pendulab.published import (
    CLAIMS,
    THESIS,
    VALUES,
    get,
    lab_report,
    thesis_calculus,
    thesis_model,
    thesis_pid,
    thesis_systems,
)


def checks(key):
    return [c for c in thesis_calculus.consistency_checks() if c.key == key]


def test_entries_are_well_formed_and_do_not_collide():
    keys = [entry.key for entry in thesis_calculus._ENTRIES]
    others = [lab_report, thesis_model, thesis_pid, thesis_systems]
    assert len(keys) == len(set(keys))
    assert not set(keys) & set().union(*(m.VALUES for m in others))
    assert not set(thesis_calculus.CLAIMS) & set().union(*(m.CLAIMS for m in others))
    for key, entry in thesis_calculus.VALUES.items():
        assert VALUES[key] is entry and entry.document == THESIS
        assert entry.section.startswith("§") and entry.description
        assert key.split(".")[0] in ("calculus", "oustaloup", "action")
    for key, claim in thesis_calculus.CLAIMS.items():
        assert CLAIMS[key] is claim and claim.section.startswith("§")
        assert key.split(".")[0] in ("calculus", "oustaloup", "action")


def test_the_worked_example_three_ways():
    printed = get("calculus.half_integral_x3").value
    assert printed == 32 / (35 * math.sqrt(math.pi))
    beta_form = gamma(4) / gamma(4.5)
    quadrature = integrate.quad(lambda u: u**3, 0, 1, weight="alg", wvar=(0, -0.5))[0]
    n = 4000
    gl = grunwald_letnikov((np.arange(n + 1) / n) ** 3, -0.5, 1 / n)[-1]
    assert beta_form == pytest.approx(printed, rel=1e-15)
    assert quadrature / gamma(0.5) == pytest.approx(printed, rel=1e-15)  # measured 2e-16
    assert gl == pytest.approx(printed, rel=1e-3)  # first order: measured 2.2e-4 relative
    (check,) = checks("calculus.half_integral_x3")
    assert check.consistent


def test_the_cauchy_weights_are_not_constants():
    l = np.arange(4)  # noqa: E741
    order3 = gamma(3 + l) / (gamma(l + 1) * gamma(3))
    order4 = gamma(4 + l) / (gamma(l + 1) * gamma(4))
    np.testing.assert_allclose(order3, (l + 1) * (l + 2) / 2)
    np.testing.assert_allclose(order4, (l + 1) * (l + 2) * (l + 3) / 6)
    for key in ("calculus.gl_ratio_order3", "calculus.gl_ratio_order4", "calculus.repeat_order"):
        (check,) = checks(key)
        assert not check.consistent, key
    assert checks("calculus.repeat_order")[0].recomputed == 4


def test_the_printed_grunwald_letnikov_integrals_diverge_or_vanish():
    one = np.ones_like
    exact = 2 / math.sqrt(math.pi)  # I^{1/2} 1 at x = 1
    for n in (100, 1000):
        h = 1 / n
        eq436 = thesis_calculus.printed_gl_integral(one, 0.5, 1.0, n, "4.3.6")
        eq437 = thesis_calculus.printed_gl_integral(one, 0.5, 1.0, n, "4.3.7")
        correct = grunwald_letnikov(np.ones(n + 1), -0.5, h)[-1]
        # eq. 4.3.6 is h^{−2α} = n times the correct sum, eq. 4.3.7 h times it
        assert eq436 == pytest.approx(correct * n, rel=1e-12)
        assert eq437 == pytest.approx(correct * h, rel=1e-12)
        assert correct == pytest.approx(exact, rel=2 / n)  # measured 0.375/n relative
    for key in ("calculus.eq436_h_power", "calculus.eq437_h_power"):
        (check,) = checks(key)
        assert not check.consistent and check.recomputed == 1.0


def test_the_printed_laplace_rules_are_not_the_transforms():
    s = np.array([0.5, 2.0, 1.0 + 1.0j])
    alpha = 1.5
    # RL: f = t^{α−1}/Γ(α) + t^{α−2}/Γ(α−1) has D^α f = 0
    f = PowerSum.terms([1.0, 1.0], 0.0, [alpha - 1, alpha - 2])
    assert f.differintegral(alpha).coefficients == ()
    np.testing.assert_allclose(riemann_liouville_transform(f, alpha, s), 0, atol=1e-14)
    initial = f.differintegral(alpha - math.ceil(alpha) - 1).value_at_zero()
    printed = thesis_calculus.printed_rl_transform(f.laplace(s), s, alpha, initial)
    assert np.min(np.abs(printed)) > 0.1  # measured 0.375 at s = 2
    # Caputo: f = 1 + t has ᶜD^α f = 0 for 1 < α < 2
    g = PowerSum.monomial(0) + PowerSum.monomial(1)
    np.testing.assert_allclose(caputo_transform(g, alpha, s), 0, atol=1e-14)
    printed = thesis_calculus.printed_caputo_transform(g.laplace(s), s, alpha, [1.0, 1.0])
    assert np.min(np.abs(printed)) > 0.1
    # the printed Caputo rule is right only where f^{(k)}(0) = 0
    h = PowerSum.monomial(2.5)
    np.testing.assert_allclose(
        thesis_calculus.printed_caputo_transform(h.laplace(s), s, alpha, [0.0, 0.0]),
        h.caputo(alpha).laplace(s),
        rtol=1e-13,
    )


@pytest.mark.parametrize("gamma_", [0.3, 0.5, -0.4])
@pytest.mark.parametrize("order", [1, 4])
def test_the_printed_oustaloup_filter_is_the_package_one(gamma_, order):
    printed = thesis_calculus.printed_oustaloup(gamma_, 1e-2, 1e2, order)
    zeros, poles, gain = oustaloup_zpk(gamma_, 1e-2, 1e2, order)
    np.testing.assert_allclose(np.sort(printed.zeros().real), np.sort(zeros), rtol=1e-9)
    np.testing.assert_allclose(np.sort(printed.poles().real), np.sort(poles), rtol=1e-9)
    w = np.logspace(-3, 3, 13)
    ours = gain * np.prod(
        [(1j * w - z) / (1j * w - p) for z, p in zip(zeros, poles, strict=True)], axis=0
    )
    # measured 8.9e-16 relative on the jω axis
    np.testing.assert_allclose(printed(1j * w), ours, rtol=3e-15)
    assert abs(printed.dcgain()) == pytest.approx(1e-2**gamma_, rel=1e-10)


def test_the_printed_square_wave_action_is_the_derivative():
    e = square_wave_error(1.0, 4)
    t = np.linspace(0.05, 4.95, 50)  # no sample on a switch
    printed = thesis_calculus.printed_square_wave_action(t, 1.0, 4, 0.4, gain=2.0)
    np.testing.assert_allclose(printed, derivative_action(e, 0.4, 2.0)(t), rtol=1e-13)
    assert np.max(np.abs(printed - integral_action(e, 0.4, 2.0)(t))) > 0.5
    (check,) = checks("action.square_exponent")
    assert check.consistent  # it follows from the thesis' own U(s)


def test_the_printed_trapezoid_action_departs_after_the_first_ramp():
    ramp = trapezoid_error(1.0)
    t = np.linspace(0.01, 3.99, 200)
    printed = thesis_calculus.printed_trapezoid_action(t, 1.0, 0.5)
    ours = derivative_action(ramp, 0.5)(t)
    first = t < 1.0
    np.testing.assert_allclose(printed[first], ours[first], rtol=1e-13)
    assert np.max(np.abs(printed[~first] - ours[~first])) > 0.5
    for key in ("action.trapezoid_delay_3", "action.trapezoid_delay_4"):
        (check,) = checks(key)
        assert not check.consistent
    # α = 0 must give the trapezoid back: the printed formula does not
    zero = thesis_calculus.printed_trapezoid_action(t, 1.0, 0.0)
    assert np.max(np.abs(zero - ramp(t))) > 1.0


def test_consistency_checks_filter_by_section():
    assert {c.published.section for c in thesis_calculus.consistency_checks("§6.1")} <= {
        "§6.1.1, eq. 6.1.2",
        "§6.1.3",
    }
    assert len(thesis_calculus.consistency_checks("§6.1")) == 3
