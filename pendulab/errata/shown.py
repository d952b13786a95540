"""The published tables read back from the markdown they render as: what the chapters show.

:meth:`pendulab.published.PublishedTable.to_markdown` writes one format, and
every row of a comparison, consistency or claims table starts with its
invisible anchor (:func:`pendulab.published.tables.row_anchor`); the parser
here is its exact inverse. A chapter may delete or rewrite columns after
making a table: the cells are read by their headers, and a column it removed
is simply absent.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

__all__ = ["ShownRow", "ShownTable", "read_tables", "split_status"]

_SUPERSCRIPT_DIGITS = "⁰¹²³⁴⁵⁶⁷⁸⁹"
_FROM_SUPERSCRIPTS = str.maketrans(_SUPERSCRIPT_DIGITS, "0123456789")

_ANCHOR = re.compile(
    r'^<span (?:id="(?P<id>[^"]*)" )?data-pub="(?P<kind>\w+)" data-key="(?P<key>[^"]+)"></span>'
)
_OPENING = re.compile(r"^:::\{table\}[ \t]*(?P<caption>[^\n]*)\n(?P<options>(?::[^\n]*\n)*)")
_NOTE = re.compile(rf"^(?P<number>[{_SUPERSCRIPT_DIGITS}]+) (?P<text>.*)$", re.DOTALL)
_STATUS = re.compile(rf"^(?P<words>.*?)(?: (?P<marks>[{_SUPERSCRIPT_DIGITS}]+))?$", re.DOTALL)
_CELL_SPLIT = re.compile(r"(?<!\\)\|")


@dataclass(frozen=True)
class ShownRow:
    """One keyed row of a published table, as a chapter shows it.

    Attributes
    ----------
    kind : str
        ``"comparison"``, ``"consistency"`` or ``"claims"``.
    key : str
        The published value's or claim's key.
    anchor : str
        The row's HTML ``id`` (empty if the table has no label).
    cells : dict of str to str
        Each shown column's header and cell, as MyST text (bold markers of
        our values removed, escaped pipes unescaped).
    status : str
        The status words of the status cell, without the note marker.
    notes : tuple of str
        The notes the status cell points to (the reason, finding or evidence).
    position : int
        The row's position in the table, from 0.
    """

    kind: str
    key: str
    anchor: str
    cells: dict
    status: str
    notes: tuple[str, ...]
    position: int


@dataclass(frozen=True)
class ShownTable:
    """A published table as it renders: caption, label, columns and keyed rows.

    Attributes
    ----------
    label : str or None
        Its MyST target name.
    caption : str
        Its caption.
    columns : tuple of str
        The headers shown.
    rows : tuple of ShownRow
        The rows that carry a key, in order.
    notes : tuple of str
        Every note under the table, in order (note 1 first).
    """

    label: str | None
    caption: str
    columns: tuple[str, ...]
    rows: tuple[ShownRow, ...]
    notes: tuple[str, ...]


def split_status(text: str) -> tuple[str, list[int]]:
    """A status cell's words and the numbers of the notes it points to.

    Parameters
    ----------
    text : str
        E.g. ``"differs ³"``, ``"by construction"`` or ``"reproduced ¹²"``.

    Returns
    -------
    (str, list of int)
        The words and the note numbers (from 1); no numbers without a marker.
    """
    match = _STATUS.match(text.strip())
    words, marks = match.group("words"), match.group("marks")
    return words.strip(), ([int(marks.translate(_FROM_SUPERSCRIPTS))] if marks else [])


def _cells(line: str) -> list[str]:
    inner = line.strip()
    if not (inner.startswith("|") and inner.endswith("|")):
        raise ValueError(f"not a table row: {line[:60]!r}")
    return [cell.strip() for cell in _CELL_SPLIT.split(inner[1:-1])]


def _unescape(text: str) -> str:
    return text.replace("\\|", "|")


def _unbold(text: str) -> str:
    return text[2:-2] if len(text) >= 4 and text.startswith("**") and text.endswith("**") else text


def _notes(text: str) -> tuple[str, ...]:
    if not text.strip():
        return ()
    notes = []
    for piece in text.strip().split(" \\\n"):
        match = _NOTE.match(piece.strip())
        if not match:
            raise ValueError(f"not a table note: {piece[:60]!r}")
        number = int(match.group("number").translate(_FROM_SUPERSCRIPTS))
        if number != len(notes) + 1:
            raise ValueError(f"table note {number} where note {len(notes) + 1} was expected")
        notes.append(match.group("text"))
    return tuple(notes)


def _read_one(markdown: str) -> ShownTable | None:
    label, caption, rest = None, "", markdown
    opening = _OPENING.match(markdown)
    if opening:
        caption = opening.group("caption").strip()
        for option in opening.group("options").splitlines():
            name, _, value = option[1:].partition(":")
            if name.strip() == "name":
                label = value.strip()
        body, closing, after = markdown[opening.end() :].partition("\n:::")
        if not closing:
            raise ValueError(f"table {label}: no closing ':::'")
        rest = after
        lines = [line for line in body.strip("\n").splitlines() if line.strip()]
    else:
        table_text, _, rest = markdown.partition("\n\n")
        lines = [line for line in table_text.splitlines() if line.strip()]
        if lines and not lines[0].startswith("|"):  # an unlabelled table's caption
            caption = lines[0]
            table_text, _, rest = rest.partition("\n\n")
            lines = [line for line in table_text.splitlines() if line.strip()]
    if len(lines) < 2 or not re.fullmatch(r"\|(---\|)+", lines[1].strip()):
        return None
    columns = tuple(_unescape(cell) for cell in _cells(lines[0]))
    notes = _notes(rest)
    rows = []
    for position, line in enumerate(lines[2:]):
        cells = _cells(line)
        if len(cells) != len(columns):
            raise ValueError(
                f"table {label}: row {position} has {len(cells)} cells for {len(columns)} columns"
            )
        anchor = _ANCHOR.match(cells[0])
        if not anchor:
            continue
        cells[0] = cells[0][anchor.end() :]
        pairs = zip(columns, cells, strict=True)
        texts = {column: _unbold(_unescape(cell)) for column, cell in pairs}
        status, numbers = split_status(texts.get("status", ""))
        for number in numbers:
            if not 1 <= number <= len(notes):
                raise ValueError(f"table {label}: row {position} points to a missing note")
        rows.append(
            ShownRow(
                kind=anchor.group("kind"),
                key=anchor.group("key"),
                anchor=anchor.group("id") or "",
                cells=texts,
                status=status,
                notes=tuple(notes[number - 1] for number in numbers),
                position=position,
            )
        )
    return ShownTable(label, caption, columns, tuple(rows), notes)


def read_tables(markdown: str) -> list[ShownTable]:
    """The published tables in one ``text/markdown`` output.

    Parameters
    ----------
    markdown : str
        What a cell displayed, e.g. ``PublishedTable.to_markdown()``.

    Returns
    -------
    list of ShownTable
        The tables whose rows carry keys (one, or none: a table of anything
        else, or markdown that is not a table, gives an empty list).

    Raises
    ------
    ValueError
        If the markdown is a keyed table but not in the format
        :meth:`~pendulab.published.PublishedTable.to_markdown` writes (a
        row with the wrong number of cells, notes out of order, a status
        pointing to a missing note).
    """
    if 'data-pub="' not in markdown:
        return []
    table = _read_one(markdown)
    return [table] if table is not None and table.rows else []
