"""Text such as ``"1/(0.8 s^2.2 + 0.5 s^0.9 + 1)"`` read as (coefficient, order) terms."""

from __future__ import annotations

import re

__all__ = ["parse_terms"]

_TOKEN = re.compile(
    r"\s*(?:(?P<num>(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)|(?P<op>[()+\-*/^])|(?P<s>s))"
)


class _Parser:
    def __init__(self, text: str):
        self.text = text
        self.tokens: list[tuple[str, str, int]] = []
        pos = 0
        stripped = text.rstrip()
        while pos < len(stripped):
            m = _TOKEN.match(stripped, pos)
            if not m or m.end() == pos:
                bad = re.match(r"\s*([A-Za-z_]\w*|\S)", stripped[pos:]).group(1)
                raise ValueError(f"FractionalTF.parse: unexpected token {bad!r} in {text!r}")
            kind = m.lastgroup
            self.tokens.append((kind, m.group(kind), m.start(kind)))
            pos = m.end()
        self.i = 0

    def peek(self) -> tuple[str, str, int] | None:
        return self.tokens[self.i] if self.i < len(self.tokens) else None

    def fail(self, what: str):
        tok = self.peek()
        found = "end of input" if tok is None else repr(tok[1])
        raise ValueError(f"FractionalTF.parse: expected {what}, found {found} in {self.text!r}")

    def take(self, value: str) -> bool:
        tok = self.peek()
        if tok is not None and tok[1] == value:
            self.i += 1
            return True
        return False

    def number(self) -> float:
        tok = self.peek()
        if tok is None or tok[0] != "num":
            self.fail("a number")
        self.i += 1
        return float(tok[1])

    def term(self) -> tuple[float, float]:
        tok = self.peek()
        coefficient = 1.0
        if tok is not None and tok[0] == "num":
            coefficient = self.number()
            self.take("*")
            tok = self.peek()
            if tok is None or tok[0] != "s":
                return coefficient, 0.0
        if tok is None or tok[0] != "s":
            self.fail("a number or 's'")
        self.i += 1
        order = 1.0
        if self.take("^"):
            order = self.number()
        return coefficient, order

    def polynomial(self) -> list[tuple[float, float]]:
        sign = -1.0 if self.take("-") else 1.0
        if sign > 0:
            self.take("+")
        terms = []
        while True:
            c, o = self.term()
            terms.append((sign * c, o))
            if self.take("+"):
                sign = 1.0
            elif self.take("-"):
                sign = -1.0
            else:
                return terms

    def side(self) -> list[tuple[float, float]]:
        if self.take("("):
            terms = self.polynomial()
            if not self.take(")"):
                self.fail("')'")
            return terms
        start = self.i
        terms = self.polynomial()
        if len(terms) > 1 and self.peek() is not None:
            self.i = start
            self.fail("a single term or a parenthesized sum before '/'")
        return terms

    def parse(self):
        num = self.side()
        den = [(1.0, 0.0)]
        if self.take("/"):
            den = self.side()
        if self.peek() is not None:
            self.fail("end of input")
        return num, den


def parse_terms(text: str) -> tuple[list[tuple[float, float]], list[tuple[float, float]]]:
    """Numerator and denominator terms of a fractional transfer function written as text.

    Grammar: ``side ['/' side]``, a side being one term or a parenthesized
    sum of terms; a term is ``c``, ``s``, ``s^p``, ``c s^p`` or ``c*s^p``
    with decimal numbers ``c``, ``p``.

    Parameters
    ----------
    text : str
        The expression in ``s``.

    Returns
    -------
    num, den : list of (float, float)
        ``(coefficient, order)`` pairs as written (not merged or sorted).

    Raises
    ------
    ValueError
        Naming the unexpected token and what was expected.
    """
    return _Parser(text).parse()
