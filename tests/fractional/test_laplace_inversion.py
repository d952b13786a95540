"""Inverse Laplace transforms by principal-sheet poles and the Hankel integral."""

from __future__ import annotations

import math

import numpy as np
import pytest
from numpy.polynomial.legendre import leggauss
from scipy import special

from pendulab.fractional import FractionalTF, matignon_stable, mittag_leffler
from pendulab.fractional.laplace_inversion import (
    inverse_laplace,
    pole_region_stable,
    principal_poles,
    principal_zero_count,
)

T = np.linspace(0.0, 8.0, 8001)


@pytest.mark.parametrize("alpha", [0.3, 0.5, 0.8, 1.0, 1.5])
def test_relaxation_is_the_mittag_leffler_function(alpha):
    # Y = s^(α-1)/(s^α + 1), written with orders >= 0; y = E_α(-t^α). Measured <= 7.2e-16.
    if alpha < 1:
        y = inverse_laplace([(1, 0)], [(1, 1), (1, 1 - alpha)], T)
    else:
        y = inverse_laplace([(1, alpha - 1)], [(1, alpha), (1, 0)], T)
    assert np.max(np.abs(y - mittag_leffler(-(T**alpha), alpha))) < 3e-15


@pytest.mark.parametrize("gamma", [0.5, 1.5, 2.7])
def test_a_power_of_s_is_a_power_of_t(gamma):
    # L^{-1}{s^-γ} = t^(γ-1)/Γ(γ): the cut integral alone (γ < 1) or the closed-form split
    # (γ > 1). Measured 7e-15 (γ = 0.5, where t^-0.5 is large near 0) and 0.
    y = inverse_laplace([(1, 0)], [(1, gamma)], T[1:])
    exact = T[1:] ** (gamma - 1) / special.gamma(gamma)
    assert np.max(np.abs(y - exact) / np.maximum(1, np.abs(exact))) < 3e-14


def test_non_commensurate_step_response_transforms_back_to_its_laplace_transform():
    # Independent route: the forward transform ∫ e^{-st} y(t) dt by Gauss-Legendre on
    # [0, 80] s with t = 80 u² (smooths the t^√2 start) must give G(s)/s. Measured <= 1.8e-14.
    system = FractionalTF([(1, 0)], [(1, math.sqrt(2)), (0.7, 1 / math.pi), (1, 0)])
    assert system.commensurate_order() is None
    x, w = leggauss(200)
    u = (x + 1) / 2
    t, jacobian = 80 * u**2, 80 * u
    y = system.step_response(np.linspace(0, 1, 3)).outputs  # the public route works
    assert y[0] == 0
    y = inverse_laplace(system.num, [(c, o + 1) for c, o in system.den], t)
    for s in (0.5, 1.0, 2.0):
        assert np.sum(w * jacobian * np.exp(-s * t) * y) == pytest.approx(system(s) / s, abs=6e-14)


def test_unstable_orders_grow_and_stable_ones_settle():
    # 1/(s^2.2 + 1) has poles at |arg s| = π/2.2 = 81.8° < 90°: its step response grows as
    # e^{0.142 t}; 1/(s^1.8 + 1) settles at 1. Both against the Mittag-Leffler route (q = 0.2):
    # measured 1.8e-15 and 1.3e-15 relative.
    t = np.linspace(0, 20, 2001)
    for order, grows in ((1.8, False), (2.2, True)):
        system = FractionalTF([(1, 0)], [(1, order), (1, 0)])
        exact = system.step_response(t).outputs  # commensurate: Mittag-Leffler
        y = inverse_laplace([(1, 0)], [(1, order + 1), (1, 1)], t)
        assert np.max(np.abs(y - exact)) < 6e-15 * max(1, np.max(np.abs(exact)))
        assert bool(np.max(np.abs(y[-200:])) > 5) is grows
    assert principal_poles([(1, 2.2), (1, 0)]).real.max() == pytest.approx(
        math.cos(math.pi / 2.2), rel=1e-14
    )


def test_double_pole_on_the_principal_sheet():
    # (s^1.5 + 1)^2: λ = -1 twice, s = exp(±2πi/3) twice. Against d/da of the simple-pole
    # impulse response t^(q-1) E_{q,q}(a t^q) at a = -1 (central difference, step 1e-5, whose
    # own error is ~1e-10). Measured 9.1e-11.
    den = [(1, 3), (2, 1.5), (1, 0)]
    poles = principal_poles(den)
    assert poles.size == 4 == principal_zero_count(den)
    assert poles == pytest.approx(np.repeat([np.exp(-2j * np.pi / 3), np.exp(2j * np.pi / 3)], 2))
    t = np.linspace(0, 8, 801)[1:]
    q, d = 1.5, 1e-5
    simple = lambda a: t ** (q - 1) * mittag_leffler(a * t**q, q, q)  # noqa: E731
    reference = (simple(-1 + d) - simple(-1 - d)) / (2 * d)
    h = FractionalTF([(1, 0)], den).impulse_response(np.r_[0, t]).outputs[1:]
    assert np.max(np.abs(h - reference)) < 3e-10


def test_pole_test_agrees_with_matignon_on_random_commensurate_systems():
    # 200 random pseudo-polynomials (degree 2-4 in λ, signs free, q from 0.3 to 1.5), none
    # within 1e-3 rad of the boundary |arg λ| = qπ/2: all 200 verdicts agree.
    rng = np.random.default_rng(7)
    compared = 0
    for q in (0.3, 0.5, 0.7, 1.2, 1.5):
        for _ in range(40):
            degree = int(rng.integers(2, 5))
            c = rng.normal(size=degree + 1)
            c[0] = abs(c[0]) + 0.1
            lam = np.roots(c)
            margin = np.min(np.abs(np.abs(np.angle(lam)) - q * np.pi / 2))
            if margin < 1e-3 or np.min(np.abs(lam)) < 1e-3:
                continue
            den = [(ci, (degree - k) * q) for k, ci in enumerate(c)]
            assert pole_region_stable(den) == matignon_stable(c, q), (q, c)
            compared += 1
    assert compared == 200


def test_integer_orders_are_plain_residues():
    # 1/(s^2 + 1) step: 1 - cos t. Measured 1.1e-16.
    y = inverse_laplace([(1, 0)], [(1, 3), (1, 1)], T)
    assert np.max(np.abs(y - (1 - np.cos(T)))) < 1e-15


@pytest.mark.parametrize(
    "num, den, match",
    [
        ([(1, 1)], [(1, 1), (1, 0)], "strictly proper"),
        ([(1, 0)], [], "denominator"),
        ([(1, 0)], [(float("nan"), 1)], "finite"),
        ([(1, 0)], [(1, -0.5)], "order >= 0"),
    ],
)
def test_bad_input_raises_one_line(num, den, match):
    with pytest.raises(ValueError, match=match) as info:
        inverse_laplace(num, den, T)
    assert "\n" not in str(info.value)


def test_negative_times_are_refused():
    with pytest.raises(ValueError, match="t >= 0"):
        inverse_laplace([(1, 0)], [(1, 0.5), (1, 0)], [-1.0, 0.0])


@pytest.mark.parametrize("a", [1e-3, 1e-6, 1e-12, 1e-20])
def test_a_pole_next_to_the_origin_is_enclosed_not_cancelled(a):
    """1/(s (s^0.5 - a)) = t^0.5 E_{0.5,1.5}(a t^0.5): its pole a^2 sits at 1e-6 ... 1e-40 rad/s
    with a residue of 2/a. Failed before the arc: the residue and the integral near the origin
    cancelled, and the result was off by 6e-9 (a = 1e-6), 785 (1e-12) and 7.8e18 (1e-20).
    Measured now: at most 2.2e-14."""
    t = np.linspace(0.0, 5.0, 11)
    exact = t**0.5 * mittag_leffler(a * t**0.5, 0.5, 1.5)
    f = inverse_laplace([(1.0, 0.0)], [(1.0, 1.5), (-a, 1.0)], t)
    assert np.max(np.abs(f - exact)) < 1e-13


def test_a_zero_beyond_double_precision_is_refused_in_one_line():
    # 1181.8 s^0.01 = 4.459 puts the zero at (4.459 / 1181.8)^100 ~ e^-558 ... beyond e^-690
    # once squared: a clear error, not a math domain error.
    with pytest.raises(ValueError, match="beyond double precision"):
        inverse_laplace([(1.0, 0.0)], [(1.0, 1.0), (1181.8, 0.005), (-4.459, 0.0)], [1.0])
