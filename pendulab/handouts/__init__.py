"""The book's chapters as coursework: student notebooks, instructor notebooks, handouts.

``python -m pendulab handouts --out DIR [--chapters N ...]`` (:mod:`.command`) or
:func:`~pendulab.handouts.coursework.write_handouts` write, per chapter,
``DIR/student/NN_name.ipynb``, ``DIR/student/NN_name.pdf`` (or ``.html`` without TeX)
and ``DIR/instructor/NN_name.ipynb``.

* :mod:`~pendulab.handouts.solutions`: nbgrader's solution markers and stubs, as an
  nbconvert preprocessor (:class:`~pendulab.handouts.solutions.ClearSolutions`);
* :mod:`~pendulab.handouts.plain_markdown`: the book's MyST rewritten as plain
  markdown (exercise directives, roles, glued numbers), and myst-nb's plumbing tidied;
* :mod:`~pendulab.handouts.myst_syntax`, :mod:`~pendulab.handouts.targets`,
  :mod:`~pendulab.handouts.bibliography`, :mod:`~pendulab.handouts.toc`: what that
  needs from the book (its directives, its numbered labels, its citations, its chapters);
* :mod:`~pendulab.handouts.printable`: the printable handout (nbconvert's PDF or a
  self-contained HTML file);
* :mod:`~pendulab.handouts.coursework`: the three files of a chapter.

Why not nbgrader itself. nbgrader's markers and its ``ClearSolutions`` and
``ClearOutput`` preprocessors are what instructors know, and the handouts keep
them exactly: same markers, same stubs, same indentation, and the instructor
notebook keeps the markers, so nbgrader runs on it. But nbgrader is a course
manager: ``pip install nbgrader==0.9.6`` into the book's environment (measured with
``pip install --dry-run --report`` and ``pip download``) adds 49 distributions,
46 MB of wheels and 129 MB installed, among them JupyterLab (43 MB), the
Notebook server (17 MB), jupyter_server, alembic with its database migrations,
rapidfuzz and the widgets, for two preprocessors of about 150 lines. nbconvert,
which nbgrader's preprocessors are built on, adds 6 distributions (2.7 MB of
wheels, 9.4 MB installed) and also makes the PDF and HTML handouts, so the
preprocessors here are nbconvert ``Preprocessor`` subclasses: ``ClearSolutions``
re-implements nbgrader's (with its trait names, so an nbgrader configuration
applies), and nbgrader's ``ClearOutput`` is nbconvert's ``ClearOutputPreprocessor``,
used as it is.

The public names load on first use (PEP 562): importing
:mod:`pendulab.handouts.command` for the command line does not import nbconvert.
"""

from __future__ import annotations

from .._lazy import attach

#: Where each public name lives: ``name -> submodule``.
_SOURCES = {
    "BOOK_DIR": "coursework",
    "Book": "coursework",
    "Handout": "coursework",
    "read_book": "coursework",
    "make_handout": "coursework",
    "write_handouts": "coursework",
    "BEGIN_SOLUTION": "solutions",
    "END_SOLUTION": "solutions",
    "CODE_STUB": "solutions",
    "TEXT_STUB": "solutions",
    "ClearSolutions": "solutions",
    "clear_solution_regions": "solutions",
    "has_solution": "solutions",
    "MarkdownContext": "plain_markdown",
    "PlainMarkdown": "plain_markdown",
    "to_plain_markdown": "plain_markdown",
    "glue_values": "plain_markdown",
    "html_handout": "printable",
    "pdf_handout": "printable",
    "tex_available": "printable",
    "Chapter": "toc",
    "read_chapters": "toc",
    "Target": "targets",
    "index_targets": "targets",
}
_SUBMODULES = (
    "bibliography",
    "command",
    "coursework",
    "myst_syntax",
    "plain_markdown",
    "printable",
    "solutions",
    "targets",
    "toc",
)

__all__ = list(_SOURCES)


__getattr__, __dir__ = attach(__name__, _SOURCES, _SUBMODULES, __all__)
