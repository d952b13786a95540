"""Bode and Nyquist plots of fractional systems: the curves are the exact responses."""

from __future__ import annotations

import control as ct
import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from pendulab.fractional import FractionalTF, oustaloup  # noqa: E402
from pendulab.fractional.frequency_plots import (  # noqa: E402
    bode_plot,
    frequency_response,
    nyquist_plot,
)

W = np.logspace(-2, 2, 81)


def test_bode_of_a_half_order_integrator_has_the_textbook_lines():
    # s^0.5: +10 dB per decade through 0 dB at 1 rad/s, phase 45° everywhere.
    fig = bode_plot({"exact": FractionalTF.parse("s^0.5")}, W)
    top, bottom = fig.axes
    np.testing.assert_allclose(top.get_lines()[0].get_ydata(), 10 * np.log10(W), atol=1e-12)
    np.testing.assert_allclose(bottom.get_lines()[0].get_ydata(), 45.0, atol=1e-12)
    plt.close(fig)


def test_bode_draws_an_oustaloup_filter_beside_the_exact_operator():
    # Inside the band [1e-2, 1e2] with N = 5 the standard filter is within 0.05 dB one decade
    # from the edges (the tolerance; tests/fractional/test_oustaloup.py measures it).
    filt = oustaloup(0.5, 1e-2, 1e2, 5)
    fig = bode_plot({"exact": FractionalTF.parse("s^0.5"), "Oustaloup": filt}, W)
    exact, approx = (line.get_ydata() for line in fig.axes[0].get_lines()[:2])
    inside = (W >= 1e-1) & (W <= 1e1)
    assert np.max(np.abs(exact[inside] - approx[inside])) < 0.05
    plt.close(fig)


def test_nyquist_of_a_fractional_loop_is_its_frequency_response():
    loop = FractionalTF.parse("2/(s^1.5 + s^0.5)")
    fig = nyquist_plot(loop, W)
    line = fig.axes[0].get_lines()[0]
    response = loop.frequency_response(W).complex.reshape(-1)
    np.testing.assert_allclose(line.get_xdata(), response.real, rtol=1e-14)
    np.testing.assert_allclose(line.get_ydata(), response.imag, rtol=1e-14)
    plt.close(fig)


def test_frequency_response_accepts_python_control_objects():
    lti = ct.tf([1], [1, 1])
    frd = ct.frd(lti, W)
    for system in (lti, frd):
        np.testing.assert_allclose(frequency_response(system, W), 1 / (1j * W + 1), rtol=1e-13)


@pytest.mark.parametrize(
    "system, omega, match",
    [
        ("not a system", W, "expected a FractionalTF"),
        (FractionalTF.parse("s^0.5"), np.array([0.0, 1.0]), "positive"),
        (ct.frd(ct.tf([1], [1, 1]), W[:5]), W, "other frequencies"),
        (ct.tf([1], [1, 1], dt=0.1), W, "continuous SISO"),
    ],
)
def test_bad_input_raises_one_line(system, omega, match):
    with pytest.raises(ValueError, match=match):
        frequency_response(system, omega)
