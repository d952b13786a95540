r"""Transfer functions written the way the lab report prints them (chapter 1, §2.2).

sympy writes ``b/(l**2 m)`` as ``\frac{b}{l^{2} m}`` and keeps the leading
coefficient in the denominator. The report divides it out, so that the
denominator is monic, writes mass before length (``\frac{b}{m l^{2}}``) and puts
the gain in the numerator as ``1/(m l^{2})``.
"""

from __future__ import annotations

import sympy as sp

__all__ = ["ratio_latex", "monic_fraction_latex"]


def ratio_latex(expression: sp.Expr, inline: bool = False) -> str:
    r"""A ratio of monomials as the report writes it: ``\frac{b}{m l^{2}}`` or ``b/(m l^{2})``.

    Parameters
    ----------
    expression : sympy.Expr
        A product of powers of symbols, e.g. ``b / (m * l**2)``.
    inline : bool, default False
        Write ``p/(q)`` instead of ``\frac{p}{q}``.

    Returns
    -------
    str
        LaTeX; the factors of the denominator in the order symbols before
        powers, then by name (``m`` before ``l^{2}``).
    """
    p, q = sp.fraction(expression)
    if q == 1:
        return sp.latex(p)
    factors = sorted(sp.Mul.make_args(q), key=lambda f: (f.is_Pow, str(f)))
    q_tex = " ".join(sp.latex(f) for f in factors)
    return f"{sp.latex(p)}/({q_tex})" if inline else f"\\frac{{{sp.latex(p)}}}{{{q_tex}}}"


def monic_fraction_latex(expression: sp.Expr, variable: sp.Symbol) -> str:
    r"""A gain over a polynomial in ``variable``, with the denominator made monic, as LaTeX.

    Parameters
    ----------
    expression : sympy.Expr
        A rational function of ``variable`` whose numerator does not depend on
        it, e.g. ``1 / (m l^2 s^2 + b s + m g l)``.
    variable : sympy.Symbol
        The Laplace variable, e.g. ``s``.

    Returns
    -------
    str
        ``\frac{gain}{variable^{n} + c_{n-1} variable^{n-1} + ...}`` with each
        coefficient and the gain written by :func:`ratio_latex` (the gain
        inline).

    Raises
    ------
    ValueError
        If the numerator depends on ``variable`` or the denominator does not.
    """
    numerator, denominator = sp.fraction(sp.together(expression))
    if numerator.has(variable) or not denominator.has(variable):
        raise ValueError(f"expected a gain over a polynomial in {variable}, got {expression}")
    leading = sp.Poly(denominator, variable).LC()
    monic = sp.Poly(sp.expand(denominator / leading), variable)
    terms = []
    for (power,), coefficient in sorted(monic.terms(), reverse=True):
        name = sp.latex(variable**power) if power else ""
        factor = "" if coefficient == 1 and power else ratio_latex(coefficient)
        terms.append(f"{factor}\\, {name}" if factor and name else factor or name)
    gain = ratio_latex(sp.simplify(numerator / leading), inline=True)
    return f"\\frac{{{gain}}}{{{' + '.join(terms)}}}"
