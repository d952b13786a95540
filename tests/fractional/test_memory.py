"""Memory of the Grünwald–Letnikov derivative: weight decay and the short-memory error.

The asymptote is checked against the package's recurrence weights (its next
term, α(α + 1)/(2l), is the known correction of Γ(l − α)/(Γ(−α)Γ(l + 1))), and
the short-memory bound against the package's operator run with and without
``memory``.
"""

from __future__ import annotations

import numpy as np
import pytest

from pendulab.fractional import grunwald_letnikov, grunwald_letnikov_weights
from pendulab.fractional.memory import (
    memory_for_accuracy,
    short_memory_error_bound,
    weight_asymptote,
)


@pytest.mark.parametrize("alpha", [0.3, 0.5, 0.8, 1.5])
def test_weights_decay_like_the_asymptote(alpha):
    lag = 1000
    weight = grunwald_letnikov_weights(alpha, lag + 1)[lag]
    relative = weight / weight_asymptote(alpha, lag) - 1
    # l (w_l / asymptote − 1) → α(α + 1)/2: measured 0.1951 against 0.195 (α = 0.3) to
    # 1.8780 against 1.875 (α = 1.5)
    assert lag * relative == pytest.approx(alpha * (alpha + 1) / 2, abs=0.01)
    # the sign alternates only for the first ⌈α⌉ weights: for 0 < α < 1 all w_l < 0, l ≥ 1
    if alpha < 1:
        assert np.all(grunwald_letnikov_weights(alpha, 50)[1:] < 0)


@pytest.mark.parametrize("memory", [0.1, 1.0, 5.0])
def test_a_constant_attains_the_short_memory_bound(memory):
    alpha, h = 0.5, 1e-3
    t = np.arange(10001) * h
    one = np.ones_like(t)
    error = grunwald_letnikov(one, alpha, h, memory=memory) - grunwald_letnikov(one, alpha, h)
    bound = short_memory_error_bound(alpha, t[-1], memory)
    # measured: the sampled error is the bound to 1.4e-3 (L = 0.1 s) .. 5.5e-5 (L = 5 s)
    assert error[-1] == pytest.approx(bound, rel=5e-3)
    # within the memory nothing is forgotten (FFT rounding only: measured 2.1e-14)
    assert np.max(np.abs(error[t <= memory * (1 - 1e-9)])) < 1e-13


def test_a_bounded_function_stays_below_the_bound():
    alpha, h = 0.5, 1e-3
    t = np.arange(10001) * h
    f = np.cos(3 * t)
    for memory in (0.1, 1.0, 5.0):
        error = grunwald_letnikov(f, alpha, h, memory=memory) - grunwald_letnikov(f, alpha, h)
        # measured 0.59, 0.063 and 0.0046 against 1.61, 0.39 and 0.074
        assert np.max(np.abs(error)) < short_memory_error_bound(alpha, t[-1], memory)


def test_memory_for_accuracy_keeps_the_error_below_the_tolerance():
    alpha, tolerance, h = 0.8, 0.05, 0.01
    memory = memory_for_accuracy(alpha, tolerance)
    t = np.arange(3001) * h
    one = np.ones_like(t)
    error = grunwald_letnikov(one, alpha, h, memory=memory) - grunwald_letnikov(one, alpha, h)
    # L = 6.29 s; measured 0.0357 at t = 30 s, the bound (L^{−α} − t^{−α})/Γ(1 − α)
    assert 0.5 * tolerance < np.max(np.abs(error)) < tolerance
    assert memory_for_accuracy(alpha, tolerance / 2) > memory


def test_bad_input():
    with pytest.raises(ValueError, match="not an integer"):
        weight_asymptote(1.0, [10])
    with pytest.raises(ValueError, match="lags"):
        weight_asymptote(0.5, [0])
    with pytest.raises(ValueError, match=r"alpha must be in \(0, 1\)"):
        short_memory_error_bound(1.2, 1.0, 0.5)
    with pytest.raises(ValueError, match="memory"):
        short_memory_error_bound(0.5, 1.0, 0.0)
    with pytest.raises(ValueError, match="tolerance"):
        memory_for_accuracy(0.5, -1.0)
