"""The book's bibliography style: author-year labels, ordinal editions, degree works.

A local Sphinx extension (registered in ``_config.yml``) that adds the pybtex
formatting style ``pendulab`` used by ``bibtex_default_style``. Its labels are
the author-year text of the in-text citations (``Franklin et al., 1998``), its
entries are sorted by author with accents folded (Åström under A), editions
print as ordinals (``3rd edition``), a thesis prints its own ``type`` (the degree
work it is) and every entry ends with its DOI or URL when it has one.
"""

from __future__ import annotations

import unicodedata
from collections import Counter

import pybtex.plugin
from pybtex.richtext import Text
from pybtex.style.formatting import toplevel
from pybtex.style.formatting.unsrt import Style as UnsrtStyle
from pybtex.style.formatting.unsrt import date
from pybtex.style.labels import BaseLabelStyle
from pybtex.style.sorting import BaseSortingStyle
from pybtex.style.template import (
    field,
    first_of,
    optional,
    optional_field,
    sentence,
    words,
)

__all__ = ["AuthorYearLabelStyle", "FoldedAuthorYearSortingStyle", "PendulabStyle", "setup"]


def plain(latex: str) -> str:
    """Decode LaTeX to Unicode and drop the braces.

    Parameters
    ----------
    latex : str
        A BibTeX field or name part, e.g. ``"{\\AA}str{\\"o}m"``.

    Returns
    -------
    str
        The text as printed, e.g. ``"Åström"``.
    """
    return Text.from_latex(latex).render_as("text")


def fold(text: str) -> str:
    """Sort key of a text: accents removed, case folded (``Åström`` -> ``astrom``).

    Parameters
    ----------
    text : str
        Unicode text.

    Returns
    -------
    str
        The folded text.
    """
    decomposed = unicodedata.normalize("NFKD", text)
    return "".join(c for c in decomposed if not unicodedata.combining(c)).casefold()


def _surname(person) -> str:
    return plain(" ".join(person.prelast_names + person.last_names))


def _persons(entry):
    return entry.persons.get("author") or entry.persons.get("editor") or []


def author_text(entry) -> str:
    """The author part of an author-year citation, as sphinxcontrib-bibtex writes it.

    Parameters
    ----------
    entry : pybtex.database.Entry
        The bibliography entry.

    Returns
    -------
    str
        ``"A"``, ``"A and B"`` or ``"A et al."`` (surnames with their von part).
    """
    names = [_surname(person) for person in _persons(entry)]
    if not names:
        return plain(entry.fields.get("title", entry.key))
    if len(names) == 1:
        return names[0]
    if len(names) == 2:
        return f"{names[0]} and {names[1]}"
    return f"{names[0]} et al."


class AuthorYearLabelStyle(BaseLabelStyle):
    """Labels ``Author, year`` (``a``, ``b`` appended to labels that repeat)."""

    def format_labels(self, sorted_entries):
        """Yield one label per entry, in order.

        Parameters
        ----------
        sorted_entries : iterable of pybtex.database.Entry
            The entries, already sorted.

        Returns
        -------
        iterator of str
            Their labels.
        """
        entries = list(sorted_entries)
        labels = [f"{author_text(e)}, {e.fields.get('year', 'n.d.')}" for e in entries]
        count = Counter(labels)
        seen: Counter = Counter()
        for label in labels:
            if count[label] == 1:
                yield label
            else:
                yield f"{label}{chr(ord('a') + seen[label])}"
                seen[label] += 1


class FoldedAuthorYearSortingStyle(BaseSortingStyle):
    """Sort by author surnames (accents folded), then year, then title."""

    def sorting_key(self, entry):
        """Key of one entry.

        Parameters
        ----------
        entry : pybtex.database.Entry
            The bibliography entry.

        Returns
        -------
        tuple of str
            ``(authors, year, title)``, folded.
        """
        persons = " ; ".join(
            f"{_surname(p)}, {plain(' '.join(p.first_names + p.middle_names))}"
            for p in _persons(entry)
        )
        return (
            fold(persons),
            entry.fields.get("year", ""),
            fold(plain(entry.fields.get("title", ""))),
        )


def ordinal(number: str) -> str:
    """``"3"`` -> ``"3rd"``; a word such as ``"Second"`` is returned lower-cased.

    Parameters
    ----------
    number : str
        An edition as written in the ``.bib`` file.

    Returns
    -------
    str
        The edition as an ordinal.
    """
    text = str(number).strip()
    if not text.isdigit():
        return text.lower()
    n = int(text)
    suffix = "th" if 10 <= n % 100 <= 20 else {1: "st", 2: "nd", 3: "rd"}.get(n % 10, "th")
    return f"{n}{suffix}"


class PendulabStyle(UnsrtStyle):
    """``unsrt`` with author-year labels, folded author sorting, ordinal editions and theses."""

    default_label_style = AuthorYearLabelStyle
    default_sorting_style = FoldedAuthorYearSortingStyle

    def format_edition(self, e):
        """``3rd edition`` from ``edition = {3}``."""
        return optional[words[field("edition", apply_func=ordinal), "edition"]]

    def _thesis(self, e, default):
        return toplevel[
            sentence[self.format_names("author")],
            self.format_title(e, "title"),
            sentence[
                first_of[optional_field("type"), default],
                field("school"),
                optional_field("address"),
                date,
            ],
            sentence[optional_field("note")],
            self.format_web_refs(e),
        ]

    def get_mastersthesis_template(self, e):
        """A thesis described by its ``type`` (e.g. an undergraduate degree work)."""
        return self._thesis(e, "Master's thesis")

    def get_phdthesis_template(self, e):
        """A PhD thesis, described by its ``type`` when it has one."""
        return self._thesis(e, "PhD thesis")


def setup(app):
    """Register the ``pendulab`` pybtex style.

    Parameters
    ----------
    app : sphinx.application.Sphinx
        The Sphinx application.

    Returns
    -------
    dict
        Extension metadata.
    """
    pybtex.plugin.register_plugin("pybtex.style.formatting", "pendulab", PendulabStyle)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
