"""The errata page and the glossary as Markdown pages, written from the stored chapters.

Both pages only read the chapters back (nothing on them is computed), so they are plain
Markdown files, ``book/errata.md`` and ``book/glossary.md``, written by
``python -m pendulab.errata`` (``make refresh`` runs it after the chapters) rather than
notebooks that the build would start a kernel for. ``tests/test_errata_book.py`` and
``tests/test_glossary.py`` check that the committed pages are what this module writes from
the committed chapters, so a chapter that changes a number fails the tests until the pages
are written again.
"""

from __future__ import annotations

import re
from pathlib import Path

from ..published.values import LAB_REPORT, THESIS
from .book import BOOK_ROOT, Chapter, read_chapters
from .glossary import glossary_page
from .page import claim_errata, counts, errata_table, summary, value_errata

__all__ = ["PAGES", "errata_markdown", "glossary_markdown", "write_pages"]

#: The pages this module writes, relative to the book's root.
PAGES = ("book/errata.md", "book/glossary.md")

_MADE = """
```{{admonition}} How this page is made
:class: tip
This page is written from the book itself by `python -m pendulab.errata` (`make refresh`
runs it after the chapters): {what} The tests fail when it is not what the stored
chapters give.
```
"""

_ERRATA_INTRO = """
This page lists every number that the lab report {{cite:p}}`milidoni2024` and the thesis
{{cite:p}}`kuzbari2020` publish, and every claim they make, with what the book found: where
the document prints it, the number as printed, ours, the status and the reason. Nothing on
it is computed here. It is made from the book itself: every *published vs reproduced*,
consistency and claims table of the chapters is read back from the chapter's stored outputs
and joined with the package's register of published values, `pendulab.published`. A number
here is therefore the number its chapter shows, and a number that no chapter shows is listed
too, with the reason.

## Counts

The two documents publish {values} numbers. The chapters compare {compared} of them with
ours, in their *published vs reproduced* tables; they check {checked_only} more only against
the document's other numbers, in a consistency table; the other {not_shown} are in no table,
and their note says why (most are inputs that a chapter uses as printed: a gain, a mass, the
size of a step). {{numref}}`tbl-errata-counts` counts them by status. A number compared
more than once (by two methods, or in two chapters) counts once, under its best status, and
its row shows every comparison. Of the compared numbers, {compared_inconsistent} also
disagree with the document's own other numbers: their status adds *inconsistent*, and the
note gives the finding.
"""

_LAB_REPORT = """
## The lab report's numbers

{numref}`tbl-errata-lab-report` lists the lab report's numbers in the order of the chapters
that show them (1–5), then those no table shows. Each quantity links to the row of the
chapter's table that shows it, and *shown in* names the tables; the status is the chapter's,
and the note under the table is the chapter's reason, finding or remark.
"""

_THESIS = """
## The thesis' numbers

{numref}`tbl-errata-thesis` lists the thesis' numbers in the same way, in the order of
chapters 6–10.
"""

_CLAIMS = """
## Claims

Besides numbers, the documents make {claims} claims that the chapters test: that a
controller stabilizes the plant, that a formula holds, that a figure shows what its caption
says. {claims_shown} of them are in a chapter's claims table;
{{numref}}`tbl-errata-claim-counts` counts them by status, and
{{numref}}`tbl-errata-lab-report-claims` and {{numref}}`tbl-errata-thesis-claims` list them,
each with the chapter's evidence as its note.
"""

_STAYS_RIGHT = """
## How this page stays right

The chapters compute our values; this page only reads them back. Each row of a chapter's
published table carries its key in an invisible anchor, and `pendulab.errata` parses the
tables out of the chapter notebooks' stored outputs (the format is the package's own, so the
parsing is exact) and joins them with `pendulab.published`. Those stored outputs cannot be
stale: `make test` executes every notebook afresh and fails if any stored output differs
(nbval), and a test fails if this page is not what the stored chapters give, so a chapter
that changes a number fails the tests until this page is written again. A unit test checks
that every published key, and every number a chapter quotes as published, has its row here.
"""

_GLOSSARY_INTRO = """
The lab report {cite:p}`milidoni2024` and the thesis {cite:p}`kuzbari2020` are written in
Spanish, and the book quotes their terms where it discusses them. Each entry below is a term
as the documents write it (every spelling they use, and which document uses which), with the
English this book uses for it, a definition, and a link to where the book first uses the
English term: the nearest section, figure, table or equation before its first occurrence in
the chapters' prose, in the order of the chapters. The links are found anew each time this
page is written, by `pendulab.errata.glossary`, so they follow the chapters as they change.
"""


def _tidy(parts: list[str]) -> str:
    """The blocks joined with one blank line between them, and one newline at the end."""
    text = "\n\n".join(part.strip("\n") for part in parts)
    return re.sub(r"\n{3,}", "\n\n", text) + "\n"


def _table(frame, label: str, caption: str) -> str:
    from ..display import table

    return table(frame, label=label, caption=caption).to_markdown()


def errata_markdown(chapters: list[Chapter] | None = None) -> str:
    """The errata page, as MyST Markdown.

    Parameters
    ----------
    chapters : list of Chapter, optional
        The chapters to read (default: those of ``_toc.yml``, as stored).

    Returns
    -------
    str
        The page: its counts, then every published number and claim of both documents, with
        ours, the status and the reason.
    """
    chapters = read_chapters() if chapters is None else chapters
    values, claims = value_errata(chapters), claim_errata(chapters)
    numbers = summary(values, claims)

    def listing(entries, document: str, label: str, what: str) -> str:
        caption = f"Every {what} of the {'lab report' if document == LAB_REPORT else 'thesis'}"
        caption += (
            ", with ours and the status the chapters give it."
            if what == "number"
            else ", and the status the chapters give it."
        )
        return errata_table(entries, document=document, label=label, caption=caption).to_markdown()

    return _tidy(
        [
            "(errata)=\n# Errata: every published number",
            _MADE.format(what="it reads the chapter notebooks as stored, and computes nothing."),
            _ERRATA_INTRO.format(**numbers),
            _table(
                counts(values),
                "tbl-errata-counts",
                "The numbers the two documents publish, by their status on this page.",
            ),
            _LAB_REPORT,
            listing(values, LAB_REPORT, "tbl-errata-lab-report", "number"),
            _THESIS,
            listing(values, THESIS, "tbl-errata-thesis", "number"),
            _CLAIMS.format(**numbers),
            _table(
                counts(claims),
                "tbl-errata-claim-counts",
                "The claims of the two documents, by their status on this page.",
            ),
            listing(claims, LAB_REPORT, "tbl-errata-lab-report-claims", "claim"),
            listing(claims, THESIS, "tbl-errata-thesis-claims", "claim"),
            _STAYS_RIGHT,
        ]
    )


def glossary_markdown(chapters: list[Chapter] | None = None) -> str:
    """The glossary page, as MyST Markdown.

    Parameters
    ----------
    chapters : list of Chapter, optional
        The chapters to read (default: those of ``_toc.yml``, as stored).

    Returns
    -------
    str
        The page: every Spanish term of the documents with its English, a definition and a
        link to where the book first uses it.
    """
    chapters = read_chapters() if chapters is None else chapters
    return _tidy(
        [
            "(glossary)=\n# Glossary: the documents' Spanish terms",
            _MADE.format(what="it reads the chapters' prose as stored, for first uses."),
            _GLOSSARY_INTRO,
            glossary_page(chapters).markdown,
        ]
    )


def write_pages(root: str | Path = BOOK_ROOT) -> list[Path]:
    """Write ``book/errata.md`` and ``book/glossary.md`` from the stored chapters.

    Parameters
    ----------
    root : str or pathlib.Path
        The book's root (the folder of ``_toc.yml``).

    Returns
    -------
    list of pathlib.Path
        The files written.
    """
    root = Path(root)
    chapters = read_chapters(root)
    written = []
    for name, text in zip(
        PAGES, (errata_markdown(chapters), glossary_markdown(chapters)), strict=True
    ):
        path = root / name
        path.write_text(text, encoding="utf-8")
        written.append(path)
    return written
