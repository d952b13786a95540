"""Transfer functions in the report's notation (:mod:`pendulab.servo_pendulum.report_notation`).

The report prints the pendulum's transfer function of §2.2 as
``\\frac{1/(ml^2)}{s^2 + \\frac{b}{ml^2}s + \\frac{g}{l}}``: the published form. The writer is
also checked on the sympy derivation itself and on expressions it must refuse.
"""

from __future__ import annotations

import pytest
import sympy as sp

from pendulab.servo_pendulum.derivation import pendulum_linearization
from pendulab.servo_pendulum.report_notation import monic_fraction_latex, ratio_latex

m, l, b, g, s, k = sp.symbols("m l b g s k", positive=True)
REPORT = r"\frac{1/(m l^{2})}{s^{2} + \frac{b}{m l^{2}}\, s + \frac{g}{l}}"


def test_the_derived_pendulum_is_written_as_the_report_prints_it():
    expression = pendulum_linearization()["transfer_function"].rhs
    variable = next(x for x in expression.free_symbols if x.name == "s")
    assert monic_fraction_latex(expression, variable) == REPORT


def test_the_leading_coefficient_is_divided_out_whatever_the_form():
    # The same function, written three ways, is written one way.
    forms = [
        1 / (m * l**2 * s**2 + b * s + m * g * l),
        (1 / (m * l**2)) / (s**2 + b / (m * l**2) * s + g / l),
        2 / (2 * m * l**2 * s**2 + 2 * b * s + 2 * m * g * l),
    ]
    assert {monic_fraction_latex(f, s) for f in forms} == {REPORT}


def test_a_gain_and_missing_powers():
    assert monic_fraction_latex(k / (s**2 + g / l), s) == r"\frac{k}{s^{2} + \frac{g}{l}}"
    assert monic_fraction_latex(k / (m * s**2 + b * s), s) == (
        r"\frac{k/(m)}{s^{2} + \frac{b}{m}\, s}"
    )


def test_ratio_latex_puts_symbols_before_powers():
    assert ratio_latex(b / (m * l**2)) == r"\frac{b}{m l^{2}}"
    assert ratio_latex(b / (m * l**2), inline=True) == "b/(m l^{2})"
    assert ratio_latex(g * l) == "g l"


@pytest.mark.parametrize("expression", [s / (s**2 + 1), k / m, s**2 + 1])
def test_what_is_not_a_gain_over_a_polynomial_is_refused(expression):
    with pytest.raises(ValueError, match="gain over a polynomial"):
        monic_fraction_latex(expression, s)
