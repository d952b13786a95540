"""Matignon's stability test: known verdicts, negative coefficients, q > 1."""

from __future__ import annotations

import numpy as np
import pytest

from pendulab.fractional.matignon import matignon_stable, pseudo_polynomial_roots
from pendulab.fractional.transfer_function import FractionalTF


def test_s18_stable_for_either_commensurate_order():
    # 1/(s^1.8 + 1): with q = 1.8, λ = -1 (|arg| = π > 0.9π); with q = 0.2, λ^9 = -1 whose
    # roots have smallest |arg| = π/9 > 0.1π. Both descriptions must give the same verdict.
    assert matignon_stable([1, 1], 1.8)
    assert matignon_stable([1] + [0] * 8 + [1], 0.2)
    assert FractionalTF.parse("1/(s^1.8 + 1)").is_stable()


def test_s22_unstable_for_either_commensurate_order():
    # 1/(s^2.2 + 1): q = 2.2 → |arg| = π < 1.1π; q = 0.2 → λ^11 = -1, smallest |arg| π/11 < 0.1π;
    # poles of the principal sheet s = e^{±iπ/2.2} have Re s = cos(π/2.2) > 0.
    assert not matignon_stable([1, 1], 2.2)
    assert not matignon_stable([1] + [0] * 10 + [1], 0.2)
    assert not FractionalTF.parse("1/(s^2.2 + 1)").is_stable()
    assert np.cos(np.pi / 2.2) > 0


def test_negative_coefficient_can_be_stable():
    # P(λ) = λ² - 0.5 λ + 1 has roots 0.25 ± 0.968i, |arg| = 1.318 rad: stable iff q < 0.839
    roots = pseudo_polynomial_roots([1, -0.5, 1])
    limit = float(np.min(np.abs(np.angle(roots)))) * 2 / np.pi
    assert limit == pytest.approx(0.8391, abs=1e-4)
    assert matignon_stable([1, -0.5, 1], 0.5)
    assert matignon_stable([1, -0.5, 1], 0.83)
    assert not matignon_stable([1, -0.5, 1], 0.85)
    system = FractionalTF.parse("1/(s - 0.5 s^0.5 + 1)")  # q = 0.5
    assert system.commensurate_order() == 0.5 and system.is_stable()
    # q = 1 is the integer case: s² - 0.5 s + 1 has roots with Re = +0.25 (numpy.roots)
    assert np.all(np.roots([1, -0.5, 1]).real > 0)
    assert not FractionalTF.parse("1/(s^2 - 0.5 s + 1)").is_stable()


def test_principal_sheet_poles_are_zeros_of_the_denominator():
    # independent route: for |arg λ| < qπ the root maps to s = λ^(1/q) on the principal sheet,
    # where the denominator evaluated by FractionalTF.__call__ (numpy branch) must vanish.
    for text in [
        "1/(s - 0.5 s^0.5 + 1)",
        "1/(0.8 s^2.2 + 0.5 s^0.9 + 1)",
        "1/(s^1.5 + 2 s^0.5 - 1)",
    ]:
        system = FractionalTF.parse(text)
        q = system.commensurate_order()
        den = FractionalTF(system.den, [(1.0, 0.0)])
        scale = sum(abs(c) for c, _ in system.den)
        found = 0
        for lam in pseudo_polynomial_roots(system.pseudo_polynomial()):
            if abs(np.angle(lam)) < q * np.pi:
                s = abs(lam) ** (1 / q) * np.exp(1j * np.angle(lam) / q)
                # measured <= 3.6e-15 relative
                assert abs(den(s)) < 1e-14 * scale * max(1.0, abs(s)) ** max(system.orders)
                found += 1
        assert found >= 1


@pytest.mark.parametrize(
    ("text", "stable"),
    [
        ("1/(s^1.5 + 0.1)", True),  # q = 1.5 > 1: λ = -0.1, |arg| π > 0.75π
        ("1/(s^1.5 + 2 s^0.5 - 1)", False),  # real positive root in λ = s^0.5
        ("1/(s^1.2 + s^0.6 + 1)", True),  # q = 0.6: roots at ±2π/3 > 0.3π
        # q = 1.2: λ roots at ±2π/3 > 0.6π, i.e. s poles at arg ±0.556π (left half-plane)
        ("1/(s^2.4 + s^1.2 + 1)", True),
        # q = 1.6: ±2π/3 < 0.8π, i.e. s poles at arg ±0.417π (right half-plane)
        ("1/(s^3.2 + s^1.6 + 1)", False),
        ("1/(s^0.5)", False),  # pole at s = 0
        ("1/(s^3 + 2 s^2 + 2 s + 1)", True),  # integer, roots -1, -0.5 ± 0.866i
    ],
)
def test_verdicts(text, stable):
    assert FractionalTF.parse(text).is_stable() is stable


def test_integer_verdicts_match_root_real_parts():
    rng = np.random.default_rng(7)
    for _ in range(50):
        a = rng.normal(size=4)
        system = FractionalTF([(1.0, 0.0)], [(c, 3 - i) for i, c in enumerate(a)])
        assert system.is_stable() == bool(np.all(np.roots(a).real < 0))


def test_frequency_response_against_hand_evaluation():
    system = FractionalTF.parse("(2 s^0.3 + 1)/(0.8 s^2.2 + 0.5 s^0.9 + 1)")
    w = 0.7  # rad/s; j^γ = cos(γπ/2) + i sin(γπ/2) written out by hand
    jg = {g: np.cos(g * np.pi / 2) + 1j * np.sin(g * np.pi / 2) for g in (0.3, 2.2, 0.9)}
    num = 2 * w**0.3 * jg[0.3] + 1
    den = 0.8 * w**2.2 * jg[2.2] + 0.5 * w**0.9 * jg[0.9] + 1
    value = system.frequency_response([w]).frdata[0, 0, 0]
    assert value == pytest.approx(num / den, rel=1e-14)  # measured 1e-16


def test_incommensurate_orders_are_decided_by_the_poles_on_the_principal_sheet():
    # s^√2 = -1 has the roots s = exp(±iπ/√2), |arg s| = 127.3° > 90°: stable. With the order
    # 2 + √2/10, |arg s| = π/2.141 = 84.1° < 90°: unstable.
    stable = FractionalTF([(1.0, 0.0)], [(1.0, np.sqrt(2)), (1.0, 0.0)])
    unstable = FractionalTF([(1.0, 0.0)], [(1.0, 2 + np.sqrt(2) / 10), (1.0, 0.0)])
    for system, verdict in ((stable, True), (unstable, False)):
        assert system.commensurate_order() is None
        assert system.stability_method() == "principal-sheet poles"
        assert system.is_stable() is verdict
    order = np.sqrt(2)
    expected = np.exp(1j * np.pi / order * np.array([1, -1]))
    assert np.sort_complex(stable.poles()) == pytest.approx(
        np.sort_complex(expected), abs=5e-13
    )  # measured 1.5e-13


@pytest.mark.parametrize("args", [([1, 1], 0.0), ([1, 1], -0.5), ([0, 0], 0.5), ([], 0.5)])
def test_bad_input(args):
    with pytest.raises(ValueError) as info:
        matignon_stable(*args)
    assert "\n" not in str(info.value)
