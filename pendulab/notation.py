"""How the book writes a number: fixed point, powers of ten, complex pairs and roots.

Unicode minus signs, never a negative zero, never ``7.3e-04``. These are the
primitives that :mod:`pendulab.display` (the notebooks' glue and math) and
:mod:`pendulab.published` (the comparison tables) both use.
"""

from __future__ import annotations

import numpy as np

__all__ = ["number", "scientific", "complex_number", "roots"]


def number(value: float, digits: int = 4) -> str:
    """A real number in fixed point, with a Unicode minus and never a negative zero.

    Parameters
    ----------
    value : float
        The number.
    digits : int
        Decimal places.

    Returns
    -------
    str
    """
    text = f"{float(value):.{digits}f}"
    if set(text.lstrip("-")) <= set("0."):
        text = text.lstrip("-")
    return text.replace("-", "−")


def complex_number(value: complex, digits: int = 3, pair: bool = False) -> str:
    """A complex number as ``−0.180 + 7.881j``; a real one without its zero imaginary part.

    Parameters
    ----------
    value : complex
        The number.
    digits : int
        Decimal places.
    pair : bool
        Write a conjugate pair, ``−0.180 ± 7.881j``.

    Returns
    -------
    str
    """
    value = complex(value)
    if value.imag == 0 or abs(value.imag) < 0.5 * 10.0**-digits:
        return number(value.real, digits)
    sign = "±" if pair else ("+" if value.imag > 0 else "−")
    return f"{number(value.real, digits)} {sign} {number(abs(value.imag), digits)}j"


def roots(values, digits: int = 3, zero_tolerance: float = 1e-9) -> str:
    """Roots (poles or zeros) as one line: each conjugate pair once with ``±``, zeros as 0.

    Parameters
    ----------
    values : array_like of complex
        The roots (e.g. rad/s).
    digits : int, default 3
        Decimal places.
    zero_tolerance : float, default 1e-9
        Roots smaller than this in magnitude are written as ``0``.

    Returns
    -------
    str
        Sorted by real part, e.g. ``"−14.679 (×2), −0.180 ± 7.881j, 0"``; a
        real root too small for ``digits`` in powers of ten (``−2.0×10⁻⁴``)
        (a repeated root once, with its multiplicity); an empty string for no
        roots.
    """
    values = np.asarray(values, dtype=complex)
    values = np.sort_complex(np.where(np.abs(values) < zero_tolerance, 0.0, values))
    texts = []
    for r in values:
        if r.imag < -0.5 * 10.0**-digits:
            continue
        pair = r.imag > 0.5 * 10.0**-digits
        if r == 0:
            texts.append("0")
        elif not pair and abs(r.real) < 0.5 * 10.0**-digits:
            # A slow real root that fixed point would write as 0: in powers of ten.
            texts.append(scientific(r.real, 1))
        else:
            texts.append(complex_number(r, digits, pair=pair))
    shown = []
    for text in texts:  # a repeated root once, with its multiplicity
        if shown and shown[-1][0] == text:
            shown[-1][1] += 1
        else:
            shown.append([text, 1])
    return ", ".join(text if n == 1 else f"{text} (×{n})" for text, n in shown)


_SUPERSCRIPTS = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


def scientific(value: float, digits: int = 1) -> str:
    """A number in powers of ten for the prose, ``7.3×10⁻⁴``, never ``7.3e-04``.

    Parameters
    ----------
    value : float
        The number.
    digits : int
        Decimal places of the mantissa.

    Returns
    -------
    str
    """
    if value == 0:
        return "0"
    mantissa, exponent = f"{float(value):.{digits}e}".split("e")
    return f"{number(float(mantissa), digits)}×10{str(int(exponent)).translate(_SUPERSCRIPTS)}"
