"""The book's display helpers: no negative zeros, transfer functions and matrices as LaTeX."""

from __future__ import annotations

import control as ct
import numpy as np
import pytest

from pendulab.display import (
    Math,
    complex_number,
    matrix_latex,
    number,
    polynomial_latex,
    roots,
    tf_latex,
)


@pytest.mark.parametrize(
    ("value", "digits", "text"),
    [(-0.00004, 4, "0.0000"), (-0.0, 2, "0.00"), (-1.25, 2, "−1.25"), (3.14159, 3, "3.142")],
)
def test_number_has_no_negative_zero(value, digits, text):
    assert number(value, digits) == text


def test_complex_numbers():
    assert complex_number(-14.679 - 0j) == "−14.679"
    assert complex_number(-0.18 + 7.881j, pair=True) == "−0.180 ± 7.881j"
    assert complex_number(1 - 2j, 1) == "1.0 − 2.0j"
    # An imaginary part that rounds to zero is left out.
    assert complex_number(2 + 1e-9j, 3) == "2.000"


def test_polynomial_leaves_out_zero_terms_and_unit_coefficients():
    assert polynomial_latex([1.0, 0.0, -2.5, 0.0]) == "s^{3} - 2.5\\,s"
    assert polynomial_latex([-1.0, 1.0], "z") == "-z + 1"
    assert polynomial_latex([0.0]) == "0"
    assert polynomial_latex([13370.0, 0.0], digits=4) == "1.337 \\cdot 10^{4}\\,s"


def test_tf_latex_round_trips_the_coefficients():
    G = ct.tf([-222.15, 0, 0], [1, 29.72, 288.0, 1899.0])
    text = tf_latex(G, digits=5, name="G(s)")
    assert isinstance(text, Math) and text._repr_latex_().startswith("$$")
    assert text == "G(s) = \\frac{-222.15\\,s^{2}}{s^{3} + 29.72\\,s^{2} + 288\\,s + 1899}"
    assert "z - 1" in tf_latex(ct.tf([-0.45, 0.4], [1, -1], 0.01))
    with pytest.raises(ValueError, match="single-input"):
        tf_latex(ct.tf([[[1]], [[1]]], [[[1, 1]], [[1, 2]]]))


def test_matrix_latex_writes_zeros_as_zero():
    text = matrix_latex(np.array([[0.0, -0.0], [1e-17, -61.8768]]), digits=4, name="A")
    assert text == "A = \\begin{bmatrix} 0 & 0 \\\\ 1\\cdot 10^{-17} & -61.88 \\end{bmatrix}"
    assert "-0" not in matrix_latex([[-0.0, 2.0]])


def test_scientific_notation_for_the_prose():
    from pendulab.display import scientific

    assert scientific(7.3e-4) == "7.3×10⁻⁴"
    assert scientific(-2.7e-12) == "−2.7×10⁻¹²"
    assert scientific(5.65e-9, 2) == "5.65×10⁻⁹"
    assert scientific(0.0) == "0"


def test_roots_write_pairs_once_repeats_with_multiplicity_and_zero_as_zero():
    # The servo's double pole at p, a lightly damped pair and a root at the origin (to rounding).
    values = [-14.679 + 1e-9j, -14.679 - 1e-9j, -0.18 + 7.881j, -0.18 - 7.881j, 3e-12]
    assert roots(values) == "−14.679 (×2), −0.180 ± 7.881j, 0"
    assert roots([]) == ""
