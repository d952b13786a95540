"""The valid range of Padé approximations (:mod:`pendulab.simulation.pade_validity`).

Checked against the closed-form phase of the first- and second-order approximations,
``(1 - x/2 [+ x²/12]) / (1 + x/2 [+ x²/12])`` at ``x = s tau``, solved here with brentq,
independently of python-control's ``pade`` and of the package's phase sums.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import brentq

from pendulab.simulation.pade_validity import pade_validity_table

TAU = 0.065


def _phase_error(x, order):
    """Exact phase -x minus the Padé phase, at x = omega tau (rad); both go to 0 at x = 0."""
    if order == 1:
        pade_phase = -2 * np.arctan(x / 2)
    else:
        pade_phase = -2 * np.arctan2(x / 2, 1 - x**2 / 12)
    return pade_phase + x


def _closed_form_validity(order, tolerance_deg):
    x = brentq(lambda x: _phase_error(x, order) - np.deg2rad(tolerance_deg), 1e-6, 20.0)
    return x / TAU


def test_table_against_the_closed_form():
    table = pade_validity_table(TAU, orders=(1, 2), tolerances_deg=(1, 5, 10))
    assert list(table.index) == ["order 1", "order 2"]
    assert list(table.columns) == [f"valid to {t}° (rad/s)" for t in (1, 5, 10)]
    for order in (1, 2):
        for t in (1, 5, 10):
            expected = _closed_form_validity(order, t)
            # Measured: 1.4e-11 relative; allowed 1e-9 (both sides stop brentq at ~1e-10 relative).
            assert table.loc[f"order {order}", f"valid to {t}° (rad/s)"] == pytest.approx(
                expected, rel=1e-9
            )


def test_validity_grows_with_order_and_tolerance():
    table = pade_validity_table(TAU).to_numpy()
    assert table.shape == (4, 3)
    assert np.all(np.diff(table, axis=0) > 0)  # a higher order is valid further
    assert np.all(np.diff(table, axis=1) > 0)  # a looser tolerance too


def test_validity_scales_as_one_over_the_delay():
    # The error depends on omega tau only: halving the delay doubles every frequency
    # (measured: 1.5e-14 relative; the root finder may stop anywhere within ~1e-10).
    np.testing.assert_allclose(
        pade_validity_table(TAU / 2).to_numpy(), 2 * pade_validity_table(TAU).to_numpy(), rtol=1e-9
    )


@pytest.mark.parametrize(
    "kwargs",
    [
        {"delay": 0.0},
        {"delay": -0.1},
        {"delay": TAU, "orders": (0,)},
        {"delay": TAU, "orders": (1.5,)},
        {"delay": TAU, "orders": ()},
        {"delay": TAU, "tolerances_deg": (0,)},
    ],
)
def test_bad_input_is_refused(kwargs):
    with pytest.raises(ValueError):
        pade_validity_table(**kwargs)
