"""The book's back matter, generated from the book itself: the errata page and the glossary.

Both read the chapter notebooks as stored (:mod:`~pendulab.errata.book`);
nothing is executed or recomputed. The errata page reads back the chapters'
published-vs-reproduced tables from their stored outputs
(:mod:`~pendulab.errata.shown`), which nbval keeps equal to a fresh
execution, and joins them with :mod:`pendulab.published`
(:mod:`~pendulab.errata.page`). The glossary (:mod:`~pendulab.errata.glossary`,
its terms in :mod:`~pendulab.errata.terms`) links each term to where the
chapters first use it.

* :mod:`~pendulab.errata.book`: the chapters of ``_toc.yml``, their cells and labels;
* :mod:`~pendulab.errata.shown`: the published tables read back from their markdown;
* :mod:`~pendulab.errata.page`: the errata entries, their counts and tables;
* :mod:`~pendulab.errata.glossary` and :mod:`~pendulab.errata.terms`: the documents'
  Spanish terms, their English and its first use;
* :mod:`~pendulab.errata.pages`: the two pages as Markdown, ``book/errata.md`` and
  ``book/glossary.md`` (``python -m pendulab.errata`` writes them).

The public names load on first use (PEP 562), so that the glossary page, which
needs neither pandas nor :mod:`pendulab.published`, does not import them.
"""

from __future__ import annotations

from .._lazy import attach

#: Where each public name lives: ``name -> submodule``.
_SOURCES = {
    "BOOK_ROOT": "book",
    "book_root": "book",
    "Chapter": "book",
    "Label": "book",
    "page_link": "book",
    "read_chapters": "book",
    "toc_entries": "book",
    "CLAIM_CATEGORIES": "page",
    "VALUE_CATEGORIES": "page",
    "Appearance": "page",
    "Erratum": "page",
    "appearances": "page",
    "claim_errata": "page",
    "counts": "page",
    "errata_frame": "page",
    "errata_table": "page",
    "summary": "page",
    "value_errata": "page",
    "ShownRow": "shown",
    "ShownTable": "shown",
    "read_tables": "shown",
    "PAGES": "pages",
    "errata_markdown": "pages",
    "glossary_markdown": "pages",
    "write_pages": "pages",
    "split_status": "shown",
}
_SUBMODULES = ("book", "glossary", "page", "pages", "shown", "terms")

__all__ = list(_SOURCES)


__getattr__, __dir__ = attach(__name__, _SOURCES, _SUBMODULES, __all__)
