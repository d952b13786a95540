"""Observed orders of the package's operators on t^p, and the fit itself."""

from __future__ import annotations

import numpy as np
import pytest

from pendulab.fractional import caputo, fractional_integral, grunwald_letnikov
from pendulab.fractional.convergence import discretization_errors, observed_order
from pendulab.fractional.power_functions import PowerSum

STEPS = np.array([0.1, 0.05, 0.02, 0.01, 0.005])


def test_observed_order_of_exact_powers():
    steps = np.logspace(-3, -1, 7)
    assert observed_order(steps, 3.0 * steps**1.5) == pytest.approx(1.5, abs=1e-12)
    assert observed_order(steps, -2.0 * steps) == pytest.approx(1.0, abs=1e-12)  # signs ignored


def test_orders_of_the_operators_on_a_square():
    f = PowerSum.monomial(2.0)
    gl = discretization_errors(grunwald_letnikov, f, 1.0, STEPS, order=0.5)
    exact_integral = f.differintegral(-0.5)(1.0)
    trapezoid = discretization_errors(
        fractional_integral, f, 1.0, STEPS, order=0.5, exact=exact_integral
    )
    l1 = discretization_errors(caputo, f, 1.0, STEPS, order=0.5, exact=f.caputo(0.5)(1.0))
    # measured 0.997 (GL, first order), 1.983 (product trapezoid, second), 1.483 (L1, 2 − α)
    assert observed_order(STEPS, gl) == pytest.approx(1.0, abs=0.02)
    assert observed_order(STEPS, trapezoid) == pytest.approx(2.0, abs=0.05)
    assert observed_order(STEPS, l1) == pytest.approx(1.5, abs=0.05)
    # GL's error is h times a constant: measured −0.5583 at h = 0.1, −0.2820 at 0.005 (h = 1)
    np.testing.assert_allclose(gl / STEPS, gl[-1] / STEPS[-1], rtol=0.02)


def test_bad_input():
    with pytest.raises(ValueError, match="not a multiple"):
        discretization_errors(grunwald_letnikov, PowerSum.monomial(1.0), 1.0, [0.3], order=0.5)
    with pytest.raises(ValueError, match="nonzero"):
        observed_order([0.1, 0.2], [0.0, 1.0])
    with pytest.raises(ValueError, match=">= 2"):
        observed_order([0.1], [1.0])
