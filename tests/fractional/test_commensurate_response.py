"""Exact Mittag-Leffler time responses against closed forms and independent inversions."""

from __future__ import annotations

import control as ct
import mpmath
import numpy as np
import pytest
from scipy.special import erfcx

from pendulab.fractional.commensurate_response import commensurate_impulse, commensurate_step
from pendulab.fractional.transfer_function import FractionalTF


def test_relaxation_is_erfcx_at_the_issue_target():
    # D^0.5 y = -y, y(0) = 1 → y = E_0.5(-t^0.5) = erfcx(√t) = 1 - step of 1/(s^0.5 + 1)
    T = np.linspace(0, 1, 100_001)
    response = FractionalTF([(1, 0)], [(1, 0.5), (1, 0)]).step_response(T)
    assert isinstance(response, ct.TimeResponseData)
    # measured 7.8e-16 (issue target 1e-6); 14 ms for 1e5 points
    np.testing.assert_allclose(1 - response.outputs, erfcx(np.sqrt(T)), rtol=0, atol=3e-15)


@pytest.mark.parametrize("alpha", [0.3, 0.5, 0.8, 1.0, 1.5])
def test_relaxation_orders_against_talbot_inversion(alpha):
    system = FractionalTF([(1, 0)], [(1, alpha), (1, 0)])
    T = np.linspace(0, 4, 9)
    y = system.step_response(T).outputs
    exact = [0.0] + [
        float(mpmath.invertlaplace(lambda s: 1 / (s * (s**alpha + 1)), t, method="talbot"))
        for t in T[1:]
    ]
    # measured <= 2.1e-15 (mpmath Talbot at 15 digits is the independent route)
    np.testing.assert_allclose(y, exact, rtol=0, atol=7e-15)


def test_integer_orders_match_python_control():
    T = np.linspace(0, 8, 801)
    system = FractionalTF.parse("(s + 3)/(s^2 + 3 s + 2)")
    lti = ct.tf([1, 3], [1, 3, 2])
    # measured 1.8e-14 (step) and 2.8e-14 (impulse)
    np.testing.assert_allclose(
        system.step_response(T).outputs, ct.step_response(lti, T).outputs, atol=6e-14
    )
    np.testing.assert_allclose(
        system.impulse_response(T).outputs, ct.impulse_response(lti, T).outputs, atol=9e-14
    )


@pytest.mark.parametrize(
    "text", ["1/(s - 0.5 s^0.5 + 1)", "1/(0.8 s^2.2 + 0.5 s^0.9 + 1)", "(s^0.5 + 2)/(s^1.5 + 1)"]
)
def test_against_talbot_inversion(text):
    system = FractionalTF.parse(text)
    times = np.array([0.5, 1.0, 2.0, 5.0])
    T = np.linspace(0, 5, 11)
    y = system.step_response(T).outputs[[1, 2, 4, 10]]

    def transform(s):
        num = sum(c * s**o for c, o in system.num)
        den = sum(c * s**o for c, o in system.den)
        return num / (s * den)

    exact = [float(mpmath.invertlaplace(transform, t, method="talbot")) for t in times]
    # measured 8.9e-16, 2.6e-14 (q = 0.1, 22 roots in λ), 7.1e-15
    np.testing.assert_allclose(y, exact, rtol=0, atol=8e-14)


def test_unstable_grows_and_stable_settles():
    T = np.linspace(0, 30, 301)
    unstable = FractionalTF.parse("1/(s^2.2 + 1)").step_response(T).outputs
    stable = FractionalTF.parse("1/(s^1.8 + 1)").step_response(T).outputs
    # measured: max |y| over t in [20, 30] is 54.5 (growing) and 1.024 (settling to 1)
    assert np.max(np.abs(unstable[200:])) > 20
    assert abs(stable[-1] - 1) < 0.01 and np.max(np.abs(stable[200:])) < 1.1


def test_impulse_start_values():
    t = np.array([0.0, 1.0])
    assert commensurate_impulse([1], [1, 1], 0.5, t)[0] == np.inf  # t^-0.5 singularity
    assert commensurate_impulse([2], [1, 1], 1.0, t)[0] == 2.0  # 2 e^{-t}
    assert commensurate_impulse([1], [1, 1], 1.5, t)[0] == 0.0


def test_bad_input():
    for call in (
        lambda: commensurate_step([1], [1, 2, 1], 0.5, [0, 1]),  # repeated root λ = -1
        lambda: commensurate_step([1, 0, 0], [1, 1], 0.5, [0, 1]),  # improper
        lambda: commensurate_step([1], [1, 1], 0.5, [-1, 0]),
        lambda: commensurate_impulse([1, 0], [1, 1], 0.5, [0, 1]),  # δ term
        lambda: FractionalTF.parse("1/(s^0.5 + 1)").step_response([0, 1, 3]),  # not uniform
        lambda: FractionalTF.parse("1/(s^0.5 + 1)").step_response([1, 2, 3]),  # not from 0
    ):
        with pytest.raises(ValueError) as info:
            call()
        assert "\n" not in str(info.value)
