"""The book's chapters as Jupyter Book numbers them, read from ``_toc.yml``.

Jupyter Book 1 (``format: jb-book``) numbers the chapters of the parts marked
``numbered: true``; with ``use_multitoc_numbering`` (the book's setting) the
numbers run on across parts, 1 to 10 for the book's ten notebooks. A
chapter's number is what the book prints ("Chapter 3") and what
``python -m pendulab handouts --chapters 3`` asks for. Pages that are not
notebooks (the back matter's ``.md`` files) are not chapters here.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass
from pathlib import Path

import yaml

__all__ = ["Chapter", "read_chapters", "page_sources"]


@dataclass(frozen=True)
class Chapter:
    """A notebook chapter of the book.

    Attributes
    ----------
    number : int or None
        Its number in the book (None in an unnumbered part).
    path : pathlib.Path
        The notebook, ``<book>/book/NN_name.ipynb``.
    title : str
        The text of its first ``#`` heading (the file's stem if it has none).
    """

    number: int | None
    path: Path
    title: str

    @property
    def name(self) -> str:
        """The notebook's file name, e.g. ``02_servo.ipynb``."""
        return self.path.name


def page_sources(path: Path) -> list[tuple[str, dict]]:
    """A page's cells as ``(cell_type, cell)``: a notebook's, or a markdown file as one cell.

    Parameters
    ----------
    path : pathlib.Path
        A ``.ipynb`` notebook or a ``.md`` page.

    Returns
    -------
    list of (str, dict)
        The cell type and the cell (with ``source`` as one string).
    """
    if path.suffix != ".ipynb":
        return [("markdown", {"source": path.read_text(encoding="utf-8")})]
    cells = []
    for cell in json.loads(path.read_text(encoding="utf-8")).get("cells", []):
        source = cell.get("source", "")
        cell = {**cell, "source": source if isinstance(source, str) else "".join(source)}
        cells.append((cell.get("cell_type", ""), cell))
    return cells


def _title(path: Path) -> str:
    """The first ``# `` heading of a page's markdown."""
    for cell_type, cell in page_sources(path):
        match = re.search(r"^#[ \t]+(.+?)[ \t#]*$", cell["source"], re.M)
        if cell_type == "markdown" and match:
            return match.group(1)
    return path.stem


def _entries(toc: dict) -> list[tuple[str, bool]]:
    """``(file, numbered)`` for each top-level chapter, parts or not."""
    if "parts" in toc:
        return [
            (entry["file"], bool(part.get("numbered", False)))
            for part in toc["parts"]
            for entry in part.get("chapters", [])
            if "file" in entry
        ]
    numbered = bool(toc.get("options", {}).get("numbered", toc.get("numbered", False)))
    return [(entry["file"], numbered) for entry in toc.get("chapters", []) if "file" in entry]


def read_chapters(toc: Path, book_dir: Path, *, pages: bool = False) -> list[Chapter]:
    """The notebook chapters that ``toc`` lists, in order, with their numbers.

    Parameters
    ----------
    toc : pathlib.Path
        The book's ``_toc.yml``.
    book_dir : pathlib.Path
        The book's root: the files of ``toc`` are relative to it.
    pages : bool
        Also list the entries that are markdown pages (for their targets).

    Returns
    -------
    list of Chapter
        Every entry that is a notebook (``<file>.ipynb`` exists), numbered as
        the book numbers it; with ``pages``, the ``.md`` entries too.

    Raises
    ------
    ValueError
        If ``toc`` is missing or is not a Jupyter Book table of contents, or if
        an entry names a file that does not exist.
    """
    toc, book_dir = Path(toc), Path(book_dir)
    try:
        content = yaml.safe_load(toc.read_text(encoding="utf-8"))
    except OSError as error:
        raise ValueError(f"{toc}: cannot read the table of contents ({error.strerror})") from None
    except yaml.YAMLError as error:
        raise ValueError(f"{toc}: not valid YAML ({' '.join(str(error).split())})") from None
    if not isinstance(content, dict) or not ("parts" in content or "chapters" in content):
        raise ValueError(f"{toc}: not a Jupyter Book table of contents (no parts or chapters)")
    chapters = []
    number = 0
    for file, numbered in _entries(content):
        number += numbered  # a page of markdown in a numbered part takes a number too
        stem = book_dir / file
        candidates = [stem] if stem.suffix else [stem.with_suffix(s) for s in (".ipynb", ".md")]
        path = next((c for c in candidates if c.exists()), None)
        if path is None:
            raise ValueError(f"{toc}: {file}: no such file ({candidates[0]})")
        if path.suffix == ".ipynb" or pages:
            chapters.append(Chapter(number if numbered else None, path, _title(path)))
    return chapters
