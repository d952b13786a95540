"""How the book shows results: numbers, transfer functions and matrices as math; glue.

A notebook cell should never print a python-control or numpy repr. The
functions here turn results into text or LaTeX that renders as math in the
book (objects with ``_repr_latex_``), and glue numbers for the prose with one
naming scheme: published values as ``pub.<key>``.
"""

from __future__ import annotations

import control as ct
import numpy as np

from .notation import complex_number, number, roots, scientific

__all__ = [
    "scientific",
    "glue_numbers",
    "Math",
    "number",
    "complex_number",
    "roots",
    "polynomial_latex",
    "tf_latex",
    "matrix_latex",
    "glue_values",
    "glue_published",
]


class Math(str):
    """LaTeX that renders as display math in a notebook (and as its source in plain text)."""

    def _repr_latex_(self) -> str:
        return f"$$ {self} $$"


def _coefficient(value: float, digits: int) -> str:
    text = f"{value:.{digits}g}"
    if "e" in text:
        mantissa, exponent = text.split("e")
        text = f"{mantissa} \\cdot 10^{{{int(exponent)}}}"
    return text


def polynomial_latex(coefficients, variable: str = "s", digits: int = 4) -> str:
    """A polynomial, highest power first, as LaTeX (zero terms left out).

    Parameters
    ----------
    coefficients : array_like
        Coefficients, highest power first.
    variable : str
        The variable, e.g. ``"s"`` or ``"z"``.
    digits : int
        Significant digits.

    Returns
    -------
    str
    """
    c = np.atleast_1d(np.asarray(coefficients, dtype=float))
    degree = len(c) - 1
    terms = []
    for i, value in enumerate(c):
        if value == 0:
            continue
        power = degree - i
        magnitude = abs(value)
        text = (
            ""
            if (power and np.isclose(magnitude, 1.0, rtol=0, atol=10.0**-digits))
            else _coefficient(magnitude, digits)
        )
        monomial = "" if power == 0 else (variable if power == 1 else f"{variable}^{{{power}}}")
        sign = "-" if value < 0 else "+"
        terms.append((sign, f"{text}\\,{monomial}" if text and monomial else text or monomial))
    if not terms:
        return "0"
    first_sign, first = terms[0]
    out = ("-" if first_sign == "-" else "") + first
    for sign, term in terms[1:]:
        out += f" {sign} {term}"
    return out


def tf_latex(system: ct.TransferFunction, digits: int = 4, name: str = "") -> Math:
    """A SISO transfer function as a LaTeX fraction.

    Parameters
    ----------
    system : control.TransferFunction
        The system (continuous or discrete: the variable is ``s`` or ``z``).
    digits : int
        Significant digits of the coefficients.
    name : str
        Left-hand side, e.g. ``"G(s)"``; none if empty.

    Returns
    -------
    Math
        Renders as display math in a notebook.
    """
    tf = ct.tf(system)
    if tf.ninputs != 1 or tf.noutputs != 1:
        raise ValueError("tf_latex needs a single-input single-output system")
    variable = "s" if tf.isctime() else "z"
    num = polynomial_latex(tf.num[0][0], variable, digits)
    den = polynomial_latex(tf.den[0][0], variable, digits)
    body = f"\\frac{{{num}}}{{{den}}}"
    return Math(f"{name} = {body}" if name else body)


def matrix_latex(matrix, digits: int = 4, name: str = "") -> Math:
    """A matrix as a LaTeX ``bmatrix``, in fixed point without negative zeros.

    Parameters
    ----------
    matrix : array_like
        Two-dimensional (a vector is shown as a column).
    digits : int
        Significant digits.
    name : str
        Left-hand side, e.g. ``"A"``; none if empty.

    Returns
    -------
    Math
    """
    m = np.asarray(matrix, dtype=float)
    if m.ndim == 1:
        m = m[:, None]
    rows = []
    for row in m:
        cells = []
        for value in row:
            text = f"{value:.{digits}g}"
            cells.append(
                "0"
                if float(text) == 0
                else text.replace("e", "\\cdot 10^{") + ("}" if "e" in text else "")
            )
        rows.append(" & ".join(cells))
    body = "\\begin{bmatrix} " + " \\\\ ".join(rows) + " \\end{bmatrix}"
    return Math(f"{name} = {body}" if name else body)


def glue_values(values: dict, prefix: str = "") -> None:
    """Glue every ``name -> number`` for the prose, as ``<prefix><name>`` (not displayed).

    Parameters
    ----------
    values : dict
        Names and numbers (numpy scalars become Python floats) or ready-made
        text (strings are glued as they are).
    prefix : str
        Put before every name, e.g. ``"servo."``.

    Returns
    -------
    None
    """
    from myst_nb import glue

    for name, value in values.items():
        if isinstance(value, (bool, np.bool_)):
            raise TypeError(f"{prefix}{name}: glue a number, not a truth value")
        if not isinstance(value, str) and np.isscalar(value):
            value = float(value)
        glue(f"{prefix}{name}", value, display=False)


def glue_numbers(values: dict, prefix: str = "text.") -> None:
    """Glue ``name -> (value, decimals)`` as text with a Unicode minus, as ``<prefix><name>``.

    For negative numbers in the prose, which ``{glue:text}`` formatting would
    write with an ASCII hyphen.

    Parameters
    ----------
    values : dict
        ``name -> (value, decimals)``.
    prefix : str
        Put before every name.

    Returns
    -------
    None
    """
    glue_values({name: number(value, digits) for name, (value, digits) in values.items()}, prefix)


def glue_published(document: str | None = None) -> None:
    """Glue every published number as ``pub.<key>`` (real values only; not displayed).

    Parameters
    ----------
    document : str, optional
        Only this document's values (:data:`pendulab.published.LAB_REPORT` or
        :data:`pendulab.published.THESIS`); default both.

    Returns
    -------
    None
        The names are ``pub.`` followed by the keys of :data:`pendulab.published.VALUES`.
    """
    from myst_nb import glue

    from .published import VALUES  # here, not at the top: published uses this module

    for key, entry in VALUES.items():
        if document is not None and entry.document != document:
            continue
        if isinstance(entry.value, complex):
            continue
        glue(f"pub.{key}", float(entry.value), display=False)
