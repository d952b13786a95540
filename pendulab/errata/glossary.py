"""The glossary page: the documents' Spanish terms, their English, and the English's first use.

The first use of a term is the first match of its English pattern in the
chapters' prose, in ``_toc.yml`` order; the glossary links it to the nearest
label the chapter defines before that point (a section, figure, table or
equation), or to the chapter itself. It is found anew each time the page is
executed, so it follows the chapters as they change.
"""

from __future__ import annotations

import re
import unicodedata
from collections.abc import Sequence
from dataclasses import dataclass

from .book import Chapter, Label
from .terms import TERMS, Term

__all__ = [
    "FirstUse",
    "prose",
    "first_use",
    "first_uses",
    "sort_key",
    "GlossaryPage",
    "glossary_page",
]

# What is not prose in a markdown cell: each is blanked (spaces, newlines kept) before searching.
_FENCE = re.compile(r"^(`{3,}|:{3,})([^\n]*)\n.*?^\1[ \t]*$", re.MULTILINE | re.DOTALL)
_PROSE_DIRECTIVES = ("admonition", "note", "tip", "important", "warning", "exercise", "solution")
_NOT_PROSE = [
    re.compile(r"<!--.*?-->", re.DOTALL),  # comments (nbgrader's solution markers)
    re.compile(r"\$\$.*?\$\$", re.DOTALL),  # display math
    re.compile(r"\{[\w:.-]+\}`[^`]*`"),  # roles: {numref}`...`, {glue:text}`...`, {cite:p}`...`
    re.compile(r"`[^`\n]*`"),  # inline code
    re.compile(r"(?<![\\$])\$(?!\$)[^$\n]+?\$"),  # inline math
    re.compile(r"^\([\w.-]+\)=[ \t]*$", re.MULTILINE),  # targets
    re.compile(r"^:[\w-]+:.*$", re.MULTILINE),  # directive options (:label:, :class:)
    re.compile(r"\]\([^)\s]*\)"),  # link destinations
    re.compile(r"<[^>\n]+>"),  # HTML tags
]


def _blank(match: re.Match) -> str:
    return re.sub(r"[^\n]", " ", match.group(0))


def prose(markdown: str) -> str:
    """A markdown cell with everything that is not prose blanked out, offsets kept.

    Math, code, roles (``{numref}``, ``{glue:text}``, ...), targets,
    directive options, comments, link destinations and HTML tags become
    spaces; the text of admonitions, exercises and solutions stays, and so
    do headings. Every other character keeps its offset.

    Parameters
    ----------
    markdown : str
        A markdown cell's source.

    Returns
    -------
    str
        The same length as ``markdown``.
    """

    def fence(match: re.Match) -> str:
        head = match.group(2).strip()
        directive = re.match(r"\{([\w:-]+)\}", head)
        if directive and directive.group(1).split(":")[0].split("-")[0] in _PROSE_DIRECTIVES:
            return match.group(0)  # prose inside: its options are blanked below
        return _blank(match)

    text = _FENCE.sub(fence, markdown)
    for pattern in _NOT_PROSE:
        text = pattern.sub(_blank, text)
    return text


@dataclass(frozen=True)
class FirstUse:
    """Where the book first uses a term.

    Attributes
    ----------
    chapter : Chapter
        The first chapter whose prose uses it.
    cell : int
        The markdown cell.
    offset : int
        The character offset of the match in that cell.
    text : str
        The matched text, e.g. ``"settling time"``.
    label : Label or None
        The nearest label the chapter defines before that point (None: link
        to the chapter).
    """

    chapter: Chapter
    cell: int
    offset: int
    text: str
    label: Label | None

    @property
    def reference(self) -> str:
        """MyST that links to it: the chapter, then the label if it is not the chapter's own.

        E.g. ``{ref}`ch-servo`, after {numref}`fig-servo-steps```; a section
        is named (``in the section {ref}`sec-x```), an equation is
        ``after equation {eq}`eq-x```.
        """
        chapter = f"{{ref}}`{self.chapter.label}`"
        label = self.label
        if label is None or label.name == self.chapter.label:
            return chapter
        where = {
            "section": f"in the section {label.reference}",
            "equation": f"after equation {label.reference}",
        }.get(label.kind, f"after {label.reference}")
        return f"{chapter}, {where}"


class _Prose:
    """The chapters' prose and labels, prepared once for many searches."""

    def __init__(self, chapters: Sequence[Chapter]):
        self.chapters = [
            (chapter, [(cell, prose(source)) for cell, source in chapter.markdown()])
            for chapter in chapters
        ]
        self.labels = {chapter.docname: chapter.labels() for chapter in chapters}

    def first(self, term: Term) -> FirstUse | None:
        pattern = re.compile(term.regex, re.IGNORECASE)
        for chapter, cells in self.chapters:
            for cell, text in cells:
                match = pattern.search(text)
                if match is None:
                    continue
                before = [
                    label
                    for label in self.labels[chapter.docname]
                    if (label.cell, label.offset) <= (cell, match.start())
                ]
                label = before[-1] if before else None
                return FirstUse(chapter, cell, match.start(), match.group(0), label)
        return None


def first_use(term: Term, chapters: Sequence[Chapter]) -> FirstUse | None:
    """The first use of a term's English in the chapters' prose.

    Parameters
    ----------
    term : Term
        The term (its :attr:`~pendulab.errata.terms.Term.regex`, case-insensitive).
    chapters : sequence of Chapter
        The chapters, in book order.

    Returns
    -------
    FirstUse or None
        None if no chapter's prose uses it.
    """
    return _Prose(chapters).first(term)


def first_uses(
    chapters: Sequence[Chapter], terms: Sequence[Term] = TERMS
) -> dict[str, FirstUse | None]:
    """The first use of every term.

    Parameters
    ----------
    chapters : sequence of Chapter
        The chapters, in book order (:func:`~pendulab.errata.book.read_chapters`).
    terms : sequence of Term, default TERMS
        The terms.

    Returns
    -------
    dict of str to FirstUse or None
        By English term.
    """
    prepared = _Prose(chapters)
    return {term.english: prepared.first(term) for term in terms}


@dataclass(frozen=True)
class GlossaryPage:
    """The glossary as MyST: a Sphinx ``{glossary}``, shown as markdown in a notebook.

    Attributes
    ----------
    markdown : str
        The directive and its entries.
    terms : int
        How many entries.
    unused : tuple of str
        The English terms no chapter uses (their entries say so).
    """

    markdown: str
    terms: int
    unused: tuple[str, ...]

    def __repr__(self) -> str:
        return f"glossary of {self.terms} terms"

    def _repr_markdown_(self) -> str:
        return self.markdown


def sort_key(text: str) -> str:
    """The key a dictionary sorts Spanish by: accents ignored, case folded.

    *cálculo* comes before *carro*, as in a dictionary (and not after, as in Unicode).

    Parameters
    ----------
    text : str
        A term.

    Returns
    -------
    str
    """
    decomposed = unicodedata.normalize("NFD", text.casefold())
    return "".join(c for c in decomposed if not unicodedata.combining(c))


def _forms(forms: tuple[str, ...]) -> str:
    return ", ".join(f"*{form}*" for form in forms)


def glossary_page(chapters: Sequence[Chapter], terms: Sequence[Term] = TERMS) -> GlossaryPage:
    """The glossary of the Spanish terms: one entry each, with the English and its first use.

    Each entry lists every Spanish form as a term of the glossary, then the
    English term in bold, a definition, which document writes which form, and
    a link to where the book first uses the English. The entries are in the
    order of :func:`sort_key` of their first form.

    Parameters
    ----------
    chapters : sequence of Chapter
        The chapters, in book order.
    terms : sequence of Term, default TERMS
        The terms.

    Returns
    -------
    GlossaryPage

    Raises
    ------
    ValueError
        If two terms share a Spanish form (Sphinx refuses a duplicate term).
    """
    seen: dict[str, str] = {}
    for term in terms:
        for form in term.spanish:
            if form.casefold() in seen:
                raise ValueError(
                    f"the Spanish {form!r} is a form of both {seen[form.casefold()]!r} "
                    f"and {term.english!r}"
                )
            seen[form.casefold()] = term.english
    uses = first_uses(chapters, terms)
    entries = []
    for term in sorted(terms, key=lambda t: sort_key(t.spanish[0])):
        sources = []
        if term.lab_report == term.thesis:
            sources.append("both documents")
        else:
            if term.lab_report:
                sources.append(f"lab report: {_forms(term.lab_report)}")
            if term.thesis:
                sources.append(f"thesis: {_forms(term.thesis)}")
        use = uses[term.english]
        where = f"First used in {use.reference}." if use else "The chapters do not use it."
        body = f"**{term.english}**. {term.definition} ({'; '.join(sources)}.) {where}"
        entries.append("\n".join([*term.spanish, f"  {body}"]))
    markdown = ":::{glossary}\n" + "\n\n".join(entries) + "\n:::"
    unused = tuple(english for english, use in uses.items() if use is None)
    return GlossaryPage(markdown, len(entries), unused)
