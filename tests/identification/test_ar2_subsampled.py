"""AR(2) least squares on some of the equations (:mod:`pendulab.identification.ar2_subsampled`).

A sampled damped cosine ``r^k cos(w k)`` satisfies the AR(2) recursion exactly with
``c1 = 2 r cos w`` and ``c2 = -r^2``, so any subset of its equations gives those coefficients;
with every equation the estimate is the package's ordinary least squares.
"""

from __future__ import annotations

import numpy as np
import pytest

from pendulab.identification import ar2_least_squares
from pendulab.identification.ar2_subsampled import ar2_least_squares_every

R, W = 0.998, 0.079  # a lightly damped pole near z = 1, as the pendulum's at 10 ms


def _damped_cosine(n=3000):
    k = np.arange(n)
    return 0.35 * R**k * np.cos(W * k + 0.3)


@pytest.mark.parametrize("every", [1, 2, 3, 7])
def test_any_subset_recovers_an_exact_recursion(every):
    coefficients = ar2_least_squares_every(_damped_cosine(), every)
    # Measured: 2e-15 at most, over the four subsets; allowed 1e-13.
    np.testing.assert_allclose(coefficients, [2 * R * np.cos(W), -(R**2)], atol=1e-13)


def test_every_equation_is_ordinary_least_squares():
    noisy = _damped_cosine() + np.random.default_rng(3).normal(0.0, 2e-3, 3000)
    np.testing.assert_allclose(
        ar2_least_squares_every(noisy, 1), ar2_least_squares(noisy), rtol=1e-12
    )
    # With noise, half the equations give a (slightly) different estimate.
    assert not np.allclose(ar2_least_squares_every(noisy, 2), ar2_least_squares(noisy), rtol=1e-6)


@pytest.mark.parametrize(
    ("theta", "every", "message"),
    [
        (np.ones(100), 0, "whole number"),
        (np.ones(100), 1.5, "whole number"),
        (np.ones(4), 2, "equations"),
        (np.r_[np.ones(50), np.nan], 1, "NaN"),
    ],
)
def test_bad_input_is_refused(theta, every, message):
    with pytest.raises(ValueError, match=message):
        ar2_least_squares_every(theta, every)
