"""The errata page: every number and claim the two documents publish, and what the book found.

Each published value of :mod:`pendulab.published` gets one entry: where the
document prints it, our value and status as the chapters' published tables
show them (read back from the chapters' stored outputs by
:mod:`~pendulab.errata.shown`, so nothing is recomputed here and nothing can
drift from the chapters), and why. A value that no comparison table shows
gets the status its consistency checks give, or *not shown*, with the reason;
claims get their own entries. The entries are sorted by the chapter whose
table shows them.
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from dataclasses import dataclass, field

import pandas as pd

from ..published import CLAIMS, LAB_REPORT, STATUSES, THESIS, VALUES, PublishedTable
from ..published import comparison_table as _comparison_table
from .book import Chapter, page_link
from .shown import ShownRow, ShownTable, read_tables

__all__ = [
    "VALUE_CATEGORIES",
    "CLAIM_CATEGORIES",
    "Appearance",
    "Erratum",
    "appearances",
    "value_errata",
    "claim_errata",
    "errata_frame",
    "counts",
    "errata_table",
    "summary",
]

#: What each status of a published value on the errata page means, best first.
VALUE_CATEGORIES = {
    "reproduced": STATUSES["reproduced"],
    "by construction": STATUSES["by construction"],
    "differs, explained": STATUSES["differs"],
    "differs, unexplained": "outside the tolerance, and the chapter gives no reason",
    "inconsistent in the document": STATUSES["inconsistent"],
    "not reproducible": STATUSES["not reproducible"],
    "consistent with the document": (
        "not compared with ours, but recomputed from the document's other numbers, and they agree"
    ),
    "not shown": "in no table of the book: quoted in the prose, an input of a chapter, or unused",
}

#: What each status of a published claim on the errata page means, best first.
CLAIM_CATEGORIES = {
    "reproduced": "our evidence supports the claim",
    "partly": "the claim holds only in part (see the note)",
    "does not hold": "our evidence contradicts the claim",
    "not shown": "in no chapter's claims table",
}

# A comparison table's status word, as a category of VALUE_CATEGORIES.
_FROM_STATUS = {
    "reproduced": "reproduced",
    "by construction": "by construction",
    "differs": "differs, explained",
    "inconsistent": "inconsistent in the document",
    "not reproducible": "not reproducible",
}

_SUPERSCRIPTS = str.maketrans("0123456789", "⁰¹²³⁴⁵⁶⁷⁸⁹")
_NOT_SHOWN = {
    "prose": "not in a table: quoted in the chapter's prose, as the document prints it",
    "code": "not in a table: an input of the chapter's code, used as the document prints it",
    "": "in no table, prose or code of the chapters",
}


@dataclass(frozen=True)
class Appearance:
    """One row of a chapter's published table that shows a given key.

    Attributes
    ----------
    chapter : Chapter
        The chapter.
    cell : int
        Index of the code cell whose output holds the table.
    table : ShownTable
        The table, as read back.
    row : ShownRow
        The row.
    """

    chapter: Chapter
    cell: int
    table: ShownTable
    row: ShownRow

    @property
    def order(self) -> tuple[int, int, int]:
        """Where it is in the book: chapter, cell and row positions."""
        return (self.chapter.order, self.cell, self.row.position)

    @property
    def reference(self) -> str:
        """A MyST reference to its table (or to its chapter, for an unlabelled table)."""
        if self.table.label:
            return f"{{numref}}`{self.table.label}`"
        return f"{{ref}}`{self.chapter.label}`"


@dataclass(frozen=True)
class Erratum:
    """One published value or claim on the errata page.

    Attributes
    ----------
    key : str
        Its key in :mod:`pendulab.published`.
    claim : bool
        True for a claim, False for a number.
    document : str
        :data:`~pendulab.published.LAB_REPORT` or :data:`~pendulab.published.THESIS`.
    section : str
        Where the document prints it (section, equation, figure or table).
    text : str
        The quantity (description and symbol) or the claim, as MyST.
    published : str
        The number as the book's tables print it (empty for a claim).
    unit : str
        Its unit (empty if dimensionless, or for a claim).
    ours : tuple of str
        Our value(s) as the chapters show them, with the method where a value
        is compared several ways; empty if no comparison table shows it.
    category : str
        Its status on the page: a key of :data:`VALUE_CATEGORIES` or
        :data:`CLAIM_CATEGORIES`.
    statuses : tuple of str
        The status words the page shows (several if the chapters' rows differ,
        plus ``"inconsistent"`` for a value compared with ours whose own
        document contradicts it).
    notes : tuple of str
        The explanations: the chapters' notes, findings or evidence, or why it
        is not shown.
    shown : tuple of Appearance
        The chapter rows that show it, in book order (comparison rows first).
    mentioned : tuple of (Chapter, str)
        For an entry no table shows: the chapters that quote it in their
        prose (``"prose"``) or use it in their code (``"code"``).
    """

    key: str
    claim: bool
    document: str
    section: str
    text: str
    published: str
    unit: str
    ours: tuple[str, ...]
    category: str
    statuses: tuple[str, ...]
    notes: tuple[str, ...]
    shown: tuple[Appearance, ...] = field(default=(), repr=False)
    mentioned: tuple = field(default=(), repr=False)

    @property
    def chapter(self) -> Chapter | None:
        """The chapter it is sorted under: its first table's, or its first mention's."""
        if self.shown:
            return self.shown[0].chapter
        return self.mentioned[0][0] if self.mentioned else None


def appearances(chapters: Sequence[Chapter]) -> dict[str, dict[str, list[Appearance]]]:
    """Every keyed row of every published table in the chapters' stored outputs.

    Parameters
    ----------
    chapters : sequence of Chapter
        E.g. :func:`~pendulab.errata.book.read_chapters`.

    Returns
    -------
    dict
        ``{kind: {key: [Appearance, ...]}}`` for the kinds ``"comparison"``,
        ``"consistency"`` and ``"claims"``, each list in book order.
    """
    found: dict[str, dict[str, list[Appearance]]] = {
        kind: {} for kind in ("comparison", "consistency", "claims")
    }
    for chapter in chapters:
        for cell, markdown in chapter.markdown_outputs():
            for table in read_tables(markdown):
                for row in table.rows:
                    entry = Appearance(chapter, cell, table, row)
                    found.setdefault(row.kind, {}).setdefault(row.key, []).append(entry)
    return found


def _mentions(chapters: Sequence[Chapter], key: str) -> tuple:
    """The chapters that quote ``pub.<key>`` in their prose, or the quoted key in their code."""
    glue = re.compile(rf"`pub\.{re.escape(key)}(?![\w.])")
    literal = re.compile(rf"[\"']{re.escape(key)}[\"']")
    found = []
    for chapter in chapters:
        if any(glue.search(text) for _, text in chapter.markdown()):
            found.append((chapter, "prose"))
        elif any(literal.search(text) for _, text in chapter.code()):
            found.append((chapter, "code"))
    return tuple(found)


def _method(row: ShownRow, quantity: str) -> str:
    """The method a comparison row names in its quantity cell, in parentheses after it."""
    cell = row.cells.get("quantity", "")
    if cell.startswith(quantity):
        match = re.fullmatch(r" \((.*)\)", cell[len(quantity) :])
        if match:
            return match.group(1)
    return ""


def _row_category(row: ShownRow) -> str:
    category = _FROM_STATUS.get(row.status)
    if category is None:
        raise ValueError(f"comparison row of {row.key!r}: unknown status {row.status!r}")
    if category == "differs, explained" and any(n.startswith("unexplained") for n in row.notes):
        return "differs, unexplained"
    return category


def _unique(items) -> tuple:
    return tuple(dict.fromkeys(items))


def _published_texts() -> dict[str, str]:
    """Every published value as the book's comparison tables print it."""
    keys = list(VALUES)
    table = _comparison_table([(key, VALUES[key].value) for key in keys])
    return dict(zip(keys, table.frame["published"], strict=True))


def _unit(unit: str) -> str:
    return unit.replace("^2", "²").replace("^3", "³")


def _value_erratum(key, compared, checked, mentioned, published) -> Erratum:
    entry = VALUES[key]
    quantity = f"{entry.description} {entry.symbol}".strip()
    inconsistent = [a for a in checked if a.row.status == "inconsistent"]
    several = len(compared) > 1
    ours, notes = [], []
    for appearance in compared:
        row = appearance.row
        method = _method(row, quantity) if several else ""
        value = row.cells.get("ours", "")
        if value:
            ours.append(f"{value} ({method})" if method else value)
        notes += [f"{method}: {note}" if method else note for note in row.notes]
    if compared:
        categories = [_row_category(a.row) for a in compared]
        category = min(categories, key=list(VALUE_CATEGORIES).index)
        statuses = [a.row.status for a in compared]
        if inconsistent and "inconsistent" not in statuses:
            statuses.append("inconsistent")
        notes += [note for a in inconsistent for note in a.row.notes]
    elif checked:
        category = (
            "inconsistent in the document" if inconsistent else "consistent with the document"
        )
        statuses = ["inconsistent" if inconsistent else "consistent"]
        notes += [note for a in (inconsistent or checked) for note in a.row.notes]
    else:
        category = "not shown"
        statuses = ["not shown"]
        notes.append(_NOT_SHOWN[mentioned[0][1] if mentioned else ""])
    return Erratum(
        key=key,
        claim=False,
        document=entry.document,
        section=entry.section,
        text=quantity,
        published=published,
        unit=_unit(entry.unit),
        ours=_unique(ours),
        category=category,
        statuses=_unique(statuses),
        notes=_unique(notes),
        shown=tuple(compared) + tuple(checked),
        mentioned=() if (compared or checked) else mentioned,
    )


def _sort(entries: list[Erratum], registry: list[str]) -> list[Erratum]:
    def order(entry: Erratum):
        if entry.shown:
            return (*entry.shown[0].order, 0)
        if entry.mentioned:
            return (entry.mentioned[0][0].order, math.inf, math.inf, registry.index(entry.key))
        return (math.inf, math.inf, math.inf, registry.index(entry.key))

    return sorted(entries, key=order)


def value_errata(chapters: Sequence[Chapter]) -> list[Erratum]:
    """One entry per published value of both documents, sorted by chapter.

    Parameters
    ----------
    chapters : sequence of Chapter
        The chapters, as stored (:func:`~pendulab.errata.book.read_chapters`).

    Returns
    -------
    list of Erratum
        Every key of :data:`pendulab.published.VALUES`, sorted by the chapter,
        table and row that first shows it (a comparison row, else a consistency
        row); then the values no table shows, under the first chapter that
        mentions them; then those no chapter mentions.

    Raises
    ------
    ValueError
        If a chapter's table shows a key that is not a published value, or a
        status word the page does not know.
    """
    found = appearances(chapters)
    for kind in ("comparison", "consistency"):
        unknown = sorted(set(found[kind]) - set(VALUES))
        if unknown:
            raise ValueError(f"{kind} tables show keys that are not published values: {unknown}")
    published = _published_texts()
    entries = []
    for key in VALUES:
        compared = found["comparison"].get(key, [])
        checked = found["consistency"].get(key, [])
        mentioned = () if (compared or checked) else _mentions(chapters, key)
        entries.append(_value_erratum(key, compared, checked, mentioned, published[key]))
    return _sort(entries, list(VALUES))


def claim_errata(chapters: Sequence[Chapter]) -> list[Erratum]:
    """One entry per published claim of both documents, sorted by chapter.

    Parameters
    ----------
    chapters : sequence of Chapter
        The chapters, as stored.

    Returns
    -------
    list of Erratum
        Every key of :data:`pendulab.published.CLAIMS`, sorted like
        :func:`value_errata`; a claim no claims table shows is *not shown*.

    Raises
    ------
    ValueError
        If a claims table shows a key that is not a published claim.
    """
    found = appearances(chapters)["claims"]
    unknown = sorted(set(found) - set(CLAIMS))
    if unknown:
        raise ValueError(f"claims tables show keys that are not published claims: {unknown}")
    entries = []
    for key, claim in CLAIMS.items():
        shown = found.get(key, [])
        statuses = _unique(a.row.status for a in shown) or ("not shown",)
        unknown_status = set(statuses) - set(CLAIM_CATEGORIES)
        if unknown_status:
            raise ValueError(f"claim {key!r}: unknown status {sorted(unknown_status)}")
        category = min(statuses, key=list(CLAIM_CATEGORIES).index)
        notes = [note for a in shown for note in a.row.notes] or [CLAIM_CATEGORIES["not shown"]]
        entries.append(
            Erratum(
                key=key,
                claim=True,
                document=claim.document,
                section=claim.section,
                text=claim.text,
                published="",
                unit="",
                ours=(),
                category=category,
                statuses=statuses,
                notes=_unique(notes),
                shown=tuple(shown),
            )
        )
    return _sort(entries, list(CLAIMS))


def errata_frame(entries: Sequence[Erratum]) -> pd.DataFrame:
    """The entries as plain data, one row each (for tests and analysis, not display).

    Parameters
    ----------
    entries : sequence of Erratum
        From :func:`value_errata` or :func:`claim_errata`.

    Returns
    -------
    pandas.DataFrame
        Columns: key, document, section, text, published, ours (``"; "``
        between several), unit, category, status, notes (``" | "`` between
        several), chapter (its docname, or empty), tables (their labels,
        ``", "`` between several).
    """
    records = []
    for entry in entries:
        chapter = entry.chapter
        records.append(
            {
                "key": entry.key,
                "document": entry.document,
                "section": entry.section,
                "text": entry.text,
                "published": entry.published,
                "ours": "; ".join(entry.ours),
                "unit": entry.unit,
                "category": entry.category,
                "status": ", ".join(entry.statuses),
                "notes": " | ".join(entry.notes),
                "chapter": chapter.docname if chapter else "",
                "tables": ", ".join(_unique(a.table.label or "" for a in entry.shown)),
            }
        )
    columns = ["key", "document", "section", "text", "published", "ours", "unit"]
    columns += ["category", "status", "notes", "chapter", "tables"]
    return pd.DataFrame.from_records(records, columns=columns)


def counts(entries: Sequence[Erratum]) -> pd.DataFrame:
    """How many entries of each document have each status.

    Parameters
    ----------
    entries : sequence of Erratum
        All values (:func:`value_errata`) or all claims (:func:`claim_errata`),
        not a mix.

    Returns
    -------
    pandas.DataFrame
        One row per category of :data:`VALUE_CATEGORIES` (or
        :data:`CLAIM_CATEGORIES`), in that order, and a last row "all";
        columns: status, meaning, lab report, thesis, both (integers).

    Raises
    ------
    ValueError
        If the entries mix values and claims.
    """
    kinds = {entry.claim for entry in entries}
    if len(kinds) > 1:
        raise ValueError("counts: the entries mix values and claims; count them separately")
    categories = CLAIM_CATEGORIES if kinds == {True} else VALUE_CATEGORIES
    records = []
    for category, meaning in categories.items():
        per = [
            sum(e.category == category and e.document == doc for e in entries)
            for doc in (LAB_REPORT, THESIS)
        ]
        records.append(
            {"status": category, "meaning": meaning, LAB_REPORT: per[0], THESIS: per[1]}
        )
    frame = pd.DataFrame.from_records(records)
    frame["both"] = frame[LAB_REPORT] + frame[THESIS]
    total = {"status": "all", "meaning": "", **frame[[LAB_REPORT, THESIS, "both"]].sum()}
    frame = pd.concat([frame, pd.DataFrame([total])], ignore_index=True)
    return frame.astype({LAB_REPORT: int, THESIS: int, "both": int})


class _Notes:
    def __init__(self):
        self.notes: list[str] = []

    def marks(self, notes) -> str:
        numbers = []
        for note in notes:
            if note not in self.notes:
                self.notes.append(note)
            numbers.append(str(self.notes.index(note) + 1).translate(_SUPERSCRIPTS))
        return " ".join(numbers)


def _where(entry: Erratum) -> str:
    if entry.shown:
        return ", ".join(_unique(a.reference for a in entry.shown))
    if entry.mentioned:
        return ", ".join(_unique(f"{{ref}}`{c.label}`" for c, _ in entry.mentioned))
    return "—"


def _linked_text(entry: Erratum, docname: str) -> str:
    own = f'<span id="errata-{"claim-" if entry.claim else ""}{entry.key}"></span>'
    anchored = [a for a in entry.shown if a.row.anchor]
    if not anchored:
        return own + entry.text
    first = anchored[0]
    href = page_link(docname, first.chapter.docname, first.row.anchor)
    return f'{own}<a href="{href}">{entry.text}</a>'


def errata_table(
    entries: Sequence[Erratum],
    *,
    document: str | None = None,
    label: str,
    caption: str,
    docname: str = "book/errata",
) -> PublishedTable:
    """The entries of one document as a numbered, captioned table, each explained in a note.

    Each quantity (or claim) links to the chapter row that shows it and
    carries an invisible anchor ``errata-<key>`` (``errata-claim-<key>``
    for a claim), so that a page can link to its entry.

    Parameters
    ----------
    entries : sequence of Erratum
        From :func:`value_errata` or :func:`claim_errata`.
    document : str, optional
        Keep only this document's entries.
    label : str
        The MyST target name, e.g. ``"tbl-errata-lab-report"``.
    caption : str
        The caption.
    docname : str, default "book/errata"
        The document the table is shown in (the links are relative to it).

    Returns
    -------
    PublishedTable
        For values the columns quantity, §, published, ours (bold), unit,
        status, shown in; for claims claim, §, status, shown in. The status
        cell's markers point to the notes under the table.

    Raises
    ------
    ValueError
        If the label is empty, or the entries mix values and claims.
    """
    if not label:
        raise ValueError("errata_table: a label is needed (the table is numbered)")
    if len({entry.claim for entry in entries}) > 1:
        raise ValueError("errata_table: the entries mix values and claims")
    notes = _Notes()
    records = []
    for entry in entries:
        if document is not None and entry.document != document:
            continue
        status = ", ".join(entry.statuses)
        marks = notes.marks(entry.notes)
        record = {"claim" if entry.claim else "quantity": _linked_text(entry, docname)}
        record["§"] = entry.section
        if not entry.claim:
            record["published"] = entry.published
            record["ours"] = "; ".join(f"**{o}**" for o in entry.ours) if entry.ours else "—"
            record["unit"] = entry.unit
        record["status"] = f"{status} {marks}".strip()
        record["shown in"] = _where(entry)
        records.append(record)
    frame = pd.DataFrame.from_records(records)
    return PublishedTable(frame, notes.notes, label, caption)


def summary(values: Sequence[Erratum], claims: Sequence[Erratum]) -> dict[str, int]:
    """The numbers the errata page quotes in its prose.

    Parameters
    ----------
    values : sequence of Erratum
        Every published value (:func:`value_errata`).
    claims : sequence of Erratum
        Every published claim (:func:`claim_errata`).

    Returns
    -------
    dict of str to int
        ``values`` and ``claims`` (how many), ``compared`` (values some
        comparison table shows), ``compared_inconsistent`` (of those, how many a
        consistency table finds inconsistent with the document's other
        numbers), ``checked_only`` (values only a consistency table shows),
        ``not_shown`` (values no table shows), ``chapters`` (how many chapters
        show a published table) and ``claims_shown`` (claims some claims table
        shows).
    """
    compared = [e for e in values if any(a.row.kind == "comparison" for a in e.shown)]
    return {
        "values": len(values),
        "claims": len(claims),
        "compared": len(compared),
        "compared_inconsistent": sum(
            any(a.row.kind == "consistency" and a.row.status == "inconsistent" for a in e.shown)
            for e in compared
        ),
        "checked_only": sum(bool(e.shown) for e in values) - len(compared),
        "not_shown": sum(not e.shown for e in values),
        "chapters": len({a.chapter.docname for e in [*values, *claims] for a in e.shown}),
        "claims_shown": sum(bool(e.shown) for e in claims),
    }
