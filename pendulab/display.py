"""How the book shows results: numbers, transfer functions and matrices as math; tables; glue.

A notebook cell should never print a python-control or numpy repr. The
functions here turn results into text or LaTeX that renders as math in the
book (objects with ``_repr_latex_``), turn a DataFrame into a numbered,
captioned table (:func:`table`), and glue numbers for the prose with one
naming scheme: published values as ``pub.<key>``.
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

from .notation import complex_number, number, roots, scientific
from .published.tables import PublishedTable

if TYPE_CHECKING:
    import control as ct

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
    "table",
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
    import control as ct  # here, not at the top: pages that only read values skip it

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
    from IPython.display import display as show
    from myst_nb.ext.glue import GLUE_PREFIX

    for name, value in values.items():
        if isinstance(value, (bool, np.bool_)):
            raise TypeError(f"{prefix}{name}: glue a number, not a truth value")
        if not isinstance(value, str) and (np.isscalar(value) or np.ndim(value) == 0):
            value = float(value)  # also a 0-d array, e.g. the max of a python-control signal
        if not isinstance(value, (float, str)):
            raise TypeError(f"{prefix}{name}: glue a number or a text, not {type(value).__name__}")
        # The record myst_nb.glue(name, value, display=False) writes (tests/test_display.py
        # checks they are equal), without running every IPython formatter on each number:
        # 0.4 of its 0.7 ms, over the book's ~2,300 glued values.
        show(
            {GLUE_PREFIX + "text/plain": repr(value)},
            raw=True,
            metadata={"scrapbook": {"name": f"{prefix}{name}", "mime_prefix": GLUE_PREFIX}},
        )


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

    from .published import VALUES

    for key, entry in VALUES.items():
        if document is not None and entry.document != document:
            continue
        if isinstance(entry.value, complex):
            continue
        glue(f"pub.{key}", float(entry.value), display=False)


NBSP = "\u00a0"

#: A complex number's sign between its parts: ``−6.30 ± 5.18j``.
_COMPLEX_SIGN = re.compile(r"(?<=\d) ([±+−-]) (?=\d[\d.]*j\b)")

#: A number and its unit: ``5 ms``, ``15.3 dB``, ``2 %``.
_NUMBER_UNIT = re.compile(r"(?<=\d) (?=(?:ms|s|rad/s|rad|dB|Hz|%)(?=$|[\s,;:)\]]))")


def _keep_together(text: str) -> str:
    """No-break spaces inside a complex number and between a number and its unit."""
    text = _COMPLEX_SIGN.sub(lambda m: f"{NBSP}{m.group(1)}{NBSP}", text)
    return _NUMBER_UNIT.sub(NBSP, text)


def _decimals(values: list[float], cap: int = 6) -> int:
    """The fewest decimals (at most ``cap``) that write every value as ``str`` does (as pandas)."""
    for decimals in range(cap + 1):
        if all(float(f"{v:.{decimals}f}") == v for v in values):
            return decimals
    return cap


def _is_real(value) -> bool:
    return isinstance(value, (float, np.floating))


def _cell(value, decimals: int, where: str) -> str:
    if value is None or (_is_real(value) and math.isnan(value)):
        raise ValueError(f"table: {where} is missing (None or NaN)")
    if isinstance(value, str):
        return _keep_together(value)
    if isinstance(value, (bool, np.bool_)):
        return str(bool(value))
    if isinstance(value, (int, np.integer)):
        return str(int(value)).replace("-", "−")
    if _is_real(value):
        if math.isinf(value):
            raise ValueError(f"table: {where} is infinite")
        return number(float(value), decimals)
    if isinstance(value, (complex, np.complexfloating)):
        return _keep_together(complex_number(complex(value), decimals))
    return _keep_together(str(value))


def _index_headers(index: pd.Index, index_name: str | Sequence[str]) -> list[str]:
    levels = index.nlevels
    if isinstance(index_name, str):
        names = [index_name or (index.names[0] or "")]
        names += [name or "" for name in index.names[1:]]
    else:
        names = list(index_name)
        if len(names) != levels:
            raise ValueError(
                f"table: index_name has {len(names)} names for an index of {levels} levels"
            )
    return [str(name) for name in names]


def _index_columns(index: pd.Index) -> list[list[str]]:
    """The index as one list of labels per level; a repeated outer label written once."""
    if index.nlevels == 1:
        return [[_keep_together(str(label)) for label in index]]
    rows = [tuple(_keep_together(str(part)) for part in label) for label in index]
    columns = [[] for _ in range(index.nlevels)]
    previous: tuple[str, ...] = ()
    for row in rows:
        for level, text in enumerate(row):
            same = level < index.nlevels - 1 and row[: level + 1] == previous[: level + 1]
            columns[level].append("" if same else text)
        previous = row
    return columns


def table(
    frame: pd.DataFrame,
    *,
    label: str,
    caption: str,
    index: bool = True,
    index_name: str | Sequence[str] = "",
    digits: int | None = None,
) -> PublishedTable:
    """A DataFrame as a numbered, captioned table that ``{numref}`` can refer to.

    The result renders in a notebook as a MyST ``{table}`` directive with
    ``:name:`` and the caption, like the published-vs-reproduced tables of
    :mod:`pendulab.published.tables`. Strings are written as they are; real
    numbers in fixed point with a Unicode minus and never a negative zero
    (:func:`number`). Complex numbers (``−6.30 ± 5.18j``) and a number with
    its unit (``5 ms``) are kept on one line with no-break spaces.

    Parameters
    ----------
    frame : pandas.DataFrame
        The table: one row per row, its columns' names as headers.
    label : str
        The MyST target name, e.g. ``"tbl-servo-critical-fit"``.
    caption : str
        One line saying what the table shows (MyST markup allowed).
    index : bool, default True
        Show the index as the first column (one column per level of a
        MultiIndex, a repeated outer label written once). A default
        ``RangeIndex`` (0, 1, ..., n-1) is a row count, not data, and is never
        shown.
    index_name : str or sequence of str, default ""
        The index column's header (default: the index's name, or none); for a
        MultiIndex, one header per level, or a string for the first level.
    digits : int, optional
        Decimal places of every real or complex number. By default each
        real column gets the fewest decimals (at most 6) that write all its
        values as ``str`` does, as pandas shows a rounded frame (``6.2850``
        beside ``6.2464``); complex numbers get 3.

    Returns
    -------
    PublishedTable
        Its ``frame`` holds the cells as text, its ``to_markdown`` the
        captioned table.

    Raises
    ------
    TypeError
        If ``frame`` is not a DataFrame.
    ValueError
        If the label or caption is empty, the caption spans several lines,
        two headers are the same, or a cell is missing (None or NaN) or
        infinite.
    """
    if not isinstance(frame, pd.DataFrame):
        raise TypeError(f"table: expected a pandas DataFrame, got {type(frame).__name__}")
    if not label or not re.fullmatch(r"[A-Za-z][\w.-]*", label):
        raise ValueError(f"table: label {label!r} is not a MyST target name such as 'tbl-x'")
    if not caption.strip() or "\n" in caption:
        raise ValueError(f"table {label}: the caption must be one non-empty line")
    if digits is not None and digits < 0:
        raise ValueError(f"table {label}: digits must be >= 0, got {digits}")
    default_index = isinstance(frame.index, pd.RangeIndex) and list(frame.index) == list(
        range(len(frame))
    )
    show_index = index and not (default_index and frame.index.name is None)
    headers = _index_headers(frame.index, index_name) if show_index else []
    columns = _index_columns(frame.index) if show_index else []
    for name in frame.columns:
        values = frame[name].tolist()
        reals = [float(v) for v in values if _is_real(v) and math.isfinite(v)]
        decimals = digits if digits is not None else (_decimals(reals) if reals else 3)
        column = [
            _cell(v, decimals, f"row {row!r}, column {name!r}")
            for row, v in zip(frame.index, values, strict=True)
        ]
        headers.append(_keep_together(str(name)).replace("|", "\\|"))
        columns.append(column)
    if len(set(headers)) != len(headers):
        raise ValueError(f"table {label}: two columns have the same header: {headers}")
    text = pd.DataFrame(dict(zip(headers, columns, strict=True)), columns=headers)
    return PublishedTable(text, label=label, caption=caption)
