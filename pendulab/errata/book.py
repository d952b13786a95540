"""The book as files: the chapters ``_toc.yml`` lists, their cells, and the labels they define.

Everything here reads the stored notebooks, never executes them: their
outputs are current because nbval (``make test``) checks that every stored
output equals a fresh execution. A chapter is a notebook of a *numbered* part
of the table of contents; the back matter (this package's pages among it) is
not a chapter.
"""

from __future__ import annotations

import json
import posixpath
import re
from dataclasses import dataclass, field
from pathlib import Path

__all__ = [
    "BOOK_ROOT",
    "book_root",
    "Label",
    "Chapter",
    "toc_entries",
    "read_chapters",
    "page_link",
]

#: The repository root in a source checkout: where ``_toc.yml`` and ``book/`` are.
BOOK_ROOT = Path(__file__).resolve().parents[2]

# A MyST target line, "(sec-x)=", and a heading.
_TARGET = re.compile(r"^\(([A-Za-z][\w.-]*)\)=[ \t]*$", re.MULTILINE)
_HEADING = re.compile(r"^(#{1,6})[ \t]+(.+?)[ \t]*#*[ \t]*$", re.MULTILINE)
# ```{math} with :label:, and a directive's :name: (a figure or table written in markdown).
_MATH_LABEL = re.compile(r"^(`{3,}|:{3,})\{math\}[^\n]*\n(?::[^\n]*\n)*?:label:[ \t]*(\S+)", re.M)
_DIRECTIVE_NAME = re.compile(
    r"^(`{3,}|:{3,})\{(figure|table|list-table|glue:figure)\}[^\n]*\n(?::[^\n]*\n)*?"
    r":name:[ \t]*(\S+)",
    re.MULTILINE,
)
# The :name: of a captioned {table} in a code cell's text/markdown output.
_OUTPUT_TABLE = re.compile(r"^:::\{table\}[^\n]*\n:name:[ \t]*(\S+)", re.MULTILINE)

#: How each kind of label is referred to in MyST.
_ROLES = {"section": "ref", "figure": "numref", "table": "numref", "equation": "eq"}


@dataclass(frozen=True)
class Label:
    """A target a chapter defines, where it defines it.

    Attributes
    ----------
    name : str
        The target name, e.g. ``"fig-servo-steps"``.
    kind : str
        ``"section"`` (a ``(name)=`` target before a heading), ``"figure"``,
        ``"table"`` or ``"equation"``.
    cell : int
        Index of the notebook cell that defines it.
    offset : int
        Character offset in that cell's source (0 for a code cell's figure
        or table).
    """

    name: str
    kind: str
    cell: int
    offset: int

    @property
    def reference(self) -> str:
        """The MyST role that links to it: ``{ref}``, ``{numref}`` or ``{eq}``."""
        return f"{{{_ROLES[self.kind]}}}`{self.name}`"


@dataclass(frozen=True)
class Chapter:
    """One chapter notebook as stored, with its place in the book.

    Attributes
    ----------
    docname : str
        Its Sphinx document name, e.g. ``"book/06_cartpole_model"``.
    path : pathlib.Path
        The ``.ipynb`` file.
    order : int
        Its position among the chapters, from 1 (the ``_toc.yml`` order).
    part : str
        The caption of its part.
    cells : tuple of dict
        The notebook's cells as stored (nbformat 4 JSON).
    """

    docname: str
    path: Path
    order: int
    part: str
    cells: tuple = field(repr=False)

    @property
    def label(self) -> str:
        """The chapter's target (``ch-...``): the first section label of its first cell."""
        for label in self.labels():
            if label.kind == "section":
                return label.name
        raise ValueError(f"{self.path.name}: the first cell has no (ch-...)= target")

    @property
    def title(self) -> str:
        """The chapter's title: its first ``#`` heading."""
        for _, text in self.markdown():
            match = re.search(r"^#[ \t]+(.+?)[ \t]*$", text, re.MULTILINE)
            if match:
                return match.group(1)
        raise ValueError(f"{self.path.name}: no '# ' title")

    def markdown(self) -> list[tuple[int, str]]:
        """The markdown cells' sources.

        Returns
        -------
        list of (int, str)
            ``(cell index, source)`` in notebook order.
        """
        return self._sources("markdown")

    def code(self) -> list[tuple[int, str]]:
        """The code cells' sources.

        Returns
        -------
        list of (int, str)
            ``(cell index, source)`` in notebook order.
        """
        return self._sources("code")

    def _sources(self, kind: str) -> list[tuple[int, str]]:
        return [
            (index, _source(cell))
            for index, cell in enumerate(self.cells)
            if cell.get("cell_type") == kind
        ]

    def markdown_outputs(self) -> list[tuple[int, str]]:
        """The ``text/markdown`` outputs of the code cells, as stored.

        Returns
        -------
        list of (int, str)
            ``(cell index, markdown)`` in notebook order (a cell may have several).
        """
        found = []
        for index, cell in enumerate(self.cells):
            for output in cell.get("outputs", []) if cell.get("cell_type") == "code" else []:
                markdown = output.get("data", {}).get("text/markdown")
                if markdown is not None:
                    found.append((index, _join(markdown)))
        return found

    def labels(self) -> list[Label]:
        """Every target the chapter defines that the rest of the book can refer to.

        Sections (a ``(name)=`` line directly before a heading), equations
        (``{math}`` with ``:label:``), figures and tables written in markdown
        (``:name:``), figures of code cells (their ``mystnb`` metadata) and the
        captioned tables of code cells' outputs.

        Returns
        -------
        list of Label
            In the order they appear (cell, then offset).
        """
        found = []
        for index, cell in enumerate(self.cells):
            if cell.get("cell_type") == "markdown":
                text = _source(cell)
                for match in _TARGET.finditer(text):
                    after = text[match.end() :].lstrip("\n")
                    if _HEADING.match(after):
                        found.append(Label(match.group(1), "section", index, match.start()))
                for match in _MATH_LABEL.finditer(text):
                    found.append(Label(match.group(2), "equation", index, match.start()))
                for match in _DIRECTIVE_NAME.finditer(text):
                    kind = "figure" if "figure" in match.group(2) else "table"
                    found.append(Label(match.group(3), kind, index, match.start()))
            elif cell.get("cell_type") == "code":
                figure = cell.get("metadata", {}).get("mystnb", {}).get("figure", {})
                if figure.get("name"):
                    found.append(Label(figure["name"], "figure", index, 0))
                for output in cell.get("outputs", []):
                    markdown = _join(output.get("data", {}).get("text/markdown", ""))
                    for match in _OUTPUT_TABLE.finditer(markdown):
                        found.append(Label(match.group(1), "table", index, 0))
        return sorted(found, key=lambda label: (label.cell, label.offset))


def _join(text) -> str:
    return "".join(text) if isinstance(text, list) else str(text)


def _source(cell: dict) -> str:
    return _join(cell.get("source", ""))


def book_root(start: Path | str | None = None) -> Path:
    """The book a notebook belongs to: the nearest folder with a ``_toc.yml``, upwards.

    Parameters
    ----------
    start : path-like, optional
        Where to start looking (default: the current directory, which is the
        notebook's folder when Jupyter, MyST-NB or nbval executes it).

    Returns
    -------
    pathlib.Path
        The first of ``start`` and its parents that holds ``_toc.yml``; else
        :data:`BOOK_ROOT` (a notebook downloaded out of the repository reads
        the book of the clone pendulab is installed from).
    """
    here = Path.cwd() if start is None else Path(start)
    for folder in (here, *here.resolve().parents):
        if (folder / "_toc.yml").is_file():
            return folder
    return BOOK_ROOT


def toc_entries(root: Path | str = BOOK_ROOT) -> list[tuple[str, str, bool]]:
    """The files ``_toc.yml`` lists, in order, with their part.

    Parameters
    ----------
    root : path-like, default BOOK_ROOT
        The folder that holds ``_toc.yml``.

    Returns
    -------
    list of (str, str, bool)
        ``(file, part caption, part is numbered)``; ``file`` as written in
        the table of contents (``"book/01_pendulum"``). The root page is not
        listed.

    Raises
    ------
    FileNotFoundError
        If ``root`` has no ``_toc.yml``.
    """
    import yaml  # jupyter-book's dependency; only needed here

    path = Path(root) / "_toc.yml"
    if not path.is_file():
        raise FileNotFoundError(f"no table of contents at {path}")
    toc = yaml.safe_load(path.read_text(encoding="utf-8"))
    entries = []

    def walk(items, caption, numbered):
        for item in items or []:
            if "file" in item:
                entries.append((str(item["file"]), caption, numbered))
            walk(item.get("sections"), caption, numbered)

    for part in toc.get("parts", []):
        walk(part.get("chapters"), part.get("caption", ""), bool(part.get("numbered")))
    walk(toc.get("chapters"), "", bool(toc.get("numbered")))
    return entries


def read_chapters(root: Path | str | None = None) -> list[Chapter]:
    """The chapter notebooks of the book, as stored, in ``_toc.yml`` order.

    Parameters
    ----------
    root : path-like, optional
        The folder that holds ``_toc.yml`` (the repository root); default
        :func:`book_root`.

    Returns
    -------
    list of Chapter
        The notebooks of the numbered parts (a file without an ``.ipynb`` is
        not a notebook chapter and is left out).

    Raises
    ------
    FileNotFoundError
        If ``root`` has no ``_toc.yml``.
    """
    root = book_root() if root is None else Path(root)
    chapters = []
    for name, caption, numbered in toc_entries(root):
        docname = name.removesuffix(".ipynb")
        path = root / f"{docname}.ipynb"
        if not numbered or not path.is_file():
            continue
        notebook = json.loads(path.read_text(encoding="utf-8"))
        cells = tuple(notebook.get("cells", []))
        chapters.append(Chapter(docname, path, len(chapters) + 1, caption, cells))
    return chapters


def page_link(from_docname: str, to_docname: str, anchor: str = "") -> str:
    """The relative URL of a page of the HTML book, as seen from another page.

    Parameters
    ----------
    from_docname : str
        The page that links, e.g. ``"book/errata"``.
    to_docname : str
        The page linked to, e.g. ``"book/02_servo"``.
    anchor : str, optional
        An HTML ``id`` on that page.

    Returns
    -------
    str
        E.g. ``"02_servo.html#tbl-servo-published-servo.pole"``.
    """
    path = posixpath.relpath(to_docname, posixpath.dirname(from_docname) or ".")
    return f"{path}.html" + (f"#{anchor}" if anchor else "")
