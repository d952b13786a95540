"""Each chapter notebook as coursework: a student notebook, an instructor notebook, a handout.

:func:`write_handouts` writes, per chapter, ``out/student/NN_name.ipynb`` (solutions
replaced by nbgrader's stubs, outputs cleared), ``out/student/NN_name.pdf`` or
``.html`` (the printable handout, :mod:`~pendulab.handouts.printable`) and
``out/instructor/NN_name.ipynb`` (complete, with outputs), each with a header
cell naming the chapter, the package's version and how to install it; the MyST
of both notebooks is rewritten as plain markdown
(:mod:`~pendulab.handouts.plain_markdown`).

The instructor notebook keeps the book's stored outputs rather than running
the chapter again: ``make test`` runs every chapter under nbval and compares
its outputs with the stored ones, so they are the current results, and copying
costs milliseconds where executing the ten chapters costs about a minute.
``execute=True`` (``--execute``) runs the chapter instead, for a book whose
stored outputs are not checked; a chapter with a code cell that was never run
is refused unless it is executed.
"""

from __future__ import annotations

import copy
import re
from dataclasses import dataclass
from pathlib import Path

import nbformat
import yaml
from nbconvert.preprocessors import ClearOutputPreprocessor

from .. import __version__
from .bibliography import read_bibliography
from .plain_markdown import NUMFIG_FORMAT, MarkdownContext, PlainMarkdown, glue_values
from .printable import MATHJAX, html_handout, pdf_handout, tex_available
from .solutions import ClearSolutions
from .targets import index_targets
from .toc import Chapter, read_chapters

__all__ = [
    "BOOK_DIR",
    "Book",
    "Handout",
    "read_book",
    "make_handout",
    "write_handouts",
]

#: The book of a source checkout: the repository root, where ``_toc.yml`` is.
BOOK_DIR = Path(__file__).resolve().parent.parent.parent

_SETUP = (
    "**Setting up.** This notebook runs on the `pendulab` package and the recordings in the "
    "`data/` folder of the pendulab repository: `pendulab` finds `data/` in the clone it was "
    "installed from, so the notebook can be anywhere. With `git`, GNU `make` and Python 3.11, "
    "clone the repository and run `make venv` in it (the exact pins of `requirements.lock`, "
    "and `pendulab` installed from the clone); then open this notebook with the Python of "
    "`.venv` (for Jupyter: `.venv/bin/python -m ipykernel install --user --name pendulab`, "
    "then choose the kernel **pendulab**). Without `make`, in the clone and in an environment "
    "of your own: `pip install -r requirements.lock`, then `pip install --no-deps -e .` "
    "(`pip install -e .` alone installs `pendulab`, but not the book's `myst-nb` that the "
    "notebook's `display.glue_*` cells use)."
)

_STUDENT = (
    "**Your work.** After each exercise come the cells of your solution: replace "
    "`# YOUR CODE HERE` and `raise NotImplementedError()` by your code, and "
    "`YOUR ANSWER HERE` by your answer. Everything else runs as it is, from the top; "
    "*Run All* stops at the first exercise not yet done."
)

_INSTRUCTOR = (
    "**This copy** has the worked solutions and the outputs ({outputs}). The solutions "
    "are marked as nbgrader marks them, `### BEGIN SOLUTION` ... `### END SOLUTION` in code "
    "cells and `<!-- BEGIN SOLUTION -->` ... `<!-- END SOLUTION -->` in markdown cells; the "
    "student copy has nbgrader's stubs in their place. To make the student copy with "
    "nbgrader instead, put this notebook in its `source/<assignment>/` folder and run "
    "`nbgrader generate_assignment <assignment>` (after marking the solution cells with "
    "nbgrader's *Create Assignment* toolbar, or with `--ClearSolutions.enforce_metadata=False`)."
)


@dataclass(frozen=True)
class Book:
    """What the handouts of a book need from it: chapters, numbers, references.

    Attributes
    ----------
    root : pathlib.Path
        The book's root (``_toc.yml`` and ``_config.yml``).
    chapters : list of Chapter
        Its notebook chapters (:func:`~pendulab.handouts.toc.read_chapters`).
    targets : dict
        ``label -> Target`` over every chapter.
    references : dict
        ``key -> Reference`` of its ``.bib`` files.
    numfig_format : dict
        The formats of numbered references (``_config.yml``'s ``numfig_format``).
    """

    root: Path
    chapters: list
    targets: dict
    references: dict
    numfig_format: dict


@dataclass(frozen=True)
class Handout:
    """One chapter's coursework, in memory.

    Attributes
    ----------
    chapter : Chapter
        The chapter.
    student : nbformat.NotebookNode
        The student notebook: stubs, no outputs.
    instructor : nbformat.NotebookNode
        The instructor notebook: complete, with outputs.
    printable : nbformat.NotebookNode
        The student notebook with the outputs of the cells that hold no
        solution: what the printed handout shows.
    """

    chapter: Chapter
    student: object
    instructor: object
    printable: object


def read_book(book_dir: Path = BOOK_DIR, toc: Path | None = None) -> Book:
    """Read a Jupyter Book's chapters, targets and bibliography.

    Parameters
    ----------
    book_dir : pathlib.Path
        The book's root; default the checkout ``pendulab`` is installed from.
    toc : pathlib.Path, optional
        Its table of contents; default ``book_dir / "_toc.yml"``.

    Returns
    -------
    Book
        The book.

    Raises
    ------
    ValueError
        If the table of contents is missing or invalid.
    """
    book_dir = Path(book_dir)
    toc = Path(toc) if toc is not None else book_dir / "_toc.yml"
    pages = read_chapters(toc, book_dir, pages=True)
    chapters = [page for page in pages if page.path.suffix == ".ipynb"]
    config_path = book_dir / "_config.yml"
    config = {}
    if config_path.is_file():
        config = yaml.safe_load(config_path.read_text(encoding="utf-8")) or {}
    bibfiles = [book_dir / name for name in config.get("bibtex_bibfiles", [])]
    formats = dict(NUMFIG_FORMAT)
    formats.update(config.get("sphinx", {}).get("config", {}).get("numfig_format", {}) or {})
    return Book(book_dir, chapters, index_targets(pages), read_bibliography(bibfiles), formats)


def _relative(path: Path, root: Path) -> Path:
    try:
        return path.resolve().relative_to(root.resolve())
    except ValueError:
        return path


def _header(chapter: Chapter, role: str, outputs: str = "") -> object:
    number = f"Chapter {chapter.number}. " if chapter.number is not None else ""
    kind = "student handout" if role == "student" else "instructor copy"
    lines = [
        f"# {number}{chapter.title}: {kind}",
        "",
        f"*pendulab {__version__}; made by `python -m pendulab handouts` from the book's "
        f"`{chapter.name}`.*",
        "",
        _STUDENT if role == "student" else _INSTRUCTOR.format(outputs=outputs),
        "",
        _SETUP,
    ]
    return nbformat.v4.new_markdown_cell("\n".join(lines), metadata={"tags": ["handout-header"]})


#: The book's first-cell note on running a chapter, which the header replaces in a handout.
_RUNNING_NOTE = re.compile(
    r"^(?P<fence>`{3,}|:{3,})\{admonition\}[ \t]*Running this notebook[ \t]*\n"
    r".*?^(?P=fence)[ \t]*$\n?",
    re.M | re.S,
)


def _drop_running_note(nb) -> None:
    for cell in nb.cells[:1]:
        if cell.cell_type == "markdown":
            cell.source = _RUNNING_NOTE.sub("", cell.source)


def _check_executed(nb, where: str) -> None:
    for index, cell in enumerate(nb.cells):
        if cell.cell_type == "code" and cell.source.strip() and cell.execution_count is None:
            raise ValueError(
                f"{where}: cell {index} has never been run; run the chapter "
                "(make refresh) or make the handouts with execute=True (--execute)"
            )


def _execute(nb, chapter: Chapter, where: str) -> None:
    from nbclient import NotebookClient
    from nbclient.exceptions import CellExecutionError

    client = NotebookClient(
        nb,
        timeout=600,
        kernel_name=nb.metadata.get("kernelspec", {}).get("name", "python3"),
        resources={"metadata": {"path": str(chapter.path.parent)}},
    )
    try:
        client.execute()
    except CellExecutionError as error:
        problem = " ".join(f"{error.ename}: {error.evalue}".split())
        raise ValueError(f"{where}: the chapter fails when run ({problem})") from None


def make_handout(book: Book, chapter: Chapter, *, execute: bool = False) -> Handout:
    """A chapter's student, instructor and printable notebooks, in memory.

    Parameters
    ----------
    book : Book
        The book (:func:`read_book`).
    chapter : Chapter
        One of ``book.chapters``.
    execute : bool
        Run the chapter for the instructor notebook instead of copying the
        book's stored outputs.

    Returns
    -------
    Handout
        The three notebooks.

    Raises
    ------
    ValueError
        If a solution region's markers are unbalanced (naming the notebook and
        the cell), or the chapter was never run (without ``execute``).
    """
    where = _relative(chapter.path, book.root)
    nb = nbformat.read(chapter.path, as_version=4)
    resources = {"metadata": {"name": where.stem, "path": str(where.parent)}}
    if execute:
        _execute(nb, chapter, str(where))
        outputs = f"executed with pendulab {__version__}"
    else:
        _check_executed(nb, str(where))
        outputs = "the book's stored outputs, which its tests check against a fresh run"
    values, in_solutions = glue_values(nb)
    _drop_running_note(nb)
    context = MarkdownContext(
        book.targets, book.references, values, in_solutions, False, book.numfig_format
    )

    student = copy.deepcopy(nb)
    ClearSolutions().preprocess(student, resources)
    student_context = copy.copy(context)
    student_context.student = True
    PlainMarkdown(context=student_context).preprocess(student, resources)
    printable = copy.deepcopy(student)
    clear = ClearOutputPreprocessor(remove_metadata_fields={"collapsed", "scrolled", "execution"})
    clear.preprocess(student, {})
    student.cells.insert(0, _header(chapter, "student"))
    printable.cells.insert(0, _header(chapter, "student"))

    instructor = copy.deepcopy(nb)
    PlainMarkdown(context=context).preprocess(instructor, {})
    instructor.cells.insert(0, _header(chapter, "instructor", outputs))
    return Handout(chapter, student, instructor, printable)


def _select(book: Book, chapters) -> list[Chapter]:
    by_number = {c.number: c for c in book.chapters if c.number is not None}
    if chapters is None:
        return [c for c in book.chapters if c.number is not None]
    chosen = []
    for number in chapters:
        if number not in by_number:
            known = ", ".join(str(n) for n in by_number) or "none"
            raise ValueError(f"chapter {number}: the book has no such chapter (it has {known})")
        if by_number[number] not in chosen:
            chosen.append(by_number[number])
    return chosen


def _writable(folder: Path) -> None:
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        reason = error.strerror or type(error).__name__
        raise ValueError(f"{folder}: cannot write the handouts there ({reason})") from None


def write_handouts(
    out_dir: Path,
    chapters: list[int] | None = None,
    *,
    book_dir: Path = BOOK_DIR,
    toc: Path | None = None,
    execute: bool = False,
    printable: str = "auto",
) -> list[Path]:
    """Write the student, printable and instructor handouts of chapters of the book.

    Parameters
    ----------
    out_dir : pathlib.Path
        The folder to write into (created if missing): ``student/`` and
        ``instructor/`` under it get files named after the chapters' notebooks.
    chapters : list of int, optional
        The chapters' numbers as the book numbers them; default every numbered
        notebook chapter of the table of contents.
    book_dir : pathlib.Path
        The book's root; default the checkout ``pendulab`` is installed from.
    toc : pathlib.Path, optional
        The table of contents; default ``book_dir / "_toc.yml"``.
    execute : bool
        Run each chapter for its instructor notebook instead of copying the
        book's stored outputs.
    printable : {"auto", "pdf", "html"}
        The printable handout: ``"auto"`` makes a PDF where xelatex and pandoc
        are installed, else one self-contained HTML file.

    Returns
    -------
    list of pathlib.Path
        The files written, per chapter: student notebook, printable handout,
        instructor notebook.

    Raises
    ------
    ValueError
        For a chapter the book does not have, an ``out_dir`` that cannot be
        written, a notebook whose solution markers are unbalanced (naming the
        file and the cell), or a PDF asked for without TeX. Nothing is written
        unless every chapter could be made.
    """
    if printable not in ("auto", "pdf", "html"):
        raise ValueError(f"printable: must be auto, pdf or html, not {printable!r}")
    if printable == "pdf" and not tex_available():
        raise ValueError("printable: a PDF needs xelatex and pandoc on PATH")
    book = read_book(book_dir, toc)
    selected = _select(book, chapters)
    out_dir = Path(out_dir)
    for folder in (out_dir, out_dir / "student", out_dir / "instructor"):
        _writable(folder)
    pdf = printable == "pdf" or (printable == "auto" and tex_available())
    mathjax = book.root / MATHJAX
    files: list[tuple[Path, bytes]] = []
    for chapter in selected:
        handout = make_handout(book, chapter, execute=execute)
        stem = Path(chapter.name).stem
        title = handout.student.cells[0].source.splitlines()[0].lstrip("# ")
        if pdf:
            printed = ("pdf", pdf_handout(handout.printable, title))
        else:
            printed = ("html", html_handout(handout.printable, title, mathjax).encode("utf-8"))
        files += [
            (
                out_dir / "student" / chapter.name,
                (nbformat.writes(handout.student) + "\n").encode(),
            ),
            (out_dir / "student" / f"{stem}.{printed[0]}", printed[1]),
            (
                out_dir / "instructor" / chapter.name,
                (nbformat.writes(handout.instructor) + "\n").encode(),
            ),
        ]
    written = []
    for path, content in files:
        try:
            path.write_bytes(content)
        except OSError as error:
            reason = error.strerror or type(error).__name__
            raise ValueError(f"{path}: cannot write the handout ({reason})") from None
        written.append(path)
    return written
