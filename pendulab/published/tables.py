"""Published-vs-reproduced tables in the book's one compact form.

Every table has the same columns, a status word from
:data:`~pendulab.published.values.STATUSES`, and each reason written once, as
a numbered note under the table. In a notebook the table renders as a
numbered, captioned MyST table (``:name:`` makes it a target for
``{numref}``); our values are bold, because they are computed. Each row of a
comparison, consistency or claims table carries its published key in an
invisible anchor (:func:`row_anchor`), which is how the errata page
(:mod:`pendulab.errata`) reads the tables back from the chapters' outputs.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from ..notation import number as _number
from ..notation import scientific
from .registry import CLAIMS, get
from .values import STATUSES, relative_difference

__all__ = [
    "Row",
    "PublishedTable",
    "format_value",
    "pretty",
    "comparison_table",
    "consistency_table",
    "claims_table",
    "KINDS",
    "row_anchor",
]

_SUPERSCRIPTS = str.maketrans("0123456789", "⁰¹²³⁴⁵⁶⁷⁸⁹")

#: The kinds of published table whose rows carry a key: what :attr:`PublishedTable.kind` says.
KINDS = ("comparison", "consistency", "claims")


def row_anchor(kind: str, key: str, label: str | None, occurrence: int = 1) -> str:
    """The invisible anchor a published table writes into a row's first cell.

    An empty ``<span>`` (raw HTML: nothing shows, in the book or in Jupyter)
    that names the table's kind and the row's key, so that the errata page can
    read every published table back from the chapters' stored outputs, and,
    for a labelled table, an ``id`` that the errata page links to.

    Parameters
    ----------
    kind : str
        One of :data:`KINDS`.
    key : str
        The published value's or claim's key, e.g. ``"servo.pole"``.
    label : str or None
        The table's MyST target name; no ``id`` without one.
    occurrence : int, default 1
        Which row of this key in the table this is, from 1: the second and later
        rows of a key get ``-2``, ``-3``, ... so that every ``id`` of a page is unique.

    Returns
    -------
    str
        ``<span id="<label>-<key>" data-pub="<kind>" data-key="<key>"></span>``.

    Raises
    ------
    ValueError
        If the kind is unknown, the key is not a dotted identifier or the occurrence is below 1.
    """
    if kind not in KINDS:
        raise ValueError(f"unknown kind of published table {kind!r}; expected one of {KINDS}")
    if not re.fullmatch(r"[A-Za-z0-9_]+(\.[A-Za-z0-9_]+)*", key):
        raise ValueError(f"published key {key!r} is not a dotted identifier")
    if occurrence < 1:
        raise ValueError(f"occurrence must be 1 or more, got {occurrence}")
    anchor = ""
    if label:
        suffix = f"-{occurrence}" if occurrence > 1 else ""
        anchor = f'id="{label}-{key}{suffix}" '
    return f'<span {anchor}data-pub="{kind}" data-key="{key}"></span>'


def _unit(unit: str) -> str:
    """``1/s^2`` as ``1/s²``."""
    out = []
    i = 0
    while i < len(unit):
        if unit[i] == "^" and i + 1 < len(unit) and unit[i + 1] in "23":
            out.append("²" if unit[i + 1] == "2" else "³")
            i += 2
        else:
            out.append(unit[i])
            i += 1
    return "".join(out)


_GREEK = {
    "alpha": "α",
    "beta": "β",
    "gamma": "γ",
    "theta": "θ",
    "phi": "φ",
    "sigma": "σ",
    "tau": "τ",
    "zeta": "ζ",
    "omega": "ω",
    "pi": "π",
}

# The letters and digits Unicode has as subscripts (there is no subscript c, d, ...).
_SUBSCRIPTS = dict(zip("0123456789aehijklmnoprstuvx", "₀₁₂₃₄₅₆₇₈₉ₐₑₕᵢⱼₖₗₘₙₒₚᵣₛₜᵤᵥₓ", strict=True))

# Controller gains and sample time as they are typed: kp, ki, kd, Ts.
_NAMES = {"kp": "k_p", "ki": "k_i", "kd": "k_d", "Ts": "T_s"}


def _subscript(match: re.Match) -> str:
    letter, index = match.group(1), match.group(2)
    if index in _SUBSCRIPTS:
        return letter + _SUBSCRIPTS[index]
    return f"${letter}_{index}$"  # no Unicode subscript: MyST inline math


def _pretty_plain(text: str) -> str:
    for word, letter in _GREEK.items():
        text = re.sub(rf"\b{word}(?=_[a-z0-9]\b|\b)", letter, text)
    for word, name in _NAMES.items():
        text = re.sub(rf"\b{word}\b", name, text)
    text = re.sub(r"\bsqrt\(", "√(", text)
    text = text.replace(" - ", " − ")
    # A minus sign: after a space, an opening bracket or an operator, before a number or symbol.
    text = re.sub(r"(^|[\s(=,])-(?=[\d.(|a-zA-Zα-ωĜ])", r"\1−", text)
    text = re.sub(r"\b([A-Za-zα-ω])_([a-z0-9])\b", _subscript, text)
    return re.sub(r"\^([0-9])\b", lambda m: m.group(1).translate(_SUPERSCRIPTS), text)


def pretty(text: str) -> str:
    """Plain-text formulas with Unicode: ``-p^2`` as ``−p²``, ``t_s`` as ``tₛ``, ``tau`` as ``τ``.

    Greek letters spelled out, subscripts (``S_u``, ``k_i``, and the gains
    ``kp``, ``ki``, ``kd`` and sample time ``Ts`` as typed), squares and
    minus signs become Unicode; a subscript Unicode lacks (``kd``, ``p_c``)
    becomes MyST inline math (``$k_d$``). Inline math already in the text
    (``$...$``) is left as it is.

    Parameters
    ----------
    text : str
        A note or formula written in ASCII, possibly with MyST inline math.

    Returns
    -------
    str
    """
    pieces = re.split(r"(\$[^$]*\$)", text)
    return "".join(
        piece if index % 2 else _pretty_plain(piece) for index, piece in enumerate(pieces)
    )


def format_value(value: float | complex, decimals: int) -> str:
    """A real or complex number as the book prints it, e.g. ``0.9951 + 0.0785j``.

    Parameters
    ----------
    value : float or complex
        The number.
    decimals : int
        Decimal places.

    Returns
    -------
    str
        Fixed-point text with Unicode minus signs and no negative zero.
    """
    value = complex(value)
    if value.imag == 0:
        return _number(value.real, decimals)
    sign = "+" if value.imag >= 0 else "−"
    return f"{_number(value.real, decimals)} {sign} {_number(abs(value.imag), decimals)}j"


def _is_number(text: str) -> bool:
    try:
        float(text.replace(",", "."))
    except ValueError:
        return False
    return True


def _is_power_of_ten(text: str | None) -> bool:
    """True for a printed number in e-notation, such as MATLAB's ``2.3e-06``."""
    return bool(text) and _is_number(text) and "e" in text.lower()


def _published(entry) -> str:
    """The published number as printed; e-notation in powers of ten (``2.3×10⁻⁶``)."""
    if _is_power_of_ten(entry.printed):
        mantissa = entry.printed.lower().split("e")[0]
        digits = len(mantissa.split(".")[1]) if "." in mantissa else 0
        return scientific(float(entry.printed), digits)
    if entry.printed and _is_number(entry.printed):
        return entry.printed.replace("-", "−")  # as printed, with a Unicode minus
    return entry.printed or format_value(entry.value, entry.decimals)


def _trim(text: str, keep: int) -> str:
    """Drop trailing zeros of the fraction, keeping at least ``keep`` decimals."""
    whole, _, fraction = text.partition(".")
    fraction = fraction[:keep] + fraction[keep:].rstrip("0")
    return f"{whole}.{fraction}" if fraction else whole


def _reproduced(value: float | complex, entry) -> str:
    """Ours (or a recomputed value) at the precision of the published one, plus one digit.

    The extra digit is dropped where the value has no more digits (``0.445``,
    printed ``1.3025``, as ``0.4450``, not ``0.44500``), never where it rounds
    to a zero (``4.97``, printed ``5``, as ``5.0``), and never a digit of the
    published precision. A symbolic printed value (``π/3``) has no precision: ours gets
    two decimals, or more if the tolerance band is narrower than a rounding step.
    """
    if entry.printed and not _is_number(entry.printed):
        band = abs(complex(entry.value)) * entry.tolerance
        decimals = max(2, math.ceil(-math.log10(band))) if band > 0 else 2
        return format_value(value, decimals)
    if _is_power_of_ten(entry.printed) and complex(value).imag == 0:
        mantissa = entry.printed.lower().split("e")[0]
        digits = len(mantissa.split(".")[1]) if "." in mantissa else 0
        return scientific(complex(value).real, digits + 1)
    decimals = entry.decimals
    value = complex(value)
    parts = [value.real] if value.imag == 0 else [value.real, abs(value.imag)]
    texts = [_number(part, decimals + 1) for part in parts]
    # The extra digit is left out only where the value has no more digits (0.445 = 0.4450...),
    # not where it rounds to a zero (4.97 is 5.0, not 5).
    step = 10.0**-decimals
    if all(abs(part - round(part, decimals)) <= 1e-6 * step for part in parts):
        texts = [_trim(text, decimals) for text in texts]
    if len(texts) == 1:
        return texts[0]
    sign = "+" if value.imag >= 0 else "−"
    return f"{texts[0]} {sign} {texts[1]}j"


@dataclass(frozen=True)
class Row:
    """One published number and ours.

    Attributes
    ----------
    key : str
        The published value's key.
    ours : float or complex
        The reproduced value, in the published unit.
    note : str, optional
        Why they differ (one sentence), or anything a reader must know.
    method : str, optional
        How ours was obtained, when one quantity is reproduced several ways.
    status : str, optional
        A status word of :data:`STATUSES` that overrides the computed one
        (e.g. ``"inconsistent"``).
    """

    key: str
    ours: float | complex
    note: str | None = None
    method: str | None = None
    status: str | None = None

    def __post_init__(self):
        if self.status is not None and self.status not in STATUSES:
            raise ValueError(
                f"unknown status {self.status!r}; expected one of {', '.join(STATUSES)}"
            )


@dataclass(frozen=True)
class PublishedTable:
    """A table of published numbers beside ours, with its notes.

    Attributes
    ----------
    frame : pandas.DataFrame
        The rows, as plain text (no markup).
    notes : list of str
        The distinct notes, numbered from 1 in the order they are first used.
    label : str or None
        The MyST target name (``{numref}`` it), or None for an unnumbered table.
    caption : str
        The caption (MyST markup allowed).
    bold : tuple of str
        The columns holding our (computed) values, shown bold.
    keys : tuple of str
        The published key of each row, in the order the rows were made (the
        frame's index labels 0, 1, ... point into it); empty for a table of
        anything else. :meth:`to_markdown` writes each row's key into its
        first cell as an invisible anchor (:func:`row_anchor`).
    kind : str
        What the keys are: ``"comparison"`` or ``"consistency"`` (keys of
        published values) or ``"claims"`` (keys of published claims); empty
        if there are no keys.
    """

    frame: pd.DataFrame
    notes: list[str] = field(default_factory=list)
    label: str | None = None
    caption: str = ""
    bold: tuple[str, ...] = ()
    keys: tuple[str, ...] = ()
    kind: str = ""

    def __post_init__(self):
        if self.keys and self.kind not in KINDS:
            raise ValueError(
                f"a table with keys needs a kind, one of {', '.join(KINDS)}; got {self.kind!r}"
            )

    @property
    def columns(self):
        """The frame's columns."""
        return self.frame.columns

    def __len__(self) -> int:
        return len(self.frame)

    def __repr__(self) -> str:
        text = self.frame.to_string(index=False) if len(self.frame) else "(no rows)"
        notes = [f"{i}. {note}" for i, note in enumerate(self.notes, start=1)]
        return "\n".join([text, *notes])

    def to_markdown(self) -> str:
        """The table as MyST Markdown: a captioned ``{table}`` and its notes.

        A table with :attr:`keys` starts each row's first cell with the row's
        invisible anchor (:func:`row_anchor`).

        Returns
        -------
        str

        Raises
        ------
        ValueError
            If the table has keys and a row's index label is not one of the
            positions it was made with.
        """
        columns = list(self.frame.columns)

        def cell(column, value):
            text = str(value).replace("|", "\\|")
            return f"**{text}**" if column in self.bold and text else text

        anchors = self._anchors()
        lines = ["| " + " | ".join(columns) + " |", "|" + "---|" * len(columns)]
        for position, (_, row) in enumerate(self.frame.iterrows()):
            cells = [cell(c, row[c]) for c in columns]
            if anchors and cells:
                cells[0] = anchors[position] + cells[0]
            lines.append("| " + " | ".join(cells) + " |")
        body = "\n".join(lines)
        if self.label:
            body = (
                f":::{{table}} {self.caption}\n:name: {self.label}\n:align: center\n\n{body}\n:::"
            )
        elif self.caption:
            body = f"{self.caption}\n\n{body}"
        if self.notes:
            notes = [f"{str(i).translate(_SUPERSCRIPTS)} {n}" for i, n in enumerate(self.notes, 1)]
            body += "\n\n" + " \\\n".join(notes)
        return body

    def _repr_markdown_(self) -> str:
        return self.to_markdown()

    def _anchors(self) -> list[str]:
        """The invisible anchor of each shown row, found through the frame's index labels.

        A chapter may delete or rewrite columns, or drop rows (the labels of the
        rows kept still point into :attr:`keys`); a row whose label does not is an error.
        """
        if not self.keys:
            return []
        seen: dict[str, int] = {}
        anchors = []
        for label in self.frame.index:
            if not isinstance(label, (int, np.integer)) or not 0 <= label < len(self.keys):
                raise ValueError(
                    f"table {self.label or '(unlabelled)'}: row {label!r} has no key; "
                    f"its index labels must be the positions 0..{len(self.keys) - 1} "
                    "the table was made with"
                )
            key = self.keys[label]
            seen[key] = seen.get(key, 0) + 1
            anchors.append(row_anchor(self.kind, key, self.label, seen[key]))
        return anchors


class _Notes:
    def __init__(self):
        self.notes: list[str] = []

    def mark(self, note: str | None) -> str:
        if not note:
            return ""
        if note not in self.notes:
            self.notes.append(note)
        return str(self.notes.index(note) + 1).translate(_SUPERSCRIPTS)


def _as_row(row) -> Row:
    if isinstance(row, Row):
        return row
    key, ours, *rest = row
    note = rest[0] if rest else None
    method = rest[1] if len(rest) > 1 else None
    return Row(key, ours, note, method)


def comparison_table(rows, *, label: str | None = None, caption: str = "") -> PublishedTable:
    """Published vs reproduced, one row per published number.

    A row within the value's tolerance is "reproduced", or "by construction"
    if the synthetic truth was calibrated to it; outside it is "differs", and
    one without a note is flagged "differs: unexplained" so that nothing is
    hidden. Ours is rounded to one digit more than the document prints, that
    digit dropped where ours has no more digits (``0.4450``, not ``0.44500``);
    a symbolic printed value
    (``π/3``) gets two decimals, or more where the tolerance needs them. Notes
    and methods are written with :func:`pretty`.

    Parameters
    ----------
    rows : list of Row or tuple
        :class:`Row` objects, or tuples ``(key, ours)``, ``(key, ours, note)``
        or ``(key, ours, note, method)``.
    label : str, optional
        MyST target name, e.g. ``"tbl-pendulum-published"``.
    caption : str
        The table's caption.

    Returns
    -------
    PublishedTable
        Columns: quantity, §, published, ours, unit, tolerance, status. A
        row's method is written in its quantity cell, in parentheses, so that
        the table keeps seven columns and fits the page.
    """
    rows = [_as_row(r) for r in rows]
    notes = _Notes()
    records = []
    for row in rows:
        entry = get(row.key)
        within = relative_difference(row.ours, entry.value) <= entry.tolerance
        status = row.status or (
            ("by construction" if entry.calibrated else "reproduced") if within else "differs"
        )
        note = pretty(row.note) if row.note else None
        if status == "differs" and not note:
            note = "unexplained: no reason given"
        if status == "by construction" and not note:
            note = "the synthetic truth was calibrated to this number (data/README.md)"
        quantity = f"{entry.description} {entry.symbol}".strip()
        if row.method:
            quantity += f" ({pretty(row.method)})"
        record = {
            "quantity": quantity,
            "§": entry.section,
            "published": _published(entry),
            "ours": _reproduced(row.ours, entry),
            "unit": _unit(entry.unit),
            "tolerance": f"±{100 * entry.tolerance:g} %",
            "status": f"{status} {notes.mark(note)}".strip(),
        }
        records.append(record)
    frame = pd.DataFrame.from_records(records)
    keys = tuple(row.key for row in rows)
    return PublishedTable(
        frame, notes.notes, label, caption, bold=("ours",), keys=keys, kind="comparison"
    )


def consistency_table(checks, *, label: str | None = None, caption: str = "") -> PublishedTable:
    """The document checked against itself: each published number recomputed from the others.

    Parameters
    ----------
    checks : list of ConsistencyCheck
        E.g. ``lab_report.consistency_checks("§2.3")``.
    label : str, optional
        MyST target name.
    caption : str
        The table's caption.

    Returns
    -------
    PublishedTable
        Columns: quantity, §, published, recomputed, how, status
        (``consistent`` or ``inconsistent``, with the finding as a note);
        the recomputed value has the precision of ``ours`` in
        :func:`comparison_table`, the formula and finding go through
        :func:`pretty`.
    """
    checks = list(checks)
    notes = _Notes()
    records = []
    for check in checks:
        entry = check.published
        status = "consistent" if check.consistent else "inconsistent"
        records.append(
            {
                "quantity": f"{entry.description} {entry.symbol}".strip(),
                "§": entry.section,
                "published": _published(entry),
                "recomputed": _reproduced(check.recomputed, entry),
                "how": pretty(check.how),
                "status": f"{status} {notes.mark(pretty(check.finding))}".strip(),
            }
        )
    keys = tuple(check.key for check in checks)
    frame = pd.DataFrame.from_records(records)
    return PublishedTable(frame, notes.notes, label, caption, keys=keys, kind="consistency")


def claims_table(rows, *, label: str | None = None, caption: str = "") -> PublishedTable:
    """Claims against evidence, one row per claim.

    Parameters
    ----------
    rows : list of tuples
        ``(key, evidence, holds)``: the key of a claim, our evidence in one
        sentence, and whether the claim holds (``True``, ``False`` or ``None``
        for partly).
    label : str, optional
        MyST target name.
    caption : str
        The table's caption.

    Returns
    -------
    PublishedTable
        Columns: claim, §, status (``reproduced``, ``does not hold`` or
        ``partly``); the evidence of each row is its note, written with
        :func:`pretty`.

    Raises
    ------
    KeyError
        If a key is not a published claim.
    ValueError
        If ``holds`` is not ``True``, ``False`` or ``None``.
    """
    rows = list(rows)
    notes = _Notes()
    records = []
    for key, evidence, holds in rows:
        claim = CLAIMS[key]
        if holds not in (True, False, None):
            raise ValueError(
                f"claim {key!r}: holds must be True, False or None (partly), got {holds!r}"
            )
        status = {True: "reproduced", False: "does not hold", None: "partly"}[holds]
        records.append(
            {
                "claim": claim.text,
                "§": claim.section,
                "status": f"{status} {notes.mark(pretty(evidence))}",
            }
        )
    frame = pd.DataFrame.from_records(records, columns=["claim", "§", "status"])
    keys = tuple(key for key, _, _ in rows)
    return PublishedTable(frame, notes.notes, label, caption, keys=keys, kind="claims")
