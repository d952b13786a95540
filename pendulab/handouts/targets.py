"""The book's numbered targets: what ``{numref}``, ``{eq}`` and ``{ref}`` print, per label.

Sphinx numbers what the handouts must write out by hand: with ``numfig`` and
``numfig_secnum_depth: 1`` (the book's ``_config.yml``) figures, tables,
equations and exercises are numbered per chapter, ``<chapter>.<n>`` in
document order, counting only those that have a label (and, for figures and
tables, a caption); sections are ``2``, ``2.1``, ``2.1.1`` from their headings.
The book's figures are code cells with ``metadata.mystnb.figure.name``; its
tables are the ``{table}`` directives that :func:`pendulab.display.table`
writes into markdown outputs; exercises are sphinx-exercise's ``{exercise}``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

from .myst_syntax import HEADING, TARGET, Directive, parse_blocks
from .toc import page_sources

if TYPE_CHECKING:
    from .toc import Chapter

__all__ = ["Target", "index_targets"]

#: Directive name -> the kind of target it numbers.
_NUMBERED = {
    "math": "equation",
    "exercise": "exercise",
    "figure": "figure",
    "table": "table",
    "list-table": "table",
    "csv-table": "table",
}


@dataclass(frozen=True)
class Target:
    """A label of the book and what a reference to it prints.

    Attributes
    ----------
    kind : str
        ``"chapter"``, ``"section"``, ``"figure"``, ``"table"``, ``"equation"``,
        ``"exercise"`` or ``"other"`` (a target before a paragraph).
    number : str
        Its number as the book prints it (``"2.3"``), ``""`` if unnumbered.
    title : str
        A heading's text, a caption, or ``""``.
    """

    kind: str
    number: str
    title: str


class _Numbering:
    """The counters of one chapter while its cells are read in order."""

    def __init__(self, chapter: int | None, targets: dict[str, Target]):
        self.chapter = chapter
        self.targets = targets
        self.counts: dict[str, int] = {}
        self.sections: list[int] = []
        self.pending: list[str] = []

    def number(self, kind: str) -> str:
        self.counts[kind] = self.counts.get(kind, 0) + 1
        prefix = f"{self.chapter}." if self.chapter is not None else ""
        return f"{prefix}{self.counts[kind]}"

    def add(self, label: str | None, target: Target) -> None:
        for name in [*self.pending, *([label] if label else [])]:
            self.targets.setdefault(name, target)
        self.pending = []

    def heading(self, level: int, title: str) -> None:
        if level == 1:
            number = "" if self.chapter is None else str(self.chapter)
            self.add(None, Target("chapter", number, title))
            return
        depth = level - 1
        self.sections = self.sections[:depth] + [0] * (depth - len(self.sections))
        self.sections[depth - 1] += 1
        parts = ([str(self.chapter)] if self.chapter is not None else []) + [
            str(n) for n in self.sections
        ]
        self.add(None, Target("section", ".".join(parts), title))

    def markdown(self, text: str, sections: bool = True) -> None:
        for block in parse_blocks(text.split("\n")):
            if isinstance(block, Directive):
                self.directive(block)
            elif isinstance(block, str):
                if match := TARGET.match(block):
                    self.pending.append(match["label"])
                elif sections and (match := HEADING.match(block)):
                    self.heading(len(match["hashes"]), match["title"])
                elif block.strip() and self.pending:
                    self.add(None, Target("other", "", ""))

    def directive(self, block: Directive) -> None:
        kind = _NUMBERED.get(block.name)
        label = block.options.get("label") or block.options.get("name")
        if kind == "exercise" and "nonumber" not in block.options:
            self.add(label, Target(kind, self.number(kind), block.argument))
        elif kind in ("equation", "figure", "table") and label:
            caption = block.argument if kind == "table" else " ".join(block.body).strip()
            self.add(label, Target(kind, self.number(kind), "" if kind == "equation" else caption))
        elif self.pending:
            self.add(None, Target("other", "", ""))
        self.markdown("\n".join(block.body), sections=False)  # no sections in a directive

    def code_cell(self, cell: dict) -> None:
        figure = cell.get("metadata", {}).get("mystnb", {}).get("figure", {})
        if figure.get("name") and figure.get("caption"):
            self.add(figure["name"], Target("figure", self.number("figure"), figure["caption"]))
        for output in cell.get("outputs", []):
            markdown = output.get("data", {}).get("text/markdown")
            if markdown:
                self.markdown(markdown if isinstance(markdown, str) else "".join(markdown))


def index_targets(chapters: list[Chapter]) -> dict[str, Target]:
    """Every label of the chapters, numbered as the book numbers it.

    Parameters
    ----------
    chapters : list of Chapter
        The book's pages (:func:`~pendulab.handouts.toc.read_chapters` with
        ``pages=True``): notebooks with their stored outputs (the tables are in
        them), and markdown pages.

    Returns
    -------
    dict
        ``label -> Target``. A label defined twice keeps its first target.
    """
    targets: dict[str, Target] = {}
    for chapter in chapters:
        numbering = _Numbering(chapter.number, targets)
        for cell_type, cell in page_sources(chapter.path):
            if cell_type == "markdown":
                numbering.markdown(cell["source"])
            elif cell_type == "code":
                numbering.code_cell(cell)
    return targets
